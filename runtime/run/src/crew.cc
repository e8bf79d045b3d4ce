// SPDX-License-Identifier: MIT
#include "b720/run/crew.h"

#include <cmath>

#include "b720/core/units.h"
#include "b720/core/wrap_deg.h"
#include "b720/model/aircraft_model.h"
#include "b720/run/actions.h"
#include "b720/run/stall_warning.h"
#include "b720/tables/autopilot/ils_constants.h"
#include "b720/tables/autopilot/pilot_aid_constants.h"
#include "b720/tables/controls/elevator_constants.h"

namespace b720::sim {

using namespace b720::eom;
using units::RadToDeg;

Vec3 GroundVelocity(const StateVector& x, const Outputs& y) noexcept {
  // The model's sensing at this state has the rotation already (issue 27): the Euler trig and
  // the product, about 170 instructions a step, are not done twice.
  Vec3 v;
  if (!KeptAirVelocityNed(x, y, &v)) v = BodyToNed(x[kPhiRad], x[kThetaRad], x[kPsiRad], Vec3{y.u_fps, y.v_fps, y.w_fps});
  return Vec3{v.x + y.wind_north_fps, v.y + y.wind_east_fps, v.z + y.wind_down_fps};
}

autopilot::Sensors Sense(const ils::Runway& runway, double t, const StateVector& x, const Outputs& y, const ils::IlsSignals& il,
                         double h_radio_ft, const Vec3& v_ned) noexcept {
  const double track_deg = RadToDeg(std::atan2(v_ned.y, v_ned.x));
  // Every member named, in order (designated, so a reordered or inserted member fails to compile
  // instead of shifting values), so the struct is not zeroed first and then written (a 36-word
  // store a step; issue 27).
  return autopilot::Sensors{
      .t_s = t,
      .theta_deg = RadToDeg(x[kThetaRad]),
      .phi_deg = RadToDeg(x[kPhiRad]),
      .psi_deg = RadToDeg(x[kPsiRad]),
      .p_degps = RadToDeg(x[kPRadps]),
      .q_degps = RadToDeg(x[kQRadps]),
      .r_degps = RadToDeg(x[kRRadps]),
      .h_ft = x[kAltitudeFt],
      .h_radio_ft = h_radio_ft,
      .h_dot_fps = y.h_dot_fps,
      .servo_elevator_deg = x[kServoElevatorDeg],
      .ils = il,
      .track_error_deg = core::WrapDeg180(track_deg - runway.heading_deg),
      .beta_deg = RadToDeg(x[kBetaRad]),
      // The approach guards' inputs (autopilot/approach_guard.h).
      .loc_range_ft = std::hypot(runway.length_ft + tables::autopilot::kLocalizerBeyondFarEndFt - il.along_ft, il.cross_ft),
      .ground_speed_fps = std::hypot(v_ned.x, v_ned.y),
      .vn_fps = v_ned.x,
      .ve_fps = v_ned.y,
      .tas_fps = x[kTrueAirspeedFps],
      .alpha_deg = RadToDeg(x[kAlphaRad]),
      .alpha_warning_deg = StallWarningAlphaDeg(x[kFlapDeg]),
      .ve_kt = y.ve_kt,  // the pitch protection's speed floor
      .thrust_lbf = {x[kThrust1Lbf], x[kThrust2Lbf], x[kThrust3Lbf], x[kThrust4Lbf]}};
}

Crew::Crew(const Scenario& sc)
    : sc_(sc), state_(sc), events_(sc.events), pilot_(sc), sensors_(sc.sensors, sc.sensors.seeded ? sc.sensors.seed : sc.turbulence.seed, 1.0 / sc.rate_hz) {
  if (sc.speed_hold_keas) state_.speed_hold.Engage(SpeedFor(sc, *sc.speed_hold_keas), sc.u0.throttle[0]);
  if (sc.autopilot.flare_on_radio_height) {
    state_.ap.SetFlareTrigger(*sc.autopilot.flare_on_radio_height ? autopilot::FlareTrigger::kRadioHeight : autopilot::FlareTrigger::kInnerMarker);
  }
}

autopilot::Sensors Crew::Sense(double t, const StateVector& x, const Outputs& y, const ils::IlsSignals& il) const {
  const ils::Sensed sensed = sensors_.Apply(il, y.h_gear_ft);
  return sim::Sense(sc_.runway, t, x, y, sensed.ils, sensed.h_radio_ft, GroundVelocity(x, y));
}

void Crew::Events(double t, const autopilot::Sensors& s, const StateVector& x, const Outputs& y, const ils::IlsSignals& il) {
  const EventScheduler::Look look{x, il, state_.ap, y.h_gear_ft};
  events_.Begin(t);
  for (int i = events_.Next(look); i >= 0; i = events_.Next(look)) {
    for (const EventAction& a : sc_.events[i].actions) ApplyAction(a, s, x, il, &state_, &pilot_);
  }
}

void Crew::Act(double t, double dt, const StateVector& x, const Outputs& y, const ils::IlsSignals& il) {
  const Vec3 v_ground = GroundVelocity(x, y);  // once a step: the autopilot's track and the pilot's closing speed
  // The sensors' noise moves once a step; the events look at the true signals, the pilot and
  // the autopilot at the sensed ones.
  sensors_.Step();
  const ils::Sensed sensed = sensors_.Apply(il, y.h_gear_ft);
  const autopilot::Sensors s = sim::Sense(sc_.runway, t, x, y, sensed.ils, sensed.h_radio_ft, v_ground);
  Events(t, s, x, y, il);
  Controls& base = state_.base;
  if (rollout_.active()) {
    rollout_.Step(t, x, y, il, &state_);
  } else {
    pilot_.Fly(t, dt, x, y, il, s, v_ground, &state_);
    if (state_.any_channel_engaged()) {
      const autopilot::ServoCommands c = state_.ap.Update(s, dt);
      base.servo_elevator_cmd_deg = c.elevator_deg;
      base.servo_aileron_cmd_deg = c.aileron_deg;
      base.servo_rudder_cmd_deg = c.rudder_deg;
      namespace tc = b720::tables::controls;
      base.stabilizer_cmd_deg = std::fmin(tc::kStabilizerMaxDeg, std::fmax(tc::kStabilizerMinDeg, base.stabilizer_cmd_deg + c.stabilizer_trim_degps * dt));
    }
  }
  if (state_.throttle_target >= 0.0) {
    const double rate_per_s = state_.throttle_rate_per_s > 0.0 ? state_.throttle_rate_per_s : tables::autopilot::kThrottleRateLimitPerS;
    const double step = rate_per_s * dt;
    bool reached = true;
    for (double& th : base.throttle) {
      if (std::fabs(state_.throttle_target - th) <= step) {
        th = state_.throttle_target;
      } else {
        th += state_.throttle_target > th ? step : -step;
        reached = false;
      }
    }
    if (reached) {
      state_.throttle_target = -1.0;
      state_.throttle_rate_per_s = -1.0;
    }
  }
  // The ground speed Sense worked out from the same v_ground (one hypot a step, not two).
  const double ve_kt = speed_filter_.Update(y.ve_kt, units::FpsToKt(y.airspeed_fps), units::FpsToKt(s.ground_speed_fps), dt);
  if (state_.speed_hold.active()) {
    const double ve_dot = have_ve_ ? (ve_kt - last_ve_) / dt : 0.0;
    base.throttle.fill(state_.speed_hold.Update(ve_kt, ve_dot, dt));
  }
  last_ve_ = ve_kt;
  have_ve_ = true;
}

void Crew::Relook(double t, const StateVector& x, const Outputs& y, const ils::IlsSignals& il) {
  events_.Relook(t, EventScheduler::Look{x, il, state_.ap, y.h_gear_ft});
}

void Crew::FinalEvents(double t, const StateVector& x, const Outputs& y, const ils::IlsSignals& il) { Events(t, Sense(t, x, y, il), x, y, il); }

void Crew::BeginRollout(double t, const StateVector& x, const Outputs& y, const ils::IlsSignals& il) {
  pilot_.HandOver(&state_);
  rollout_.Begin(t, Sense(t, x, y, il), &state_);
}

void Crew::ApplyLive(double t, double dt, const LiveChanges& c, const StateVector& x, const Outputs& y, const ils::IlsSignals& il, LiveReply* r) {
  ApplyLiveControls(t, dt, c, &state_);
  r->refusals.clear();
  if (c.actions.empty()) return;
  const autopilot::Sensors s = Sense(t, x, y, il);
  for (const EventAction& a : c.actions) r->refusals.push_back(ApplyLiveAction(t, a, s, x, il, &state_, &pilot_));
}

}  // namespace b720::sim
