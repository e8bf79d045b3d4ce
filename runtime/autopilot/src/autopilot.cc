// SPDX-License-Identifier: MIT
// Sign conventions: + elevator servo pitches nose down, + aileron servo rolls right,
// + rudder servo yaws nose left (report derivative signs, docs/equations.md).

#include "b720/autopilot/autopilot.h"

#include <cmath>
#include <cstdio>

#include "b720/autopilot/symmetric_clamp.h"
#include "b720/core/wrap_deg.h"
#include "b720/tables/autopilot/approach_guard_constants.h"
#include "b720/tables/autopilot/align_constants.h"
#include "b720/tables/autopilot/autopilot.h"
#include "b720/tables/autopilot/flare_constants.h"
#include "b720/tables/autopilot/ils_constants.h"

namespace b720::autopilot {
namespace {
namespace t = b720::tables::autopilot;
}  // namespace

void Autopilot::Log(double time, std::string what) { events_.push_back(ModeEvent{time, std::move(what)}); }

std::string Autopilot::Deg(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.1f deg", v);
  return b;
}

void Autopilot::EnterFailsafeHeading(const Sensors& s) {
  failsafe_heading_ = true;
  roll_mode_ = RollMode::kHeading;
  psi_ref_ = s.psi_deg;
  heading_integrator_deg_ = 0.0;
  roll_switch_ = 0;
}

std::string Autopilot::GoAround(const Sensors& s) {
  if (!pitch_on_ || !roll_on_) {
    std::string why = "go-around refused: the pitch and roll channels must be engaged";
    if (!ga_request_.empty()) RaiseAlert(s.t_s, "go-around refused", ga_request_ + "; " + why);
    ga_request_.clear();  // asked once: a refused guard does not ask every step
    escape_request_ = false;
    Log(s.t_s, why);
    return why;
  }
  if (pitch_mode_ == PitchMode::kGoAround) return "";
  // A guard's request (approach_gates.cc) gives its reason and whether it is the shear escape.
  ga_reason_ = ga_request_.empty() ? "commanded" : ga_request_;
  ga_guarded_ = !ga_request_.empty();
  escape_ = escape_request_;
  ga_request_.clear();
  escape_request_ = false;
  capture_.Stop();
  gs_limiter_.Release();
  // Every approach selector off, nothing may capture a beam during the climb; MANUAL on, the
  // report's heading hold (and the row that lets the pilot add ALT HOLD to level off).
  sel_ = Selection{};
  sel_.manual = true;
  pitch_switch_ = 0;
  pitch_wheel_ = 0.0;
  EnterFailsafeHeading(s);
  EnterPitch(PitchMode::kGoAround, s);
  Log(s.t_s, "go-around (" + ga_reason_ + "): pitch to " + Deg(escape_ ? t::kShearEscapePitchDeg : t::kGoAroundPitchDeg) +
                   ", wings level, heading hold " + Deg(s.psi_deg) + "; approach selectors off, MANUAL on");
  return "";
}

double Autopilot::bank_limit_deg() const {
  if (roll_mode_ == RollMode::kLocalizer) {
    // align.yaml: the flare's limit closing to the align's at the contact, held on the achieved
    // bank too (the envelope below), so the path can still be held in a float.
    if (align_.on()) return std::fmax(t::kAlignBankLimitDeg, t::kBankLimitFlareDeg * std::fmin(1.0, h_radio_ft_ / t::kFlareBankFadeHeightFt));
    if (pitch_mode_ == PitchMode::kFlare) {
      // Near the runway the limit closes in with the main-gear height: wings level at the contact.
      const double fade = std::fmin(1.0, std::fmax(t::kFlareBankFloorDeg / t::kBankLimitFlareDeg, h_radio_ft_ / t::kFlareBankFadeHeightFt));
      return t::kBankLimitFlareDeg * fade;
    }
    return bank_limit_reduced_ ? t::kBankLimitGlideslopeDeg : t::kBankLimitLocalizerDeg;
  }
  return t::kBankLimitAttitudeDeg;
}

void Autopilot::Engage(bool pitch, bool roll, bool yaw, const Sensors& s) {
  if (pitch && !pitch_on_) {
    theta_ref_ = s.theta_deg;
    q_lowpass_ = s.q_degps;
    alt_integrator_deg_ = 0.0;
    thrust_pitch_ = {};  // its reference and fade are stale after the channel was off (no ramp in)
    EnterPitch(sel_.alt_hold ? PitchMode::kAltitudeHold : (sel_.gs_man ? PitchMode::kGlideslope : PitchMode::kAttitude), s);
    if (sel_.gs_man) gs_limiter_.Engage(s.theta_deg);  // GS MAN's capture is limited (approach_guard.h)
  }
  if (roll && !roll_on_) {
    phi_ref_ = s.phi_deg;
    psi_ref_ = s.psi_deg;
    heading_integrator_deg_ = loc_integrator_deg_ = roll_integrator_deg_ = 0.0;
    loc_blend_.Reset();  // its estimate is stale after the channel was off
    aileron_cmd_deg_ = 0.0;  // the crew centres the servo command while the channel is off
  }
  if (yaw && !yaw_on_) r_lowpass_ = s.r_degps;
  if (pitch != pitch_on_) Log(s.t_s, std::string("pitch channel ") + (pitch ? "engaged" : "disengaged"));
  if (roll != roll_on_) Log(s.t_s, std::string("roll channel ") + (roll ? "engaged" : "disengaged"));
  if (yaw != yaw_on_) Log(s.t_s, std::string("yaw channel ") + (yaw ? "engaged" : "disengaged"));
  pitch_on_ = pitch;
  roll_on_ = roll;
  yaw_on_ = yaw;
}

void Autopilot::EnterPitch(PitchMode m, const Sensors& s) {
  if (m == pitch_mode_ && !(m == PitchMode::kAttitude)) return;
  switch (m) {
    case PitchMode::kAttitude:
      theta_ref_ = s.theta_deg;
      break;
    case PitchMode::kAltitudeHold:
      h_ref_ = s.h_ft;
      theta_base_ = s.theta_deg;
      alt_integrator_deg_ = 0.0;
      break;
    case PitchMode::kGlideslope:
      // The integrator carries over from ALT HOLD (report: the same integrator serves both).
      theta_base_ = s.theta_deg + t::kGlideslopeCapturePitchStepDeg;
      gs_damper_.Reset();
      if (t_gs_ < 0.0) t_gs_ = s.t_s;
      break;
    case PitchMode::kFlare:
      flare_psi_deg_ = s.psi_deg;
      loc_blend_.StartFlare();
      flare_.Engage(s.t_s, s.h_radio_ft, -s.h_dot_fps);
      t_flare_ = s.t_s;
      if (t_flare_first_ < 0.0) t_flare_first_ = s.t_s;
      break;
    case PitchMode::kGoAround:
      // Rotates from here to the go-around attitude at its rate. From the flare, from its command
      // when that is above the attitude: the flare's nose-up elevator is kept, not released to the
      // attitude the ground effect left (go_around_30ft: command 4.7 deg, attitude 0.5 deg).
      theta_ref_ = pitch_mode_ == PitchMode::kFlare ? std::fmax(s.theta_deg, theta_cmd_) : s.theta_deg;
      ga_integrator_deg_ = 0.0;
      t_ga_ = s.t_s;
      break;
  }
  if (m != pitch_mode_) Log(s.t_s, std::string(PitchModeName(m)) + " engaged");
  pitch_mode_ = m;
}

std::string Autopilot::Select(Selector which, bool on, const Sensors& s) {
  const bool gs_track = pitch_mode_ == PitchMode::kGlideslope || pitch_mode_ == PitchMode::kFlare;
  std::string why = Request(&sel_, which, on, gs_track);
  if (!why.empty()) {
    Log(s.t_s, why);
    return why;
  }
  Log(s.t_s, std::string(SelectorName(which)) + (on ? " selected" : " deselected"));
  // Immediate consequences in the pitch channel.
  if (on && which == Selector::kGsMan) {
    EnterPitch(PitchMode::kGlideslope, s);
    gs_limiter_.Engage(s.theta_deg);  // GS MAN captures from wherever it is: limited (approach_guard.h)
  }
  if (on && which == Selector::kAltHold) EnterPitch(PitchMode::kAltitudeHold, s);
  if (!on && which == Selector::kAltHold && pitch_mode_ == PitchMode::kAltitudeHold) EnterPitch(PitchMode::kAttitude, s);
  // Deselecting the selector that holds glide-slope track (or the flare) leaves it for pitch
  // attitude hold at the present attitude: nothing tracks a beam the pilot has turned off.
  if (!on && (which == Selector::kGsMan || which == Selector::kGsAuto) && gs_track) {
    EnterPitch(PitchMode::kAttitude, s);
    Log(s.t_s, "glide-slope track left: pitch attitude hold");
  }
  if (on && which == Selector::kManual) {
    psi_ref_ = s.psi_deg;  // heading hold at the engagement value
    failsafe_heading_ = false;
  }
  // LOCALIZER selected again after the fail-safe arms under the heading hold; the hold ends at
  // the capture, so an armed roll channel never flies a bank left over from before.
  // Leaving go-around: ALT HOLD (above) or GS MAN take over; LOCALIZER re-arms the roll channel.
  return "";
}

void Autopilot::UpdateModes(const Sensors& s) {
  // Roll channel.
  if (sel_.manual) {
    roll_mode_ = RollMode::kHeading;
  } else if (sel_.localizer) {
    const bool within = std::fabs(s.ils.loc_error_deg) < t::kLocCaptureThresholdDeg;
    const double y_ft = lateral_ft_;
    // Inside the threshold the track law takes over once the track is near the course; farther
    // out, or steeper, the capture path turns onto it first (approach_guard.h).
    const bool handover = within && std::fabs(s.track_error_deg) <= t::kLocCaptureHandoverTrackDeg;
    if (roll_mode_ != RollMode::kLocalizer && handover) {
      roll_mode_ = RollMode::kLocalizer;
      failsafe_heading_ = false;
      capture_.Stop();
      loc_integrator_deg_ = 0.0;
      if (t_loc_ < 0.0) t_loc_ = s.t_s;
      Log(s.t_s, "localizer track engaged");
    } else if (roll_mode_ == RollMode::kLocalizer && !within) {
      // Beyond the capture threshold the LOCALIZER mode deactivates itself: it alerts and arms
      // again (approach_gates.cc).
      LocalizerLost(s);
    } else if (roll_mode_ != RollMode::kLocalizer) {
      roll_mode_ = RollMode::kLocalizerArmed;
      // Not in the landing (below the gates' floor): the fail-safe's heading hold stays until the capture.
      if (!capture_.active() && !(failsafe_heading_ && s.h_radio_ft <= t::kApproachGateFloorHeightFt) &&
          (within || LocalizerCapture::ShouldStart(y_ft, s.track_error_deg, s.ground_speed_fps))) {
        capture_.Start(std::fmax(std::fabs(s.track_error_deg), t::kLocReinterceptAngleDeg));
        failsafe_heading_ = false;
        Log(s.t_s, "localizer capture: turn onto the course from " + Deg(s.track_error_deg) + " of track, " +
                       std::to_string(static_cast<long>(std::lround(y_ft))) + " ft off it");
      }
    }
  } else if (failsafe_heading_) {
    roll_mode_ = RollMode::kHeading;
  } else if (roll_mode_ != RollMode::kAttitude) {
    roll_mode_ = RollMode::kAttitude;
    phi_ref_ = s.phi_deg;
  }
  if (roll_mode_ == RollMode::kLocalizerArmed && !sel_.localizer) roll_mode_ = RollMode::kAttitude;
  if (roll_mode_ != RollMode::kLocalizerArmed) capture_.Stop();

  // Pitch channel: GS AUTO switches from ALT HOLD at the glide-slope centreline crossing.
  const double e = s.ils.gs_error_deg;
  if (sel_.gs_auto && sel_.localizer && roll_mode_ == RollMode::kLocalizer &&
      (pitch_mode_ == PitchMode::kAltitudeHold || pitch_mode_ == PitchMode::kAttitude) && have_last_gs_ &&
      ((last_gs_error_ < -t::kGlideslopeCaptureHysteresisDeg && e >= 0.0) || (last_gs_error_ > t::kGlideslopeCaptureHysteresisDeg && e <= 0.0) ||
       std::fabs(e) <= t::kGlideslopeCaptureHysteresisDeg)) {
    sel_.alt_hold = false;
    EnterPitch(PitchMode::kGlideslope, s);
  } else if (sel_.gs_auto && sel_.localizer && roll_mode_ == RollMode::kLocalizer &&
             (pitch_mode_ == PitchMode::kAltitudeHold || pitch_mode_ == PitchMode::kAttitude) && e > t::kGlideslopeCaptureHysteresisDeg &&
             e < t::kGsAboveCaptureMaxDeg) {
    // Above the beam, level flight only moves away from it (the beam descends toward the
    // runway): GS AUTO captures from above at once, the limiter holding the push-over to about
    // 0.1 g and a few degrees (addition beyond the report, approach_guard.yaml).
    sel_.alt_hold = false;
    Log(s.t_s, "glide slope captured from above (" + Deg(e) + " above the path)");
    EnterPitch(PitchMode::kGlideslope, s);
    gs_limiter_.Engage(s.theta_deg);
  }
  last_gs_error_ = e;
  have_last_gs_ = true;
  // Flare at the inner marker (the report) or at the radio height (issue 24, flare.yaml): only
  // from glide-slope track with the pitch channel engaged.
  const bool flare_now = flare_trigger_ == FlareTrigger::kInnerMarker ? s.ils.last_marker_passed == ils::Marker::kInner
                                                                      : s.h_radio_ft <= tables::autopilot::kFlareEngageHeightFt;
  if (pitch_on_ && pitch_mode_ == PitchMode::kGlideslope && flare_now) EnterPitch(PitchMode::kFlare, s);
  if (t_gs_ >= 0.0 && !bank_limit_reduced_ && s.t_s - t_gs_ >= t::kBankLimitReductionDelayS) {
    bank_limit_reduced_ = true;
    Log(s.t_s, "localizer bank limit reduced to 17 deg (60 s after GS track)");
  }
  CheckGates(s);
}

void Autopilot::UpdateAlign(const Sensors& s) {
  // The runway align (align.yaml, an addition beyond the report): in the flare under LOCALIZER
  // track with the roll and yaw channels engaged, from its height to the contact.
  const bool may = roll_on_ && yaw_on_ && roll_mode_ == RollMode::kLocalizer && pitch_mode_ == PitchMode::kFlare;
  if (align_.on() && !may) {
    align_.Disengage();
    Log(s.t_s, "runway align off");
  } else if (!align_.on() && may && s.h_radio_ft <= t::kAlignHeightFt &&
             s.h_radio_ft <= t::kAlignTimeToContactS * std::fmax(-s.h_dot_fps, t::kAlignSinkFloorFps)) {
    align_.Engage(s.ils.course_error_deg);
    Log(s.t_s, "runway align engaged: crab " + Deg(s.ils.course_error_deg) + " to the runway heading");
  }
}

ServoCommands Autopilot::Update(const Sensors& s, double dt) {
  h_radio_ft_ = s.h_radio_ft;
  // The step's offsets from the beams in feet, once: the modes, the laws and the gates read them.
  lateral_ft_ = LocalizerCapture::LateralFt(s.ils.loc_error_deg, s.loc_range_ft);
  above_glidepath_ft_ = ils::AboveGlidepathFt(s.ils);
  shear_.Update(ShearMonitor::Sample{s.vn_fps, s.ve_fps, s.tas_fps, s.h_dot_fps, s.theta_deg, s.alpha_deg, s.phi_deg, s.psi_deg + s.beta_deg}, dt);
  UpdateModes(s);
  UpdateAlign(s);
  ServoCommands c;
  // Pitch channel (Figure 66).
  if (pitch_on_) {
    if (pitch_mode_ != PitchMode::kFlare) flare_.Observe(s.theta_deg, s.h_dot_fps, dt);
    switch (pitch_mode_) {
      case PitchMode::kAttitude: {
        const double rate = pitch_switch_ != 0 ? pitch_switch_ : pitch_wheel_;
        theta_ref_ = Clamp(theta_ref_ + rate * t::kPitchCommandRateDegps * dt, t::kPitchLimitDeg);
        theta_cmd_ = theta_ref_;
        break;
      }
      case PitchMode::kGoAround:
        theta_cmd_ = GoAroundCommand(s, dt);  // approach_gates.cc (with the shear escape's)
        break;
      case PitchMode::kAltitudeHold: {
        const double err_ft = h_ref_ - s.h_ft;
        // Anti-windup: no climb integral while the alpha/speed ceiling holds the command.
        if (!(ceiling_held_ && err_ft > 0.0)) alt_integrator_deg_ += t::kAltitudeIntegratorGainDegPerFtS * err_ft * dt;
        theta_cmd_ = theta_base_ + t::kAltitudeGainDegPerFt * err_ft + alt_integrator_deg_;
        break;
      }
      case PitchMode::kGlideslope: {
        // Angular error times range: feet below (+) the path; desensitizes as the beam narrows.
        const double below_ft = -above_glidepath_ft_;
        if (!(ceiling_held_ && below_ft > 0.0)) alt_integrator_deg_ += t::kAltitudeIntegratorGainDegPerFtS * below_ft * dt;
        theta_cmd_ = theta_base_ + t::kGlideslopeGainDegPerFt * below_ft + alt_integrator_deg_;
        // The vertical-speed path (glideslope_damper.h, issue 24): damps, and meets a gust at once.
        theta_cmd_ += gs_damper_.CommandDeg(s.h_dot_fps, s.ground_speed_fps, dt);
        // The capture limiter (GS MAN, GS AUTO from above): rate and bounds; the integrator holds
        // while it limits (anti-windup).
        bool limited = false;
        theta_cmd_ = gs_limiter_.Apply(theta_cmd_, s.ils.gs_dots, s.theta_deg, s.h_dot_fps, s.ground_speed_fps, dt, &limited);
        if (limited) alt_integrator_deg_ -= t::kAltitudeIntegratorGainDegPerFtS * below_ft * dt;
        break;
      }
      case PitchMode::kFlare:
        // Report FLARE MODE on the main-gear height, with issue 24's additions (flare_law.h).
        theta_cmd_ = flare_.Command(s.t_s, s.h_radio_ft, s.h_dot_fps, s.theta_deg, dt);
        break;
    }
    // Alpha and speed protection in every pitch mode (issue 24, flare.yaml).
    const double ceiling_deg = protection_.CeilingDeg(s.theta_deg, s.alpha_deg, s.alpha_warning_deg, s.ve_kt, dt);
    ceiling_held_ = theta_cmd_ > ceiling_deg;
    theta_cmd_ = std::fmin(theta_cmd_, ceiling_deg);
    // Attitude hold's reference stops at the ceiling too, so a pilot's command does not wind up past it.
    if (pitch_mode_ == PitchMode::kAttitude) theta_ref_ = std::fmin(theta_ref_, ceiling_deg);
    theta_cmd_ = Clamp(theta_cmd_, t::kPitchLimitDeg);
    q_lowpass_ += (s.q_degps - q_lowpass_) * dt / t::kPitchRateWashoutS;
    const double q_wo = s.q_degps - q_lowpass_;
    c.elevator_deg = t::kPitchAttitudeGainDegPerDeg * (s.theta_deg - theta_cmd_) + t::kPitchRateGainDegPerDegps * q_wo;
    // The flare's feed-forward of the ground effect's nose-down moment (autopilot.yaml), scaled
    // by flare.yaml (0 since issue 24: the flare's attitude integral holds the attitude instead).
    if (pitch_mode_ == PitchMode::kFlare) {
      c.elevator_deg += t::kFlareGroundEffectFeedforwardScale * tables::autopilot::FlareGroundEffectElevator(s.h_radio_ft);
    }
    c.elevator_deg += thrust_pitch_.ServoDeg(pitch_mode_ == PitchMode::kFlare, s.thrust_lbf, s.ve_kt, dt);
    // Automatic trim: a steady servo offset moves the stabilizer the way that unloads it
    // (+ servo, trailing edge down, is relieved by a nose-down, more positive stabilizer).
    if (std::fabs(s.servo_elevator_deg) > t::kAutotrimBandDeg) c.stabilizer_trim_degps = s.servo_elevator_deg > 0 ? t::kAutotrimRateDegps : -t::kAutotrimRateDegps;
  }
  // Roll channel (Figure 65). Its demand before the servo's clamp also tells the align how much
  // aileron travel is left (align.h AileronExcessBankDeg).
  double aileron_demand_deg = 0.0;
  if (roll_on_) {
    double phi_cmd = 0.0;
    switch (roll_mode_) {
      case RollMode::kAttitude:
      case RollMode::kLocalizerArmed:
        loc_blend_.Reset();
        if (capture_.active()) {  // the localizer capture path (approach_guard.h)
          phi_cmd = capture_.BankDeg(lateral_ft_, s.track_error_deg, s.ground_speed_fps);
          break;
        }
        if (!failsafe_heading_) {
          phi_ref_ = Clamp(phi_ref_ + roll_switch_ * t::kRollCommandRateDegps * dt, t::kBankLimitAttitudeDeg);
          phi_cmd = phi_ref_;
          break;
        }
        [[fallthrough]];  // armed after the fail-safe: the heading hold goes on until the capture
      case RollMode::kHeading: {
        loc_blend_.Reset();
        const double err = core::WrapDeg180(psi_ref_ - s.psi_deg);
        // Only near the heading (anti-windup): a turn's error is the proportional term's.
        if (std::fabs(err) < t::kHeadingIntegratorBandDeg) heading_integrator_deg_ += t::kHeadingIntegratorGainDegPerDegS * err * dt;
        phi_cmd = t::kHeadingGainDegPerDeg * err + heading_integrator_deg_;
        break;
      }
      case RollMode::kLocalizer: {
        // Near the runway the beam's error blended with the inertial cross-track speed (localizer_blend.h).
        loc_blend_.Update(lateral_ft_, s.track_error_deg, s.ground_speed_fps, dt);
        const double e = loc_blend_.LawErrorDeg(s.ils.loc_error_deg, s.loc_range_ft, s.h_radio_ft) * tables::autopilot::LocDesensitization(s.h_radio_ft);
        // The integrator runs only while |error| < Gamma_R (report LOCALIZER).
        if (std::fabs(s.ils.loc_error_deg) < t::kLocIntegratorWindowDeg) loc_integrator_deg_ += t::kLocIntegratorGainDegPerDegS * e * dt;
        // Path damping from the ground track's error to the runway course. The report assumes
        // heading error; in a crosswind the heading differs from the track by the crab, and a
        // heading term then balances a standing beam error (0.8 dot at 15 kt). On the track the
        // balance is at the centreline whatever the wind (tables/autopilot/autopilot.yaml).
        phi_cmd = -t::kLocGainDegPerDeg * e - loc_integrator_deg_ - t::kLocPathDampingGainDegPerDeg * s.track_error_deg;
        break;
      }
    }
    // In the align the upwind wing goes down with the crab left: the tyres' side force at the
    // contact rolls the aircraft downwind (align.yaml align_upwind_bank_per_crab).
    if (align_.on() && roll_mode_ == RollMode::kLocalizer) phi_cmd += UpwindBankDeg(s.ils.course_error_deg);
    phi_cmd_ = Clamp(phi_cmd, bank_limit_deg());
    // A low-gain integral of the bank error carries a steady rolling moment (an engine out, a
    // rudder held against it) so the bank follows its command; held to a share of the servo.
    const double bank_error_deg = phi_cmd_ - s.phi_deg;
    // It integrates only near the command (anti-windup: a turn's large error is the proportional
    // term's). It is not reset at a mode change: it holds a steady moment, which does not change.
    if (std::fabs(bank_error_deg) < t::kRollIntegratorBandDeg) {
      roll_integrator_deg_ = Clamp(roll_integrator_deg_ + t::kRollIntegratorGainDegPerDegS * bank_error_deg * dt, t::kRollIntegratorLimitDeg);
    }
    // The align's roll loop is as stiff as a pilot's wheel on the slip's rolling moment (align.yaml).
    // So is the flare's under LOCALIZER (align.yaml): near the runway the bank, held within a few
    // degrees, is what steers the path, and the default loop let gusts roll the aircraft past it.
    const bool stiff = align_.on() || (pitch_mode_ == PitchMode::kFlare && roll_mode_ == RollMode::kLocalizer);
    // Under LOCALIZER track the roll loop is faster than the track loop around it (autopilot.yaml
    // roll_attitude_gain_localizer: the track loop's phase margin).
    const bool loc = roll_mode_ == RollMode::kLocalizer;
    const double k_phi = stiff ? t::kAlignRollGainDegPerDeg : loc ? t::kRollAttitudeGainLocalizerDegPerDeg : t::kRollAttitudeGainDegPerDeg;
    const double k_p = stiff ? t::kAlignRollRateGainDegPerDegps : loc ? t::kRollRateGainLocalizerDegPerDegps : t::kRollRateGainDegPerDegps;
    c.aileron_deg = k_phi * bank_error_deg - k_p * s.p_degps + roll_integrator_deg_;
    // Under LOCALIZER the limit holds on the aircraft's bank as well as on the command (align.yaml).
    if (roll_mode_ == RollMode::kLocalizer) c.aileron_deg += BankEnvelopeAileronDeg(s.phi_deg, s.p_degps, bank_limit_deg());
    // In the align the slip's rolling moment (dihedral effect) and the decrab's roll due to yaw
    // rate are met as they build, and the whole wheel's roll control may be used; the other modes
    // keep the servo's travel.
    if (align_.on()) c.aileron_deg += t::kAlignSideslipAileronGainDegPerDeg * s.beta_deg - t::kAlignYawRateAileronGainDegPerDegps * s.r_degps;
    aileron_demand_deg = c.aileron_deg;
    c.aileron_deg = Clamp(c.aileron_deg, stiff ? t::kAlignAileronServoLimitDeg : t::kAileronServoLimitDeg);
    // The servo's rate is the align's; the other modes move the command no faster than
    // aileron_servo_rate_limit (the servo then follows it as it did at that limit).
    const double step_deg = (stiff ? t::kAlignAileronServoRateLimitDegps : t::kAileronServoRateLimitDegps) * dt;
    c.aileron_deg = aileron_cmd_deg_ + Clamp(c.aileron_deg - aileron_cmd_deg_, step_deg);
    aileron_cmd_deg_ = c.aileron_deg;
  }
  // Yaw channel (Figure 67): washed-out yaw rate; roll command fed across during GS track.
  if (yaw_on_) {
    r_lowpass_ += (s.r_degps - r_lowpass_) * dt / t::kYawRateWashoutS;
    c.rudder_deg = t::kYawDamperGainDegPerDegps * (s.r_degps - r_lowpass_);
    if (pitch_mode_ == PitchMode::kGlideslope || pitch_mode_ == PitchMode::kFlare) c.rudder_deg -= t::kRollToYawCrossfeedDegPerDeg * phi_cmd_;
    // In the flare the yaw channel also holds the heading it had at the flare's start (the crab):
    // gusts then yaw the aircraft less, and its track wanders less in the last seconds.
    // Under LOCALIZER that heading moves to steer the track onto the centreline (localizer_blend.h).
    double steer_deg = 0.0;
    if (pitch_mode_ == PitchMode::kFlare) {
      // Only while the roll channel flies LOCALIZER: the blend is updated there, and a roll
      // channel switched off would leave the rudder steering on a frozen estimate.
      if (roll_on_ && roll_mode_ == RollMode::kLocalizer) steer_deg = loc_blend_.FlareHeadingOffsetDeg(s.ground_speed_fps, dt);
      c.rudder_deg += t::kFlareHeadingGainDegPerDeg * core::WrapDeg180(s.psi_deg - flare_psi_deg_ - steer_deg);
    }
    // On the glide slope and in the flare the yaw channel also works the sideslip off: + sideslip
    // (nose left of the air path) asks for nose-right rudder.
    if (pitch_mode_ == PitchMode::kGlideslope || pitch_mode_ == PitchMode::kFlare) c.rudder_deg -= t::kSideslipGainDegPerDeg * s.beta_deg;
    // The runway align yaws the nose to the runway heading with its own servo travel; the other
    // modes keep the servo's (the actuator allows the align's, align.yaml).
    c.rudder_deg = align_.on() ? align_.RudderServoDeg(s.ils.course_error_deg - steer_deg, s.r_degps, BankExcessDeg(s.phi_deg, s.p_degps, t::kAlignRudderBankLimitDeg) + align_.GivingBackExcessDeg(aileron_demand_deg), dt) : Clamp(c.rudder_deg, t::kServoLimitDeg);
  }
  return c;
}

}  // namespace b720::autopilot
