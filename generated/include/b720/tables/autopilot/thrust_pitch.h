// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/thrust_pitch.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The flare's thrust-pitch compensation (issue 24), an addition beyond the report, whose FLARE MODE has no thrust term: the engines sit below the cg (tables/aero/pitch.yaml dcm_thrust, 5.3 and 7.7 ft), so the retard in the flare takes away a nose-up moment just as the flare asks for nose-up. The autopilot feeds the elevator the moment of the thrust change since the flare engaged, at the model's own dcm_thrust and elevator power (dcm_elevator), through the servo gearing (tables/controls/elevator.yaml elevator_per_servo) (runtime/autopilot/src/thrust_pitch.cc).

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/autopilot/thrust_pitch_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::autopilot {

namespace detail_thrust_pitch {
}  // namespace detail_thrust_pitch

}  // namespace b720::tables::autopilot
