// SPDX-License-Identifier: MIT
#include "b720/autopilot/flare_law.h"

#include <cmath>

#include "b720/tables/aero/stall.h"
#include "b720/tables/aircraft/aircraft_constants.h"
#include "b720/tables/autopilot/autopilot_constants.h"
#include "b720/tables/autopilot/flare_constants.h"

namespace b720::autopilot {
namespace {
namespace t = b720::tables::autopilot;
}  // namespace

FlareTrigger DefaultFlareTrigger() noexcept {
  return t::kFlareTriggerRadioHeight >= 0.5 ? FlareTrigger::kRadioHeight : FlareTrigger::kInnerMarker;
}

void FlareLaw::TrackLoadFactor(double h_dot_fps, double dt) {
  // The vertical acceleration as the vertical speed's rate (earth axes; in the flare's small
  // bank and attitude it is the normal load factor less one g).
  const double n_z = 1.0 + (h_dot_fps - h_dot_last_fps_) / dt / tables::aircraft::kGravityFps2;
  n_z_lag_ += (n_z - n_z_lag_) * std::fmin(1.0, dt / t::kFlareLoadFactorLagS);
  h_dot_last_fps_ = h_dot_fps;
}

void FlareLaw::Observe(double theta_deg, double h_dot_fps, double dt) {
  if (!have_theta_) {
    theta_lag_deg_ = theta_deg;
    h_dot_last_fps_ = h_dot_fps;
  }
  have_theta_ = true;
  theta_lag_deg_ += (theta_deg - theta_lag_deg_) * std::fmin(1.0, dt / t::kFlareAttitudeLagS);
  TrackLoadFactor(h_dot_fps, dt);
}

void FlareLaw::Engage(double t_s, double h_ft, double sink_fps) {
  t0_s_ = t_s;
  h0_ft_ = h_ft;
  theta0_deg_ = theta_lag_deg_;
  // tau such that the exponential's rate at t = 0, (h0 - h_F)/tau, is the sink the aircraft has:
  // no height or rate error at engagement, so nothing pitches the nose down to meet the curve.
  const double hf = t::kFlareFinalAltitudeFt;
  // Not sinking (an updraft at the engagement): the report's preset tau.
  const double tau = sink_fps > 0.0 ? (h_ft - hf) / sink_fps : t::kFlareTimeConstantS;
  tau_s_ = std::fmin(t::kFlareTauMaxS, std::fmax(t::kFlareTauMinS, tau));
  h_cmd_ft_ = h_ft;
  integral_deg_ = 0.0;
}

double FlareLaw::Command(double t_s, double h_ft, double h_dot_fps, double theta_deg, double dt) {
  const double hf = t::kFlareFinalAltitudeFt;
  const double decay = std::exp(-(t_s - t0_s_) / tau_s_);
  h_cmd_ft_ = hf + (h0_ft_ - hf) * decay;
  const double h_dot_cmd_fps = -(h0_ft_ - hf) * decay / tau_s_;  // the exponential's own rate
  // Its vertical acceleration, as load factor: what the aircraft pulls flying the curve exactly.
  const double n_z_cmd = 1.0 + (h0_ft_ - hf) * decay / (tau_s_ * tau_s_) / tables::aircraft::kGravityFps2;
  TrackLoadFactor(h_dot_fps, dt);
  const double h_e_ft = h_cmd_ft_ - h_ft;
  const double theta_path_deg = theta0_deg_ + t::kFlareGainDegPerFt * h_e_ft + t::kFlareRateGainDegPerFps * (h_dot_cmd_fps - h_dot_fps);
  // The gust term acts about the floored path command, both ways and bounded: a downdraft (less
  // load factor than the curve's) pitches up at once, an updraft or a headwind gust down a little.
  const double gust_deg =
      std::fmax(-t::kFlareLoadFactorLimitDeg, std::fmin(t::kFlareLoadFactorLimitDeg, t::kFlareLoadFactorGainDeg * (n_z_cmd - n_z_lag_)));
  // The path command only pitches up: never below the attitude it engaged at.
  const double law_deg = std::fmax(theta_path_deg, theta0_deg_) + gust_deg;
  // The attitude loop is proportional: the ground effect's nose-down moment leaves the attitude
  // below its command. The integral takes that out, and only adds nose up (it cannot lower the
  // command below the law's, which a balloon's nose-high attitude would otherwise do).
  integral_deg_ += t::kFlareAttitudeIntegratorGainPerS * (law_deg - theta_deg) * dt;
  integral_deg_ = std::fmin(t::kFlareAttitudeIntegratorLimitDeg, std::fmax(0.0, integral_deg_));
  return law_deg + integral_deg_;
}

double PitchProtection::CeilingDeg(double theta_deg, double alpha_deg, double flap_deg, double ve_kt, double dt) {
  if (!have_) Reset(alpha_deg);
  alpha_lag_deg_ += (alpha_deg - alpha_lag_deg_) * std::fmin(1.0, dt / t::kAlphaProtectionLagS);
  const double alpha_max_deg = tables::aero::StallWarningAlpha(flap_deg) - t::kAlphaProtectionMarginDeg;
  // No airspeed sensed (0, a Sensors without it): no speed floor.
  const double slow_kt = ve_kt > 0.0 ? std::fmax(0.0, t::kSpeedProtectionSpeedKt - ve_kt) : 0.0;
  return theta_deg - alpha_lag_deg_ + alpha_max_deg - t::kSpeedProtectionGainDegPerKt * slow_kt;
}

}  // namespace b720::autopilot
