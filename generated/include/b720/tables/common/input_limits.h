// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/common/input_limits.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// What the b720 command accepts on its command line and in the files it reads beyond a scenario or a campaign (a record b720 replay plays back, a --site): sanity bounds, not aircraft data, each far around what a real input can be, so that a typo or a file that is not a record is refused with a message naming it instead of being flown, sent to FlightGear or held in memory.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/common/input_limits_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::common {

namespace detail_input_limits {
}  // namespace detail_input_limits

}  // namespace b720::tables::common
