// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/glideslope_damper.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Glide-slope track's vertical-speed path (issue 24 item 2): an addition beyond the report, whose GLIDE SLOPE TRACK law is the beam deviation's straight and integrated gains only, so that a vertical gust acts on the pitch command only once it has become a beam error (in the default campaign's turbulence the sink at 100 ft was 12.4 +- 3.7 ft/s and the largest deviation below the 1,000 ft gate 1.2 dots, p95 2.0). The rate at which the aircraft goes below the path, from the inertial vertical speed against the glide path's sink at the ground speed, is washed out and added to the pitch command times a gain (runtime/autopilot/src/glideslope_damper.cc).

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/autopilot/glideslope_damper_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::autopilot {

namespace detail_glideslope_damper {
}  // namespace detail_glideslope_damper

}  // namespace b720::tables::autopilot
