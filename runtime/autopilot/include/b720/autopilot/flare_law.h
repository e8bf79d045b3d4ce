// SPDX-License-Identifier: MIT
#pragma once

// The flare's pitch command (report FLARE MODE, with the additions of issue 24): the report's
// exponential h_F + (h0 - h_F) e^(-t/tau) on main-gear height, flown by default as its
// differential equation on the height the aircraft has (flare.yaml flare_height_schedule), its
// time constant the design's (or chosen from the sensed sink, within bounds) and the sink it owes
// never more than the sensed sink at engagement (no push-over), a path command that goes below the
// engagement attitude only by a bounded allowance that fades near the runway (none on the clock's
// schedule), normal-load-factor feedback that resists a vertical gust before it becomes a sink
// error, and a floor on the attitude at the runway.
// Constants: tables/autopilot/{autopilot,flare}.yaml.

namespace b720::autopilot {

/// What triggers FLARE from glide-slope track: the report's inner marker, or radio height.
enum class FlareTrigger { kInnerMarker, kRadioHeight };

/// The default trigger (tables/autopilot/flare.yaml flare_trigger_radio_height).
FlareTrigger DefaultFlareTrigger() noexcept;

/// Main-gear height at which FLARE engages under the radio-height trigger [ft] (flare.yaml
/// flare_engage_height): here, not as the constant in callers, so a flare.yaml edit recompiles
/// this file and not theirs (`b720 margins`' flare rows; the YAML edit loop, docs/performance.md).
double FlareEngageHeightFt() noexcept;

class FlareLaw {
 public:
  /// Follows the attitude and the vertical speed before the flare (every step): the flare's floor
  /// is the lagged attitude, the one the aircraft flies the glide path at, not a gust's momentary
  /// peak; the vertical speed's rate is the load factor the flare feeds back.
  void Observe(double theta_deg, double h_dot_fps, double dt);
  /// Starts the exponential at main-gear height h_ft sinking sink_fps (+ down), at the lagged attitude.
  void Engage(double t_s, double h_ft, double sink_fps);
  /// Pitch command [deg] from the sensed main-gear height, vertical speed (+ up) and attitude: the
  /// load factor is 1 + the vertical speed's lagged rate / g (an integral of the attitude error,
  /// nose up only, holds the command against the ground effect's nose-down moment).
  double Command(double t_s, double h_ft, double h_dot_fps, double theta_deg, double dt);
  double tau_s() const { return tau_s_; }
  double theta0_deg() const { return theta0_deg_; }

 private:
  double t0_s_ = 0.0, h0_ft_ = 0.0, tau_s_ = 1.0, theta0_deg_ = 0.0, sink_cap_fps_ = 0.0;
  /// The law's command before the gust term and the attitude integral, and the sink it owes now
  /// (flare.yaml flare_height_schedule: the report's exponential in time, or on height).
  double PathCommandDeg(double t_s, double h_ft, double h_dot_fps, double dt, double* h_dot_cmd_fps);
  double sink_integral_deg_ = 0.0;
  /// Tracks the lagged vertical acceleration from the vertical speed (as load factor).
  void TrackLoadFactor(double h_dot_fps, double dt);
  double n_z_lag_ = 1.0, theta_lag_deg_ = 0.0, integral_deg_ = 0.0, h_dot_last_fps_ = 0.0;
  bool have_theta_ = false;
};

/// Ceiling on the pitch command of every mode: the flight-path angle (theta - alpha) plus the
/// largest angle of attack allowed (the stall warning's, less a margin), lowered further below the
/// low-speed floor. alpha_lag_deg is the lagged angle of attack (PitchProtection keeps it).
class PitchProtection {
 public:
  void Reset(double alpha_deg) { alpha_lag_deg_ = alpha_deg; have_ = true; }
  /// Largest pitch command [deg] allowed now, below the stall warning's angle `alpha_warning_deg`
  /// (the one the crew's warning sounds at, Sensors::alpha_warning_deg).
  double CeilingDeg(double theta_deg, double alpha_deg, double alpha_warning_deg, double ve_kt, double dt);

 private:
  double alpha_lag_deg_ = 0.0;
  bool have_ = false;
};

}  // namespace b720::autopilot
