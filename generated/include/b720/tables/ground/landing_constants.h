// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/ground/landing.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/ground/landing.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::ground {

/// Nearest touchdown to the threshold inside the touchdown box (main-gear contact, along the runway). [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown (estimated)
inline constexpr double kTouchdownDistanceMinFt = 200.0;
/// touchdown_distance_min's criterion is an average-risk one (met at 95 %): P(outside) <= 0.05 to be shown.
inline constexpr bool kTouchdownDistanceMinIsLimitCriterion = false;
inline constexpr double kTouchdownDistanceMinOutsideAtMost = 0.05;

/// Farthest touchdown from the threshold inside the touchdown box. [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown (estimated)
inline constexpr double kTouchdownDistanceMaxFt = 2700.0;

/// Largest distance of the main-gear contact from the centreline inside the touchdown box (either side). [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown (estimated)
inline constexpr double kTouchdownLateralMaxFt = 27.0;
/// touchdown_lateral_max's criterion is an average-risk one (met at 95 %): P(outside) <= 0.05 to be shown.
inline constexpr bool kTouchdownLateralMaxIsLimitCriterion = false;
inline constexpr double kTouchdownLateralMaxOutsideAtMost = 0.05;

/// Largest main-gear sink rate at touchdown that counts as a landing inside the criteria. [fps]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown (estimated)
inline constexpr double kTouchdownSinkMaxFps = 10.0;
/// touchdown_sink_max's criterion is a limit one (an event to be shown improbable): P(outside) <= 1e-06 to be shown.
inline constexpr bool kTouchdownSinkMaxIsLimitCriterion = true;
inline constexpr double kTouchdownSinkMaxOutsideAtMost = 1e-06;

/// Main-gear sink rate at touchdown beyond which the contact is a crash (outcome crashed), whatever the struts then do. [fps]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown (estimated)
inline constexpr double kTouchdownSinkStructuralFps = 12.0;

/// Largest bank at touchdown inside the criteria (either side). [deg]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown (estimated)
inline constexpr double kTouchdownBankMaxDeg = 5.0;
/// touchdown_bank_max's criterion is an average-risk one (met at 95 %): P(outside) <= 0.05 to be shown.
inline constexpr bool kTouchdownBankMaxIsLimitCriterion = false;
inline constexpr double kTouchdownBankMaxOutsideAtMost = 0.05;

/// Least pitch attitude at touchdown inside the criteria (below it the nose gear lands first). [deg]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown (estimated)
inline constexpr double kTouchdownPitchMinDeg = 0.0;
/// touchdown_pitch_min's criterion is an average-risk one (met at 95 %): P(outside) <= 0.05 to be shown.
inline constexpr bool kTouchdownPitchMinIsLimitCriterion = false;
inline constexpr double kTouchdownPitchMinOutsideAtMost = 0.05;

/// Largest pitch attitude at touchdown inside the criteria. [deg]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown (estimated)
inline constexpr double kTouchdownPitchMaxDeg = 8.0;

/// Least equivalent airspeed at touchdown inside the criteria. [kt]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text 190 KIAS with flaps 50 (estimated)
inline constexpr double kTouchdownSpeedMinKt = 110.0;
/// touchdown_speed_min's criterion is an average-risk one (met at 95 %): P(outside) <= 0.05 to be shown.
inline constexpr bool kTouchdownSpeedMinIsLimitCriterion = false;
inline constexpr double kTouchdownSpeedMinOutsideAtMost = 0.05;

/// Weight the touchdown speed limits are written for. At another weight both limits are multiplied by sqrt(weight / this): the stall speed, and with it the approach speed, go with the square root of the weight (same lift coefficient). [lbf]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text 190 KIAS with flaps 50 (estimated)
inline constexpr double kTouchdownSpeedReferenceWeightLbf = 185000.0;

/// Campaign statistics (runs.csv max_glideslope_dots): the glide-slope deviation is watched from its capture down to this main-gear height. Below it the beam's angular deviation grows without meaning as the range to the antenna shrinks (a 3 ft error at 50 ft is most of a dot), and the flare takes over. [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text glide slope (estimated)
inline constexpr double kGlideslopeMonitorFloorHeightFt = 100.0;

/// Campaign statistics (runs.csv max_lateral_deviation_ft, max_vertical_deviation_ft): the linear deviations from the beams are watched from this main-gear height down (the lateral to touchdown, the vertical to glideslope_monitor_floor_height). Above it the intercept and the capture are still settling and a deviation in feet far out says little. [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text glide slope (estimated)
inline constexpr double kApproachMonitorTopHeightFt = 1000.0;

