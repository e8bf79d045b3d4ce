// SPDX-License-Identifier: MIT
#include "b720/autopilot/flare_law.h"

#include <cmath>

#include "b720/tables/aircraft/aircraft_constants.h"
#include "b720/tables/autopilot/autopilot_constants.h"
#include "b720/tables/autopilot/flare_constants.h"

namespace b720::autopilot {
namespace {
namespace t = b720::tables::autopilot;

/// 1 at and above the fade height, 0 at the runway: how much of the nose-down allowances is left.
double PitchDownFade(double h_ft) noexcept { return std::fmin(1.0, std::fmax(0.0, h_ft / t::kFlarePitchDownFadeHeightFt)); }
}  // namespace

FlareTrigger DefaultFlareTrigger() noexcept {
  return t::kFlareTriggerRadioHeight >= 0.5 ? FlareTrigger::kRadioHeight : FlareTrigger::kInnerMarker;
}

double FlareEngageHeightFt() noexcept { return t::kFlareEngageHeightFt; }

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
  // The most sink the height schedule may owe: the curve's own at engagement, or (flare.yaml
  // flare_sink_cap_sensed) the sensed sink, at least the curve's sink at touchdown. With tau
  // bounded, the curve's own exceeds a slow arrival's sink (a push-over), and a short tau lands a
  // fast arrival hard; the sensed cap lets tau be the design's whatever the arrival.
  const double curve_fps = (h_ft - hf) / tau_s_;
  sink_cap_fps_ = t::kFlareSinkCapSensed >= 0.5 ? std::fmin(curve_fps, std::fmax(sink_fps, -hf / tau_s_)) : curve_fps;
  integral_deg_ = 0.0;
  sink_integral_deg_ = 0.0;
}

double FlareLaw::PathCommandDeg(double t_s, double h_ft, double h_dot_fps, double dt, double* h_dot_cmd_fps) {
  const double hf = t::kFlareFinalAltitudeFt;
  if (t::kFlareHeightSchedule < 0.5) {
    // The report's exponential in time: a gust that lifts the aircraft above it leaves a height
    // error the law can only meet by waiting (the path command's floor), so the flare floats.
    const double decay = std::exp(-(t_s - t0_s_) / tau_s_);
    const double h_cmd_ft = hf + (h0_ft_ - hf) * decay;
    *h_dot_cmd_fps = -(h0_ft_ - hf) * decay / tau_s_;
    const double theta_deg = theta0_deg_ + t::kFlareGainDegPerFt * (h_cmd_ft - h_ft) + t::kFlareRateGainDegPerFps * (*h_dot_cmd_fps - h_dot_fps);
    return std::fmax(theta_deg, theta0_deg_);
  }
  // The same exponential as its differential equation, h_dot = -(h - h_F)/tau, on the height the
  // aircraft has: the sink it commands is never more than the engagement's (no push-over), and a
  // gust that lifts or drops the aircraft changes only the sink owed at the new height, not a
  // debt against the clock. The sink error's integral stands for the height error, both ways.
  const double sink_cmd_fps = std::fmin(sink_cap_fps_, std::fmax(0.0, (h_ft - hf) / tau_s_));
  *h_dot_cmd_fps = -sink_cmd_fps;
  const double rate_error_fps = *h_dot_cmd_fps - h_dot_fps;  // + : sinking faster than owed
  sink_integral_deg_ += t::kFlareSinkIntegratorGainDegPerFt * rate_error_fps * dt;
  sink_integral_deg_ = std::fmin(t::kFlareSinkIntegratorLimitDeg, std::fmax(-t::kFlareSinkIntegratorLimitDeg, sink_integral_deg_));
  const double theta_deg = theta0_deg_ + t::kFlareRateGainDegPerFps * rate_error_fps + sink_integral_deg_;
  // Below the engagement attitude only as far as a gust's rejection needs (autopilot.yaml), and
  // less so near the runway: there the ground effect takes the sink away, which is the flare's
  // work, not an updraft's, and a nose lowered against it lands on the nose wheel.
  return std::fmax(theta_deg, theta0_deg_ - t::kFlarePitchDownLimitDeg * PitchDownFade(h_ft));
}

double FlareLaw::Command(double t_s, double h_ft, double h_dot_fps, double theta_deg, double dt) {
  double h_dot_cmd_fps = 0.0;
  const double path_deg = PathCommandDeg(t_s, h_ft, h_dot_fps, dt, &h_dot_cmd_fps);
  // The curve's vertical acceleration, as load factor: what the aircraft pulls flying it exactly
  // (d/dt of -(h - h_F)/tau is the sink over tau, on either schedule).
  const double n_z_cmd = 1.0 + (-h_dot_cmd_fps) / tau_s_ / tables::aircraft::kGravityFps2;
  TrackLoadFactor(h_dot_fps, dt);
  // The gust term acts about the floored path command, both ways and bounded: a downdraft (less
  // load factor than the curve's) pitches up at once, an updraft or a headwind gust down a little.
  // Nose down it fades near the runway as the path command's allowance does: there an updraft
  // lowered the nose onto the runway (touchdown attitude below 0 deg).
  const double fade = PitchDownFade(h_ft);
  const double gust_deg =
      std::fmax(-t::kFlareLoadFactorLimitDeg * fade, std::fmin(t::kFlareLoadFactorLimitDeg, t::kFlareLoadFactorGainDeg * (n_z_cmd - n_z_lag_)));
  const double law_deg = path_deg + gust_deg;
  // The attitude loop is proportional: the ground effect's nose-down moment leaves the attitude
  // below its command. The integral takes that out, and only adds nose up (it cannot lower the
  // command below the law's, which a balloon's nose-high attitude would otherwise do).
  // It grows only while the aircraft sinks faster than the schedule owes: floating above the
  // schedule, the attitude it lacks is what lets it come down, and a growing integral held a
  // floater off at 8 ft for 5 s (the tuning campaign's run 219, 3,025 ft past the threshold).
  if (h_dot_cmd_fps > h_dot_fps || law_deg < theta_deg) integral_deg_ += t::kFlareAttitudeIntegratorGainPerS * (law_deg - theta_deg) * dt;
  integral_deg_ = std::fmin(t::kFlareAttitudeIntegratorLimitDeg, std::fmax(0.0, integral_deg_));
  // Near the runway the nose is held at least at the touchdown attitude's floor, rising as the
  // pitch-down allowance fades: the main gear, not the nose gear, meets the runway.
  return std::fmax(law_deg + integral_deg_, t::kFlareTouchdownAttitudeMinDeg * (1.0 - fade));
}

double PitchProtection::CeilingDeg(double theta_deg, double alpha_deg, double alpha_warning_deg, double ve_kt, double dt) {
  if (!have_) Reset(alpha_deg);
  alpha_lag_deg_ += (alpha_deg - alpha_lag_deg_) * std::fmin(1.0, dt / t::kAlphaProtectionLagS);
  const double alpha_max_deg = alpha_warning_deg - t::kAlphaProtectionMarginDeg;
  // No airspeed sensed (0, a Sensors without it): no speed floor.
  const double slow_kt = ve_kt > 0.0 ? std::fmax(0.0, t::kSpeedProtectionSpeedKt - ve_kt) : 0.0;
  return theta_deg - alpha_lag_deg_ + alpha_max_deg - t::kSpeedProtectionGainDegPerKt * slow_kt;
}

}  // namespace b720::autopilot
