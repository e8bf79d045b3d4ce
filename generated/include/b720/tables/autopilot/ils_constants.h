// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/ils.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/autopilot/ils.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::autopilot {

/// Glide-slope angle. [deg]
/// Figure 68; Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kGlideslopeAngleDeg = 3.0;

/// Distance of the glide-slope antenna down the runway from the threshold (the touchdown-zone aim point). [ft]
/// Figure 68 (estimated)
inline constexpr double kGlideslopeAntennaPastThresholdFt = 1000.0;

/// Glide-slope deviation at full-scale (two-dot) receiver output. [deg]
/// Figure 68 (estimated)
inline constexpr double kGlideslopeFullScaleDeg = 0.7;

/// Distance of the localizer antenna beyond the far end of the runway. [ft]
/// Figure 68 (estimated)
inline constexpr double kLocalizerBeyondFarEndFt = 1000.0;

/// Full-scale fly-left to full-scale fly-right width of the localizer course at the threshold. [ft]
/// Figure 68 (estimated)
inline constexpr double kLocalizerWidthAtThresholdFt = 700.0;

/// Outer marker distance from the threshold. [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text outer marker (altitude approximately 1500 feet) (estimated)
inline constexpr double kOuterMarkerDistanceFt = 30380.0;

/// Middle marker distance from the threshold. [ft]
/// Figure 68 (estimated)
inline constexpr double kMiddleMarkerDistanceFt = 3500.0;

/// Inner marker distance from the threshold (flare initiation, report FLARE MODE). [ft]
/// Section FLARE MODE; Text upon crossing the inner marker (estimated)
inline constexpr double kInnerMarkerDistanceFt = 1000.0;

/// Receiver output at full-scale deviation (the indicator's dots); outputs are clipped there. [1]
/// Figure 68 (estimated)
inline constexpr double kReceiverFullScaleDots = 2.0;

}  // namespace b720::tables::autopilot
