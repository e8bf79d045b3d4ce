// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/flare.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The autoland's pitch side beyond the report's FLARE MODE text (issue 24): the flare's trigger on radio height, its time constant chosen at engagement from the sensed sink, its load-factor feedback, its height schedule, and the alpha protection of every pitch mode. The report's exponential law and its h_F (autopilot.yaml flare_final_altitude) stay (the height schedule flies the same curve on height, not on the clock); every entry here is an addition beyond the report.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/autopilot/flare_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::autopilot {

namespace detail_flare {
}  // namespace detail_flare

}  // namespace b720::tables::autopilot
