// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/common/error_model_limits.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The scenario loader's ranges for the error-model keys (sensors:, environment.ils.beam_bends, environment.ils.threshold_crossing_height_ft, environment.wind_model) and the events' height_below_ft: sanity bounds on the scenario text, not aircraft data, kept apart from scenario_limits.yaml because they belong to one concern (tables/autopilot/sensor_errors.yaml).

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/common/error_model_limits_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::common {

namespace detail_error_model_limits {
}  // namespace detail_error_model_limits

}  // namespace b720::tables::common
