// SPDX-License-Identifier: MIT
#pragma once

// The simulation state vector, its inputs, and the per-step outputs.
//
// Units: every state index names its unit (kAlphaRad, kFlapDeg; kGear and kLeFlap are
// fractions, 0 .. 1). One convention, with its boundary here:
// - The rigid body, which the equations of motion integrate (V, alpha, beta, p, q, r, phi,
//   theta, psi, north, east, h): ft, ft/s, and radians and rad/s for every angle and rate.
// - Control-surface and configuration positions (flaps, airbrake, stabilizer, and the
//   cockpit-driven elevator, aileron, rudder and servos): degrees and deg/s, the units the
//   report's tables and linkages take, so they reach them without conversion (the report's
//   interfaces). They enter only tables, linkages and hinge-moment equations, never a sine
//   or cosine, so no conversion is needed anywhere.
// Every interface a person reads (CSV, JSON, scenario YAML, CLI) uses degrees and knots; the
// radian states are converted there, in b720/units.h.

#include <array>
#include <cstddef>

#include "b720/tables/aero/lift_constants.h"

namespace b720::eom {

/// Indices into the state vector. The order is fixed: CSV columns, linearisation and
/// golden files follow it.
enum StateIndex : std::size_t {
  kTrueAirspeedFps = 0, ///< true airspeed [ft/s]
  kAlphaRad,            ///< angle of attack to the FRL [rad]
  kBetaRad,             ///< sideslip [rad]
  kPRadps,              ///< body roll rate [rad/s]
  kQRadps,              ///< body pitch rate [rad/s]
  kRRadps,              ///< body yaw rate [rad/s]
  kPhiRad,              ///< roll angle [rad]
  kThetaRad,            ///< pitch angle [rad]
  kPsiRad,              ///< heading [rad]
  kNorthFt,             ///< [ft]
  kEastFt,              ///< [ft]
  kAltitudeFt,          ///< altitude of the cg [ft]
  kThrust1Lbf,          ///< net thrust, engine 1 (left outboard) [lbf]
  kThrust2Lbf,          ///< engine 2 (left inboard)
  kThrust3Lbf,          ///< engine 3 (right inboard)
  kThrust4Lbf,          ///< engine 4 (right outboard)
  kFlapDeg,             ///< trailing-edge flap angle [deg]
  kGear,                ///< gear extension, 0 up .. 1 down
  kAirbrakeDeg,         ///< speed-brake (symmetric spoiler) angle [deg]
  kLeFlap,              ///< leading-edge flap extension, 0 .. 1
  kStabilizerDeg,       ///< stabilizer incidence to the FRL [deg]
  // Cockpit-driven flight controls (used when Controls::cockpit is set):
  kElevatorDeg,         ///< free-floating elevator [deg], hinge-moment equation
  kElevatorRateDegps,   ///< [deg/s]
  kAileronDeg,          ///< free-floating inboard aileron [deg]
  kAileronRateDegps,    ///< [deg/s]
  kRudderDeg,           ///< rudder behind the boost PCU [deg]
  kServoElevatorDeg,    ///< autopilot servo positions [deg]
  kServoAileronDeg,
  kServoRudderDeg,
  kStateCount
};

using StateVector = std::array<double, kStateCount>;

/// Number of states of the rigid body plus engines (what linearisation perturbs).
inline constexpr std::size_t kDynamicStateCount = kThrust4Lbf + 1;

/// Pilot or scenario commands, in the report's units. With `cockpit` false the surface
/// fields are positions set directly; with `cockpit` true the column, wheel, pedal and the
/// autopilot servo commands drive the surfaces through the manual flight-control system
/// (linkages, spring tabs, hinge moments, boost).
struct Controls {
  bool cockpit = false;
  double column_in = 0.0;           ///< + forward (nose down)
  double wheel_deg = 0.0;           ///< + right
  double pedal_in = 0.0;            ///< + drives the rudder + (trailing edge left, nose left): rudder = 8.3 deg/in x pedal (rudder.yaml)
  double servo_elevator_cmd_deg = 0.0;
  double servo_aileron_cmd_deg = 0.0;
  double servo_rudder_cmd_deg = 0.0;
  /// Motion of the cockpit controls as a control loader measures it: sets the sign of the
  /// friction forces and the inertia terms (zero when nobody moves them).
  double column_rate_inps = 0.0, wheel_rate_degps = 0.0, wheel_accel_degps2 = 0.0, pedal_rate_inps = 0.0;
  double elevator_deg = 0.0;        ///< + trailing edge down, relative to the stabilizer
  double stabilizer_cmd_deg = tables::aero::kStabilizerReferenceDeg;  ///< commanded incidence; the stabilizer moves at its trim rate
  double aileron_deg = 0.0;         ///< inboard aileron; + rolls right
  double rudder_deg = 0.0;          ///< + trailing edge left (nose left)
  double spoiler_deg = 0.0;         ///< lateral spoiler, signed: + right-wing spoilers up
  double airbrake_cmd_deg = 0.0;    ///< speed-brake handle
  std::array<double, 4> throttle{0.5, 0.5, 0.5, 0.5};  ///< 0 idle .. 1 take-off
  double flap_cmd_deg = 0.0;
  double gear_cmd = 0.0;            ///< 0 up, 1 down
  double le_flap_cmd = -1.0;        ///< -1: scheduled with the trailing-edge flaps; else 0 or 1
  double brake_left = 0.0, brake_right = 0.0;  ///< wheel brakes, 0 .. 1 of maximum
  double nose_steer_deg = 0.0;                 ///< nose-wheel steering, + nose right
  /// Engines failed (fuel cut): each spools down to windmilling, whatever its throttle says.
  std::array<bool, 4> engine_failed{false, false, false, false};
};

/// Turbulence and discrete gusts in effect over one step (the run loop sets them before
/// each step and holds them over it): velocity and rotation of the air, body axes. They
/// change the air the aerodynamics see, not the state (V, alpha, beta are relative to the
/// mean air mass), so position follows the mean wind only.
struct AirDisturbance {
  bool any = false;  ///< false: all zero, and the calm-air path is taken bit for bit
  double u_fps = 0.0, v_fps = 0.0, w_fps = 0.0;
  double p_radps = 0.0, q_radps = 0.0, r_radps = 0.0;
};

/// Everything a derivative evaluation computes besides the state derivative.
struct Outputs {
  double qbar_psf, mach, ve_kt, density_slugpft3, sound_speed_fps;
  double u_fps, v_fps, w_fps;
  double c_l, c_d, c_y, c_roll, c_m, c_n;
  double alpha_dot_radps, beta_dot_radps;
  double w_dot_fps2;       ///< report ACCELERATION EQUATIONS: vertical acceleration at the cg
  double w_dot_accel_fps2; ///< at the accelerometer station
  double a_n_fps2;         ///< measured normal acceleration (body z specific force, + down)
  double n_y, n_z;         ///< load factors: lateral, and normal (+1 in level flight)
  double h_dot_fps, gamma_rad, ground_speed_fps;
  double track_rad;        ///< direction of the velocity over the ground, from north
  double airspeed_fps;     ///< true airspeed the aerodynamics see (V with the disturbance)
  double wind_north_fps, wind_east_fps, wind_down_fps;  ///< mean wind at the aircraft
  double h_gear_ft;        ///< main-gear contact point above the runway
  double h_dot_gear_fps;
  double k_ground;         ///< ground-effect factor K
  double elevator_deg, aileron_deg, aileron_outboard_deg, rudder_deg;  ///< surface positions in effect
  double spoiler_left_deg, spoiler_right_deg, airbrake_inboard_deg, airbrake_outboard_deg;
  double elevator_tab_deg, aileron_tab_deg, rudder_tab_deg;  ///< tab relative to its surface
  double stick_force_lbf, wheel_force_lbf, pedal_force_lbf;  ///< control-loader forces
  double wheel_corrected_deg;  ///< wheel angle with cable stretch: dw' = dw + .187 sum(forces)
  double q_dot_radps2;
  std::array<double, 4> thrust_cmd_lbf;
  /// Landing gear: normal load of the nose, left main and right main gear (0 in the air).
  std::array<double, 3> gear_load_lbf;
  double gear_side_force_lbf;  ///< lateral ground force of the three legs together, body y (+ right; 0 in the air)
  std::array<double, 3> gear_compression_ft;  ///< leg compression (tyre deflection plus oleo stroke), same order
  std::array<double, 3> gear_stroke_ft;       ///< oleo stroke from full extension, same order
  bool weight_on_wheels;
};

}  // namespace b720::eom
