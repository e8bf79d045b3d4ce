// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/approach_guard.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/autopilot/approach_guard.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::autopilot {

/// Bank the localizer capture path is planned for (its turn radius, V^2 / (g tan phi)). [deg]
/// Figure 65 (estimated)
inline constexpr double kLocCaptureBankDeg = 20.0;

/// Bank command per degree of ground-track error from the capture path's track. [deg/deg]
/// Figure 65 (estimated)
inline constexpr double kLocCaptureTrackGainDegPerDeg = 2.0;

/// Time of the roll-in the capture point is advanced by (the closure flown while the bank builds). [s]
/// Figure 65 (estimated)
inline constexpr double kLocCaptureLeadS = 4.0;

/// Ground-track error to the course under which the capture hands over to localizer track. [deg]
/// Figure 65 (estimated)
inline constexpr double kLocCaptureHandoverTrackDeg = 10.0;

/// Track angle to the course the re-armed localizer flies back toward the beam after a loss. [deg]
/// Figure 65 (estimated)
inline constexpr double kLocReinterceptAngleDeg = 30.0;

/// Rate the glide-slope pitch command may change at while the capture limiter holds it (GS MAN, GS AUTO from above). [deg/s]
/// Section GLIDE SLOPE TRACK (estimated)
inline constexpr double kGsLimitPitchRateDegps = 0.5;

/// Largest nose-down change of the glide-slope pitch command from its engagement attitude while the capture limiter holds it. [deg]
/// Section GLIDE SLOPE TRACK (estimated)
inline constexpr double kGsLimitPitchDownDeg = 5.0;

/// Sink beyond the glide path's (ground speed times tan 3 deg) the capture limiter allows at gs_limit_full_dots or more above the beam, in proportion to the deviation below it. [fps]
/// Section GLIDE SLOPE TRACK (estimated)
inline constexpr double kGsLimitSinkExtraFps = 15.0;

/// Pitch-command floor per ft/s of sink beyond the limiter's allowed sink (above the beam, the floor is the attitude plus this times the excess). [deg/fps]
/// Section GLIDE SLOPE TRACK (estimated)
inline constexpr double kGsLimitSinkGainDegPerFps = 0.1;

/// Glide-slope deviation from which the capture limiter allows its whole gs_limit_sink_extra. [1]
/// Section GLIDE SLOPE TRACK (estimated)
inline constexpr double kGsLimitFullDots = 1.0;

/// Largest nose-up change of the glide-slope pitch command from its engagement attitude while the capture limiter holds it. [deg]
/// Section GLIDE SLOPE TRACK (estimated)
inline constexpr double kGsLimitPitchUpDeg = 3.0;

/// Glide-slope deviation inside which the capture limiter lets go (the track law alone from then on). [1]
/// Section GLIDE SLOPE TRACK (estimated)
inline constexpr double kGsLimitRelease = 0.3;

/// Glide-slope error above the path beyond which GS AUTO does not capture from above (a false lobe or the beam's edge). [deg]
/// Section GLIDE SLOPE TRACK (estimated)
inline constexpr double kGsAboveCaptureMaxDeg = 3.0;

/// Radio height below which an approach that has not captured both beams, or loses one, goes around. [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kApproachGateHeightFt = 1000.0;

/// Radio height below which no approach gate acts (the aircraft is landing, or on the ground). [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kApproachGateFloorHeightFt = 50.0;

/// Radio height below which an excess beam deviation makes the approach go around (down to approach_deviation_floor_height). [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kApproachDeviationGateHeightFt = 1000.0;

/// Radio height below which the deviation gate no longer applies (the decision height, the flare and the decrab own the landing). [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kApproachDeviationFloorHeightFt = 500.0;

/// Localizer deviation between the deviation gate and its floor beyond which the approach goes around. [1]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kApproachLocalizerDeviationMax = 1.0;

/// Glide-slope deviation between the deviation gate and its floor at or beyond which the approach goes around. [1]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kApproachGlideslopeDeviationMax = 2.0;

/// Time constant of the F-factor's low-pass (the rates it is made of are differences of sensed speeds). [s]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kShearFilterTimeS = 3.0;

/// F-factor (performance loss in g, tailwind-shear rate over g less the updraft over airspeed) above which the wind-shear alert starts. [1]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kShearAlertFFactor = 0.105;

/// Time the filtered F-factor must stay above the alert level before the alert and the escape. [s]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kShearAlertSustainS = 2.0;

/// Radio height above which the wind-shear alert does not start. [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kShearAlertCeilingHeightFt = 1500.0;

/// Radio height below which no shear escape starts (the aircraft is landing; the touchdown is judged). [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kShearAlertFloorHeightFt = 50.0;

/// Pitch attitude the wind-shear escape rotates to (limited by the stall-warning angle of attack). [deg]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kShearEscapePitchDeg = 10.0;

/// Rate the wind-shear escape rotates the pitch command at. [deg/s]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kShearEscapePitchRateDegps = 2.0;

/// Margin below the stall-warning angle of attack at which the escape's pitch command is held. [deg]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kShearEscapeAlphaMarginDeg = 1.0;

/// Throttle the scenario pilot sets for the wind-shear escape. [1]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kShearEscapeThrottle = 1.0;

/// Radio height at which the scenario pilot selects ALT HOLD after a go-around the autopilot's guards started. [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kGoAroundLevelOffHeightFt = 2000.0;

/// How many of the approach guards' latest alerts the panel's ALERTS list shows (the run summary has them all). [1]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kPanelAlertsMax = 4.0;

}  // namespace b720::tables::autopilot
