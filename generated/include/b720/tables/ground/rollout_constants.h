// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/ground/rollout.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/ground/rollout.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::ground {

/// Time after main-gear touchdown over which the landing's peak load factor is taken (touchdown.peak_vertical_load_factor). With simulation.stop = touchdown the run flies on this long with a copy of the rollout crew acting to find it, then reports the touchdown as always. [s]
/// Section AIRCRAFT DESCRIPTION; Text no ground procedure given (estimated)
inline constexpr double kLandingLoadWindowS = 1.5;

/// Speed-brake handle at main-gear touchdown (ground spoilers). [deg]
/// Figure 3; Text Speed brakes (delta_s): 0 deg to 60 deg (estimated)
inline constexpr double kRolloutSpeedBrakeDeg = 60.0;

/// Rate of the speed-brake panels with weight on the wheels (the ground spoilers that rollout_speed_brake raises at main-gear contact); in flight they move at envelope.yaml airbrake_rate. [deg/s]
/// Section DEFINITION OF FLIGHT REGIME; Text rate of change ... not available (estimated)
inline constexpr double kGroundSpoilerRateDegps = 60.0;

/// Wheel brakes applied on the rollout, fraction of maximum braking. [1]
/// Section AIRCRAFT DESCRIPTION; Text no ground procedure given (estimated)
inline constexpr double kRolloutBrakeFraction = 0.5;

/// Time from nose-gear contact to brake application. [s]
/// Section AIRCRAFT DESCRIPTION; Text no ground procedure given (estimated)
inline constexpr double kRolloutBrakeDelayS = 1.0;

/// Nose-wheel steering per foot of lateral offset from the centreline (+ right of the line steers left). [deg/ft]
/// Section AIRCRAFT DESCRIPTION; Text no ground procedure given (estimated)
inline constexpr double kRolloutSteerCrossGainDegPerFt = 0.08;

/// Largest heading away from the runway heading the rollout law asks for to regain the centreline. [deg]
/// Section AIRCRAFT DESCRIPTION; Text no ground procedure given (estimated)
inline constexpr double kRolloutInterceptLimitDeg = 5.0;

/// Nose-wheel steering per degree of heading away from the runway heading (+ nose right steers left). [deg/deg]
/// Section AIRCRAFT DESCRIPTION; Text no ground procedure given (estimated)
inline constexpr double kRolloutSteerHeadingGainDegPerDeg = 1.0;

/// Nose-wheel steering per deg/s of yaw rate (+ yawing right steers left), the heading loop's damping. [deg/degps]
/// Section AIRCRAFT DESCRIPTION; Text no ground procedure given (estimated)
inline constexpr double kRolloutSteerYawRateGainDegPerDegps = 0.5;

/// Rudder per degree of steering command (the pilot's pedals move rudder and nose wheel together; the rudder does the work at speed, the nose wheel as the aircraft slows). [deg/deg]
/// Section AIRCRAFT DESCRIPTION; Text no ground procedure given (estimated)
inline constexpr double kRolloutRudderPerSteerDegPerDeg = 3.0;

/// Largest nose-wheel steering the rollout law commands (the tiller goes further at taxi speed). [deg]
/// Section AIRCRAFT DESCRIPTION; Text no ground procedure given (estimated)
inline constexpr double kRolloutSteerLimitDeg = 7.0;

/// Ground speed below which the aircraft counts as stopped (simulation.stop = stopped ends the run). [kt]
/// Section AIRCRAFT DESCRIPTION; Text no ground procedure given (estimated)
inline constexpr double kRolloutStopGroundSpeedKt = 3.0;

/// Airspeed below which a run on the ground ends: the state carries V, alpha and beta relative to the air, which are singular as the airspeed goes to zero. [kt]
/// Section EQUATIONS; Text translational equations in wind axes (V, alpha, beta) (estimated)
inline constexpr double kRolloutMinAirspeedKt = 2.0;

