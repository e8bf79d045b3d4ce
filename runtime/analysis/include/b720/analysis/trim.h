// SPDX-License-Identifier: MIT
#pragma once

// Trim: Newton's method (Eigen) on alpha, beta, the pitch control (stabilizer or
// elevator), a common throttle, aileron, rudder, pitch angle and turn rate, for steady
// wings-level or steady coordinated (zero lateral load factor) turning flight.

#include <array>
#include <string>

#include "b720/model/environment.h"
#include "b720/state/state.h"
#include "b720/tables/aero/lift_constants.h"
#include "b720/tables/common/scenario_limits_constants.h"

namespace b720::sim {

enum class PitchTrim { kStabilizer, kElevator };

struct TrimRequest {
  double altitude_ft = tables::common::kTrimDefaultAltitudeFt;
  double mach = tables::common::kTrimDefaultMach;  ///< used when keas <= 0
  double keas = 0.0;       ///< equivalent airspeed [kt]; takes precedence when > 0
  double flaps_deg = 0.0;
  bool gear_down = false;
  double gamma_deg = 0.0;  ///< air-relative flight-path angle
  double bank_deg = 0.0;
  double heading_deg = 0.0;
  /// Where the trim is made: a microburst's wind and gradient depend on it.
  double north_ft = 0.0, east_ft = 0.0;
  PitchTrim pitch_trim = PitchTrim::kStabilizer;
  double fixed_elevator_deg = 0.0;    ///< when trimming with the stabilizer
  double fixed_stabilizer_deg = tables::aero::kStabilizerReferenceDeg;  ///< when trimming with the elevator
  /// Engines failed: windmilling, the common throttle sets the others.
  std::array<bool, 4> engine_failed{false, false, false, false};
  eom::Environment env{};
};

struct TrimResult {
  bool converged = false;
  std::string message;  ///< why not, when not converged
  int iterations = 0;
  double residual = 0.0;  ///< largest |derivative| that should be zero
  eom::StateVector x{};
  eom::Controls u{};
  double throttle = 0.0;
  double turn_rate_radps = 0.0;
  eom::Outputs y{};
};

[[nodiscard]] TrimResult Trim(const TrimRequest& req, const eom::ModelOptions& opt = {});

/// The trim as flown with cockpit controls (a run's `simulation.controls: cockpit`): the
/// column, wheel and pedal that hold its surfaces with the servos at zero, and the surface
/// states at their hinge equilibrium (fcs::CockpitFromSurfaces at the trim's flight condition).
void ToCockpitControls(const TrimResult& t, eom::StateVector* x, eom::Controls* u) noexcept;

/// Largest |derivative| among V, alpha, beta, p, q, r, phi, theta, thrusts, configuration.
[[nodiscard]] double SteadyResidual(const eom::StateVector& xdot) noexcept;

}  // namespace b720::sim
