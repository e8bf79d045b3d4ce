// SPDX-License-Identifier: MIT
#include "b720/run/runner.h"

#include <algorithm>
#include <csignal>
#include <cerrno>
#include <cstring>
#include <unistd.h>
#include <charconv>
#include <queue>
#include <cmath>
#include <cstdio>

#include "b720/environment/gust.h"
#include "b720/ground/airframe.h"
#include "b720/ground/gear.h"
#include "b720/tables/ground/gear_constants.h"
#include "b720/environment/turbulence.h"
#include "b720/tables/aircraft/aircraft_constants.h"
#include "b720/tables/aircraft/domain_constants.h"
#include "b720/tables/autopilot/pilot_aid_constants.h"
#include "b720/tables/common/run_limits_constants.h"
#include "b720/model/aircraft_model.h"
#include "b720/core/rigid_body.h"
#include "b720/core/float_mode.h"
#include "b720/model/integrator.h"
#include "b720/core/format.h"
#include "b720/aircraft/model_domain.h"
#include "b720/run/pilot_aid.h"
#include "b720/tables/controls/elevator_constants.h"
#include "b720/tables/controls/rudder_constants.h"
#include "b720/tables/ground/rollout_constants.h"
#include "b720/tables/support.h"
#include "b720/core/units.h"

namespace b720::sim {
namespace {

using namespace b720::eom;
using units::RadToDeg;

const char* const kStateNames[kStateCount] = {"V", "alpha", "beta", "p", "q", "r", "phi", "theta", "psi", "north", "east", "h",
                                              "thrust1", "thrust2", "thrust3", "thrust4", "flap", "gear", "airbrake", "le_flap", "stabilizer",
                                              "elevator", "elevator_rate", "aileron", "aileron_rate", "rudder", "servo_elevator",
                                              "servo_aileron", "servo_rudder"};

Touchdown MakeTouchdown(const Scenario& sc, double t, const StateVector& x, const Outputs& y) {
  const double hdg = units::DegToRad(sc.runway.heading_deg);
  const double dn = x[kNorthFt] - sc.runway.threshold_north_ft, de = x[kEastFt] - sc.runway.threshold_east_ft;
  Touchdown td{};
  td.t_s = t;
  td.distance_past_threshold_ft = dn * std::cos(hdg) + de * std::sin(hdg);
  td.lateral_offset_ft = -dn * std::sin(hdg) + de * std::cos(hdg);
  td.sink_rate_fps = -y.h_dot_gear_fps;
  td.pitch_deg = RadToDeg(x[kThetaRad]);
  td.bank_deg = RadToDeg(x[kPhiRad]);
  td.airspeed_kt = units::FpsToKt(x[kTrueAirspeedFps]);
  td.ve_kt = y.ve_kt;
  td.north_ft = x[kNorthFt];
  td.east_ft = x[kEastFt];
  td.heading_deg = RadToDeg(x[kPsiRad]);
  td.crab_deg = std::remainder(RadToDeg(x[kPsiRad] - y.track_rad), 360.0);
  td.ground_speed_kt = units::FpsToKt(y.ground_speed_fps);
  td.vertical_load_factor = y.n_z;
  return td;
}

}  // namespace

namespace {

/// The world around the model during a run: base controls as events change them, the
/// autopilot, the scenario pilot, and the one-shot events.
class Crew {
 public:
  explicit Crew(const Scenario& sc)
      : sc_(sc), base_(sc.u0), fired_(sc.events.size(), false), was_(sc.events.size(), -1), followers_(sc.events.size()) {
    if (sc.speed_hold_keas) pilot_.Engage(SpeedFor(*sc.speed_hold_keas), sc.u0.throttle[0]);
    for (std::size_t i = 0; i < sc.events.size(); ++i) {
      const bool armed = sc.events[i].after < 0;
      // No mode is engaged before the run starts: one that engages at t = 0 has crossed.
      if (armed && sc.events[i].has_when && sc.events[i].when.kind == EventCondition::kModeEngaged) was_[i] = 0;
      if (armed) Arm(static_cast<int>(i), 0.0, -1.0);
      else followers_[sc.events[i].after].push_back(static_cast<int>(i));
    }
  }
  const Controls& base() const { return base_; }

  /// Main-gear touchdown on a run that rolls out: autopilot off (servos centred), throttles
  /// idle, speed brakes up (tables/ground/rollout.yaml).
  void BeginRollout(double t, const autopilot::Sensors& s) {
    namespace tg = b720::tables::ground;
    rollout_ = true;
    descent_.Stop();
    throttle_target_ = -1.0;  // a late go-around's throttle ramp ends with the landing
    engine_out_.Stop();  // the rollout crew steers with the pedals
    if (decrabbing_) base_.wheel_deg = 0.0;
    decrabbing_ = false;
    if (ap_.pitch_engaged() || ap_.roll_engaged() || ap_.yaw_engaged()) ap_.Engage(false, false, false, s);
    base_.servo_elevator_cmd_deg = base_.servo_aileron_cmd_deg = base_.servo_rudder_cmd_deg = 0.0;
    pilot_.Disengage();
    base_.throttle.fill(0.0);
    base_.airbrake_cmd_deg = tg::kRolloutSpeedBrakeDeg;
    log_.push_back(autopilot::ModeEvent{t, "rollout: autopilot off, throttles idle, speed brakes " + core::FormatNumber(tg::kRolloutSpeedBrakeDeg)});
  }

  /// Every rollout step: brakes once the nose gear has been down for the delay, nose-wheel
  /// steering back to the centreline and onto the runway heading.
  void Rollout(double t, const StateVector& x, const Outputs& y, const ils::IlsSignals& il) {
    namespace tg = b720::tables::ground;
    if (std::isnan(t_nose_s_) && y.gear_load_lbf[0] > 0.0) {
      t_nose_s_ = t;
      log_.push_back(autopilot::ModeEvent{t, "nose gear on the runway"});
    }
    if (!brakes_on_ && !std::isnan(t_nose_s_) && t >= t_nose_s_ + tg::kRolloutBrakeDelayS) {
      brakes_on_ = true;
      base_.brake_left = base_.brake_right = tg::kRolloutBrakeFraction;
      log_.push_back(autopilot::ModeEvent{t, "brakes " + core::FormatNumber(tg::kRolloutBrakeFraction)});
    }
    const double heading_error_deg = std::remainder(RadToDeg(x[kPsiRad]) - sc_.runway.heading_deg, 360.0);
    // A heading to regain the centreline, at most the intercept limit, then steering onto it.
    const double heading_cmd_deg = tables::ClampTo(-tg::kRolloutSteerCrossGainDegPerFt / tg::kRolloutSteerHeadingGainDegPerDeg * il.cross_ft,
                                                   -tg::kRolloutInterceptLimitDeg, tg::kRolloutInterceptLimitDeg);
    const double steer = -tg::kRolloutSteerHeadingGainDegPerDeg * (heading_error_deg - heading_cmd_deg) -
                         tg::kRolloutSteerYawRateGainDegPerDegps * RadToDeg(x[kRRadps]);
    base_.nose_steer_deg = tables::ClampTo(steer, -tg::kRolloutSteerLimitDeg, tg::kRolloutSteerLimitDeg);
    // The pedals move the rudder with the nose wheel (+ rudder is nose left, + steering nose right).
    namespace tc = b720::tables::controls;
    const double rudder_deg = tables::ClampTo(-tg::kRolloutRudderPerSteerDegPerDeg * base_.nose_steer_deg, -tc::kRudderLimitDeg, tc::kRudderLimitDeg);
    if (base_.cockpit) base_.pedal_in = rudder_deg / tc::kRudderPerPedalDegPerIn;
    else base_.rudder_deg = rudder_deg;
  }
  bool rolling_out() const { return rollout_; }

