// SPDX-License-Identifier: MIT
#include "b720/autopilot/thrust_pitch.h"

#include <cmath>

#include "b720/tables/aero/pitch.h"
#include "b720/tables/controls/elevator_constants.h"
#include "b720/tables/autopilot/thrust_pitch_constants.h"

namespace b720::autopilot {

double ThrustPitchCompensation::ServoDeg(bool active, const std::array<double, 4>& thrust_lbf, double ve_kt, double dt_s) noexcept {
  namespace t = b720::tables::autopilot;
  // Leaving FLARE with the channel on (a go-around): the last feed-forward ramps out over the
  // fade time instead of stepping the elevator; a new flare's own compensation adds to what is left.
  if (have_ref_ && !active) {
    fade_deg_ += last_deg_;
    fade_rate_degps_ = std::fabs(fade_deg_) / t::kThrustPitchFadeS;
  }
  const double step_deg = fade_rate_degps_ * dt_s;
  fade_deg_ = std::fabs(fade_deg_) <= step_deg ? 0.0 : fade_deg_ - std::copysign(step_deg, fade_deg_);
  last_deg_ = 0.0;
  if (!active || t::kThrustPitchCompensationScale <= 0.0) {
    have_ref_ = false;
    return fade_deg_;
  }
  if (!have_ref_) {
    ref_lbf_ = thrust_lbf;
    have_ref_ = true;
  }
  const double ve = std::fmax(t::kThrustPitchSpeedMinKt, ve_kt);
  // The moment the thrust change added (- when the thrust fell: nose down), at today's speed.
  const double dcm = tables::aero::DcmThrust(thrust_lbf[0], thrust_lbf[1], thrust_lbf[2], thrust_lbf[3], ve) -
                     tables::aero::DcmThrust(ref_lbf_[0], ref_lbf_[1], ref_lbf_[2], ref_lbf_[3], ve);
  // The elevator's power per degree (+ trailing edge down, nose down: negative).
  const double cm_per_elevator_deg = tables::aero::DcmElevator(1.0, ve);
  const double elevator_deg = -t::kThrustPitchCompensationScale * dcm / cm_per_elevator_deg;
  last_deg_ = elevator_deg / tables::controls::kElevatorPerServoDegPerDeg;
  return last_deg_ + fade_deg_;
}

}  // namespace b720::autopilot
