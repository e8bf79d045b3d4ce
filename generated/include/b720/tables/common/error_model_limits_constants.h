// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/common/error_model_limits.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/common/error_model_limits.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::common {

/// Largest radio altimeter bias (plus or minus). [ft]
/// Text sensors radio_altimeter bias_ft (estimated)
inline constexpr double kScenarioRadioAltimeterBiasMaxFt = 100.0;

/// Largest radio altimeter scale error (plus or minus, a fraction of the height). [1]
/// Text sensors radio_altimeter scale_error (estimated)
inline constexpr double kScenarioRadioAltimeterScaleErrorMax = 0.5;

/// Largest radio altimeter noise rms. [ft]
/// Text sensors radio_altimeter noise_ft (estimated)
inline constexpr double kScenarioRadioAltimeterNoiseMaxFt = 50.0;

/// Largest ILS receiver bias, noise rms or beam-bend rms, in receiver current. [1]
/// Text sensors ils_receiver localizer_bias_ua ..., environment ils beam_bends (estimated)
inline constexpr double kScenarioIlsCurrentMax = 150.0;

/// Shortest correlation time of a sensor noise. [s]
/// Text sensors ... noise_correlation_s (estimated)
inline constexpr double kScenarioSensorCorrelationMinS = 0.01;

/// Longest correlation time of a sensor noise. [s]
/// Text sensors ... noise_correlation_s (estimated)
inline constexpr double kScenarioSensorCorrelationMaxS = 100.0;

/// Shortest beam-bend correlation length. [ft]
/// Text environment ils beam_bends correlation_length_ft (estimated)
inline constexpr double kScenarioBeamBendLengthMinFt = 100.0;

/// Longest beam-bend correlation length. [ft]
/// Text environment ils beam_bends correlation_length_ft (estimated)
inline constexpr double kScenarioBeamBendLengthMaxFt = 20000.0;

/// Lowest glide-path threshold crossing height. [ft]
/// Text environment ils threshold_crossing_height_ft (estimated)
inline constexpr double kScenarioThresholdCrossingHeightMinFt = 20.0;

/// Highest glide-path threshold crossing height. [ft]
/// Text environment ils threshold_crossing_height_ft (estimated)
inline constexpr double kScenarioThresholdCrossingHeightMaxFt = 150.0;

/// Highest main-gear height of an event's height_below_ft. [ft]
/// Text events when height_below_ft (estimated)
inline constexpr double kScenarioEventHeightMaxFt = 20000.0;

}  // namespace b720::tables::common