  /// After initial.disturbance moved the aircraft at t = 0: the crossing conditions' first look
  /// is taken again at the state the run flies from.
  void Relook(double t, const StateVector& x, const ils::IlsSignals& il) {
    for (const int i : watched_) {  // the armed, unfired conditions (a later-armed one has had no look yet)
      const ScenarioEvent& ev = sc_.events[i];
      if (ev.when.kind == EventCondition::kModeEngaged) continue;
      if (was_[i] != -1) was_[i] = Holds(ev.when, t, x, il) ? 1 : 0;
    }
  }
  void Note(double t, const std::string& what) { log_.push_back(autopilot::ModeEvent{t, what}); }
  double t_nose_gear_s() const { return t_nose_s_; }
  const autopilot::Autopilot& ap() const { return ap_; }
  const PilotSpeedHold& pilot() const { return pilot_; }
  std::vector<autopilot::ModeEvent>& log() { return log_; }

  /// Velocity over the ground, north-east-down: the air-relative velocity plus the mean wind.
  static Vec3 GroundVelocity(const StateVector& x, const Outputs& y) {
    const Vec3 v = BodyToNed(x[kPhiRad], x[kThetaRad], x[kPsiRad], Vec3{y.u_fps, y.v_fps, y.w_fps});
    return Vec3{v.x + y.wind_north_fps, v.y + y.wind_east_fps, v.z + y.wind_down_fps};
  }

  autopilot::Sensors Sense(double t, const StateVector& x, const Outputs& y, const ils::IlsSignals& il) const {
    return Sense(t, x, y, il, GroundVelocity(x, y));
  }
  autopilot::Sensors Sense(double t, const StateVector& x, const Outputs& y, const ils::IlsSignals& il, const Vec3& v_ned) const {
    const double track_deg = RadToDeg(std::atan2(v_ned.y, v_ned.x));
    return autopilot::Sensors{t, RadToDeg(x[kThetaRad]), RadToDeg(x[kPhiRad]), RadToDeg(x[kPsiRad]), RadToDeg(x[kPRadps]), RadToDeg(x[kQRadps]),
                              RadToDeg(x[kRRadps]), x[kAltitudeFt], y.h_gear_ft, y.h_dot_fps, x[kServoElevatorDeg], il,
                              std::remainder(track_deg - sc_.runway.heading_deg, 360.0), RadToDeg(x[kBetaRad])};
  }

  /// The events at the run's final time, when it has flown its whole duration: they fire as at
  /// any step (logged; no step follows for their actions to move anything).
  void FinalEvents(double t, const StateVector& x, const Outputs& y, const ils::IlsSignals& il) { Events(t, Sense(t, x, y, il), x, il); }

  /// Once per step, before integrating it: events, autopilot, pilot.
  void Act(double t, double dt, const StateVector& x, const Outputs& y, const ils::IlsSignals& il) {
    const Vec3 v_ground = GroundVelocity(x, y);  // once a step: the autopilot's track and the pilot's closing speed
    const autopilot::Sensors s = Sense(t, x, y, il, v_ground);
    Events(t, s, x, il);
    if (!rollout_) Pilot(t, dt, x, y, il, s, v_ground);
    if (rollout_) {
      Rollout(t, x, y, il);
    } else if (ap_.pitch_engaged() || ap_.roll_engaged() || ap_.yaw_engaged()) {
      const autopilot::ServoCommands c = ap_.Update(s, dt);
      base_.servo_elevator_cmd_deg = c.elevator_deg;
      base_.servo_aileron_cmd_deg = c.aileron_deg;
      base_.servo_rudder_cmd_deg = c.rudder_deg;
      namespace tc = b720::tables::controls;
      base_.stabilizer_cmd_deg = std::fmin(tc::kStabilizerMaxDeg, std::fmax(tc::kStabilizerMinDeg, base_.stabilizer_cmd_deg + c.stabilizer_trim_degps * dt));
    }
    if (throttle_target_ >= 0.0) {
      const double step = tables::autopilot::kThrottleRateLimitPerS * dt;
      bool reached = true;
      for (double& th : base_.throttle) {
        if (std::fabs(throttle_target_ - th) <= step) {
          th = throttle_target_;
        } else {
          th += throttle_target_ > th ? step : -step;
          reached = false;
        }
      }
      if (reached) throttle_target_ = -1.0;
    }
    if (pilot_.active()) {
      const double ve_dot = have_ve_ ? (y.ve_kt - last_ve_) / dt : 0.0;
      base_.throttle.fill(pilot_.Update(y.ve_kt, ve_dot, dt));
    }
    last_ve_ = y.ve_kt;
    have_ve_ = true;
  }

