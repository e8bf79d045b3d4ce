// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/autopilot.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/autopilot/autopilot.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::autopilot {

/// Autopilot elevator servo gearing (see controls/elevator.yaml elevator_per_servo). [deg/deg]
/// Table 19 (report)
inline constexpr double kApElevatorPerServoDegPerDeg = 0.26;

/// Bank command limit in attitude hold and MANUAL (heading hold). [deg]
/// Section NONE SELECTED MODE; Text bank angle is limited to +/-35 degrees (report)
inline constexpr double kBankLimitAttitudeDeg = 35.0;

/// Bank command limit in LOCALIZER until 60 s after GS track engages. [deg]
/// Section LOCALIZER; Text limited to +/-30 degrees (report)
inline constexpr double kBankLimitLocalizerDeg = 30.0;

/// Bank command limit in LOCALIZER from 60 s after GS track engages. [deg]
/// Section LOCALIZER; Text reduced to +/-17 degrees (report)
inline constexpr double kBankLimitGlideslopeDeg = 17.0;

/// Bank command limit in LOCALIZER once the flare has engaged. [deg]
/// Section LOCALIZER (estimated)
inline constexpr double kBankLimitFlareDeg = 5.0;

/// Main-gear height below which the flare's bank limit closes in proportion to the height. [ft]
/// Section LOCALIZER (estimated)
inline constexpr double kFlareBankFadeHeightFt = 25.0;

/// Least bank limit at the contact (the fade stops here). [deg]
/// Section LOCALIZER (estimated)
inline constexpr double kFlareBankFloorDeg = 1.0;

/// Time after GS track engagement at which the LOCALIZER bank limit drops to 17 deg. [s]
/// Section LOCALIZER; Text 60 seconds after glide slope track mode is engaged (report)
inline constexpr double kBankLimitReductionDelayS = 60.0;

/// Pitch attitude command limit. [deg]
/// Section NONE SELECTED MODE; Text pitch angle is limited to +/-17 degrees (report)
inline constexpr double kPitchLimitDeg = 17.0;

/// Localizer error below which the localizer integrator runs (Gamma_R). [deg]
/// Section LOCALIZER; Text less than Gamma_R (0.267 degrees) (report)
inline constexpr double kLocIntegratorWindowDeg = 0.267;

/// Localizer error below which LOCALIZER can activate, and above which it deactivates ('a preset constant whose value was not specified'). [deg]
/// Figure 65 (estimated)
inline constexpr double kLocCaptureThresholdDeg = 1.75;

/// Rate at which the roll attitude command switch moves the bank command. [deg/s]
/// Figure 65 (estimated)
inline constexpr double kRollCommandRateDegps = 3.0;

/// Rate at which the pitch attitude command switch moves the pitch command. [deg/s]
/// Figure 66 (estimated)
inline constexpr double kPitchCommandRateDegps = 1.0;

/// Aileron servo per degree of bank error. [deg/deg]
/// Figure 65 (estimated)
inline constexpr double kRollAttitudeGainDegPerDeg = 10.0;

/// Aileron servo per deg/s of roll rate (roll damping). [deg/degps]
/// Figure 65 (estimated)
inline constexpr double kRollRateGainDegPerDegps = 5.0;

/// Aileron servo per degree of bank error under LOCALIZER track, above the flare (elsewhere roll_attitude_gain; the flare and align align_roll_gain). [deg/deg]
/// Figure 65 (estimated)
inline constexpr double kRollAttitudeGainLocalizerDegPerDeg = 20.0;

/// Aileron servo per deg/s of roll rate under LOCALIZER track, above the flare (elsewhere roll_rate_gain; the flare and align align_roll_rate_gain). [deg/degps]
/// Figure 65 (estimated)
inline constexpr double kRollRateGainLocalizerDegPerDegps = 15.0;

/// Aileron servo per degree-second of bank error (the roll loop's integral). [deg/(deg*s)]
/// Figure 65 (estimated)
inline constexpr double kRollIntegratorGainDegPerDegS = 0.5;

/// Bank error within which the roll loop's integral runs (anti-windup). [deg]
/// Figure 65 (estimated)
inline constexpr double kRollIntegratorBandDeg = 5.0;

/// Largest aileron servo the roll integral may hold. [deg]
/// Figure 65 (estimated)
inline constexpr double kRollIntegratorLimitDeg = 30.0;

/// Bank command per degree of heading error (MANUAL heading hold). [deg/deg]
/// Figure 65 (estimated)
inline constexpr double kHeadingGainDegPerDeg = 1.2;

/// Bank command per degree-second of heading error (low-gain integrator). [deg/(deg*s)]
/// Figure 65 (estimated)
inline constexpr double kHeadingIntegratorGainDegPerDegS = 0.02;

/// Heading error within which the heading hold's integral runs (anti-windup). [deg]
/// Figure 65 (estimated)
inline constexpr double kHeadingIntegratorBandDeg = 3.0;

/// Bank command per degree of localizer error (straight gain). [deg/deg]
/// Figure 65 (estimated)
inline constexpr double kLocGainDegPerDeg = 40.0;

/// Bank command per degree-second of localizer error (inside Gamma_R only). [deg/(deg*s)]
/// Figure 65 (estimated)
inline constexpr double kLocIntegratorGainDegPerDegS = 0.05;

/// Bank command per degree of ground-track error from the runway course (the localizer's path damping). [deg/deg]
/// Figure 65 (estimated)
inline constexpr double kLocPathDampingGainDegPerDeg = 4.0;

/// Bank command per degree of the preset course signal. [deg/deg]
/// Figure 65 (estimated)
inline constexpr double kLocCoursePresetGainDegPerDeg = 1.0;

