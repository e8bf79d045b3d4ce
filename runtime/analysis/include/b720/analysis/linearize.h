// SPDX-License-Identifier: MIT
#pragma once

// Numerical linearisation about a trim point and identification of the classical modes.

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "b720/model/environment.h"
#include "b720/state/state.h"

namespace b720::sim {

struct Mode {
  std::string name;  ///< short period, phugoid, Dutch roll, roll subsidence, spiral (or "other")
  double eigenvalue_re, eigenvalue_im;
  double wn_radps, zeta;
  double t_half_s;    ///< time to half amplitude; NaN when unstable
  double t_double_s;  ///< time to double amplitude; NaN when stable
};

struct Linearization {
  std::vector<std::string> states, inputs, outputs;
  Eigen::MatrixXd a, b, c, d;
  std::vector<Mode> modes;
};

/// Central-difference Jacobians about (x0, u0). States: the rigid body and the four
/// engines; inputs: elevator, aileron, rudder, spoiler [deg], throttle (all four);
/// outputs: the states plus n_z, n_y and climb rate.
[[nodiscard]] Linearization Linearize(const eom::StateVector& x0, const eom::Controls& u0, const eom::Environment& env,
                                      const eom::ModelOptions& opt = {});

/// Names the modes from the longitudinal (V, alpha, q, theta) and lateral (beta, p, r, phi) blocks of A.
[[nodiscard]] std::vector<Mode> IdentifyModes(const Eigen::MatrixXd& a);

}  // namespace b720::sim
