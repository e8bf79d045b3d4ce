// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/align.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The autopilot's runway align (decrab) in the flare and the bank envelope of the localizer modes: an addition beyond the report, whose autopilot ends the lateral channel at the flare's bank limit and gives no decrab (its pilot lands the crab). The align keeps the roll channel's localizer law closed through the decrab (the scenario pilot's decrab, pilot_aid.yaml, turns the channels off and steers the track only); the rudder yaws the nose to the runway heading, the aileron holds the beam with the wing down into the wind, and the bank is held on the aircraft's bank, not only on the command (runtime/autopilot/src/align.cc).

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/autopilot/align_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::autopilot {

namespace detail_align {
}  // namespace detail_align

}  // namespace b720::tables::autopilot