  /// A person's inputs before a step (b720 fly): cockpit controls held to their travel, the
  /// stabilizer trim switch, and panel actions applied as events' are, each refusal returned.
  void ApplyLive(double t, double dt, const LiveChanges& c, const StateVector& x, const Outputs& y, const ils::IlsSignals& il, LiveReply* r) {
    auto held = [](double v, Channel ch) { return tables::ClampTo(v, TravelOf(ch).lo, TravelOf(ch).hi); };
    if (c.column_in) base_.column_in = held(*c.column_in, Channel::kColumn);
    if (c.wheel_deg) base_.wheel_deg = held(*c.wheel_deg, Channel::kWheel);
    if (c.pedal_in) base_.pedal_in = held(*c.pedal_in, Channel::kPedal);
    if (c.throttle) {
      if (pilot_.active()) Note(t, "pilot: speed hold off (the throttles are taken by hand)");
      pilot_.Disengage();
      throttle_target_ = -1.0;
      for (int e = 0; e < 4; ++e) base_.throttle[e] = held((*c.throttle)[e], Channel::kThrottle);
    }
    if (c.flaps_deg && *c.flaps_deg != base_.flap_cmd_deg) {
      base_.flap_cmd_deg = held(*c.flaps_deg, Channel::kFlaps);
      Note(t, "pilot: flaps " + core::FormatNumber(base_.flap_cmd_deg));
    }
    if (c.gear && (*c.gear > 0.5) != (base_.gear_cmd > 0.5)) {
      base_.gear_cmd = *c.gear > 0.5 ? 1.0 : 0.0;
      Note(t, base_.gear_cmd > 0.5 ? "pilot: gear down" : "pilot: gear up");
    }
    if (c.airbrake_deg) base_.airbrake_cmd_deg = held(*c.airbrake_deg, Channel::kAirbrake);
    if (c.stab_trim != 0) {
      namespace tc = b720::tables::controls;
      base_.stabilizer_cmd_deg = held(base_.stabilizer_cmd_deg + (c.stab_trim > 0 ? -1.0 : 1.0) * tc::kStabilizerTrimRateDegps * dt, Channel::kStabilizer);
    }
    for (const std::string& n : c.notes) Note(t, n);
    r->refusals.clear();
    if (c.actions.empty()) return;
    const autopilot::Sensors s = Sense(t, x, y, il);
    for (const EventAction& a : c.actions) {
      std::string why;
      if (a.kind == EventAction::kSelect || a.kind == EventAction::kDeselect) {
        why = ap_.Select(a.selector, a.kind == EventAction::kSelect, s);
      } else if (a.kind == EventAction::kGoAround) {
        why = ap_.GoAround(s);
        if (why.empty()) GoAround(t, s);
      } else {
        Apply(a, s, x, il);
      }
      if (!why.empty()) Note(t, "panel: refused: " + why);
      r->refusals.push_back(why);
    }
  }

 private:
  static bool Timed(const ScenarioEvent& ev) { return !ev.has_when || ev.when.kind == EventCondition::kTime; }

  /// Arms event i from t_armed_s: a timed one (t_s, or none: at arming) is due at the later of
  /// its time and its arming; a condition is watched from its arming. When that is already the
  /// step `t_now` (>= 0), it joins this step's candidates instead of a queue.
  void Arm(int i, double t_armed_s, double t_now) {
    const ScenarioEvent& ev = sc_.events[i];
    const bool timed = Timed(ev);
    const double at = timed && ev.has_when ? std::fmax(t_armed_s, ev.when.value) : t_armed_s;
    if (t_now >= 0.0 && t_now >= at - 1e-9) {
      if (!timed) Watch(i);
      candidates_.push(i);
    } else if (timed) {
      due_.push({at, i});
    } else if (t_armed_s <= 0.0) {
      Watch(i);  // armed at the start: watched from the first step
    } else {
      arming_.push({at, i});
    }
  }
  void Watch(int i) { watched_.insert(std::lower_bound(watched_.begin(), watched_.end(), i), i); }

  /// The events of step t, at O(events that can fire now): the timed ones due by t come off a
  /// time-ordered queue, and only the armed, unfired conditions are looked at. Each fires (in
  /// the scenario's order, the order the actions apply in) as the scenario reference says: a
  /// time when t >= t_s, a condition on crossing (seen false, then true, once armed), an
  /// `after` event armed when the one it follows fires (plus delay_s; with no `when` it fires
  /// at arming, within the same step when that is now).
  void Events(double t, const autopilot::Sensors& s, const StateVector& x, const ils::IlsSignals& il) {
    while (!due_.empty() && t >= due_.top().t_s - 1e-9) {
      candidates_.push(due_.top().index);
      due_.pop();
    }
    while (!arming_.empty() && t >= arming_.top().t_s - 1e-9) {
      Watch(arming_.top().index);
      arming_.pop();
    }
    for (const int i : watched_) candidates_.push(i);
    bool watched_fired = false;
    while (!candidates_.empty()) {
      const int i = candidates_.top();
      candidates_.pop();
      const ScenarioEvent& ev = sc_.events[i];
      if (!Timed(ev)) {
        // On crossing: true now, and seen false since the event was armed.
        const bool now = Holds(ev.when, t, x, il);
        const bool fire = now && was_[i] == 0;
        was_[i] = now ? 1 : 0;
        if (!fire) continue;
        watched_fired = true;
      }
      fired_[i] = true;
      for (const auto& a : ev.actions) Apply(a, s, x, il);
      for (const int j : followers_[i]) Arm(j, t + sc_.events[j].after_delay_s, t);
    }
    if (watched_fired) std::erase_if(watched_, [&](int i) { return fired_[i]; });
  }

  /// A scenario speed as the pilot flies it at the run's weight (pilot.speeds_at_weight_lbf).
  double SpeedFor(double keas) const {
    const double w_ref = sc_.pilot.speeds_at_weight_lbf;
    if (w_ref <= 0.0 || sc_.options.mass.weight_lbf == w_ref) return keas;
    return keas * std::sqrt(sc_.options.mass.weight_lbf / w_ref);
  }

  /// The pilot's standing orders each step: the planned descent, the decision height, the decrab.
  void Pilot(double t, double dt, const StateVector& x, const Outputs& y, const ils::IlsSignals& il, const autopilot::Sensors& s,
             const Vec3& v) {
    if (descent_.active()) {
      if (!ap_.pitch_engaged() || ap_.pitch_mode() != autopilot::PitchMode::kAttitude) {
        descent_.Stop();
        ap_.SetPitchCommand(0.0);
        Note(t, "pilot: planned descent ended (the autopilot left pitch attitude hold)");
      } else {
        const double hdg = units::DegToRad(sc_.runway.heading_deg);
        const double closing_fps = v.x * std::cos(hdg) + v.y * std::sin(hdg);
        const double range_ft = -il.along_ft;
        ap_.SetPitchCommand(descent_.Update(x[kAltitudeFt], y.h_dot_fps, range_ft, closing_fps));
        if (descent_.Levelled(x[kAltitudeFt], y.h_dot_fps, range_ft)) {
          descent_.Stop();
          ap_.SetPitchCommand(0.0);
          Note(t, "pilot: descent complete at " + core::FormatNumber(std::round(x[kAltitudeFt])) + " ft, ALT HOLD selected");
          ap_.Select(autopilot::Selector::kAltHold, true, s);
        }
      }
    }
    const PilotOrders& po = sc_.pilot;
    // Heights are crossed going down: a run that starts below one has not crossed it.
    auto crossed = [&](double h_ft) { return h_gear_prev_ > h_ft && y.h_gear_ft <= h_ft; };
    if (po.decision_height.on && !decided_ && crossed(po.decision_height.height_ft)) {
      decided_ = true;
      const bool tracking = ap_.roll_mode() == autopilot::RollMode::kLocalizer &&
                            (ap_.pitch_mode() == autopilot::PitchMode::kGlideslope || ap_.pitch_mode() == autopilot::PitchMode::kFlare);
      const bool within = std::fabs(il.loc_dots) <= po.decision_height.localizer_dots && std::fabs(il.gs_dots) <= po.decision_height.glideslope_dots;
      char b[200];
      std::snprintf(b, sizeof(b), "pilot: decision height %.0f ft: localizer %.2f dot, glide slope %.2f dot, %s", po.decision_height.height_ft,
                    il.loc_dots, il.gs_dots, tracking ? "both beams tracked" : "the autopilot is not tracking both beams");
      if (tracking && within) {
        Note(t, std::string(b) + "; continuing");
      } else {
        Note(t, std::string(b) + "; go-around");
        GoAround(t, s);
      }
    }
    const bool decrab_now = po.decrab.on && !decrabbing_ && !decrabbed_ && crossed(po.decrab.height_ft) &&
                            ap_.pitch_mode() != autopilot::PitchMode::kGoAround;
    h_gear_prev_ = y.h_gear_ft;
    if (decrab_now) {
      decrabbing_ = decrabbed_ = true;
      decrab_pedal0_in_ = base_.pedal_in;  // an engine-out pedal stays in under the decrab's
      ap_.Engage(ap_.pitch_engaged(), false, false, s);
      base_.servo_aileron_cmd_deg = base_.servo_rudder_cmd_deg = 0.0;
      Note(t, "pilot: decrab at " + core::FormatNumber(po.decrab.height_ft) + " ft: roll and yaw channels off, rudder to align, wing down to hold the track");
    }
    if (engine_out_.active() && !decrabbing_) base_.pedal_in = engine_out_.Update(t, RadToDeg(x[kBetaRad]), dt);
    if (decrabbing_) {
      const DecrabControls c = Decrab(std::remainder(RadToDeg(x[kPsiRad]) - sc_.runway.heading_deg, 360.0), RadToDeg(x[kRRadps]), s.track_error_deg,
                                      RadToDeg(x[kPhiRad]), RadToDeg(x[kPRadps]));
      base_.wheel_deg = c.wheel_deg;
      base_.pedal_in = decrab_pedal0_in_ + c.pedal_in;
    }
  }

