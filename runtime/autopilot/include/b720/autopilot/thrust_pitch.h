// SPDX-License-Identifier: MIT
#pragma once

// The flare's thrust-pitch compensation (issue 24, an addition beyond the report): the engines'
// thrust line is below the cg, so the retard in the flare takes a nose-up moment away as the
// flare needs one. From FLARE's engagement the elevator is fed the moment of the thrust change
// since then, at the model's own thrust-moment and elevator-power data (tables/aero/pitch.yaml
// dcm_thrust, dcm_elevator). Constants: tables/autopilot/thrust_pitch.yaml.

#include <array>

namespace b720::autopilot {

class ThrustPitchCompensation {
 public:
  /// Elevator servo feed-forward [deg] (- nose up) this step: 0 and the reference forgotten while
  /// `active` (FLARE) is false; on its first active step the engines' thrust `thrust_lbf` becomes
  /// the reference. `ve_kt`: equivalent airspeed (the moment coefficients' dynamic pressure).
  double ServoDeg(bool active, const std::array<double, 4>& thrust_lbf, double ve_kt) noexcept;

 private:
  bool have_ref_ = false;
  std::array<double, 4> ref_lbf_{};
};

}  // namespace b720::autopilot
