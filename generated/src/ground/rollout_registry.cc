// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/ground/rollout.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/ground/rollout.h"

namespace b720::tables {
namespace {

constexpr RegistryEntry kEntries[] = {
    {"landing_load_window", "constant", "b720::tables::ground::kLandingLoadWindowS", "s", "estimated",
     "Section AIRCRAFT DESCRIPTION; Text no ground procedure given", "tables/ground/rollout.yaml", "Time after main-gear touchdown over which the landing's peak load factor is taken (touchdown.peak_vertical_load_factor). With simulation.stop = touchdown the run flies on this long with a copy of the rollout crew acting to find it, then reports the touchdown as always.",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kLandingLoadWindowS; }},
    {"rollout_speed_brake", "constant", "b720::tables::ground::kRolloutSpeedBrakeDeg", "deg", "estimated",
     "Figure 3; Text Speed brakes (delta_s): 0 deg to 60 deg", "tables/ground/rollout.yaml", "Speed-brake handle at main-gear touchdown (ground spoilers).",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kRolloutSpeedBrakeDeg; }},
    {"ground_spoiler_rate", "constant", "b720::tables::ground::kGroundSpoilerRateDegps", "deg/s", "estimated",
     "Section DEFINITION OF FLIGHT REGIME; Text rate of change ... not available", "tables/ground/rollout.yaml", "Rate of the speed-brake panels with weight on the wheels (the ground spoilers that rollout_speed_brake raises at main-gear contact); in flight they move at envelope.yaml airbrake_rate.",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kGroundSpoilerRateDegps; }},
    {"rollout_brake_fraction", "constant", "b720::tables::ground::kRolloutBrakeFraction", "1", "estimated",
     "Section AIRCRAFT DESCRIPTION; Text no ground procedure given", "tables/ground/rollout.yaml", "Wheel brakes applied on the rollout, fraction of maximum braking.",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kRolloutBrakeFraction; }},
    {"rollout_brake_delay", "constant", "b720::tables::ground::kRolloutBrakeDelayS", "s", "estimated",
     "Section AIRCRAFT DESCRIPTION; Text no ground procedure given", "tables/ground/rollout.yaml", "Time from nose-gear contact to brake application.",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kRolloutBrakeDelayS; }},
    {"rollout_steer_cross_gain", "constant", "b720::tables::ground::kRolloutSteerCrossGainDegPerFt", "deg/ft", "estimated",
     "Section AIRCRAFT DESCRIPTION; Text no ground procedure given", "tables/ground/rollout.yaml", "Nose-wheel steering per foot of lateral offset from the centreline (+ right of the line steers left).",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kRolloutSteerCrossGainDegPerFt; }},
    {"rollout_intercept_limit", "constant", "b720::tables::ground::kRolloutInterceptLimitDeg", "deg", "estimated",
     "Section AIRCRAFT DESCRIPTION; Text no ground procedure given", "tables/ground/rollout.yaml", "Largest heading away from the runway heading the rollout law asks for to regain the centreline.",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kRolloutInterceptLimitDeg; }},
    {"rollout_steer_heading_gain", "constant", "b720::tables::ground::kRolloutSteerHeadingGainDegPerDeg", "deg/deg", "estimated",
     "Section AIRCRAFT DESCRIPTION; Text no ground procedure given", "tables/ground/rollout.yaml", "Nose-wheel steering per degree of heading away from the runway heading (+ nose right steers left).",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kRolloutSteerHeadingGainDegPerDeg; }},
    {"rollout_steer_yaw_rate_gain", "constant", "b720::tables::ground::kRolloutSteerYawRateGainDegPerDegps", "deg/degps", "estimated",
     "Section AIRCRAFT DESCRIPTION; Text no ground procedure given", "tables/ground/rollout.yaml", "Nose-wheel steering per deg/s of yaw rate (+ yawing right steers left), the heading loop's damping.",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kRolloutSteerYawRateGainDegPerDegps; }},
    {"rollout_rudder_per_steer", "constant", "b720::tables::ground::kRolloutRudderPerSteerDegPerDeg", "deg/deg", "estimated",
     "Section AIRCRAFT DESCRIPTION; Text no ground procedure given", "tables/ground/rollout.yaml", "Rudder per degree of steering command (the pilot's pedals move rudder and nose wheel together; the rudder does the work at speed, the nose wheel as the aircraft slows).",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kRolloutRudderPerSteerDegPerDeg; }},
    {"rollout_steer_limit", "constant", "b720::tables::ground::kRolloutSteerLimitDeg", "deg", "estimated",
     "Section AIRCRAFT DESCRIPTION; Text no ground procedure given", "tables/ground/rollout.yaml", "Largest nose-wheel steering the rollout law commands (the tiller goes further at taxi speed).",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kRolloutSteerLimitDeg; }},
    {"rollout_stop_ground_speed", "constant", "b720::tables::ground::kRolloutStopGroundSpeedKt", "kt", "estimated",
     "Section AIRCRAFT DESCRIPTION; Text no ground procedure given", "tables/ground/rollout.yaml", "Ground speed below which the aircraft counts as stopped (simulation.stop = stopped ends the run).",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kRolloutStopGroundSpeedKt; }},
    {"rollout_min_airspeed", "constant", "b720::tables::ground::kRolloutMinAirspeedKt", "kt", "estimated",
     "Section EQUATIONS; Text translational equations in wind axes (V, alpha, beta)", "tables/ground/rollout.yaml", "Airspeed below which a run on the ground ends: the state carries V, alpha and beta relative to the air, which are singular as the airspeed goes to zero.",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kRolloutMinAirspeedKt; }},
    {"rollout_wheel_bank_gain", "constant", "b720::tables::ground::kRolloutWheelBankGainDegPerDeg", "deg/deg", "estimated",
     "Section AIRCRAFT DESCRIPTION; Text no ground procedure given", "tables/ground/rollout.yaml", "Wheel per degree of bank on the rollout (+ bank right asks for left wheel).",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kRolloutWheelBankGainDegPerDeg; }},
    {"rollout_wheel_roll_rate_gain", "constant", "b720::tables::ground::kRolloutWheelRollRateGainDegPerDegps", "deg/degps", "estimated",
     "Section AIRCRAFT DESCRIPTION; Text no ground procedure given", "tables/ground/rollout.yaml", "Wheel per deg/s of roll rate on the rollout.",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kRolloutWheelRollRateGainDegPerDegps; }},
    {"rollout_wheel_sideslip_gain", "constant", "b720::tables::ground::kRolloutWheelSideslipGainDegPerDeg", "deg/deg", "estimated",
     "Section AIRCRAFT DESCRIPTION; Text no ground procedure given", "tables/ground/rollout.yaml", "Wheel per degree of sideslip on the rollout (+ sideslip, the wind from the right, asks for right wheel: into the wind).",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kRolloutWheelSideslipGainDegPerDeg; }},
    {"rollout_lateral_max", "constant", "b720::tables::ground::kRolloutLateralMaxFt", "ft", "estimated",
     "Section AIRCRAFT DESCRIPTION; Text no ground procedure given", "tables/ground/rollout.yaml", "Campaign rollout criterion rollout_max_lateral_offset_ft: the cg's largest distance from the centreline on the ground, from the contact to the stop (judged only on runs that roll out, simulation.stop: stopped or duration).",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kRolloutLateralMaxFt; }},
    {"rollout_left_runway_max", "constant", "b720::tables::ground::kRolloutLeftRunwayMax", "1", "estimated",
     "Section AIRCRAFT DESCRIPTION; Text no ground procedure given", "tables/ground/rollout.yaml", "Campaign rollout criterion rollout_left_runway: 1 when the cg was on the ground outside the paved runway (off a side or past the far end, the scenario's runway) at any moment of the rollout, else 0; at most this.",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kRolloutLeftRunwayMax; }},
    {"rollout_steer_integral_rate", "constant", "b720::tables::ground::kRolloutSteerIntegralRatePerS", "1/s", "estimated",
     "Section AIRCRAFT DESCRIPTION; Text no ground procedure given", "tables/ground/rollout.yaml", "The centreline's integral on the rollout: the heading command grows by this times the lateral term (rollout_steer_cross_gain over the heading gain, times the offset) a second, once the nose gear is on the runway and the yaw rate is within rollout_steer_integral_gate (the inverse of the integral time).",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kRolloutSteerIntegralRatePerS; }},
    {"rollout_steer_integral_limit", "constant", "b720::tables::ground::kRolloutSteerIntegralLimitDeg", "deg", "estimated",
     "Section AIRCRAFT DESCRIPTION; Text no ground procedure given", "tables/ground/rollout.yaml", "Largest heading command the rollout's centreline integral gives (either way).",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kRolloutSteerIntegralLimitDeg; }},
    {"rollout_steer_integral_gate", "constant", "b720::tables::ground::kRolloutSteerIntegralGateDegps", "degps", "estimated",
     "Section AIRCRAFT DESCRIPTION; Text no ground procedure given", "tables/ground/rollout.yaml", "The centreline integral runs only while the yaw rate is within this (the heading settled) and the nose gear is down.",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kRolloutSteerIntegralGateDegps; }},
    {"rollout_stopped_on_runway_min", "constant", "b720::tables::ground::kRolloutStoppedOnRunwayMin", "1", "estimated",
     "Section AIRCRAFT DESCRIPTION; Text no ground procedure given", "tables/ground/rollout.yaml", "Campaign rollout criterion rollout_stopped_on_runway: 1 when the aircraft came to a stop (rollout_stop_ground_speed) on the paved runway, after no excursion, and the run ended with no strike (no airframe point on the runway, no oleo on its stop), else 0; at least this. A rollout that ends in a strike, leaves the runway, or ends before the stop (the air-relative floor, rollout_min_airspeed, or the end of simulation.duration_s) fails it.",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kRolloutStoppedOnRunwayMin; }},
};

}  // namespace

std::span<const RegistryEntry> GroundRolloutEntries() noexcept { return kEntries; }

}  // namespace b720::tables