  void GoAround(double t, const autopilot::Sensors& s) {
    if (decrabbing_) {
      // The pilot lets go of the decrab and gives the roll and yaw back to the autopilot, which
      // the go-around needs.
      decrabbing_ = false;
      base_.wheel_deg = 0.0;
      base_.pedal_in = decrab_pedal0_in_;
      ap_.Engage(ap_.pitch_engaged(), true, true, s);
      Note(t, "pilot: decrab ended for the go-around, roll and yaw channels back on");
    }
    if (!ap_.GoAround(s).empty()) return;
    descent_.Stop();
    pilot_.Disengage();
    // The throttles go up at the pilot's throttle rate, not in one step: the thrust's nose-up
    // moment then builds no faster than the pitch loop holds the attitude.
    throttle_target_ = tables::autopilot::kGoAroundThrottle;
    Note(t, "pilot: go-around thrust, throttles to " + core::FormatNumber(tables::autopilot::kGoAroundThrottle));
  }

  bool Holds(const EventCondition& c, double t, const StateVector& x, const ils::IlsSignals& il) const {
    switch (c.kind) {
      case EventCondition::kTime: return t >= c.value - 1e-9;
      case EventCondition::kAltitudeBelow: return x[kAltitudeFt] < c.value;
      case EventCondition::kAltitudeAbove: return x[kAltitudeFt] > c.value;
      case EventCondition::kRangeBelow: return -il.along_ft < c.value;
      case EventCondition::kMarker: return static_cast<int>(il.last_marker_passed) >= static_cast<int>(c.marker);
      case EventCondition::kModeEngaged:
        switch (c.mode) {
          case EngagedMode::kLocalizer: return ap_.roll_mode() == autopilot::RollMode::kLocalizer;
          case EngagedMode::kAltitudeHold: return ap_.pitch_mode() == autopilot::PitchMode::kAltitudeHold;
          case EngagedMode::kGlideslope: return ap_.pitch_mode() == autopilot::PitchMode::kGlideslope;
          case EngagedMode::kFlare: return ap_.pitch_mode() == autopilot::PitchMode::kFlare;
          case EngagedMode::kGoAround: return ap_.pitch_mode() == autopilot::PitchMode::kGoAround;
        }
        return false;
    }
    return false;
  }

  void Apply(const EventAction& a, const autopilot::Sensors& s, const StateVector& x, const ils::IlsSignals& il) {
    using K = EventAction;
    std::string what;
    switch (a.kind) {
      case K::kEngage:
      case K::kDisengage: {
        const bool on = a.kind == K::kEngage;
        ap_.Engage(a.channel == ApChannel::kPitch ? on : ap_.pitch_engaged(), a.channel == ApChannel::kRoll ? on : ap_.roll_engaged(),
                   a.channel == ApChannel::kYaw ? on : ap_.yaw_engaged(), s);
        return;
      }
      case K::kSelect:
      case K::kDeselect: ap_.Select(a.selector, a.kind == K::kSelect, s); return;
      case K::kFlaps: base_.flap_cmd_deg = a.value; what = "flaps " + core::FormatNumber(a.value); break;
      case K::kGear: base_.gear_cmd = a.value; what = a.value > 0.5 ? "gear down" : "gear up"; break;
      case K::kAirbrake: base_.airbrake_cmd_deg = a.value; what = "speed brakes " + core::FormatNumber(a.value); break;
      case K::kThrottle:
        pilot_.Disengage();
        throttle_target_ = -1.0;
        base_.throttle.fill(a.value);
        what = "pilot: throttles " + core::FormatNumber(a.value);
        break;
      case K::kSpeed: {
        throttle_target_ = -1.0;  // the speed hold has the throttles now
        const double keas = SpeedFor(a.value);
        if (!pilot_.active()) pilot_.Engage(keas, base_.throttle[0]);
        pilot_.SetSpeed(keas);
        what = "pilot: speed " + core::FormatNumber(std::round(keas * 10.0) / 10.0) + " KEAS";
        if (keas != a.value) what += " (" + core::FormatNumber(a.value) + " at " + core::FormatNumber(sc_.pilot.speeds_at_weight_lbf) + " lbf)";
        break;
      }
      case K::kSpeedHoldOff: pilot_.Disengage(); what = "pilot: speed hold off"; break;
      case K::kPitchSwitch: ap_.SetPitchSwitch(static_cast<int>(a.value)); what = "pitch command switch " + core::FormatNumber(a.value); break;
      case K::kRollSwitch: ap_.SetRollSwitch(static_cast<int>(a.value)); what = "roll command switch " + core::FormatNumber(a.value); break;
      case K::kColumn: base_.column_in = a.value; what = "column " + core::FormatNumber(a.value) + " in"; break;
      case K::kWheel: base_.wheel_deg = a.value; what = "wheel " + core::FormatNumber(a.value) + " deg"; break;
      case K::kPedal: base_.pedal_in = a.value; what = "pedal " + core::FormatNumber(a.value) + " in"; break;
      case K::kStabilizer: base_.stabilizer_cmd_deg = a.value; what = "stabilizer trim to " + core::FormatNumber(a.value); break;
      case K::kEngineFail:
        base_.engine_failed[static_cast<int>(a.value) - 1] = true;
        what = "engine " + core::FormatNumber(a.value) + " failed";
        if (base_.cockpit && sc_.pilot.engine_out_rudder && !rollout_ && !engine_out_.active()) {
          engine_out_.Start(s.t_s, base_.pedal_in);
          log_.push_back(autopilot::ModeEvent{s.t_s, what});
          what = "pilot: rudder to centre the slip from " + core::FormatNumber(s.t_s + tables::autopilot::kEngineOutReactionTimeS) + " s";
        }
        break;
      case K::kGoAround: GoAround(s.t_s, s); return;
      case K::kDescent:
        if (!ap_.pitch_engaged()) {
          what = "pilot: planned descent refused: the pitch channel is not engaged";
          break;
        }
        if (ap_.selection().alt_hold) ap_.Select(autopilot::Selector::kAltHold, false, s);
        descent_.Start(x[kAltitudeFt], -il.along_ft, a.value, a.value2);
        what = "pilot: planned descent to " + core::FormatNumber(a.value) + " ft at " + core::FormatNumber(a.value2) + " ft from the threshold";
        break;
    }
    log_.push_back(autopilot::ModeEvent{s.t_s, what});
  }

