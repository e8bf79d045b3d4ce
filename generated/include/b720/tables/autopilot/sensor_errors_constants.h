// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/sensor_errors.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/autopilot/sensor_errors.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::autopilot {

/// Correlation time of the radio altimeter's noise (a first-order Gauss-Markov process, the noise's autocorrelation exp(-|dt|/T)), when the scenario gives no noise_correlation_s. [s]
/// Text sensors.radio_altimeter.noise_correlation_s default (estimated)
inline constexpr double kRadioAltimeterNoiseCorrelationS = 0.1;

/// Correlation time of the ILS receiver's noise on each deviation output (first-order Gauss-Markov), when the scenario gives no noise_correlation_s. [s]
/// Text sensors.ils_receiver.noise_correlation_s default (estimated)
inline constexpr double kIlsReceiverNoiseCorrelationS = 0.5;

/// Receiver current at full-scale deflection (receiver_full_scale_dots, two dots), the unit of the scenario's ILS biases, noises and beam bends: 75 uA a dot. [1]
/// Section 3.1.3.7 / 3.1.5.6; Text full-scale deflection 150 microamperes (estimated)
inline constexpr double kIlsReceiverFullScale = 150.0;

/// Correlation length of the beam bends along the approach path (their autocorrelation exp(-|dx|/L) in the along-track distance), when the scenario gives no correlation_length_ft. [ft]
/// Section Attachment C 2.1.4 / 2.1.5; Text bends evaluated over a 40 s averaging window (estimated)
inline constexpr double kBeamBendCorrelationLengthFt = 1000.0;

/// How far before the threshold the beam-bend noise is drawn; beyond it the bend of the grid's end holds. [ft]
/// Text beam-bend grid extent (estimated)
inline constexpr double kBeamBendGridBeforeThresholdFt = 152000.0;

/// How far past the threshold the beam-bend noise is drawn (the rollout); beyond it the last bend holds. [ft]
/// Text beam-bend grid extent (estimated)
inline constexpr double kBeamBendGridPastThresholdFt = 21000.0;

/// Grid nodes per correlation length of the beam-bend noise (linear interpolation between them). [1]
/// Text beam-bend grid spacing (estimated)
inline constexpr double kBeamBendNodesPerLength = 48.0;

}  // namespace b720::tables::autopilot
