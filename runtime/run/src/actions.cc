// SPDX-License-Identifier: MIT
#include "b720/run/actions.h"

#include <cmath>

#include "b720/core/format.h"
#include "b720/tables/autopilot/pilot_aid_constants.h"
#include "b720/tables/common/realtime_constants.h"
#include "b720/tables/controls/elevator_constants.h"
#include "b720/tables/support.h"

namespace b720::sim {

using namespace b720::eom;

void ApplyAction(const EventAction& a, const autopilot::Sensors& s, const StateVector& x, const ils::IlsSignals& il, CrewState* crew,
                 ScenarioPilot* pilot) {
  using K = EventAction;
  autopilot::Autopilot& ap = crew->ap;
  Controls& base = crew->base;
  std::string what;
  switch (a.kind) {
    case K::kEngage:
    case K::kDisengage: {
      const bool on = a.kind == K::kEngage;
      ap.Engage(a.channel == ApChannel::kPitch ? on : ap.pitch_engaged(), a.channel == ApChannel::kRoll ? on : ap.roll_engaged(),
                a.channel == ApChannel::kYaw ? on : ap.yaw_engaged(), s);
      return;
    }
    case K::kSelect:
    case K::kDeselect: ap.Select(a.selector, a.kind == K::kSelect, s); return;
    case K::kFlaps: base.flap_cmd_deg = a.value; what = "flaps " + core::FormatNumber(a.value); break;
    case K::kGear: base.gear_cmd = a.value; what = a.value > 0.5 ? "gear down" : "gear up"; break;
    case K::kAirbrake: base.airbrake_cmd_deg = a.value; what = "speed brakes " + core::FormatNumber(a.value); break;
    case K::kThrottle:
      crew->speed_hold.Disengage();
      crew->throttle_target = -1.0;
      base.throttle.fill(a.value);
      what = "pilot: throttles " + core::FormatNumber(a.value);
      break;
    case K::kSpeed: {
      crew->throttle_target = -1.0;  // the speed hold has the throttles now
      const double keas = SpeedFor(crew->sc, a.value);
      if (!crew->speed_hold.active()) crew->speed_hold.Engage(keas, base.throttle[0]);
      crew->speed_hold.SetSpeed(keas);
      what = "pilot: speed " + core::FormatNumber(std::round(keas * 10.0) / 10.0) + " KEAS";
      if (keas != a.value) what += " (" + core::FormatNumber(a.value) + " at " + core::FormatNumber(crew->sc.pilot.speeds_at_weight_lbf) + " lbf)";
      break;
    }
    case K::kSpeedHoldOff: crew->speed_hold.Disengage(); what = "pilot: speed hold off"; break;
    case K::kPitchSwitch: ap.SetPitchSwitch(static_cast<int>(a.value)); what = "pitch command switch " + core::FormatNumber(a.value); break;
    case K::kRollSwitch: ap.SetRollSwitch(static_cast<int>(a.value)); what = "roll command switch " + core::FormatNumber(a.value); break;
    case K::kColumn: base.column_in = a.value; what = "column " + core::FormatNumber(a.value) + " in"; break;
    case K::kWheel: base.wheel_deg = a.value; what = "wheel " + core::FormatNumber(a.value) + " deg"; break;
    case K::kPedal: base.pedal_in = a.value; what = "pedal " + core::FormatNumber(a.value) + " in"; break;
    case K::kStabilizer: base.stabilizer_cmd_deg = a.value; what = "stabilizer trim to " + core::FormatNumber(a.value); break;
    case K::kEngineFail:
      base.engine_failed[static_cast<int>(a.value) - 1] = true;
      what = "engine " + core::FormatNumber(a.value) + " failed";
      if (pilot->EngineFailed(s.t_s, base)) {
        crew->Note(s.t_s, what);
        what = "pilot: rudder to centre the slip from " + core::FormatNumber(s.t_s + tables::autopilot::kEngineOutReactionTimeS) + " s";
      }
      break;
    case K::kGoAround: pilot->GoAround(s.t_s, s, crew); return;
    case K::kDescent: pilot->StartDescent(a, x[kAltitudeFt], -il.along_ft, s, crew); return;
  }
  crew->Note(s.t_s, what);
}

void ApplyLiveControls(double t, double dt, const LiveChanges& c, CrewState* crew) {
  Controls& base = crew->base;
  auto held = [](double v, Channel ch) { return tables::ClampTo(v, TravelOf(ch).lo, TravelOf(ch).hi); };
  if (c.column_in) base.column_in = held(*c.column_in, Channel::kColumn);
  if (c.wheel_deg) base.wheel_deg = held(*c.wheel_deg, Channel::kWheel);
  if (c.pedal_in) base.pedal_in = held(*c.pedal_in, Channel::kPedal);
  if (c.throttle) {
    if (crew->speed_hold.active()) crew->Note(t, "pilot: speed hold off (the throttles are taken by hand)");
    crew->speed_hold.Disengage();
    crew->throttle_target = -1.0;
    for (int e = 0; e < 4; ++e) base.throttle[e] = held((*c.throttle)[e], Channel::kThrottle);
  }
  if (c.flaps_deg && *c.flaps_deg != base.flap_cmd_deg) {
    base.flap_cmd_deg = held(*c.flaps_deg, Channel::kFlaps);
    crew->Note(t, "pilot: flaps " + core::FormatNumber(base.flap_cmd_deg));
  }
  if (c.gear && (*c.gear > 0.5) != (base.gear_cmd > 0.5)) {
    base.gear_cmd = *c.gear > 0.5 ? 1.0 : 0.0;
    crew->Note(t, base.gear_cmd > 0.5 ? "pilot: gear down" : "pilot: gear up");
  }
  if (c.airbrake_deg) base.airbrake_cmd_deg = held(*c.airbrake_deg, Channel::kAirbrake);
  if (c.stab_trim != 0) {
    namespace tc = b720::tables::controls;
    base.stabilizer_cmd_deg = held(base.stabilizer_cmd_deg + (c.stab_trim > 0 ? -1.0 : 1.0) * tc::kStabilizerTrimRateDegps * dt, Channel::kStabilizer);
  }
  if (c.stabilizer_deg && *c.stabilizer_deg != base.stabilizer_cmd_deg) {
    base.stabilizer_cmd_deg = held(*c.stabilizer_deg, Channel::kStabilizer);
    ++crew->trim_wheel_moves_unlogged;
  }
  // A moving wheel is a move a packet (28k log lines in 3 s): logged once an interval, the last
  // position told when it rests.
  if (crew->trim_wheel_moves_unlogged > 0 && t - crew->trim_wheel_note_t_s >= tables::common::kLiveLogIntervalS) {
    const long more = crew->trim_wheel_moves_unlogged - 1;
    crew->Note(t, "pilot: stabilizer trim wheel to " + core::FormatNumber(base.stabilizer_cmd_deg) + " deg" +
                      (more > 0 ? " (" + std::to_string(more) + " moves before it not logged)" : ""));
    crew->trim_wheel_note_t_s = t;
    crew->trim_wheel_moves_unlogged = 0;
  }
  for (const std::string& n : c.notes) crew->Note(t, n);
}

std::string ApplyLiveAction(double t, const EventAction& a, const autopilot::Sensors& s, const StateVector& x, const ils::IlsSignals& il,
                            CrewState* crew, ScenarioPilot* pilot) {
  std::string why;
  if (a.kind == EventAction::kSelect || a.kind == EventAction::kDeselect) {
    why = crew->ap.Select(a.selector, a.kind == EventAction::kSelect, s);
  } else if (a.kind == EventAction::kGoAround) {
    why = crew->ap.GoAround(s);
    if (why.empty()) pilot->GoAround(t, s, crew);
  } else {
    ApplyAction(a, s, x, il, crew, pilot);
  }
  if (!why.empty()) crew->Note(t, "panel: refused: " + why);
  return why;
}

}  // namespace b720::sim