  const Scenario& sc_;
  Controls base_;
  autopilot::Autopilot ap_;
  PilotSpeedHold pilot_;
  std::vector<bool> fired_;
  std::vector<int> was_;  ///< the condition at the last look: -1 not yet looked at, 0 false, 1 true
  std::vector<std::vector<int>> followers_;  ///< the `after` events of each event
  struct At {
    double t_s;
    int index;
    bool operator>(const At& o) const { return t_s != o.t_s ? t_s > o.t_s : index > o.index; }
  };
  std::priority_queue<At, std::vector<At>, std::greater<At>> due_;     ///< armed timed events, by due time
  std::priority_queue<At, std::vector<At>, std::greater<At>> arming_;  ///< conditions armed later, by arming time
  std::vector<int> watched_;                                           ///< armed, unfired conditions, in scenario order
  std::priority_queue<int, std::vector<int>, std::greater<int>> candidates_;  ///< this step's, in scenario order
  PilotDescent descent_;
  PilotEngineOut engine_out_;
  double throttle_target_ = -1.0;  ///< throttles moving there at the pilot's rate (go-around), or < 0
  bool decided_ = false, decrabbing_ = false, decrabbed_ = false;
  double decrab_pedal0_in_ = 0.0;
  double h_gear_prev_ = NAN;  ///< main-gear height at the last step (NaN before the first: nothing crossed)
  std::vector<autopilot::ModeEvent> log_;
  double last_ve_ = 0.0;
  bool have_ve_ = false;
  bool rollout_ = false, brakes_on_ = false;
  double t_nose_s_ = NAN;
};

}  // namespace

namespace {

/// Two decimals for a figure in a message ("1.53 ft"), three when that would hide a limit.
std::string Ft(double v) { return core::FormatNumber(std::round(v * 1000.0) / 1000.0); }

/// What ends a run in the ground at this state, or empty: an airframe point below the runway,
/// or (once a wheel can touch, `y` holding the full outputs) a strut beyond its stroke.
std::string GroundStrike(const StateVector& x, const Outputs& y, const Environment& env, const ModelOptions& opt, bool gear_down,
                         bool wheels_can_touch) {
  namespace tg = b720::tables::ground;
  const ground::AirframeClearance c =
      ground::LowestAirframePoint(MakeEulerTrig(x[kPhiRad], x[kThetaRad], 0.0), x[kAltitudeFt] - env.runway_elevation_ft, opt.mass.cg_aft_of_reference_ft);
  if (c.height_ft < 0.0) return std::string(ground::AirframePointName(c.lowest)) + " struck the runway" + (gear_down ? "" : " (gear not down)");
  if (wheels_can_touch && y.gear_compression_ft[0] > tg::kNoseGearStrokeFt) {
    return "nose gear bottomed (compression " + Ft(y.gear_compression_ft[0]) + " ft, stroke " + Ft(tg::kNoseGearStrokeFt) + " ft)";
  }
  if (wheels_can_touch && (y.gear_compression_ft[1] > tg::kMainGearStrokeFt || y.gear_compression_ft[2] > tg::kMainGearStrokeFt)) {
    return "main gear bottomed (compression " + Ft(std::fmax(y.gear_compression_ft[1], y.gear_compression_ft[2])) + " ft, stroke " +
           Ft(tg::kMainGearStrokeFt) + " ft)";
  }
  return {};
}

/// The record of a crash at state `x` (full outputs `y`).
Crash MakeCrash(const Scenario& sc, double t_s, const std::string& what, const StateVector& x, const Outputs& y) {
  const ils::IlsSignals il = ils::Compute(sc.runway, x[kNorthFt], x[kEastFt], x[kAltitudeFt], RadToDeg(x[kPsiRad]));
  return Crash{t_s, what, il.along_ft, il.cross_ft, -y.h_dot_fps, RadToDeg(x[kThetaRad]), RadToDeg(x[kPhiRad]), units::FpsToKt(y.ground_speed_fps)};
}

/// The landing's load found by flying on: the largest n_z over `window_s` from `x` with the
/// controls `u` held (on a copy: the run's own state is untouched), and whether the aircraft
/// crashes within it (then `what` says how, at `x_crash`, `dt_s` after the start).
struct LookAhead {
  double peak_n_z;
  std::string what;
  double dt_s = 0.0;
  StateVector x_crash{};
  Outputs y_crash{};
};

LookAhead FlyOn(const Scenario& sc, const Environment& env, const Controls& u, const StateVector& x, double n_z_now, double window_s) {
  const double dt = 1.0 / sc.rate_hz;
  StateVector xs = x;
  auto f = [&](double, const StateVector& s, StateVector* d) { Derivatives(s, u, env, sc.options, d, nullptr); };
  LookAhead la{n_z_now, {}};
  StateVector d;
  Outputs yo;
  const long n = std::lround(window_s * sc.rate_hz);
  const bool gear_down = xs[kGear] >= tables::ground::kGearDownThreshold;
  for (long i = 0; i < n; ++i) {
    Step(sc.method, f, i * dt, dt, &xs);
    Derivatives(xs, u, env, sc.options, &d, &yo);
    if (!std::isfinite(yo.n_z)) break;
    la.peak_n_z = std::fmax(la.peak_n_z, yo.n_z);
    la.what = GroundStrike(xs, yo, env, sc.options, gear_down, gear_down);
    if (!la.what.empty()) {
      la.dt_s = (i + 1) * dt;
      la.x_crash = xs;
      la.y_crash = yo;
      break;
    }
  }
  return la;
}
}  // namespace

namespace {

/// The run's outcome and touchdown criteria (landing/outcome.h) from how it ended.
void Judge(RunOutcome* out, double weight_lbf) {
  RunOutcome& o = *out;
  landing::RunEnd end = landing::RunEnd::kFlown;
  switch (o.status) {
    case RunStatus::kInterrupted: end = landing::RunEnd::kInterrupted; break;
    case RunStatus::kDiverged: end = landing::RunEnd::kDiverged; break;
    // envelope: error is the domain the scenario asked the run to keep to (README).
    case RunStatus::kLeftModel:
    case RunStatus::kEnvelopeError: end = landing::RunEnd::kLeftModel; break;
    case RunStatus::kCrashed: end = landing::RunEnd::kCrashed; break;
    default: break;
  }
  std::optional<landing::Contact> contact;
  if (o.touchdown) {
    const Touchdown& t = *o.touchdown;
    contact = landing::Contact{{t.distance_past_threshold_ft, t.lateral_offset_ft, t.sink_rate_fps, t.bank_deg, t.pitch_deg, t.ve_kt, weight_lbf},
                               t.on_runway};
  }
  const landing::Judgement j = landing::Judge(end, contact);
  o.outcome = j.outcome;
  o.criteria = j.criteria;
}

}  // namespace

RunOutcome Simulate(const Scenario& sc, const RowSink& sink, const volatile int* stop, LiveLink* live) {
  const FlushSubnormals ftz;  // see float_mode.h
  RunOutcome out;
  const double dt = 1.0 / sc.rate_hz;
  const long n_steps = std::lround(sc.duration_s * sc.rate_hz);
  const long out_every = std::lround(sc.rate_hz / sc.output_rate_hz);
  StateVector x = sc.x0;
  EnvelopeMonitor env_mon;
  Crew crew(sc);
  // The run's environment: the scenario's, with the disturbance of each step set below.
  Environment env = sc.env;
  environment::GustSet gusts(sc.gusts);
  environment::TurbulenceSpec turbulence_spec = sc.turbulence;  // an instructor may change it in flight
  environment::DrydenTurbulence turbulence(turbulence_spec, tables::aircraft::kWingSpanFt, dt);
  double air_distance_ft = 0.0;  // flown through the air since t = 0: a gust's penetration
  std::array<double, 6> turb{};   // this step's turbulence (u, v, w ft/s; p, q, r rad/s)
  std::array<double, 3> gust{};   // this step's discrete gusts
  // Turbulence and gusts for the step about to be flown, held over it (the integrator's
  // stages see one value: the discrete noise is white at the step).
  auto disturb = [&](double t, const StateVector& xs) {
    if (gusts.size() == 0 && !turbulence_spec.on && !env.disturbance.any) return;
    const double h_agl_ft = xs[kAltitudeFt] - env.runway_elevation_ft;
    turb = {};
    if (turbulence_spec.on) {
      const environment::TurbulenceSample ts = turbulence.Next(h_agl_ft, xs[kTrueAirspeedFps]);
      turb = {ts.u_fps, ts.v_fps, ts.w_fps, ts.p_radps, ts.q_radps, ts.r_radps};
    }
    // A gust's altitude_below_ft is the cg altitude, as the events' altitude_below_ft is.
    const environment::GustSet::Body g = gusts.Update(t, xs[kAltitudeFt], air_distance_ft);
    gust = {g.u_fps, g.v_fps, g.w_fps};
    AirDisturbance& d = env.disturbance;
    d.u_fps = turb[0] + gust[0];
    d.v_fps = turb[1] + gust[1];
    d.w_fps = turb[2] + gust[2];
    d.p_radps = turb[3];
    d.q_radps = turb[4];
    d.r_radps = turb[5];
    d.any = d.u_fps != 0.0 || d.v_fps != 0.0 || d.w_fps != 0.0 || d.p_radps != 0.0 || d.q_radps != 0.0 || d.r_radps != 0.0;
  };
  // Within this reach of the runway (squared, from the geometry) a wheel or the airframe can touch it.
  const double near_ground_reach2 = ground::AirframeReachSquaredFt2();
  // Without timed inputs the controls are constant over a step: worked out once per step
  // rather than at each of the integrator's stages.
  const bool timed_inputs = !sc.inputs.empty();
  Controls u_step;
  auto deriv = [&](double t, const StateVector& xs, StateVector* d) {
    if (timed_inputs) {
      Derivatives(xs, ControlsAt(sc, crew.base(), t), env, sc.options, d, nullptr);
    } else {
      Derivatives(xs, u_step, env, sc.options, d, nullptr);
    }
  };
  Controls u;
  Outputs y;
  ils::IlsSignals il{};
  // Every step the crew, the envelope monitor and the touchdown detector read only the
  // outputs that need no aerodynamics (SensorOutputs, bit for bit the same values); the full
  // set, a fifth evaluation of the model, is made only for a CSV row and for the summary.
  auto sample = [&](double t, const StateVector& xs) {
    u = ControlsAt(sc, crew.base(), t);
    SensorOutputs(xs, u, env, sc.options, &y);
    il = ils::Compute(sc.runway, xs[kNorthFt], xs[kEastFt], xs[kAltitudeFt], RadToDeg(xs[kPsiRad]));
  };
  long full_at_step = -1;  // the step whose full outputs `y` holds (k + 1 after step k)
  long step_now = 0;
  auto full_outputs = [&](const StateVector& xs) {
    StateVector d;
    Derivatives(xs, u, env, sc.options, &d, &y);
    full_at_step = step_now;
  };
  // The load factor needs the aerodynamic forces: the domain checks it every
  // domain_load_check_interval (and whenever the full outputs exist anyway), on the same steps
  // whether or not a CSV is written.
  const long load_every = std::max(1L, std::lround(sc.rate_hz * tables::aircraft::kDomainLoadCheckIntervalS));
  auto extras = [&] {
    const auto& ap = crew.ap();
    return RowExtras{il, static_cast<int>(ap.roll_mode()), static_cast<int>(ap.pitch_mode()),
                     ap.pitch_engaged() ? ap.theta_cmd_deg() : NAN, ap.roll_engaged() ? ap.phi_cmd_deg() : NAN,
                     crew.pilot().active() ? crew.pilot().target_kt() : NAN, turb, gust, sc.options.mass.weight_lbf,
                     sc.options.mass.cg_mac};
  };
  disturb(0.0, x);
  sample(0.0, x);
  crew.Act(0.0, dt, x, y, il);
  ApplyDisturbance(sc.disturbance, &x);
  sample(0.0, x);
  crew.Relook(0.0, x, il);
  full_outputs(x);
  if (sink) sink(0.0, x, u, y, extras());
  const bool out_at_start = env_mon.Check(0.0, x, y);
  double h_gear_prev = y.h_gear_ft;
  double t_first_contact_s = NAN;
  bool nose_first = false;
  StateVector x_prev = x;
  Outputs y_prev = y;
  out.status = RunStatus::kCompleted;
  if (out_at_start && sc.envelope_is_error) {
    out.status = RunStatus::kEnvelopeError;
    out.message = "initial state is outside the model envelope";
  }
  LiveChanges live_changes;
  LiveReply live_reply;
  live_changes.actions.reserve(16);
  live_reply.refusals.reserve(16);
  long k = 0;
  for (; k < n_steps && out.status == RunStatus::kCompleted; ++k) {
    const double t = k * dt;
    if (stop != nullptr && *stop != 0) {
      out.status = RunStatus::kInterrupted;
      out.message = "interrupted by a signal at t = " + core::FormatNumber(t) + " s";
      break;
    }
    if (live) {
      // A person's inputs for this step, before the crew acts on it.
      live_changes.Clear();
      live->BeforeStep(t, &live_changes);
      if (live_changes.weather) {
        const LiveChanges::Weather& w = *live_changes.weather;
        const double from = units::DegToRad(w.wind_from_deg), spd = units::KtToFps(w.wind_speed_kt);
        env.wind.steady_north_fps = -spd * std::cos(from) + 0.0;
        env.wind.steady_east_fps = -spd * std::sin(from) + 0.0;
        env.delta_t_degR = units::DegCToDegR(w.isa_deviation_degC);
        turbulence_spec = w.turbulence;
        turbulence = environment::DrydenTurbulence(turbulence_spec, tables::aircraft::kWingSpanFt, dt);
        crew.Note(t, "instructor: wind " + core::FormatNumber(w.wind_from_deg) + "/" + core::FormatNumber(w.wind_speed_kt) + " kt, ISA " +
                         core::FormatNumber(w.isa_deviation_degC) + " degC, turbulence " + (turbulence_spec.on ? "on" : "off"));
      }
      crew.ApplyLive(t, dt, live_changes, x, y, il, &live_reply);
      live->Replied(live_reply);
    }
    if (k > 0) crew.Act(t, dt, x, y, il);
    if (!timed_inputs) u_step = ControlsAt(sc, crew.base(), t);
    if (k > 0) disturb(t, x);
    Step(sc.method, deriv, t, dt, &x);
    air_distance_ft += 0.5 * (x_prev[kTrueAirspeedFps] + x[kTrueAirspeedFps]) * dt;
    const double t1 = (k + 1) * dt;
    step_now = k + 1;
    // A non-finite state makes the sum non-finite, so a finite sum clears all of them at once;
    // only otherwise is each looked at (a finite overflow of the sum just takes the slow path).
    double state_sum = 0.0;
    for (std::size_t i = 0; i < kStateCount; ++i) state_sum += x[i];
    for (std::size_t i = 0; !std::isfinite(state_sum) && i < kStateCount; ++i) {
      if (!std::isfinite(x[i])) {
        out.status = RunStatus::kDiverged;
        out.message = std::string("state '") + kStateNames[i] + "' became non-finite at t = " + core::FormatNumber(t1) +
                      " s; the last good state (t = " + core::FormatNumber(t) + " s) is in the summary";
        x = x_prev;
        out.t_end_s = t;
        break;
      }
    }
    if (out.status == RunStatus::kDiverged) break;
    sample(t1, x);
    if (env_mon.Check(t1, x, y) && sc.envelope_is_error) {
      out.status = RunStatus::kEnvelopeError;
      out.message = "left the model envelope (" + env_mon.events().back().variable + ") at t = " + core::FormatNumber(t1) + " s";
    }
    // Near the runway every step has the full outputs: gear loads and compressions for the
    // contact bookkeeping, the crew and the crash checks.
    const double h_ref_ft = x[kAltitudeFt] - env.runway_elevation_ft;
    const bool near_ground = h_ref_ft < 0.0 || h_ref_ft * h_ref_ft < near_ground_reach2;
    const bool gear_down = x[kGear] >= tables::ground::kGearDownThreshold;
    // Gear loads and compressions (full outputs) only once a wheel can touch.
    const bool wheels_can_touch = gear_down && ground::GearCanTouch(h_ref_ft);
    if (wheels_can_touch) full_outputs(x);
    if (wheels_can_touch && std::isnan(t_first_contact_s) && (y.gear_load_lbf[0] > 0.0 || y.weight_on_wheels)) {
      t_first_contact_s = t1;
      nose_first = !y.weight_on_wheels;
    }
    if (gear_down && y.h_gear_ft <= 0.0 && h_gear_prev > 0.0 && !out.touchdown) {
      // Touchdown between the two steps: interpolate to where the gear height is zero.
      const double f = h_gear_prev / (h_gear_prev - y.h_gear_ft);
      StateVector xt;
      for (std::size_t i = 0; i < kStateCount; ++i) xt[i] = x_prev[i] + f * (x[i] - x_prev[i]);
      // The ground track, ground speed and load factor at the contact instant; the other
      // touchdown values as they always were (the sensed outputs after the step).
      Outputs yt;
      StateVector dt_unused;
      Derivatives(xt, u, env, sc.options, &dt_unused, &yt);
      const Outputs y_full_t = yt;
      yt = y;
      yt.track_rad = y_full_t.track_rad;
      yt.ground_speed_fps = y_full_t.ground_speed_fps;
      yt.n_z = y_full_t.n_z;
      yt.h_dot_gear_fps = y_prev.h_dot_gear_fps + f * (y.h_dot_gear_fps - y_prev.h_dot_gear_fps);
      out.touchdown = MakeTouchdown(sc, t + f * dt, xt, yt);
      Touchdown& td = *out.touchdown;
      td.on_runway = ils::OnRunway(sc.runway, td.distance_past_threshold_ft, td.lateral_offset_ft);
      td.nose_gear_first = nose_first;
      // The mains' contact is interpolated within the step; a nose gear first is known to the step.
      td.t_first_contact_s = nose_first ? t_first_contact_s : td.t_s;
      td.peak_vertical_load_factor = y.n_z;
      if (sc.stop == Scenario::StopAt::kTouchdown) {
        // The run ends at the contact as always; the landing's load comes from flying on
        // landing_load_window with the controls held, on a copy of the state.
        const LookAhead la = FlyOn(sc, env, u, x, y.n_z, tables::ground::kLandingLoadWindowS);
        td.peak_vertical_load_factor = la.peak_n_z;
        if (!la.what.empty()) {
          // The landing breaks the aircraft a moment after the contact: that is the run's end.
          out.crash = MakeCrash(sc, t1 + la.dt_s,
                                la.what + ", " + core::FormatNumber(std::round(la.dt_s * 100.0) / 100.0) + " s after the touchdown (flown on with the controls held)",
                                la.x_crash, la.y_crash);
        }
        out.status = RunStatus::kTouchdown;
        out.message = td.on_runway ? "touchdown" : "touchdown off the runway";
        if (nose_first) out.message += " (nose gear first)";
        if (out.crash) {
          out.status = RunStatus::kCrashed;
          out.message = "crashed: " + out.crash->what;
        }
      } else {
        crew.BeginRollout(t1, crew.Sense(t1, x, y, il));
        out.rollout = Rollout{};
      }
    }
    if (near_ground && (out.status == RunStatus::kCompleted || out.status == RunStatus::kTouchdown)) {
      // The airframe meeting the runway, or a strut driven beyond its stroke, ends the run (also
      // in the step of a touchdown: a tail strike there is a crash, the touchdown still recorded).
      const std::string what = GroundStrike(x, y, env, sc.options, gear_down, wheels_can_touch);
      if (!what.empty()) {
        if (!wheels_can_touch) full_outputs(x);  // ground speed for the record
        out.crash = MakeCrash(sc, t1, what, x, y);
        out.status = RunStatus::kCrashed;
        out.message = "crashed: " + what + " at t = " + core::FormatNumber(std::round(t1 * 1000.0) / 1000.0) + " s";
      }
    }
    if (out.rollout && out.status == RunStatus::kCompleted) {
      if (!wheels_can_touch) full_outputs(x);  // the crew and the stop checks read the full outputs
      Rollout& ro = *out.rollout;
      namespace tg = b720::tables::ground;
      if (t1 <= out.touchdown->t_s + tg::kLandingLoadWindowS) {
        out.touchdown->peak_vertical_load_factor = std::fmax(out.touchdown->peak_vertical_load_factor, y.n_z);
      }
      const bool on_ground = y.weight_on_wheels || y.gear_load_lbf[0] > 0.0;
      if (on_ground) ro.max_lateral_offset_ft = std::fmax(ro.max_lateral_offset_ft, std::fabs(il.cross_ft));
      if (on_ground && std::isnan(ro.t_excursion_s) && !ils::OnRunway(sc.runway, il.along_ft, il.cross_ft)) {
        ro.t_excursion_s = t1;
        ro.excursion_distance_past_threshold_ft = il.along_ft;
        ro.excursion_lateral_offset_ft = il.cross_ft;
        crew.Note(t1, il.along_ft > sc.runway.length_ft ? "runway excursion: past the far end" : "runway excursion: off the side");
      }
      if (!ro.stopped && y.weight_on_wheels && y.ground_speed_fps < units::KtToFps(tg::kRolloutStopGroundSpeedKt)) {
        ro.stopped = true;
        ro.t_stop_s = t1;
        ro.stop_distance_past_threshold_ft = il.along_ft;
        ro.stop_lateral_offset_ft = il.cross_ft;
        ro.stopped_on_runway = ils::OnRunway(sc.runway, il.along_ft, il.cross_ft) && std::isnan(ro.t_excursion_s);
        if (sc.stop == Scenario::StopAt::kStopped) {
          out.status = RunStatus::kStopped;
          out.message = ro.stopped_on_runway ? "stopped on the runway" : "stopped after a runway excursion";
        }
      }
      if (out.status == RunStatus::kCompleted && y.airspeed_fps < units::KtToFps(tg::kRolloutMinAirspeedKt)) {
        // The air-relative states are singular at zero airspeed: the run cannot go on.
        out.status = RunStatus::kLowAirspeed;
        out.message = "airspeed below " + core::FormatNumber(tg::kRolloutMinAirspeedKt) + " kt on the ground while still rolling at " +
                      core::FormatNumber(std::round(units::FpsToKt(y.ground_speed_fps) * 10.0) / 10.0) +
                      " kt: the model's air-relative states end the run here, before the requested stop";
        if (ro.stopped) {
          // At rest the run is over: the air-relative states cannot carry it further in calm air.
          out.status = RunStatus::kStopped;
          out.message = std::string(ro.stopped_on_runway ? "stopped on the runway" : "stopped after a runway excursion") +
                        "; at rest the air-relative states (airspeed below " + core::FormatNumber(tg::kRolloutMinAirspeedKt) +
                        " kt) end the run before duration_s";
        }
      }
    }
    if (out.status == RunStatus::kCompleted && !out.touchdown) {
      // Airborne, the state must stay where the model makes physical sense (aircraft/model_domain.h).
      if (full_at_step != k + 1 && (k + 1) % load_every == 0) full_outputs(x);
      const bool loads_known = full_at_step == k + 1 && !y.weight_on_wheels && !(y.gear_load_lbf[0] > 0.0);
      const std::string why = aircraft::OutsideModelDomain(x, y, loads_known);
      if (!why.empty()) {
        out.status = RunStatus::kLeftModel;
        out.message = "left the model's domain (tables/aircraft/domain.yaml): " + why + " at t = " + core::FormatNumber(t1) + " s";
      }
    }
    if (sink && (((k + 1) % out_every) == 0 || out.status != RunStatus::kCompleted)) {
      if (full_at_step != k + 1) full_outputs(x);
      sink(t1, x, u, y, extras());
    }
    if (live) {
      if (full_at_step != k + 1) full_outputs(x);  // the panel reads forces and thrusts every step
      if (!live->AfterStep(t1, x, u, y, extras(), crew.ap(), crew.log()) && out.status == RunStatus::kCompleted) {
        out.status = RunStatus::kInterrupted;
        // The live link ends the run on the stop signal too (a Ctrl-C while frozen, or between
        // two steps): that is not the panel's doing.
        out.message = (stop != nullptr && *stop != 0 ? "interrupted by a signal at t = " : "ended from the panel at t = ") + core::FormatNumber(t1) + " s";
      }
    }
    h_gear_prev = y.h_gear_ft;
    x_prev = x;
    y_prev = y;
    out.t_end_s = t1;
  }
  // The events due at the final time fire too, when the run has flown its whole duration.
  if (out.status == RunStatus::kCompleted && k == n_steps) crew.FinalEvents(out.t_end_s, x, y, il);
  out.steps = k;
  out.x_end = x;
  out.u_end = u;
  full_outputs(x);
  out.y_end = y;
  out.envelope_events = env_mon.events();
  // One log, in time order: scenario actions and the autopilot's own events.
  out.mode_events = crew.log();
  for (const auto& e : crew.ap().events()) out.mode_events.push_back(e);
  std::stable_sort(out.mode_events.begin(), out.mode_events.end(), [](const auto& a, const auto& b) { return a.t_s < b.t_s; });
  out.t_localizer_s = crew.ap().loc_engaged_t();
  out.t_glideslope_s = crew.ap().gs_engaged_t();
  out.t_flare_s = crew.ap().flare_engaged_t();
  out.t_go_around_s = crew.ap().go_around_t();
  if (out.rollout) out.rollout->t_nose_gear_s = crew.t_nose_gear_s();
  Judge(&out, sc.options.mass.weight_lbf);
  return out;
}

}  // namespace b720::sim
