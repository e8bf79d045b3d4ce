// SPDX-License-Identifier: MIT
// The approach's guards (approach_guard.h): the localizer capture path, the glide-slope capture
// limiter and the wind-shear F-factor. Sign conventions: lateral offset and track + right of the
// course, bank + right, pitch + nose up, F + a performance loss.

#include "b720/autopilot/approach_guard.h"

#include <cmath>

#include "b720/core/units.h"
#include "b720/core/wrap_deg.h"
#include "b720/tables/aircraft/aircraft_constants.h"
#include "b720/tables/autopilot/approach_guard_constants.h"
#include "b720/tables/autopilot/ils_constants.h"

namespace b720::autopilot {
namespace {

namespace t = b720::tables::autopilot;
using units::DegToRad;
using units::RadToDeg;

double Clamp(double v, double lo, double hi) noexcept { return v > hi ? hi : (v < lo ? lo : v); }

/// The arc's radius at the capture bank (ft): V^2 / (g tan phi) over the ground.
double RadiusFt(double vg_fps) noexcept {
  return vg_fps * vg_fps / (tables::aircraft::kGravityFps2 * std::tan(DegToRad(t::kLocCaptureBankDeg)));
}

/// The closure flown while the bank builds (ft).
double LeadFt(double track_deg, double vg_fps) noexcept {
  return t::kLocCaptureLeadS * vg_fps * std::fabs(std::sin(DegToRad(track_deg)));
}

}  // namespace

double LocalizerCapture::LateralFt(double loc_error_deg, double loc_range_ft) noexcept {
  return loc_range_ft * std::tan(DegToRad(loc_error_deg));
}

bool LocalizerCapture::ShouldStart(double y_ft, double track_deg, double vg_fps) noexcept {
  const double closing_fps = -vg_fps * std::sin(DegToRad(track_deg)) * (y_ft < 0.0 ? -1.0 : 1.0);
  if (closing_fps <= 0.0) return false;
  const double chi = std::fmin(std::fabs(track_deg), 180.0);
  const double arc_ft = RadiusFt(vg_fps) * (1.0 - std::cos(DegToRad(chi)));
  return std::fabs(y_ft) <= arc_ft + LeadFt(track_deg, vg_fps);
}

double LocalizerCapture::BankDeg(double y_ft, double track_deg, double vg_fps) const noexcept {
  const double r_ft = RadiusFt(vg_fps);
  if (!(r_ft > 0.0)) return 0.0;  // no ground speed (a bench test): no path to fly, wings level
  const double toward = y_ft < 0.0 ? 1.0 : -1.0;  // the course is right (+) of an aircraft left of it
  // The path is the arc tangent to the course, shifted out by the roll-in's lead: at offset d
  // its track to the course is acos(1 - d / R), and beyond the arc a straight line at the path's
  // largest angle.
  const double d_ft = std::fmax(0.0, std::fabs(y_ft) - LeadFt(track_deg, vg_fps));
  const double chi_arc_deg = RadToDeg(std::acos(Clamp(1.0 - d_ft / r_ft, -1.0, 1.0)));
  const bool on_arc = chi_arc_deg < max_track_deg_;
  const double chi_path_deg = toward * std::fmin(chi_arc_deg, max_track_deg_);
  // On the arc its own bank turns the track as the path does (V / R); the track error to the path
  // takes up the roll-in, the wind and the speed's change.
  const double feed_forward_deg = on_arc ? -toward * t::kLocCaptureBankDeg : 0.0;
  return feed_forward_deg + t::kLocCaptureTrackGainDegPerDeg * core::WrapDeg180(chi_path_deg - track_deg);
}

double GlideslopeLimiter::Apply(double theta_cmd_deg, double gs_dots, double theta_deg, double h_dot_fps, double vg_fps, double dt_s,
                                bool* limited) noexcept {
  if (!active_) {
    *limited = false;
    return theta_cmd_deg;
  }
  if (bounded_ && std::fabs(gs_dots) <= t::kGsLimitRelease) bounded_ = false;
  double target = theta_cmd_deg;
  if (bounded_) {
    target = Clamp(target, theta0_deg_ - t::kGsLimitPitchDownDeg, theta0_deg_ + t::kGsLimitPitchUpDeg);
    if (gs_dots > 0.0) {
      // Above the beam: no more sink than the glide path's and an extra that shrinks with the
      // deviation (an exponential closure of the beam, not a dive through it).
      const double sink_max_fps = vg_fps * std::tan(DegToRad(t::kGlideslopeAngleDeg)) +
                                  t::kGsLimitSinkExtraFps * std::fmin(1.0, gs_dots / t::kGsLimitFullDots);
      target = std::fmax(target, theta_deg + t::kGsLimitSinkGainDegPerFps * (-h_dot_fps - sink_max_fps));
      target = std::fmin(target, theta0_deg_ + t::kGsLimitPitchUpDeg);
    }
  }
  const double step = t::kGsLimitPitchRateDegps * dt_s;
  theta_cmd_deg_ += Clamp(target - theta_cmd_deg_, -step, step);
  *limited = std::fabs(theta_cmd_deg_ - theta_cmd_deg) > 1e-9;
  // Released from its bounds and caught up with the law: the limiter's work is done.
  if (!bounded_ && !*limited) active_ = false;
  return theta_cmd_deg_;
}

double ShearMonitor::Update(const Sample& m, double dt_s) noexcept {
  // The air path's angle from the attitude: gamma_a = theta - alpha cos(phi) (sideslip neglected).
  const double gamma_air_rad = DegToRad(m.theta_deg - m.alpha_deg * std::cos(DegToRad(m.phi_deg)));
  const double w_fps = m.h_dot_fps - m.tas_fps * std::sin(gamma_air_rad);  // updraft
  const double tau = t::kShearFilterTimeS;
  if (!started_) {
    started_ = true;
    last_ = {m.vn_fps, m.ve_fps, m.tas_fps};
    w_lowpass_fps_ = w_fps;
    return f_;
  }
  // The step's inertial acceleration projected on the air path at once (in a turn it is normal to
  // the path: no shear), less the airspeed's rate: the tailwind's rate, then low-passed.
  const double chi = DegToRad(m.air_track_deg);
  const double along_fps2 = ((m.vn_fps - last_.vn_fps) * std::cos(chi) + (m.ve_fps - last_.ve_fps) * std::sin(chi)) / dt_s;
  const double wx_rate_fps2 = along_fps2 - (m.tas_fps - last_.tas_fps) / dt_s;
  last_ = {m.vn_fps, m.ve_fps, m.tas_fps};
  const double a = dt_s / (tau + dt_s);
  wx_rate_lowpass_fps2_ += (wx_rate_fps2 - wx_rate_lowpass_fps2_) * a;
  w_lowpass_fps_ += (w_fps - w_lowpass_fps_) * a;
  // The floor by a compare, not the out-of-line std::fmax: the same value for every airspeed
  // (a NaN gets 1.0 either way; issue 27).
  const double tas_floor_fps = m.tas_fps > 1.0 ? m.tas_fps : 1.0;
  f_ = wx_rate_lowpass_fps2_ / tables::aircraft::kGravityFps2 - w_lowpass_fps_ / tas_floor_fps;
  above_s_ = f_ > t::kShearAlertFFactor ? above_s_ + dt_s : 0.0;
  return f_;
}

}  // namespace b720::autopilot
