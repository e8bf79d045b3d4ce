// SPDX-License-Identifier: MIT
#pragma once

// Three-axis autopilot (report AUTOMATIC FLIGHT CONTROL SYSTEM, AUTOPILOT OPERATION,
// Figures 65-67): control laws of the roll, pitch and yaw channels, evaluated once per
// integration step (the servos hold their command through the step). Gains and limits
// in tables/autopilot/autopilot.yaml.

#include <array>
#include <string>
#include <vector>

#include "b720/autopilot/approach_guard.h"
#include "b720/autopilot/flare_law.h"
#include "b720/autopilot/glideslope_damper.h"
#include "b720/autopilot/landing_monitor.h"
#include "b720/autopilot/localizer_blend.h"
#include "b720/autopilot/align.h"
#include "b720/autopilot/mode_logic.h"
#include "b720/autopilot/thrust_pitch.h"
#include "b720/ils/ils.h"

namespace b720::autopilot {

/// What the autopilot senses, in degrees, feet and seconds.
struct Sensors {
  double t_s;
  double theta_deg, phi_deg, psi_deg;
  double p_degps, q_degps, r_degps;
  double h_ft;        ///< barometric altitude (ALT HOLD)
  double h_radio_ft;  ///< main-gear height above the runway (flare)
  double h_dot_fps;
  double servo_elevator_deg;  ///< servo position (auto-trim unloads it)
  ils::IlsSignals ils;
  /// Ground track minus the runway course, wrapped to +-180 (the localizer's path damping: in a
  /// crosswind the heading differs from it by the crab, the track does not).
  double track_error_deg = 0.0;
  double beta_deg = 0.0;  ///< sideslip (sideslip vane), + nose left of the air path
  // The approach's guards (approach_guard.h): the localizer's range (its lateral offset from the
  // angular error), the speeds and angles the capture path and the wind-shear F-factor use.
  double loc_range_ft = 0.0;       ///< horizontal distance to the localizer antenna
  double ground_speed_fps = 0.0;   ///< horizontal speed over the ground
  double vn_fps = 0.0, ve_fps = 0.0;  ///< ground velocity north and east (inertial)
  double tas_fps = 0.0;            ///< true airspeed
  double alpha_deg = 0.0;          ///< angle of attack (vane)
  /// The stall warning's angle at the present flaps: the pitch protection's ceiling, the shear
  /// escape's and the landing monitor's limit (one source: run/stall_warning.h).
  double alpha_warning_deg = 0.0;
  double ve_kt = 0.0;  ///< equivalent airspeed (the pitch protection's speed floor)
  std::array<double, 4> thrust_lbf{};  ///< the engines' thrust (the flare's thrust-pitch compensation)
};

struct ServoCommands {
  double elevator_deg = 0.0, aileron_deg = 0.0, rudder_deg = 0.0;
  double stabilizer_trim_degps = 0.0;  ///< automatic trim rate (pitch channel engaged)
};

/// One line of the mode log (engagements, transitions, refusals).
struct ModeEvent {
  double t_s;
  std::string what;
};

class Autopilot {
 public:
  /// Engages or disengages a channel; an engaging channel synchronises its references to
  /// the current attitude, heading and altitude.
  void Engage(bool pitch, bool roll, bool yaw, const Sensors& s);
  /// Turns a mode selector on or off. Returns "" or the refusal reason (also logged).
  std::string Select(Selector which, bool on, const Sensors& s);
  /// Attitude command switches: -1, 0 or +1 (moves the command at the data-defined rate).
  void SetPitchSwitch(int dir) { pitch_switch_ = dir; }
  void SetRollSwitch(int dir) { roll_switch_ = dir; }
  /// The pilot's pitch command wheel: moves the pitch-attitude reference at `fraction` (-1..1) of
  /// the pitch command rate, as the switch does at +-1 (pitch attitude hold only).
  void SetPitchCommand(double fraction) { pitch_wheel_ = fraction > 1.0 ? 1.0 : (fraction < -1.0 ? -1.0 : fraction); }
  /// Go-around: pitch to the go-around attitude, wings level holding the heading (MANUAL), every
  /// approach selector off. Returns "" or the refusal reason (also logged).
  std::string GoAround(const Sensors& s);
  /// Why the last go-around started ("commanded", a guard's reason), "" before any.
  const std::string& go_around_reason() const { return ga_reason_; }
  /// A guard (approach_guard.h) asks the crew to go around: the reason, "" when none is pending.
  const std::string& go_around_request() const { return ga_request_; }
  /// Whether the go-around is the wind-shear escape (full thrust, the escape attitude).
  bool shear_escape() const { return escape_; }
  /// Whether the go-around was started by a guard rather than commanded.
  bool guarded_go_around() const { return ga_guarded_; }
  /// Every alert so far: a deactivation, a lost capture, a gate's go-around, wind shear.
  const std::vector<Alert>& alerts() const { return alerts_; }
  /// Whether the localizer capture path is being flown (LOCALIZER armed, turning onto the course).
  bool loc_capturing() const { return capture_.active(); }
  /// The filtered wind-shear F-factor (+ performance-decreasing).
  double shear_f_factor() const { return shear_.f_factor(); }
  /// What engages FLARE from glide-slope track (scenario autopilot.flare.trigger; default from YAML).
  void SetFlareTrigger(FlareTrigger f) { flare_trigger_ = f; }
  FlareTrigger flare_trigger() const { return flare_trigger_; }