/// Wheel per degree of bank on the rollout (+ bank right asks for left wheel). [deg/deg]
/// Section AIRCRAFT DESCRIPTION; Text no ground procedure given (estimated)
inline constexpr double kRolloutWheelBankGainDegPerDeg = 20.0;

/// Wheel per deg/s of roll rate on the rollout. [deg/degps]
/// Section AIRCRAFT DESCRIPTION; Text no ground procedure given (estimated)
inline constexpr double kRolloutWheelRollRateGainDegPerDegps = 8.0;

/// Wheel per degree of sideslip on the rollout (+ sideslip, the wind from the right, asks for right wheel: into the wind). [deg/deg]
/// Section AIRCRAFT DESCRIPTION; Text no ground procedure given (estimated)
inline constexpr double kRolloutWheelSideslipGainDegPerDeg = 5.0;

/// Campaign rollout criterion rollout_max_lateral_offset_ft: the cg's largest distance from the centreline on the ground, from the contact to the stop (judged only on runs that roll out, simulation.stop: stopped or duration). [ft]
/// Section AIRCRAFT DESCRIPTION; Text no ground procedure given (estimated)
inline constexpr double kRolloutLateralMaxFt = 27.0;
/// rollout_lateral_max's criterion is an average-risk one (met at 95 %): P(outside) <= 0.05 to be shown.
inline constexpr bool kRolloutLateralMaxIsLimitCriterion = false;
inline constexpr double kRolloutLateralMaxOutsideAtMost = 0.05;

/// Campaign rollout criterion rollout_left_runway: 1 when the cg was on the ground outside the paved runway (off a side or past the far end, the scenario's runway) at any moment of the rollout, else 0; at most this. [1]
/// Section AIRCRAFT DESCRIPTION; Text no ground procedure given (estimated)
inline constexpr double kRolloutLeftRunwayMax = 0.0;
/// rollout_left_runway_max's criterion is a limit one (an event to be shown improbable): P(outside) <= 1e-06 to be shown.
inline constexpr bool kRolloutLeftRunwayMaxIsLimitCriterion = true;
inline constexpr double kRolloutLeftRunwayMaxOutsideAtMost = 1e-06;

/// The centreline's integral on the rollout: the heading command grows by this times the lateral term (rollout_steer_cross_gain over the heading gain, times the offset) a second, once the nose gear is on the runway and the yaw rate is within rollout_steer_integral_gate (the inverse of the integral time). [1/s]
/// Section AIRCRAFT DESCRIPTION; Text no ground procedure given (estimated)
inline constexpr double kRolloutSteerIntegralRatePerS = 0.2;

/// Largest heading command the rollout's centreline integral gives (either way). [deg]
/// Section AIRCRAFT DESCRIPTION; Text no ground procedure given (estimated)
inline constexpr double kRolloutSteerIntegralLimitDeg = 0.75;

/// The centreline integral runs only while the yaw rate is within this (the heading settled) and the nose gear is down. [degps]
/// Section AIRCRAFT DESCRIPTION; Text no ground procedure given (estimated)
inline constexpr double kRolloutSteerIntegralGateDegps = 0.5;

/// Campaign rollout criterion rollout_stopped_on_runway: 1 when the aircraft came to a stop (rollout_stop_ground_speed) on the paved runway, after no excursion, and the run ended with no strike (no airframe point on the runway, no oleo on its stop), else 0; at least this. A rollout that ends in a strike, leaves the runway, or ends before the stop (the air-relative floor, rollout_min_airspeed, or the end of simulation.duration_s) fails it. [1]
/// Section AIRCRAFT DESCRIPTION; Text no ground procedure given (estimated)
inline constexpr double kRolloutStoppedOnRunwayMin = 1.0;
/// rollout_stopped_on_runway_min's criterion is a limit one (an event to be shown improbable): P(outside) <= 1e-06 to be shown.
inline constexpr bool kRolloutStoppedOnRunwayMinIsLimitCriterion = true;
inline constexpr double kRolloutStoppedOnRunwayMinOutsideAtMost = 1e-06;

}  // namespace b720::tables::ground
