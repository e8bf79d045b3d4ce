// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/approach_guard.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The approach's guards (issue 24 items 6 and 7), all additions beyond the report: the localizer capture path (a turn onto the course planned on the closure rate), the re-arm after a loss, the glide-slope capture from above and its pitch limiter, the go-around gates that end an approach that cannot land, and the wind-shear alert and escape. The report's autopilot has none of them; each value says what chose it.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/autopilot/approach_guard_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::autopilot {

namespace detail_approach_guard {
}  // namespace detail_approach_guard

}  // namespace b720::tables::autopilot
