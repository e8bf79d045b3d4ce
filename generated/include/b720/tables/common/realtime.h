// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/common/realtime.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Flying in real time (b720 fly): the pacing policy, the rates the panel and FlightGear are fed at, when an input counts as stale, and the instructor's reposition points. None is aircraft data; each is a design value of the simulator, stated with its reason.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/common/realtime_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::common {

namespace detail_realtime {
}  // namespace detail_realtime

}  // namespace b720::tables::common
