// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/controls/forces.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Cockpit control forces as the report sums them (LONGITUDINAL CONTROL SYSTEM, WHEEL FORCE CHARACTERISTICS, DIRECTIONAL CONTROL FORCES): the column, wheel and pedal force build-ups. Their parts (spring tables, tab hinge moments, friction, gradients) are in elevator.yaml, aileron.yaml and rudder.yaml. Friction signs follow the controls' motion, which a control loader supplies; at rest they are 0.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/controls/aileron.h"
#include "b720/tables/controls/aileron_constants.h"
#include "b720/tables/controls/elevator.h"
#include "b720/tables/controls/elevator_constants.h"
#include "b720/tables/controls/rudder.h"
#include "b720/tables/controls/rudder_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::controls {

namespace detail_forces {
}  // namespace detail_forces

/// What the control-force build-ups read, in the report's units.
/// Section LONGITUDINAL CONTROL SYSTEM; WHEEL FORCE CHARACTERISTICS; DIRECTIONAL CONTROL FORCES (report)
/// What the build-ups on 'control_force_condition' read. The caller fills the scalars, then locates each
/// position from the scalar it names (once per evaluation: every table on that axis shares it).
struct ControlForceCondition {
  double qbar_psf;  ///< [psf], check points on [0.0, 400.0]
  double flap_deg;  ///< [deg], check points on [0.0, 50.0]
  double beta_deg;  ///< [deg], check points on [-20.0, 20.0]
  double column_in;  ///< [in], check points on [-4.5, 7.0]
  double column_rate_sign;  ///< [1], check points on [-1.0, 1.0]
  double elevator_deg;  ///< [deg], check points on [-23.5, 15.0]
  double elevator_tab_deg;  ///< [deg], check points on [-20.0, 20.0]
  double wheel_deg;  ///< [deg], check points on [-120.0, 120.0]
  double wheel_magnitude_deg;  ///< [deg], check points on [0.0, 120.0]
  double wheel_sign;  ///< [1], check points on [-1.0, 1.0]
  double wheel_rate_sign;  ///< [1], check points on [-1.0, 1.0]
  double wheel_accel_degps2;  ///< [degps2], check points on [-200.0, 200.0]
  double wheel_stop_deg;  ///< [deg], check points on [60.0, 90.0]
  double wheel_tab_stop_deg;  ///< [deg], check points on [90.0, 110.0]
  double wheel_beyond_tab_stop_deg;  ///< [deg], check points on [-110.0, 30.0]
  double pedal_in;  ///< [in], check points on [-4.2, 4.2]
  double pedal_rate_sign;  ///< [1], check points on [-1.0, 1.0]
  double rudder_deg;  ///< [deg], check points on [-25.0, 25.0]
  double rudder_magnitude_deg;  ///< [deg], check points on [0.0, 25.0]
  double rudder_accel_degps2;  ///< [degps2], check points on [-400.0, 400.0]
};

/// Column force, report LONGITUDINAL CONTROL SYSTEM: F = F_spring + C_Ht q G S c + F_friction, the tab hinge moment from the flaps-up or the flaps-down chart.
/// Section LONGITUDINAL CONTROL SYSTEM (report)
/// @return stick_force_lbf [lbf], the sum of 4 terms in this order:
///   column_centering_force
///   elevator_tab_hinge_flaps_down * qbar * stick_force_gsc [when flap > 0.0]
///   elevator_tab_hinge_flaps_up * qbar * stick_force_gsc [when flap <= 0.0]
///   column_rate_sign * stick_friction
[[nodiscard]] inline double StickForce(const ControlForceCondition& c) noexcept {
  return ColumnCenteringForce(c.column_in)
         + (c.flap_deg > 0.0 ? ElevatorTabHingeFlapsDown(c.elevator_tab_deg, c.elevator_deg) * c.qbar_psf * kStickForceGscFt2 : 0.0)
         + (c.flap_deg <= 0.0 ? ElevatorTabHingeFlapsUp(c.elevator_tab_deg, c.elevator_deg) * c.qbar_psf * kStickForceGscFt2 : 0.0)
         + c.column_rate_sign * kStickFrictionLbf;
}

/// Wheel force of the cable stretch beyond the tab stop dw2 (WHEEL FORCE CHARACTERISTICS).
/// Section WHEEL FORCE CHARACTERISTICS (report)
/// @return cable_stretch_force_lbf [lbf], the sum of 2 terms in this order:
///   cable_stretch_base * wheel_tab_stop
///   cable_stretch_gradient * wheel_beyond_tab_stop
[[nodiscard]] inline double CableStretchForce(const ControlForceCondition& c) noexcept {
  return kCableStretchBaseLbfPerDeg * c.wheel_tab_stop_deg
         + kCableStretchGradientLbfPerDeg * c.wheel_beyond_tab_stop_deg;
}

