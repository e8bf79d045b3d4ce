// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/localizer_blend.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The localizer's complementary path (issue 24, the autoland's lateral half): an addition beyond the report, whose LOCALIZER law is the beam error's straight and integrated gains with the path damping, and whose flare holds the heading (autopilot.yaml flare_heading_gain) while the bank limit closes to the runway, so that a gust's drift in the flare went uncorrected (tuning runs 186 and 261 of autoland.yaml, seed 720: 10-12 ft/s of cross-track speed after a 35 ft/s side gust at 30 ft, 41 and 72 ft off at the contact, the bank command at its 2.5 deg). The offset from the beam is blended with the inertial cross-track speed (runtime/autopilot/src/localizer_blend.cc); the localizer law takes the blend below its height, and in the flare the heading held moves to steer the track back onto the centreline with the rudder.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/autopilot/localizer_blend_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::autopilot {

namespace detail_localizer_blend {
}  // namespace detail_localizer_blend

}  // namespace b720::tables::autopilot
