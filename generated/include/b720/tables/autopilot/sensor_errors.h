// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/sensor_errors.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Error models of the approach sensors the autopilot and the scenario pilot read: the radio altimeter (bias, scale error, correlated noise), the ILS receiver (localizer and glide-slope bias and correlated noise) and the beam bends of the ground installation (a spatial noise along the approach path). Every amplitude is a scenario key (sensors:, environment.ils.beam_bends) with default zero, so a scenario that names none flies the exact signals; these entries are the fixed parts of the models: correlation times and lengths when the scenario does not give them, the receiver's current scale, and the extent of the beam-bend grid. None of this is in the 720B report (runtime/ils/src/sensor_errors.cc does the arithmetic; docs/environment.md "Sensor errors").

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/autopilot/sensor_errors_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::autopilot {

namespace detail_sensor_errors {
}  // namespace detail_sensor_errors

}  // namespace b720::tables::autopilot