/// Elevator servo per degree of pitch attitude error. [deg/deg]
/// Figure 66 (estimated)
inline constexpr double kPitchAttitudeGainDegPerDeg = 6.0;

/// Elevator servo per deg/s of washed-out pitch rate. [deg/degps]
/// Figure 66 (estimated)
inline constexpr double kPitchRateGainDegPerDegps = 4.0;

/// Time constant of the pitch-rate washout. [s]
/// Figure 66 (estimated)
inline constexpr double kPitchRateWashoutS = 2.0;

/// Pitch command per foot of altitude error (ALT HOLD). [deg/ft]
/// Figure 66 (estimated)
inline constexpr double kAltitudeGainDegPerFt = 0.03;

/// Pitch command per foot-second of altitude error (shared with GS track). [deg/(ft*s)]
/// Figure 66 (estimated)
inline constexpr double kAltitudeIntegratorGainDegPerFtS = 0.0008;

/// Pitch command per foot of glide-slope deviation (straight gain). The receiver's angular error is turned into feet below/above the path with the range to the antenna, which desensitizes it as the beam narrows. [deg/ft]
/// Figure 66 (estimated)
inline constexpr double kGlideslopeGainDegPerFt = 0.03;

/// Pitch-attitude reference change at glide-slope engagement (the level-to-descent preset). [deg]
/// Figure 66 (estimated)
inline constexpr double kGlideslopeCapturePitchStepDeg = -3.0;

/// Preset final altitude h_F of the exponential flare ('unspecified'), as main-gear height above the runway. [ft]
/// Figure 66 (estimated)
inline constexpr double kFlareFinalAltitudeFt = -20.0;

/// Preset flare time constant tau ('unspecified'). [s]
/// Figure 66 (estimated)
inline constexpr double kFlareTimeConstantS = 10.0;

/// Pitch command per foot of flare altitude error h_e. [deg/ft]
/// Figure 66; Section FLARE MODE (estimated)
inline constexpr double kFlareGainDegPerFt = 0.15;

/// Pitch command per ft/s of sink-rate error against the exponential's own rate, -(h - h_F)/tau. [deg/fps]
/// Figure 66; Section FLARE MODE (estimated)
inline constexpr double kFlareRateGainDegPerFps = 0.5;

/// Rudder servo per deg/s of washed-out yaw rate. [deg/degps]
/// Figure 67 (estimated)
inline constexpr double kYawDamperGainDegPerDegps = 2.0;

/// Time constant of the yaw-rate washout. [s]
/// Figure 67 (estimated)
inline constexpr double kYawRateWashoutS = 3.0;

/// Rudder servo per degree of roll command during GS track (turn coordination). [deg/deg]
/// Figure 67 (estimated)
inline constexpr double kRollToYawCrossfeedDegPerDeg = 0.1;

/// Autopilot servo travel limit (all three channels). [deg]
/// Figure 65 (estimated)
inline constexpr double kServoLimitDeg = 40.0;

/// Autopilot aileron servo travel limit (the roll channel; servo_limit holds the other two). [deg]
/// Figure 65 (estimated)
inline constexpr double kAileronServoLimitDeg = 80.0;

/// Autopilot aileron servo rate limit (the roll channel; servo_rate_limit holds the other two). [deg/s]
/// Figure 65 (estimated)
inline constexpr double kAileronServoRateLimitDegps = 80.0;

/// Autopilot servo rate limit. [deg/s]
/// Figure 65 (estimated)
inline constexpr double kServoRateLimitDegps = 40.0;

/// Glide-slope error band counted as crossing the centreline for GS AUTO engagement. [deg]
/// Figure 66 (estimated)
inline constexpr double kGlideslopeCaptureHysteresisDeg = 0.01;

/// First-order lag of the three autopilot servos (electro-hydraulic actuators). [s]
/// Figure 65, 66, 67 (estimated)
inline constexpr double kServoTimeConstantS = 0.05;

/// Elevator-servo offset beyond which the pitch channel runs the stabilizer trim to unload it. [deg]
/// Section LONGITUDINAL CONTROL SYSTEM; Text stabilizer ... electric motor (estimated)
inline constexpr double kAutotrimBandDeg = 2.0;

/// Stabilizer rate when the autopilot trims. [deg/s]
/// Section LONGITUDINAL CONTROL SYSTEM (estimated)
inline constexpr double kAutotrimRateDegps = 0.15;

/// Pitch attitude the go-around mode rotates to and holds. [deg]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kGoAroundPitchDeg = 7.0;

/// Rate at which the go-around mode rotates the pitch-attitude reference. [deg/s]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kGoAroundPitchRateDegps = 1.0;

/// Pitch command per degree-second of attitude error in the go-around mode. [1/s]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kGoAroundIntegratorGainPerS = 0.3;

/// Largest correction the go-around integral may make to the pitch command. [deg]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kGoAroundIntegratorLimitDeg = 6.0;

/// Rudder servo per degree of heading change from the flare's start (the yaw channel's heading hold in the flare). [deg/deg]
/// Figure 67 (estimated)
inline constexpr double kFlareHeadingGainDegPerDeg = 8.0;

/// Rudder servo per degree of sideslip in glide-slope track and the flare. [deg/deg]
/// Figure 67 (estimated)
inline constexpr double kSideslipGainDegPerDeg = 6.0;

/// Largest sink rate the flare law commands (the exponential's rate is held to it). [fps]
/// Section FLARE MODE (estimated)
inline constexpr double kFlareMaxSinkFps = 15.0;

/// Most the flare may lower its path command below the attitude it started at (the height schedule, flare.yaml flare_height_schedule; the exponential in time never goes below it). [deg]
/// Section FLARE MODE (estimated)
inline constexpr double kFlarePitchDownLimitDeg = 2.0;

}  // namespace b720::tables::autopilot