  /// Advances the mode logic and control laws by dt; returns the servo commands.
  ServoCommands Update(const Sensors& s, double dt);

  bool pitch_engaged() const { return pitch_on_; }
  bool roll_engaged() const { return roll_on_; }
  bool yaw_engaged() const { return yaw_on_; }
  const Selection& selection() const { return sel_; }
  RollMode roll_mode() const { return roll_mode_; }
  PitchMode pitch_mode() const { return pitch_mode_; }
  double bank_limit_deg() const;
  double theta_cmd_deg() const { return theta_cmd_; }
  double phi_cmd_deg() const { return phi_cmd_; }
  const FlareLaw& flare_law() const { return flare_; }
  /// The flare's runway align (align.yaml, an addition beyond the report) engaged.
  bool align_engaged() const { return align_.on(); }
  const std::vector<ModeEvent>& events() const { return events_; }
  /// Time a mode first engaged (glide-slope track, flare, localizer track), or -1.
  double gs_engaged_t() const { return t_gs_; }
  double flare_engaged_t() const { return t_flare_first_; }
  double loc_engaged_t() const { return t_loc_; }
  double go_around_t() const { return t_ga_; }

 private:
  void Log(double t, std::string what);
  static std::string Deg(double v);
  void EnterFailsafeHeading(const Sensors& s);
  void UpdateModes(const Sensors& s);
  void EnterPitch(PitchMode m, const Sensors& s);
  // The approach's guards (approach_gates.cc): alerts, the localizer's loss and re-arm, the gates.
  void RaiseAlert(double t, const std::string& what, const std::string& why);
  void LocalizerLost(const Sensors& s);
  void CheckGates(const Sensors& s);
  void RequestGoAround(const Sensors& s, const std::string& reason, bool escape);
  double GoAroundCommand(const Sensors& s, double dt);
  void UpdateAlign(const Sensors& s);

  bool pitch_on_ = false, roll_on_ = false, yaw_on_ = false;
  Selection sel_;
  RollMode roll_mode_ = RollMode::kAttitude;
  PitchMode pitch_mode_ = PitchMode::kAttitude;
  int pitch_switch_ = 0, roll_switch_ = 0;
  double pitch_wheel_ = 0.0;
  /// Heading hold entered because the localizer was lost (or a go-around): kept until the pilot
  /// selects a lateral mode, so the roll channel never holds a stale bank command.
  bool failsafe_heading_ = false;
  double theta_ref_ = 0.0, phi_ref_ = 0.0, psi_ref_ = 0.0, h_ref_ = 0.0, theta_base_ = 0.0;
  double theta_cmd_ = 0.0, phi_cmd_ = 0.0;
  double alt_integrator_deg_ = 0.0, heading_integrator_deg_ = 0.0, loc_integrator_deg_ = 0.0, roll_integrator_deg_ = 0.0,
         ga_integrator_deg_ = 0.0;
  double q_lowpass_ = 0.0, r_lowpass_ = 0.0;
  double aileron_cmd_deg_ = 0.0;  ///< the last aileron servo command (its rate limit)
  double last_gs_error_ = 0.0;
  bool have_last_gs_ = false;
  bool bank_limit_reduced_ = false;
  double flare_psi_deg_ = 0.0;
  FlareTrigger flare_trigger_ = DefaultFlareTrigger();
  FlareLaw flare_;
  PitchProtection protection_;
  ThrustPitchCompensation thrust_pitch_;  ///< the retard's moment fed to the elevator in FLARE (thrust_pitch.h)
  bool ceiling_held_ = false;  ///< the protection's ceiling held the last pitch command (anti-windup)
  double h_radio_ft_ = 0.0;  ///< the last sensed main-gear height (the flare's bank limit)
  double lateral_ft_ = 0.0;  ///< this step's offset from the beam (LocalizerCapture::LateralFt), worked out once in Update
  double above_glidepath_ft_ = 0.0;  ///< this step's height above the glide path (ils::AboveGlidepathFt), once in Update
  double t_gs_ = -1.0, t_flare_ = -1.0, t_flare_first_ = -1.0, t_loc_ = -1.0, t_ga_ = -1.0;
  RunwayAlign align_;
  std::vector<ModeEvent> events_;
  std::vector<Alert> alerts_;
  LocalizerCapture capture_;
  GlideslopeLimiter gs_limiter_;
  GlideslopeDamper gs_damper_;
  LocalizerBlend loc_blend_;  ///< the localizer's complementary path (localizer_blend.h)
  ShearMonitor shear_;
  LandingMonitor landing_monitor_;  ///< below the gates to the commit height (landing_monitor.h)
  std::string ga_reason_, ga_request_;
  bool escape_ = false, escape_request_ = false, ga_guarded_ = false, shear_alerted_ = false;
};

}  // namespace b720::autopilot
