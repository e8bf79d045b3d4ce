// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/common/scenario_limits.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// What a scenario file (runtime/scenario/src/scenario.cc), the b720 trim options and the panel's weather form accept, and the defaults they use when a key is left out. None is aircraft data: each bound is a sanity range far around what a flight can be, so that a typo (altitude_ft: 200000 for 20000) is refused with a message naming the key and the range. Bounds that are aircraft data (surface stops, stabilizer travel, the data's flap range, the loading envelope) come from the aircraft's own tables, not from here.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/common/scenario_limits_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::common {

namespace detail_scenario_limits {
}  // namespace detail_scenario_limits

}  // namespace b720::tables::common
