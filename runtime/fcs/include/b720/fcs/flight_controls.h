// SPDX-License-Identifier: MIT
#pragma once

// Manual flight-control system (report MANUAL FLIGHT CONTROL SYSTEM, CONTROLS OPERATION):
// column, wheel and pedal plus the autopilot servos move the tabs through the linkage
// ratios of Tables 16-22; the elevator and inboard aileron float on their spring tabs
// (hinge-moment equations, second order); the rudder follows the boost PCU; spoilers
// follow the aileron quadrant and the speed-brake handle. Also the control-loader forces.

#include "b720/state/state.h"

namespace b720::fcs {

struct Surfaces {
  double elevator_deg, aileron_inboard_deg, aileron_outboard_deg, rudder_deg;
  double spoiler_left_deg, spoiler_right_deg;
  double spoiler_lateral_deg;   ///< signed differential (+ right wing up), for the roll data
  double wheel_equivalent_deg;  ///< lateral command at the aileron quadrant, as wheel degrees
};

struct FlightCondition {
  double qbar_psf, ve_kt, alpha_deg, beta_deg, p_degps, r_degps;
};

/// Surface positions in effect (from the state in cockpit mode, from Controls otherwise).
[[nodiscard]] Surfaces SurfacePositions(const eom::StateVector& x, const eom::Controls& u, double ve_kt) noexcept;

/// Writes the derivatives of the surface and servo states. q_dot is the airplane's pitch
/// acceleration [deg/s^2] (the elevator equation's inertial term).
void SurfaceDerivatives(const eom::StateVector& x, const eom::Controls& u, const FlightCondition& fc, double q_dot_degps2,
                        eom::StateVector* xdot) noexcept;

/// Stick, wheel and pedal forces for a control loader, plus the tab angles.
void ControlForces(const eom::StateVector& x, const eom::Controls& u, const FlightCondition& fc, const eom::StateVector& xdot,
                   eom::Outputs* y) noexcept;

/// Turns a direct-surface trim into the cockpit inputs that hold it with the servos at
/// zero, and sets the surface states to their equilibrium.
void CockpitFromSurfaces(const FlightCondition& fc, eom::StateVector* x, eom::Controls* u) noexcept;

}  // namespace b720::fcs
