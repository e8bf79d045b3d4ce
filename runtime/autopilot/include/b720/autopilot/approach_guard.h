// SPDX-License-Identifier: MIT
#pragma once

// The approach's guards (issue 24 items 6 and 7), each an addition beyond the report with its
// values in tables/autopilot/approach_guard.yaml: the localizer capture path, the glide-slope
// capture limiter, the wind-shear F-factor monitor, and the alert record they raise. The
// autopilot (autopilot.cc, approach_gates.cc) owns one of each and decides when they act.

#include <string>

namespace b720::autopilot {

/// An alert: what was lost or detected, when, and why (the run summary's `alerts`, the panel's).
struct Alert {
  double t_s;
  std::string what;  ///< "localizer lost", "go-around", "wind shear", ...
  std::string why;
};

/// The localizer capture path: the turn onto the course is planned on the closure rate, an arc
/// of the radius that the capture bank gives at the ground speed, entered early by the roll-in's
/// lead, so an intercept up to 90 deg ends on the course rather than through the beam.
class LocalizerCapture {
 public:
  /// Lateral offset from the course (ft, + right) at `loc_error_deg` and `loc_range_ft`.
  [[nodiscard]] static double LateralFt(double loc_error_deg, double loc_range_ft) noexcept;
  /// Whether the turn must start now: closing the course (`track_deg`, + right of it) at
  /// `vg_fps` and no farther from it (`y_ft`) than the arc plus the roll-in's lead.
  [[nodiscard]] static bool ShouldStart(double y_ft, double track_deg, double vg_fps) noexcept;
  /// Starts flying the path, never steeper to the course than `max_track_deg`.
  void Start(double max_track_deg) noexcept {
    active_ = true;
    max_track_deg_ = max_track_deg;
  }
  void Stop() noexcept { active_ = false; }
  [[nodiscard]] bool active() const noexcept { return active_; }
  /// The path's bank command (deg, + right): the arc's bank while on it, plus the track error to
  /// the path's track at this offset.
  [[nodiscard]] double BankDeg(double y_ft, double track_deg, double vg_fps) const noexcept;

 private:
  bool active_ = false;
  double max_track_deg_ = 90.0;
};

/// The glide-slope capture limiter (GS MAN, and GS AUTO from above): the pitch command moves no
/// faster than a rate (about 0.1 g), stays within bounds of its engagement attitude, and above
/// the beam never asks for more sink than the glide path's and an extra that shrinks with the
/// deviation, until the beam is within the release deviation; then the rate limit holds until
/// the law's command and the limited one agree.
class GlideslopeLimiter {
 public:
  void Engage(double theta_deg) noexcept {
    active_ = true;
    bounded_ = true;
    theta0_deg_ = theta_cmd_deg_ = theta_deg;
  }
  void Release() noexcept { active_ = false; }
  [[nodiscard]] bool active() const noexcept { return active_; }
  /// The limited command from the law's `theta_cmd_deg` at deviation `gs_dots` (attitude
  /// `theta_deg`, climb rate `h_dot_fps`, ground speed `vg_fps`); `limited` says whether it
  /// differs (the law's integrator then holds).
  double Apply(double theta_cmd_deg, double gs_dots, double theta_deg, double h_dot_fps, double vg_fps, double dt_s, bool* limited) noexcept;

 private:
  bool active_ = false, bounded_ = false;
  double theta0_deg_ = 0.0, theta_cmd_deg_ = 0.0;
};

/// The wind-shear F-factor from sensed speeds: F = (d W_x / dt) / g - w / V, the tailwind's rate
/// being the inertial acceleration along the air path less the airspeed's rate (zero in a turn in
/// a steady wind, where the ground speed changes and the air does not), w the vertical wind (the
/// inertial climb rate less the air path's); each through a first-order filter. F > 0 is a
/// performance loss in g.
class ShearMonitor {
 public:
  /// The sensed motion at one step: ground velocity north and east, true airspeed, climb rate,
  /// the attitude and air angles, the air path's horizontal direction (heading plus sideslip).
  struct Sample {
    double vn_fps, ve_fps, tas_fps, h_dot_fps, theta_deg, alpha_deg, phi_deg, air_track_deg;
  };
  /// One sample; returns the filtered F.
  double Update(const Sample& m, double dt_s) noexcept;
  [[nodiscard]] double f_factor() const noexcept { return f_; }
  /// How long the filtered F has been above the alert level (s).
  [[nodiscard]] double above_s() const noexcept { return above_s_; }

 private:
  bool started_ = false;
  /// The last sample's ground velocity and airspeed (all the rates read of it).
  struct Last {
    double vn_fps, ve_fps, tas_fps;
  } last_{};
  double wx_rate_lowpass_fps2_ = 0.0, w_lowpass_fps_ = 0.0, f_ = 0.0, above_s_ = 0.0;
};

}  // namespace b720::autopilot