/// Aerodynamic wheel force magnitude: the flaps-up or flaps-down law, plus the cable stretch beyond the tab stop.
/// Section WHEEL FORCE CHARACTERISTICS (report)
/// @return wheel_aero_force_lbf [lbf], the sum of 3 terms in this order:
///   wheel_aero_force_flaps_down [when flap > 0.0]
///   wheel_aero_force_flaps_up [when flap <= 0.0]
///   cable_stretch_force [when wheel_beyond_tab_stop > 0.0]
[[nodiscard]] inline double WheelAeroForce(const ControlForceCondition& c) noexcept {
  return (c.flap_deg > 0.0 ? WheelAeroForceFlapsDown(c.qbar_psf, c.wheel_magnitude_deg, c.wheel_stop_deg, c.wheel_tab_stop_deg) : 0.0)
         + (c.flap_deg <= 0.0 ? WheelAeroForceFlapsUp(c.qbar_psf, c.wheel_magnitude_deg, c.wheel_stop_deg, c.wheel_tab_stop_deg) : 0.0)
         + (c.wheel_beyond_tab_stop_deg > 0.0 ? CableStretchForce(c) : 0.0);
}

/// Wheel force, report WHEEL FORCE CHARACTERISTICS: spring + aerodynamic force (signed by the wheel) + friction + inertia.
/// Section WHEEL FORCE CHARACTERISTICS (report)
/// @return wheel_force_lbf [lbf], the sum of 4 terms in this order:
///   wheel_spring_force
///   wheel_sign * wheel_aero_force
///   wheel_rate_sign * wheel_friction
///   wheel_inertia * wheel_accel
[[nodiscard]] inline double WheelForce(const ControlForceCondition& c) noexcept {
  return WheelSpringForce(c.wheel_deg)
         + c.wheel_sign * WheelAeroForce(c)
         + c.wheel_rate_sign * kWheelFrictionLbf
         + kWheelInertiaLbfS2PerDeg * c.wheel_accel_degps2;
}

/// Pedal force with the rudder inside the programmed-boost range: tab hinge moment + centering + inertia + friction (DIRECTIONAL CONTROL FORCES).
/// Section DIRECTIONAL CONTROL FORCES (report)
/// @return pedal_force_lbf [lbf], the sum of 5 terms in this order:
///   pedal_force_per_tab_hinge * qbar * rudder_tab_hinge
///   pedal_centering_force
///   pedal_inertia_accel * rudder_accel
///   pedal_inertia_deflection * rudder
///   pedal_rate_sign * pedal_friction
[[nodiscard]] inline double PedalForceProgrammedBoost(const ControlForceCondition& c) noexcept {
  return kPedalForcePerTabHingeLbfPerPsf * c.qbar_psf * RudderTabHinge(c.rudder_deg, c.beta_deg)
         + PedalCenteringForce(c.pedal_in)
         + kPedalInertiaAccelLbfS2PerDeg * c.rudder_accel_degps2
         + kPedalInertiaDeflectionLbfPerDeg * c.rudder_deg
         + c.pedal_rate_sign * kPedalFrictionLbf;
}

/// Pedal force with the rudder beyond the programmed-boost range: q bellows + q spring + centering + friction (DIRECTIONAL CONTROL FORCES).
/// Section DIRECTIONAL CONTROL FORCES (report)
/// @return pedal_force_lbf [lbf], the sum of 4 terms in this order:
///   q_bellows_gradient * qbar * rudder
///   q_spring_gradient * pedal
///   pedal_centering_force
///   pedal_rate_sign * pedal_friction
[[nodiscard]] inline double PedalForceFullTimeBoost(const ControlForceCondition& c) noexcept {
  return kQBellowsGradientLbfPerPsfDeg * c.qbar_psf * c.rudder_deg
         + kQSpringGradientLbfPerIn * c.pedal_in
         + PedalCenteringForce(c.pedal_in)
         + c.pedal_rate_sign * kPedalFrictionLbf;
}

/// Pedal force, report DIRECTIONAL CONTROL FORCES: programmed boost up to its rudder limit, full-time boost beyond.
/// Section DIRECTIONAL CONTROL FORCES (report)
/// @return pedal_force_lbf [lbf], the sum of 2 terms in this order:
///   pedal_force_programmed_boost [when rudder_magnitude <= rudder_programmed_boost_limit]
///   pedal_force_full_time_boost [when rudder_magnitude > rudder_programmed_boost_limit]
[[nodiscard]] inline double PedalForce(const ControlForceCondition& c) noexcept {
  return (c.rudder_magnitude_deg <= kRudderProgrammedBoostLimitDeg ? PedalForceProgrammedBoost(c) : 0.0)
         + (c.rudder_magnitude_deg > kRudderProgrammedBoostLimitDeg ? PedalForceFullTimeBoost(c) : 0.0);
}

}  // namespace b720::tables::controls
