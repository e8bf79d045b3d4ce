// SPDX-License-Identifier: MIT
#include "b720/autopilot/thrust_pitch.h"

#include <cmath>

#include "b720/tables/aero/pitch.h"
#include "b720/tables/controls/elevator_constants.h"
#include "b720/tables/autopilot/thrust_pitch_constants.h"

namespace b720::autopilot {

double ThrustPitchCompensation::ServoDeg(bool active, const std::array<double, 4>& thrust_lbf, double ve_kt) noexcept {
  namespace t = b720::tables::autopilot;
  if (!active || t::kThrustPitchCompensationScale <= 0.0) {
    have_ref_ = false;
    return 0.0;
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
  return elevator_deg / tables::controls::kElevatorPerServoDegPerDeg;
}

}  // namespace b720::autopilot