/// Largest equivalent airspeed at touchdown inside the criteria. [kt]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text 190 KIAS with flaps 50 (estimated)
inline constexpr double kTouchdownSpeedMaxKt = 160.0;

/// Largest peak normal load factor of the landing (touchdown.peak_vertical_load_factor, over rollout.yaml's landing_load_window after contact) inside the criteria. [1]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown (estimated)
inline constexpr double kTouchdownLoadFactorMax = 2.5;
/// touchdown_load_factor_max's criterion is a limit one (an event to be shown improbable): P(outside) <= 1e-06 to be shown.
inline constexpr bool kTouchdownLoadFactorMaxIsLimitCriterion = true;
inline constexpr double kTouchdownLoadFactorMaxOutsideAtMost = 1e-06;

/// Largest side-load ratio of the landing inside the criteria: the largest |lateral ground force| of the gear (body y, all legs) over the largest total normal load of the legs, both over rollout.yaml's landing_load_window after contact (a crabbed contact's tyre side force). [1]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown (estimated)
inline constexpr double kTouchdownSideLoadRatioMax = 0.7;
/// touchdown_side_load_ratio_max's criterion is a limit one (an event to be shown improbable): P(outside) <= 1e-06 to be shown.
inline constexpr bool kTouchdownSideLoadRatioMaxIsLimitCriterion = true;
inline constexpr double kTouchdownSideLoadRatioMaxOutsideAtMost = 1e-06;

/// Nose gear first: the touchdown's nose_gear_first flag (1 when the nose gear touched before the mains, else 0) must not exceed this; 0, no nose-first contact inside the criteria. [1]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown (estimated)
inline constexpr double kTouchdownNoseGearFirstMax = 0.0;
/// touchdown_nose_gear_first_max's criterion is a limit one (an event to be shown improbable): P(outside) <= 1e-06 to be shown.
inline constexpr bool kTouchdownNoseGearFirstMaxIsLimitCriterion = true;
inline constexpr double kTouchdownNoseGearFirstMaxOutsideAtMost = 1e-06;

/// How far inside the runway's edge the outboard main gear must stay: the criterion outboard_gear_from_centreline_ft is judged against the runway's half width minus this, from contact over rollout.yaml's landing_load_window. [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown (estimated)
inline constexpr double kOutboardGearEdgeMarginFt = 5.0;
/// outboard_gear_edge_margin's criterion is a limit one (an event to be shown improbable): P(outside) <= 1e-06 to be shown.
inline constexpr bool kOutboardGearEdgeMarginIsLimitCriterion = true;
inline constexpr double kOutboardGearEdgeMarginOutsideAtMost = 1e-06;

/// Least height of the lowest engine nacelle (airframe.yaml's four) above the runway, from contact over rollout.yaml's landing_load_window, inside the criteria (below 0 it has struck: a crash). [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown (estimated)
inline constexpr double kNacelleClearanceMinFt = 1.0;
/// nacelle_clearance_min's criterion is a limit one (an event to be shown improbable): P(outside) <= 1e-06 to be shown.
inline constexpr bool kNacelleClearanceMinIsLimitCriterion = true;
inline constexpr double kNacelleClearanceMinOutsideAtMost = 1e-06;

/// Least height of the lower wingtip above the runway, from contact over rollout.yaml's landing_load_window, inside the criteria. [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown (estimated)
inline constexpr double kWingtipClearanceMinFt = 1.0;
/// wingtip_clearance_min's criterion is a limit one (an event to be shown improbable): P(outside) <= 1e-06 to be shown.
inline constexpr bool kWingtipClearanceMinIsLimitCriterion = true;
inline constexpr double kWingtipClearanceMinOutsideAtMost = 1e-06;

/// Campaign metric sink_100ft_fps: the main-gear sink rate as the main gear passes this height above the runway, going down (the first time). [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text flare (estimated)
inline constexpr double kSinkGateHighHeightFt = 100.0;

/// Campaign metrics sink_50ft_fps, headwind_kt and crosswind_kt: the main-gear sink rate, and the mean wind's components along and across the runway, as the main gear passes this height, going down (the first time). [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text flare (estimated)
inline constexpr double kSinkGateMiddleHeightFt = 50.0;

/// Campaign metric sink_20ft_fps: the main-gear sink rate as the main gear passes this height, going down (the first time). [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text flare (estimated)
inline constexpr double kSinkGateLowHeightFt = 20.0;

}  // namespace b720::tables::ground
