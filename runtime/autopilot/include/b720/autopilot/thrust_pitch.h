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
  /// Elevator servo feed-forward [deg] (- nose up) this step. On its first active (FLARE) step
  /// the engines' thrust `thrust_lbf` becomes the reference; when `active` falls the reference is
  /// forgotten and the last feed-forward ramps to 0 over thrust_pitch_fade (a go-around does
  /// not step the elevator). `ve_kt`: equivalent airspeed (the moment coefficients' dynamic
  /// pressure); `dt_s`: the step.
  double ServoDeg(bool active, const std::array<double, 4>& thrust_lbf, double ve_kt, double dt_s) noexcept;

 private:
  bool have_ref_ = false;
  std::array<double, 4> ref_lbf_{};
  double last_deg_ = 0.0;         ///< the compensation's last active value (without the fade)
  double fade_deg_ = 0.0;         ///< what is left of it after leaving FLARE, ramping to 0
  double fade_rate_degps_ = 0.0;  ///< the ramp's rate: the value at the exit over the fade time
};

}  // namespace b720::autopilot
