// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/landing_monitor.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The landing monitor (issue 24 item 6, an addition beyond the report): below the approach gates' 500 ft and down to the commit height, an approach in glide-slope track or the flare under LOCALIZER track that is leaving what lands (the glide path by many feet, a sink, a bank, the centreline, the stall warning's angle of attack) goes around with its reason. Below the commit height the landing is committed: a go-around from there touches down anyway. The report's autopilot has none of it; each value says what chose it (the 20-seed turbulence_levels campaign, tuned on its moderate and severe seeds; the cost on the default campaign in docs/autoland.md).

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/autopilot/landing_monitor_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::autopilot {

namespace detail_landing_monitor {
}  // namespace detail_landing_monitor

}  // namespace b720::tables::autopilot
