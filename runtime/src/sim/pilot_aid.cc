// SPDX-License-Identifier: MIT
#include "b720/sim/pilot_aid.h"

#include <cmath>

#include "b720/tables/autopilot/pilot_aid.h"

namespace b720::sim {

namespace t = b720::tables::autopilot;

void PilotSpeedHold::Engage(double keas, double throttle_now) {
  active_ = true;
  target_kt_ = keas;
  throttle_ = throttle_now;
  integral_ = throttle_now;  // bumpless: the integral starts at the present throttle
}

double PilotSpeedHold::Update(double ve_kt, double ve_dot_ktps, double dt) {
  const double err = target_kt_ - ve_kt;
  const double unclamped = integral_ + t::kSpeedHoldGainPerKt * err - t::kSpeedHoldRateGainPerKt * ve_dot_ktps;
  // Integrate only while the throttle is not pinned (anti-windup).
  if ((unclamped < 1.0 || err < 0.0) && (unclamped > 0.0 || err > 0.0)) integral_ += t::kSpeedHoldIntegralGainPerKt * err * dt;
  const double want = std::fmin(1.0, std::fmax(0.0, unclamped));
  const double step = t::kThrottleRateLimitPerS * dt;
  throttle_ += std::fmin(step, std::fmax(-step, want - throttle_));
  return throttle_;
}

}  // namespace b720::sim
