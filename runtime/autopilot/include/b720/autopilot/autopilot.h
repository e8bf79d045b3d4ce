// SPDX-License-Identifier: MIT
#pragma once

// Three-axis autopilot (report AUTOMATIC FLIGHT CONTROL SYSTEM, AUTOPILOT OPERATION,
// Figures 65-67): control laws of the roll, pitch and yaw channels, evaluated once per
// integration step (the servos hold their command through the step). Gains and limits
// in tables/autopilot/autopilot.yaml.

#include <string>
#include <vector>

#include "b720/autopilot/align.h"
#include "b720/autopilot/mode_logic.h"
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
  double flare_h_cmd_ft() const { return flare_h_cmd_; }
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
  double flare_h0_ = 0.0, flare_h_cmd_ = 0.0, flare_psi_deg_ = 0.0;
  double h_radio_ft_ = 0.0;  ///< the last sensed main-gear height (the flare's bank limit)
  double t_gs_ = -1.0, t_flare_ = -1.0, t_flare_first_ = -1.0, t_loc_ = -1.0, t_ga_ = -1.0;
  RunwayAlign align_;
  std::vector<ModeEvent> events_;
};

}  // namespace b720::autopilot
