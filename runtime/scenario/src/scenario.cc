// SPDX-License-Identifier: MIT
#include "b720/scenario/scenario.h"
#include "b720/scenario/event_names.h"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cstdlib>
#include <fstream>
#include <map>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "b720/scenario/yaml_read.h"

#include "b720/aircraft/mass_properties.h"
#include "b720/engine/engines.h"
#include "b720/model/aircraft_model.h"
#include "b720/core/rigid_body.h"
#include "b720/core/format.h"
#include "b720/core/read_file.h"
#include "b720/core/utf8.h"
#include "b720/tables/aircraft/envelope_constants.h"
#include "b720/tables/aircraft/mass_constants.h"
#include "b720/tables/aero/lift_constants.h"
#include "b720/tables/common/run_limits_constants.h"
#include "b720/tables/common/scenario_limits_constants.h"
#include "b720/tables/autopilot/pilot_aid_constants.h"
#include "b720/tables/controls/aileron_constants.h"
#include "b720/tables/controls/elevator_constants.h"
#include "b720/tables/controls/rudder_constants.h"
#include "b720/tables/controls/spoiler_constants.h"
#include "b720/ground/airframe.h"
#include "b720/ground/gear.h"
#include "b720/tables/ground/gear_constants.h"
#include "b720/tables/support.h"
#include "b720/core/units.h"

namespace b720::sim {
namespace {

using namespace b720::eom;
namespace lim = b720::tables::common;  // the loader's ranges and defaults (tables/common/scenario_limits.yaml)
namespace ta = b720::tables::aero;
namespace tc = b720::tables::controls;
namespace te = b720::tables::aircraft;
using units::DegToRad;

using yamlread::Fail;
using yamlread::Keys;
using yamlread::ParseNumber;
using yamlread::Throw;



double Num(const YAML::Node& parent, const std::string& key, double lo, double hi, std::optional<double> def = std::nullopt) {
  const YAML::Node n = parent[key];
  if (!n) {
    if (def) return *def;
    Throw(parent, key, "missing required key '" + key + "'");
  }
  double v = 0.0;
  if (!n.IsScalar() || !ParseNumber(n.Scalar(), &v) || !std::isfinite(v)) {
    Throw(n, key, "'" + key + "' must be a finite number" + (n.IsScalar() ? " (got '" + n.Scalar() + "')" : ""));
  }
  // A number is a plain YAML scalar: "5" or !!str 5 is text that merely looks like one.
  if (n.Tag() != "?") Throw(n, key, "'" + key + "' must be a plain YAML number, not quoted or tagged (got '" + n.Scalar() + "')");
  if (!std::isfinite(v) || v < lo || v > hi) {
    Throw(n, key, "'" + key + "' = " + n.as<std::string>() + " is outside [" + core::FormatShortest(lo) + ", " + core::FormatShortest(hi) + "]");
  }
  return v;
}

/// A whole number in [lo, hi] (Num's checks, and no fraction).
int Int(const YAML::Node& parent, const std::string& key, int lo, int hi, std::optional<int> def = std::nullopt) {
  const double v = Num(parent, key, lo, hi, def ? std::optional<double>(*def) : std::nullopt);
  if (v != std::floor(v)) Throw(parent[key], key, "'" + key + "' must be a whole number (got '" + parent[key].Scalar() + "')");
  return static_cast<int>(v);
}

// A time this close to a step (in steps: 1e-6 of one) is on it; it absorbs only the rounding of
// the decimal text (0.07 s x 100 Hz = 7.000000000000001).
constexpr double kOnStepTolerance = 1e-6;

/// Refuses a time between two integration steps: the run looks at events, inputs and gusts at
/// t = k / rate_hz only, so such a time would silently mean "the next step" (README, Scenarios).
void OnStep(const YAML::Node& n, const std::string& key, double t_s, const Scenario& sc) {
  const double steps = t_s * sc.rate_hz;
  if (std::fabs(steps - std::round(steps)) <= kOnStepTolerance) return;
  Throw(n, key, "'" + key + "' = " + n.Scalar() + " s falls between integration steps (rate_hz " + core::FormatShortest(sc.rate_hz) + ": one every " +
                    core::FormatShortest(1.0 / sc.rate_hz) + " s); give " + core::FormatShortest(std::floor(steps) / sc.rate_hz) + " or " + core::FormatShortest(std::ceil(steps) / sc.rate_hz));
}

/// Refuses a list longer than its tables/common/run_limits.yaml bound.
void AtMost(const YAML::Node& n, const std::string& what, double max, const char* id) {
  if (static_cast<double>(n.size()) <= max) return;
  Throw(n, what, what + " lists " + std::to_string(n.size()) + " entries, more than the " + core::FormatShortest(max) + " allowed (tables/common/run_limits.yaml " +
                     id + ")");
}

std::string Str(const YAML::Node& parent, const std::string& key, const std::set<std::string>& allowed, const std::string& def) {
  const YAML::Node n = parent[key];
  if (!n) return def;
  if (!n.IsScalar()) Throw(n, key, "'" + key + "' must be a string");
  const std::string v = n.as<std::string>();
  if (!allowed.empty() && !allowed.count(v)) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    Throw(n, key, "'" + key + "' = '" + v + "' is not one of " + list);
  }
  return v;
}

bool GearDown(const YAML::Node& parent) { return Str(parent, "gear", {"up", "down"}, "up") == "down"; }

/// initial.{trim,state}.weight_lbf / cg_mac: the run's loading, inside mass.yaml's envelope.
void ParseLoading(const YAML::Node& n, Scenario* sc) {
  namespace tm = b720::tables::aircraft;
  const double w = Num(n, "weight_lbf", 0.0, lim::kScenarioWeightMaxLbf, tm::kGrossWeightLbf);
  const double cg = Num(n, "cg_mac", -lim::kScenarioCgMax, lim::kScenarioCgMax, tm::kCgPosition);
  const std::string why = aircraft::CheckLoading(w, cg);
  if (!why.empty()) {
    const bool weight_bad = !(w >= tm::kWeightMinLbf && w <= tm::kWeightMaxLbf);
    const char* key = weight_bad ? "weight_lbf" : "cg_mac";
    Throw(n[key], key, why);
  }
  sc->options.mass = aircraft::MakeMassProperties(w, cg);
}

/// failed_engines: [N, ...] (1 left outboard .. 4 right outboard): fuel cut from the start.
std::array<bool, 4> ParseFailedEngines(const YAML::Node& parent) {
  std::array<bool, 4> failed{false, false, false, false};
  const YAML::Node n = parent["failed_engines"];
  if (!n) return failed;
  if (!n.IsSequence()) Throw(n, "failed_engines", "failed_engines is a list of engine numbers 1..4");
  for (const auto& e : n) {
    double v = 0.0;
    if (!e.IsScalar() || e.Tag() != "?" || !ParseNumber(e.Scalar(), &v) || !(v >= 1.0 && v <= lim::kScenarioEngineCount && v == std::floor(v))) {
      Throw(e, "failed_engines", "engine numbers are 1 (left outboard) .. 4 (right outboard)");
    }
    const int i = static_cast<int>(v) - 1;
    if (failed[i]) Throw(e, "failed_engines", "engine " + e.Scalar() + " is listed twice");
    failed[i] = true;
  }
  if (failed[0] && failed[1] && failed[2] && failed[3]) Throw(n, "failed_engines", "all four engines failed: nothing to trim or fly with");
  return failed;
}

void ParseTrim(const YAML::Node& n, Scenario* sc) {
  Keys(n, "initial.trim", {"altitude_ft", "mach", "keas", "flaps_deg", "gear", "gamma_deg", "bank_deg", "heading_deg", "trim_with", "stabilizer_deg",
                                "weight_lbf", "cg_mac", "failed_engines"});
  TrimRequest& t = sc->trim;
  t.altitude_ft = Num(n, "altitude_ft", lim::kScenarioAltitudeMinFt, lim::kScenarioAltitudeMaxFt);
  if (n["mach"] && n["keas"]) Throw(n, "keas", "give mach or keas, not both");
  if (n["keas"]) t.keas = Num(n, "keas", lim::kScenarioKeasMinKt, lim::kScenarioKeasMaxKt);
  else t.mach = Num(n, "mach", lim::kScenarioMachMin, lim::kScenarioMachMax);
  t.flaps_deg = Num(n, "flaps_deg", te::kEnvelopeFlapMinDeg, te::kEnvelopeFlapMaxDeg, 0.0);
  t.gear_down = GearDown(n);
  t.gamma_deg = Num(n, "gamma_deg", -lim::kScenarioGammaMaxDeg, lim::kScenarioGammaMaxDeg, 0.0);
  t.bank_deg = Num(n, "bank_deg", -lim::kScenarioBankMaxDeg, lim::kScenarioBankMaxDeg, 0.0);
  t.heading_deg = Num(n, "heading_deg", -lim::kScenarioHeadingMaxDeg, lim::kScenarioHeadingMaxDeg, 0.0);
  t.pitch_trim = Str(n, "trim_with", {"stabilizer", "elevator"}, "stabilizer") == "elevator" ? PitchTrim::kElevator : PitchTrim::kStabilizer;
  t.fixed_stabilizer_deg = Num(n, "stabilizer_deg", tc::kStabilizerMinDeg, tc::kStabilizerMaxDeg, ta::kStabilizerReferenceDeg);
  ParseLoading(n, sc);
  t.engine_failed = ParseFailedEngines(n);
  sc->trimmed = true;
}

void ParseState(const YAML::Node& n, Scenario* sc) {
  // The report's Table 3 list, one key per item.
  Keys(n, "initial.state", {"gear", "flaps_deg", "speed_brake_deg", "altitude_ft", "airspeed_kt", "p_degps", "q_degps", "r_degps",
                            "alpha_deg", "beta_deg", "phi_deg", "theta_deg", "psi_deg", "thrust_lbf", "elevator_deg", "stabilizer_deg",
                            "aileron_deg", "rudder_deg", "weight_lbf", "cg_mac", "failed_engines"});
  StateVector& x = sc->x0;
  x.fill(0.0);
  x[kTrueAirspeedFps] = units::KtToFps(Num(n, "airspeed_kt", lim::kScenarioAirspeedMinKt, lim::kScenarioAirspeedMaxKt));
  x[kAlphaRad] = DegToRad(Num(n, "alpha_deg", lim::kScenarioAlphaMinDeg, lim::kScenarioAlphaMaxDeg));
  x[kBetaRad] = DegToRad(Num(n, "beta_deg", -lim::kScenarioBetaMaxDeg, lim::kScenarioBetaMaxDeg, 0.0));
  x[kPRadps] = DegToRad(Num(n, "p_degps", -lim::kScenarioBodyRateMaxDegps, lim::kScenarioBodyRateMaxDegps, 0.0));
  x[kQRadps] = DegToRad(Num(n, "q_degps", -lim::kScenarioBodyRateMaxDegps, lim::kScenarioBodyRateMaxDegps, 0.0));
  x[kRRadps] = DegToRad(Num(n, "r_degps", -lim::kScenarioBodyRateMaxDegps, lim::kScenarioBodyRateMaxDegps, 0.0));
  x[kPhiRad] = DegToRad(Num(n, "phi_deg", -lim::kScenarioRollMaxDeg, lim::kScenarioRollMaxDeg, 0.0));
  x[kThetaRad] = DegToRad(Num(n, "theta_deg", -lim::kScenarioPitchMaxDeg, lim::kScenarioPitchMaxDeg));
  x[kPsiRad] = DegToRad(Num(n, "psi_deg", -lim::kScenarioHeadingMaxDeg, lim::kScenarioHeadingMaxDeg, 0.0));
  x[kAltitudeFt] = Num(n, "altitude_ft", lim::kScenarioAltitudeMinFt, lim::kScenarioAltitudeMaxFt);
  x[kFlapDeg] = Num(n, "flaps_deg", te::kEnvelopeFlapMinDeg, te::kEnvelopeFlapMaxDeg, 0.0);
  x[kGear] = GearDown(n) ? 1.0 : 0.0;
  x[kAirbrakeDeg] = Num(n, "speed_brake_deg", 0.0, tc::kAirbrakeMaxDeg, 0.0);
  x[kLeFlap] = ScheduledLeFlap(x[kFlapDeg]);
  x[kStabilizerDeg] = Num(n, "stabilizer_deg", tc::kStabilizerMinDeg, tc::kStabilizerMaxDeg, ta::kStabilizerReferenceDeg);
  const YAML::Node t = n["thrust_lbf"];
  if (!t) Throw(n, "thrust_lbf", "missing required key 'thrust_lbf' (one value for all engines, or a list of four)");
  std::array<double, 4> thr{};
  if (t.IsSequence()) {
    if (t.size() != 4) Throw(t, "thrust_lbf", "thrust_lbf lists one value per engine (four)");
    for (int i = 0; i < 4; ++i) {
      if (!t[i].IsScalar() || !ParseNumber(t[i].Scalar(), &thr[i]) || t[i].Tag() != "?") {
        Throw(t[i], "thrust_lbf", "thrust_lbf values must be plain YAML numbers");
      }
    }
  } else {
    thr.fill(Num(n, "thrust_lbf", 0.0, lim::kScenarioThrustMaxLbf));
  }
  Controls& u = sc->u0;
  for (int i = 0; i < 4; ++i) {
    if (!(thr[i] >= 0.0 && thr[i] <= lim::kScenarioThrustMaxLbf)) Throw(t, "thrust_lbf", "thrust must be within [0, " + core::FormatShortest(lim::kScenarioThrustMaxLbf) + "] lbf");
    x[kThrust1Lbf + i] = thr[i];
  }
  u.elevator_deg = Num(n, "elevator_deg", tc::kElevatorUpLimitDeg, tc::kElevatorDownLimitDeg, 0.0);
  // The state's aileron is the inboard one (eom::Controls): its stop, as TravelOf(kAileron).
  u.aileron_deg = Num(n, "aileron_deg", -tc::kAileronInboardStopDeg, tc::kAileronInboardStopDeg, 0.0);
  u.rudder_deg = Num(n, "rudder_deg", -tc::kRudderLimitDeg, tc::kRudderLimitDeg, 0.0);
  u.stabilizer_cmd_deg = x[kStabilizerDeg];
  u.flap_cmd_deg = x[kFlapDeg];
  u.gear_cmd = x[kGear];
  u.airbrake_cmd_deg = x[kAirbrakeDeg];
  ParseLoading(n, sc);
  u.engine_failed = ParseFailedEngines(n);
  sc->trimmed = false;
}

Channel ParseChannel(const YAML::Node& n) {
  static const std::map<std::string, Channel> kMap = {
      {"elevator_deg", Channel::kElevator}, {"stabilizer_deg", Channel::kStabilizer}, {"aileron_deg", Channel::kAileron},
      {"rudder_deg", Channel::kRudder},     {"spoiler_deg", Channel::kSpoiler},       {"airbrake_deg", Channel::kAirbrake},
      {"throttle", Channel::kThrottle},     {"flaps_deg", Channel::kFlaps},           {"gear", Channel::kGear},
      {"column_in", Channel::kColumn},      {"wheel_deg", Channel::kWheel},           {"pedal_in", Channel::kPedal}};
  std::set<std::string> names;
  for (const auto& kv : kMap) names.insert(kv.first);
  return kMap.at(Str(n, "channel", names, ""));
}

void ParseInputs(const YAML::Node& n, Scenario* sc) {
  if (!n.IsSequence()) Throw(n, "inputs", "inputs must be a list");
  AtMost(n, "inputs", tables::common::kScenarioInputsMax, "scenario_inputs_max");
  for (const auto& e : n) {
    Keys(e, "an input", {"channel", "shape", "engine", "start_s", "duration_s", "amplitude", "to"});
    if (!e["channel"]) Throw(e, "channel", "input has no 'channel'");
    InputEvent ev{};
    ev.channel = ParseChannel(e);
    const std::string shape = Str(e, "shape", {"step", "ramp", "doublet"}, "");
    if (shape.empty()) Throw(e, "shape", "input has no 'shape' (step, ramp or doublet)");
    ev.shape = shape == "step" ? Shape::kStep : (shape == "ramp" ? Shape::kRamp : Shape::kDoublet);
    ev.engine = Int(e, "engine", 0, static_cast<int>(lim::kScenarioEngineCount), 0);
    if (e["engine"] && ev.channel != Channel::kThrottle) Throw(e["engine"], "engine", "'engine' applies to the throttle channel only");
    ev.start_s = Num(e, "start_s", 0.0, lim::kScenarioEventTimeMaxS);
    if (ev.start_s > sc->duration_s) Throw(e["start_s"], "start_s", "input starts after the end of the run");
    OnStep(e["start_s"], "start_s", ev.start_s, *sc);
    ev.duration_s = Num(e, "duration_s", 0.0, lim::kScenarioEventTimeMaxS, 0.0);
    if (e["duration_s"]) OnStep(e["duration_s"], "duration_s", ev.duration_s, *sc);
    if (ev.shape != Shape::kStep && !(ev.duration_s > 0.0)) Throw(e, "duration_s", "ramp and doublet need duration_s > 0");
    if (e["to"]) {
      if (ev.shape == Shape::kDoublet) Throw(e["to"], "to", "a doublet takes 'amplitude', not 'to'");
      if (e["amplitude"]) Throw(e["to"], "to", "give 'amplitude' (change) or 'to' (target), not both");
      // A target beyond the control's travel is a constant the aircraft cannot take: refused.
      const Travel tr = TravelOf(ev.channel);
      ev.to = Num(e, "to", tr.lo, tr.hi);
    } else {
      ev.amplitude = Num(e, "amplitude", -lim::kScenarioInputAmplitudeMax, lim::kScenarioInputAmplitudeMax);
    }
    sc->inputs.push_back(ev);
  }
}

/// A control setting inside its travel (TravelOf): the one home of those limits.
double NumIn(const YAML::Node& parent, const std::string& key, Channel c) {
  const Travel tr = TravelOf(c);
  return Num(parent, key, tr.lo, tr.hi);
}

void ParseEvents(const YAML::Node& n, Scenario* sc) {
  if (!n.IsSequence()) Throw(n, "events", "events must be a list");
  AtMost(n, "events", tables::common::kScenarioEventsMax, "scenario_events_max");
  std::map<std::string, int> named;
  for (const auto& e : n) {
    Keys(e, "an event", {"name", "after", "when", "do"});
    if (!e["do"]) Throw(e, "do", "an event needs 'do'");
    if (!e["when"] && !e["after"]) Throw(e, "when", "an event needs 'when', 'after' or both");
    ScenarioEvent ev;
    ev.line = e.Mark().line + 1;
    if (e["name"]) {
      ev.name = Str(e, "name", {}, "");
      if (ev.name.empty()) Throw(e["name"], "name", "an event name must not be empty");
      if (named.count(ev.name)) Throw(e["name"], "name", "event name '" + ev.name + "' is used twice");
    }
    if (e["after"]) {
      const YAML::Node af = e["after"];
      std::string target;
      if (af.IsMap()) {
        Keys(af, "event.after", {"event", "delay_s"});
        if (!af["event"]) Throw(af, "event", "event.after needs 'event' (the name of an earlier event)");
        target = Str(af, "event", {}, "");
        ev.after_delay_s = Num(af, "delay_s", 0.0, lim::kScenarioEventTimeMaxS, 0.0);
        if (af["delay_s"]) OnStep(af["delay_s"], "delay_s", ev.after_delay_s, *sc);
      } else {
        target = Str(e, "after", {}, "");
      }
      const auto it = named.find(target);
      if (it == named.end()) Throw(af, "after", "'" + target + "' is not the name of an earlier event");
      ev.after = it->second;
    }
    const int index = static_cast<int>(sc->events.size());
    if (!ev.name.empty()) named[ev.name] = index;
    ev.has_when = static_cast<bool>(e["when"]);
    const YAML::Node w = e["when"];
    if (!ev.has_when) {
      ev.when.kind = EventCondition::kTime;  // unused: fires after_delay_s after the event it follows
    } else {
    Keys(w, "event.when", {"t_s", "altitude_below_ft", "altitude_above_ft", "range_to_threshold_below_ft", "marker", "mode_engaged"});
    if (w.size() != 1) Throw(w, "when", "event.when takes exactly one condition");
    if (w["t_s"]) {
      ev.when = {EventCondition::kTime, Num(w, "t_s", 0.0, sc->duration_s)};
      OnStep(w["t_s"], "t_s", ev.when.value, *sc);
    }
    else if (w["altitude_below_ft"]) ev.when = {EventCondition::kAltitudeBelow, Num(w, "altitude_below_ft", lim::kScenarioAltitudeMinFt, lim::kScenarioAltitudeMaxFt)};
    else if (w["altitude_above_ft"]) ev.when = {EventCondition::kAltitudeAbove, Num(w, "altitude_above_ft", lim::kScenarioAltitudeMinFt, lim::kScenarioAltitudeMaxFt)};
    else if (w["range_to_threshold_below_ft"]) ev.when = {EventCondition::kRangeBelow, Num(w, "range_to_threshold_below_ft", 0.0, lim::kScenarioRangeMaxFt)};
    else if (w["marker"]) {
      const std::string m = Str(w, "marker", {"outer", "middle", "inner"}, "");
      ev.when.kind = EventCondition::kMarker;
      ev.when.marker = m == "outer" ? ils::Marker::kOuter : (m == "middle" ? ils::Marker::kMiddle : ils::Marker::kInner);
    } else {
      ev.when.kind = EventCondition::kModeEngaged;
      // Str refuses a name the table lacks, with the file, line and the names it takes.
      ev.when.mode = *FromName(kEngagedModeNames, Str(w, "mode_engaged", NameSet(kEngagedModeNames), ""));
    }
    }
    const YAML::Node d = e["do"];
    if (!d.IsSequence()) Throw(d, "do", "event.do is a list of actions");
    for (const auto& a : d) {
      Keys(a, "an event action", {"engage", "disengage", "select", "deselect", "flaps_deg", "gear", "airbrake_deg", "throttle",
                                  "speed_keas", "speed_hold", "pitch_switch", "roll_switch", "column_in", "wheel_deg", "pedal_in",
                                  "stabilizer_deg", "engine_fail", "go_around", "descent"});
      if (a.size() != 1) Throw(a, "do", "each action is one key");
      const std::string k = a.begin()->first.as<std::string>();
      EventAction act{};
      auto names = [&](const std::set<std::string>& allowed) {
        const YAML::Node v = a[k];
        std::vector<std::string> out;
        if (v.IsSequence()) for (const auto& x : v) out.push_back(x.as<std::string>());
        else out.push_back(v.as<std::string>());
        for (const auto& o : out) {
          if (!allowed.count(o)) Throw(v, k, "'" + o + "' is not a valid " + k + " argument");
        }
        return out;
      };
      // names() refuses a name the table lacks, located: what remains resolves.
      if (k == "engage" || k == "disengage") {
        for (const auto& c : names(NameSet(kApChannelNames))) {
          EventAction ea{k == "engage" ? EventAction::kEngage : EventAction::kDisengage};
          ea.channel = *FromName(kApChannelNames, c);
          ev.actions.push_back(ea);
        }
        continue;
      }
      if (k == "select" || k == "deselect") {
        for (const auto& c : names(NameSet(kSelectorNames))) {
          EventAction ea{k == "select" ? EventAction::kSelect : EventAction::kDeselect};
          ea.selector = *FromName(kSelectorNames, c);
          ev.actions.push_back(ea);
        }
        continue;
      }
      if (k == "go_around") {
        if (!a[k].IsScalar() || a[k].as<std::string>() != "true") Throw(a[k], k, "go_around takes true");
        act = {EventAction::kGoAround, 0.0};
      } else if (k == "descent") {
        const YAML::Node dn = a[k];
        Keys(dn, "descent", {"to_altitude_ft", "at_range_ft"});
        if (!dn["to_altitude_ft"] || !dn["at_range_ft"]) Throw(dn, k, "descent needs to_altitude_ft and at_range_ft");
        act = {EventAction::kDescent, Num(dn, "to_altitude_ft", lim::kScenarioAltitudeMinFt, lim::kScenarioAltitudeMaxFt), Num(dn, "at_range_ft", 0.0, lim::kScenarioRangeMaxFt)};
      } else if (k == "gear") {
        act = {EventAction::kGear, Str(a, "gear", {"up", "down"}, "") == "down" ? 1.0 : 0.0};
      } else if (k == "speed_hold") {
        Str(a, "speed_hold", {"off"}, "");
        act = {EventAction::kSpeedHoldOff, 0.0};
      } else if (k == "flaps_deg") act = {EventAction::kFlaps, NumIn(a, k, Channel::kFlaps)};
      else if (k == "airbrake_deg") act = {EventAction::kAirbrake, NumIn(a, k, Channel::kAirbrake)};
      else if (k == "throttle") act = {EventAction::kThrottle, NumIn(a, k, Channel::kThrottle)};
      else if (k == "speed_keas") act = {EventAction::kSpeed, Num(a, k, lim::kScenarioSpeedCommandMinKt, lim::kScenarioSpeedCommandMaxKt)};
      else if (k == "pitch_switch") act = {EventAction::kPitchSwitch, static_cast<double>(Int(a, k, -1, 1))};  // -1, 0, +1
      else if (k == "roll_switch") act = {EventAction::kRollSwitch, static_cast<double>(Int(a, k, -1, 1))};
      else if (k == "column_in") act = {EventAction::kColumn, NumIn(a, k, Channel::kColumn)};
      else if (k == "wheel_deg") act = {EventAction::kWheel, NumIn(a, k, Channel::kWheel)};
      else if (k == "pedal_in") act = {EventAction::kPedal, NumIn(a, k, Channel::kPedal)};
      else if (k == "engine_fail") {
        const double n_eng = Num(a, k, 1.0, lim::kScenarioEngineCount);
        if (n_eng != std::floor(n_eng)) Throw(a[k], k, "engine_fail takes an engine number 1..4");
        act = {EventAction::kEngineFail, n_eng};
      }
      else act = {EventAction::kStabilizer, NumIn(a, k, Channel::kStabilizer)};
      ev.actions.push_back(act);
    }
    sc->events.push_back(ev);
  }
}

/// environment.wind_shear: the steady wind becomes the wind at reference_height_ft, with the
/// MIL-F-8785C 3.7.3 log profile or a power law below and above it (environment/wind_field.h).
void ParseShear(const YAML::Node& n, environment::WindShear* s) {
  Keys(n, "environment.wind_shear", {"model", "reference_height_ft", "z0_ft", "exponent"});
  const std::string model = Str(n, "model", {"log", "power_law"}, "");
  if (model.empty()) Throw(n, "model", "wind_shear needs 'model' (log or power_law)");
  s->model = model == "log" ? environment::WindShear::Model::kLog : environment::WindShear::Model::kPowerLaw;
  s->reference_height_ft = Num(n, "reference_height_ft", lim::kScenarioShearReferenceHeightMinFt, lim::kScenarioShearReferenceHeightMaxFt, s->reference_height_ft);
  if (n["z0_ft"] && model != "log") Throw(n["z0_ft"], "z0_ft", "z0_ft belongs to the log profile");
  if (n["exponent"] && model != "power_law") Throw(n["exponent"], "exponent", "exponent belongs to the power_law profile");
  s->z0_ft = Num(n, "z0_ft", lim::kScenarioShearZ0MinFt, lim::kScenarioShearZ0MaxFt, s->z0_ft);
  s->exponent = Num(n, "exponent", lim::kScenarioShearExponentMin, 1.0, s->exponent);
}

/// environment.microburst: the Oseguera-Bowles downburst (environment/wind_field.h).
void ParseMicroburst(const YAML::Node& n, environment::Microburst* m) {
  Keys(n, "environment.microburst", {"center_north_ft", "center_east_ft", "radius_ft", "max_outflow_kt", "altitude_of_max_ft"});
  m->on = true;
  m->center_north_ft = Num(n, "center_north_ft", -lim::kScenarioPositionMaxFt, lim::kScenarioPositionMaxFt);
  m->center_east_ft = Num(n, "center_east_ft", -lim::kScenarioPositionMaxFt, lim::kScenarioPositionMaxFt);
  m->radius_ft = Num(n, "radius_ft", lim::kScenarioMicroburstRadiusMinFt, lim::kScenarioMicroburstRadiusMaxFt, m->radius_ft);
  m->max_outflow_kt = Num(n, "max_outflow_kt", 0.0, lim::kScenarioMicroburstOutflowMaxKt, m->max_outflow_kt);
  m->altitude_of_max_ft = Num(n, "altitude_of_max_ft", lim::kScenarioMicroburstAltitudeOfMaxMinFt, lim::kScenarioMicroburstAltitudeOfMaxMaxFt, m->altitude_of_max_ft);
}

/// environment.turbulence: {model: dryden, intensity: light | moderate | severe, seed: N} or
/// explicit w20_kt (low-altitude wind at 20 ft) or sigma_fps (every linear component).
void ParseTurbulence(const YAML::Node& n, environment::TurbulenceSpec* t) {
  Keys(n, "environment.turbulence", {"model", "intensity", "w20_kt", "sigma_fps", "seed"});
  if (Str(n, "model", {"dryden"}, "").empty()) Throw(n, "model", "turbulence needs 'model: dryden'");
  t->on = true;
  const int given = (n["intensity"] ? 1 : 0) + (n["w20_kt"] ? 1 : 0) + (n["sigma_fps"] ? 1 : 0);
  if (given != 1) Throw(n, "intensity", "turbulence takes exactly one of intensity, w20_kt or sigma_fps");
  if (n["intensity"]) {
    const std::string i = Str(n, "intensity", {"light", "moderate", "severe"}, "");
    using I = environment::TurbulenceSpec::Intensity;
    t->intensity = i == "light" ? I::kLight : (i == "moderate" ? I::kModerate : I::kSevere);
  }
  if (n["w20_kt"]) t->w20_kt = Num(n, "w20_kt", 0.0, lim::kScenarioWindSpeedMaxKt);
  if (n["sigma_fps"]) t->sigma_fps = Num(n, "sigma_fps", 0.0, lim::kScenarioTurbulenceSigmaMaxFps);
  // The seed is read as an integer (a double would merge seeds above 2^53): 0 .. 2^64 - 1.
  if (const YAML::Node sn = n["seed"]) {
    const std::string text = sn.IsScalar() && sn.Tag() == "?" ? sn.Scalar() : std::string();
    std::uint64_t v = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size()) {
      Throw(sn, "seed", "seed must be a whole number from 0 to 18446744073709551615" + (text.empty() ? std::string() : " (got '" + text + "')"));
    }
    t->seed = v;
  }
}

/// environment.gusts: [{t_s | altitude_below_ft, axis: u|v|w, amplitude_kt, length_ft}].
void ParseGusts(const YAML::Node& n, Scenario* sc) {
  if (!n.IsSequence()) Throw(n, "gusts", "gusts must be a list");
  AtMost(n, "gusts", tables::common::kScenarioGustsMax, "scenario_gusts_max");  // GustSet's fixed storage
  for (const auto& g : n) {
    Keys(g, "a gust", {"t_s", "altitude_below_ft", "axis", "amplitude_kt", "length_ft", "shape"});
    environment::DiscreteGust d;
    if (g["t_s"] && g["altitude_below_ft"]) Throw(g, "t_s", "a gust starts at t_s or altitude_below_ft, not both");
    if (g["t_s"]) {
      d.trigger = environment::DiscreteGust::Trigger::kTime;
      d.t_s = Num(g, "t_s", 0.0, sc->duration_s);
      OnStep(g["t_s"], "t_s", d.t_s, *sc);
    } else if (g["altitude_below_ft"]) {
      d.trigger = environment::DiscreteGust::Trigger::kAltitudeBelow;
      d.altitude_ft = Num(g, "altitude_below_ft", 0.0, lim::kScenarioAltitudeMaxFt);
    } else {
      Throw(g, "t_s", "a gust needs t_s or altitude_below_ft");
    }
    const std::string axis = Str(g, "axis", {"u", "v", "w"}, "");
    if (axis.empty()) Throw(g, "axis", "a gust needs 'axis' (u, v or w)");
    d.axis = axis == "u" ? 0 : (axis == "v" ? 1 : 2);
    d.amplitude_fps = units::KtToFps(Num(g, "amplitude_kt", -lim::kScenarioGustAmplitudeMaxKt, lim::kScenarioGustAmplitudeMaxKt));
    d.length_ft = Num(g, "length_ft", lim::kScenarioGustLengthMinFt, lim::kScenarioGustLengthMaxFt);
    d.shape = Str(g, "shape", {"ramp", "pulse"}, "ramp") == "ramp" ? environment::DiscreteGust::Shape::kRamp : environment::DiscreteGust::Shape::kPulse;
    sc->gusts.push_back(d);
  }
}

void ParseTolerances(const YAML::Node& n, Scenario* sc) {
  if (!n.IsMap()) Throw(n, "golden", "golden must be a mapping of column -> {abs, rel}");
  for (const auto& kv : n) {
    Keys(kv.second, "a golden tolerance", {"abs", "rel"});
    ColumnTolerance t;
    t.abs = Num(kv.second, "abs", 0.0, lim::kScenarioToleranceAbsMax, 0.0);
    t.rel = Num(kv.second, "rel", 0.0, 1.0, 0.0);
    sc->tolerances[kv.first.as<std::string>()] = t;
  }
}

}  // namespace

std::string ScenarioError::Format() const {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: " + message + (key.empty() ? "" : " [key: " + key + "]");
}

std::optional<Scenario> LoadScenario(const std::string& path, ScenarioError* err) {
  err->file = path;
  // Bounded: a file past kMaxScenarioBytes is read one byte past it, which LoadScenarioText refuses.
  std::string text;
  const core::ReadResult r = core::ReadFileBounded(path, kMaxScenarioBytes, &text);
  if (r.status == core::ReadStatus::kUnreadable || r.status == core::ReadStatus::kDirectory) {
    err->message = r.status == core::ReadStatus::kDirectory ? "is a directory" : "cannot read the file";
    return std::nullopt;
  }
  return LoadScenarioText(text, path, err);
}

std::optional<Scenario> LoadScenarioText(const std::string& text, const std::string& path, ScenarioError* err) {
  err->file = path;
  if (text.size() > kMaxScenarioBytes) {
    err->line = err->column = 1;
    err->message = "scenario is larger than 4 MiB";
    return std::nullopt;
  }
  if (const std::size_t bad = core::FirstInvalidUtf8(text); bad != std::string::npos) {
    err->line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(bad), '\n'));
    const std::size_t nl = text.rfind('\n', bad == 0 ? 0 : bad - 1);
    err->column = static_cast<int>(bad - (nl == std::string::npos || bad == 0 ? 0 : nl + 1)) + 1;
    err->message = "scenario is not valid UTF-8 (byte " + std::to_string(static_cast<unsigned char>(text[bad])) + ")";
    return std::nullopt;
  }
  try {
    return LoadScenarioNode(YAML::Load(text), path, err);
  } catch (const YAML::Exception& e) {
    err->line = std::max(1, e.mark.line + 1);
    err->column = std::max(1, e.mark.column + 1);
    err->message = "YAML: " + e.msg;
  }
  return std::nullopt;
}

std::optional<Scenario> LoadScenarioNode(const YAML::Node& root, const std::string& path, ScenarioError* err) {
  err->file = path;
  try {
    Scenario sc;
    sc.path = path;
    Keys(root, "the scenario", {"name", "description", "initial", "environment", "simulation", "inputs", "golden", "model", "pilot", "events"});
    // Unnamed, a run is known by its file's canonical path: the summary says the same however
    // the file was reached (./s.yaml, ../x/s.yaml, a symlink). Text with no file keeps its label.
    if (root["name"]) sc.name = Str(root, "name", {}, path);
    else if (char* real = ::realpath(path.c_str(), nullptr)) {
      sc.name = real;
      std::free(real);
    } else {
      sc.name = path;
    }
    if (root["simulation"]) {
      const YAML::Node s = root["simulation"];
      Keys(s, "simulation", {"duration_s", "rate_hz", "output_rate_hz", "integrator", "envelope", "controls", "stop"});
      const std::string stop = Str(s, "stop", {"touchdown", "stopped", "duration"}, "touchdown");
      sc.stop = stop == "touchdown" ? Scenario::StopAt::kTouchdown : (stop == "stopped" ? Scenario::StopAt::kStopped : Scenario::StopAt::kDuration);
      sc.cockpit = Str(s, "controls", {"direct", "cockpit"}, "direct") == "cockpit";
      sc.duration_s = Num(s, "duration_s", lim::kScenarioDurationMinS, lim::kScenarioDurationMaxS, lim::kScenarioDurationDefaultS);
      sc.rate_hz = Num(s, "rate_hz", 1.0, lim::kScenarioRateMaxHz, lim::kScenarioRateDefaultHz);
      sc.output_rate_hz = Num(s, "output_rate_hz", lim::kScenarioOutputRateMinHz, lim::kScenarioRateMaxHz, lim::kScenarioOutputRateDefaultHz);
      if (sc.output_rate_hz > sc.rate_hz) Throw(s["output_rate_hz"], "output_rate_hz", "output_rate_hz exceeds rate_hz");
      const double ratio = sc.rate_hz / sc.output_rate_hz;
      if (std::fabs(ratio - std::round(ratio)) > 1e-9) Throw(s["output_rate_hz"], "output_rate_hz", "rate_hz must be a whole multiple of output_rate_hz");
      // The run is a whole number of steps, at least one (a shorter duration would fly none).
      const YAML::Node dn = s["duration_s"] ? s["duration_s"] : s["rate_hz"];
      const std::string dkey = s["duration_s"] ? "duration_s" : "rate_hz";
      if (sc.duration_s * sc.rate_hz < 1.0 - kOnStepTolerance) {
        Throw(dn, dkey, "duration_s = " + core::FormatShortest(sc.duration_s) + " s is shorter than one integration step (" + core::FormatShortest(1.0 / sc.rate_hz) + " s at rate_hz " +
                            core::FormatShortest(sc.rate_hz) + ")");
      }
      if (s["duration_s"]) OnStep(dn, dkey, sc.duration_s, sc);
      else if (const double steps = sc.duration_s * sc.rate_hz; std::fabs(steps - std::round(steps)) > kOnStepTolerance) {
        Throw(dn, dkey, "the default duration_s = " + core::FormatShortest(sc.duration_s) + " s is not a whole number of steps at rate_hz " + core::FormatShortest(sc.rate_hz) + "; give duration_s");
      }
      sc.output_rate_line = (s["output_rate_hz"] ? s["output_rate_hz"] : s).Mark().line + 1;
      sc.output_rate_column = (s["output_rate_hz"] ? s["output_rate_hz"] : s).Mark().column + 1;
      ParseMethod(Str(s, "integrator", {"rk4", "rk2", "euler"}, "rk4"), &sc.method);
      sc.envelope_is_error = Str(s, "envelope", {"warn", "error"}, "warn") == "error";
    }
    if (!root["initial"]) Throw(root, "initial", "missing required key 'initial' (trim: or state:)");
    const YAML::Node ini = root["initial"];
    Keys(ini, "initial", {"trim", "state", "north_ft", "east_ft", "disturbance"});
    if (ini["disturbance"]) {
      const YAML::Node d = ini["disturbance"];
      Keys(d, "initial.disturbance", {"theta_deg", "psi_deg", "phi_deg", "h_ft", "east_ft", "north_ft"});
      sc.disturbance.theta_deg = Num(d, "theta_deg", -lim::kScenarioDisturbancePitchMaxDeg, lim::kScenarioDisturbancePitchMaxDeg, 0.0);
      sc.disturbance.psi_deg = Num(d, "psi_deg", -lim::kScenarioRollMaxDeg, lim::kScenarioRollMaxDeg, 0.0);
      sc.disturbance.phi_deg = Num(d, "phi_deg", -lim::kScenarioDisturbanceBankMaxDeg, lim::kScenarioDisturbanceBankMaxDeg, 0.0);
      sc.disturbance.h_ft = Num(d, "h_ft", -lim::kScenarioDisturbanceHeightMaxFt, lim::kScenarioDisturbanceHeightMaxFt, 0.0);
      sc.disturbance.east_ft = Num(d, "east_ft", -lim::kScenarioDisturbancePositionMaxFt, lim::kScenarioDisturbancePositionMaxFt, 0.0);
      sc.disturbance.north_ft = Num(d, "north_ft", -lim::kScenarioDisturbancePositionMaxFt, lim::kScenarioDisturbancePositionMaxFt, 0.0);
    }
    if (ini["trim"] && ini["state"]) Throw(ini, "initial", "give initial.trim or initial.state, not both");
    if (ini["trim"]) ParseTrim(ini["trim"], &sc);
    else if (ini["state"]) ParseState(ini["state"], &sc);
    else Throw(ini, "initial", "initial needs trim: or state:");
    const double north = Num(ini, "north_ft", -lim::kScenarioPositionMaxFt, lim::kScenarioPositionMaxFt, 0.0), east = Num(ini, "east_ft", -lim::kScenarioPositionMaxFt, lim::kScenarioPositionMaxFt, 0.0);
    if (root["environment"]) {
      const YAML::Node e = root["environment"];
      Keys(e, "environment", {"delta_t_degR", "isa_deviation_degC", "wind_from_deg", "wind_speed_kt", "vertical_wind_fps", "wind_shear",
                              "microburst", "gusts", "turbulence", "runway", "ils"});
      if (e["delta_t_degR"] && e["isa_deviation_degC"]) {
        Throw(e["isa_deviation_degC"], "isa_deviation_degC", "give isa_deviation_degC or delta_t_degR, not both (they are the same offset)");
      }
      sc.env.delta_t_degR = e["isa_deviation_degC"] ? units::DegCToDegR(Num(e, "isa_deviation_degC", -lim::kScenarioIsaDeviationMaxDegC, lim::kScenarioIsaDeviationMaxDegC))
                                                    : Num(e, "delta_t_degR", -lim::kScenarioDeltaTMaxDegR, lim::kScenarioDeltaTMaxDegR, 0.0);
      const double from_deg = Num(e, "wind_from_deg", -lim::kScenarioHeadingMaxDeg, lim::kScenarioHeadingMaxDeg, 0.0);
      const environment::SteadyWind wind = environment::SteadyWindFrom(from_deg, Num(e, "wind_speed_kt", 0.0, lim::kScenarioWindSpeedMaxKt, 0.0));
      sc.env.wind.steady_north_fps = wind.north_fps;
      sc.env.wind.steady_east_fps = wind.east_fps;
      // + up (an updraft), as a person states it; the field is NED.
      sc.env.wind.steady_down_fps = -Num(e, "vertical_wind_fps", -lim::kScenarioVerticalWindMaxFps, lim::kScenarioVerticalWindMaxFps, 0.0) + 0.0;
      if (e["wind_shear"]) ParseShear(e["wind_shear"], &sc.env.wind.shear);
      if (e["microburst"]) ParseMicroburst(e["microburst"], &sc.env.wind.microburst);
      if (e["gusts"]) ParseGusts(e["gusts"], &sc);
      if (e["turbulence"]) ParseTurbulence(e["turbulence"], &sc.turbulence);
      if (e["runway"]) {
        const YAML::Node r = e["runway"];
        Keys(r, "environment.runway", {"threshold_north_ft", "threshold_east_ft", "heading_deg", "elevation_ft", "length_ft", "width_ft"});
        sc.runway.length_ft = Num(r, "length_ft", lim::kScenarioRunwayLengthMinFt, lim::kScenarioRunwayLengthMaxFt, lim::kScenarioRunwayLengthDefaultFt);
        sc.runway.width_ft = Num(r, "width_ft", lim::kScenarioRunwayWidthMinFt, lim::kScenarioRunwayWidthMaxFt, lim::kScenarioRunwayWidthDefaultFt);
        sc.runway.threshold_north_ft = Num(r, "threshold_north_ft", -lim::kScenarioPositionMaxFt, lim::kScenarioPositionMaxFt, 0.0);
        sc.runway.threshold_east_ft = Num(r, "threshold_east_ft", -lim::kScenarioPositionMaxFt, lim::kScenarioPositionMaxFt, 0.0);
        sc.runway.heading_deg = Num(r, "heading_deg", 0.0, lim::kScenarioHeadingMaxDeg, 0.0);
        sc.runway.elevation_ft = Num(r, "elevation_ft", lim::kScenarioAltitudeMinFt, lim::kScenarioRunwayElevationMaxFt, 0.0);
      }
      if (e["ils"]) {
        // A localizer course beyond its half-width at the threshold, or a glide path off by more
        // than a third of its angle, is no longer an ILS a flight check would pass at all.
        const YAML::Node il = e["ils"];
        Keys(il, "environment.ils", {"localizer_offset_ft", "glideslope_angle_error_deg"});
        sc.runway.localizer_offset_ft = Num(il, "localizer_offset_ft", -lim::kScenarioLocalizerOffsetMaxFt, lim::kScenarioLocalizerOffsetMaxFt, 0.0);
        sc.runway.glideslope_angle_error_deg = Num(il, "glideslope_angle_error_deg", -lim::kScenarioGlideslopeAngleErrorMaxDeg, lim::kScenarioGlideslopeAngleErrorMaxDeg, 0.0);
      }
      sc.env.runway_elevation_ft = sc.runway.elevation_ft;
    }
    if (root["model"]) {
      const YAML::Node m = root["model"];
      Keys(m, "model", {"aerodynamics", "propulsion"});
      sc.options.aerodynamics = Str(m, "aerodynamics", {"on", "off"}, "on") == "on";
      sc.options.propulsion = Str(m, "propulsion", {"on", "off"}, "on") == "on";
    }
    if (root["inputs"]) ParseInputs(root["inputs"], &sc);
    if (root["pilot"]) {
      const YAML::Node p = root["pilot"];
      Keys(p, "pilot", {"speed_hold_keas", "speeds_at_weight_lbf", "engine_out_rudder", "decision_height", "decrab"});
      sc.pilot.engine_out_rudder = Str(p, "engine_out_rudder", {"on", "off"}, "on") == "on";
      if (p["speeds_at_weight_lbf"]) {
        namespace tm = b720::tables::aircraft;
        sc.pilot.speeds_at_weight_lbf = Num(p, "speeds_at_weight_lbf", tm::kWeightMinLbf, tm::kWeightMaxLbf);
      }
      if (p["speed_hold_keas"]) sc.speed_hold_keas = Num(p, "speed_hold_keas", lim::kScenarioSpeedCommandMinKt, lim::kScenarioSpeedCommandMaxKt);
      if (p["decision_height"]) {
        namespace tp = b720::tables::autopilot;
        const YAML::Node dh = p["decision_height"];
        Keys(dh, "pilot.decision_height", {"height_ft", "localizer_dots", "glideslope_dots"});
        if (!dh["height_ft"]) Throw(dh, "height_ft", "pilot.decision_height needs height_ft");
        PilotOrders::DecisionHeight& o = sc.pilot.decision_height;
        o.on = true;
        o.height_ft = Num(dh, "height_ft", 0.0, lim::kScenarioDecisionHeightMaxFt);
        o.localizer_dots = Num(dh, "localizer_dots", 0.0, lim::kScenarioIlsDotsMax, tp::kDecisionLocalizerLimitDots);
        o.glideslope_dots = Num(dh, "glideslope_dots", 0.0, lim::kScenarioIlsDotsMax, tp::kDecisionGlideslopeLimitDots);
      }
      if (p["decrab"]) {
        namespace tp = b720::tables::autopilot;
        const YAML::Node dc = p["decrab"];
        Keys(dc, "pilot.decrab", {"height_ft"});
        sc.pilot.decrab.on = true;
        sc.pilot.decrab.height_ft = Num(dc, "height_ft", 0.0, lim::kScenarioDecrabHeightMaxFt, tp::kDecrabHeightFt);
      }
      if (sc.pilot.decrab.on && sc.pilot.decision_height.on && sc.pilot.decision_height.height_ft <= sc.pilot.decrab.height_ft) {
        Throw(p["decision_height"]["height_ft"], "height_ft",
              "the decision height (" + core::FormatShortest(sc.pilot.decision_height.height_ft) + " ft) must be above the decrab height (" +
                  core::FormatShortest(sc.pilot.decrab.height_ft) + " ft): under the decrab the autopilot no longer tracks the localizer");
      }
    }
    if (root["events"]) ParseEvents(root["events"], &sc);
    if (root["golden"]) ParseTolerances(root["golden"], &sc);
    if (sc.trimmed) {
      // A trim is steady flight: refuse one whose wheels would be in the runway before the
      // Newton search meets the gear's forces (level attitude; the gear hangs 12 ft below the cg).
      const double wheels_ft = sc.trim.altitude_ft - sc.env.runway_elevation_ft - tables::ground::kMainGearZFt;
      if (wheels_ft < 0.0) {
        const YAML::Node a = ini["trim"]["altitude_ft"];
        Throw(a ? a : ini["trim"], "altitude_ft",
              "a trim is steady flight, but at altitude " + core::FormatShortest(sc.trim.altitude_ft) + " ft the main gear would be " + core::FormatShortest(-wheels_ft) +
                  " ft below the runway (elevation " + core::FormatShortest(sc.env.runway_elevation_ft) + " ft)");
      }
      sc.trim.env = sc.env;
      sc.trim.north_ft = north;
      sc.trim.east_ft = east;
      const TrimResult tr = Trim(sc.trim, sc.options);
      if (!tr.converged) Throw(ini["trim"], "initial.trim", "no trim: " + tr.message);
      sc.x0 = tr.x;
      sc.u0 = tr.u;
      if (sc.cockpit) ToCockpitControls(tr, &sc.x0, &sc.u0);
    } else if (sc.cockpit) {
      Throw(ini, "initial", "simulation.controls: cockpit needs initial.trim (the surfaces start at their hinge equilibrium)");
    }
    for (const auto& ev : sc.events) {
      for (const auto& a : ev.actions) {
        if (!sc.cockpit && (a.kind == EventAction::kEngage || a.kind == EventAction::kSelect || a.kind == EventAction::kGoAround ||
                            a.kind == EventAction::kDescent)) {
          Throw(root["events"], "events", "the autopilot acts through the servos: it needs simulation.controls: cockpit");
        }
      }
    }
    if (!sc.cockpit && (sc.pilot.decrab.on || sc.pilot.decision_height.on)) {
      Throw(root["pilot"], sc.pilot.decrab.on ? "decrab" : "decision_height",
            "the pilot's decrab and decision height work with the autopilot and the cockpit controls: they need simulation.controls: cockpit");
    }
    sc.x0[kNorthFt] = north;
    sc.x0[kEastFt] = east;
    {
      // Nothing starts inside the runway. Gear up: no wheel or airframe point below the surface.
      // Gear down: the mains compressed at most as far as the whole weight would compress them
      // (more launches the aircraft), the nose strut within its stroke, no airframe point below.
      // The state the run starts from: initial.disturbance is added at t = 0, so it is checked too.
      namespace tg = b720::tables::ground;
      StateVector xc = sc.x0;
      ApplyDisturbance(sc.disturbance, &xc);
      Outputs y0;
      SensorOutputs(xc, sc.u0, sc.env, sc.options, &y0);
      const bool down = xc[kGear] >= tg::kGearDownThreshold;
      const double h_ref = xc[kAltitudeFt] - sc.env.runway_elevation_ft;
      const EulerTrig e0 = MakeEulerTrig(xc[kPhiRad], xc[kThetaRad], 0.0);
      const ground::AirframeClearance c0 = ground::LowestAirframePoint(e0, h_ref, sc.options.mass.cg_aft_of_reference_ft);
      std::string why;
      if (h_ref < 0.0) {
        why = "the cg is " + core::FormatShortest(std::round(-h_ref * 100.0) / 100.0) + " ft below it";
      } else if (c0.height_ft < 0.0) {
        why = std::string("the ") + ground::AirframePointName(c0.lowest) + " is " + core::FormatShortest(std::round(-c0.height_ft * 100.0) / 100.0) + " ft below it";
      } else if (y0.h_gear_ft < 0.0) {
        why = "the main-gear contact point is " + core::FormatShortest(std::round(-y0.h_gear_ft * 100.0) / 100.0) + " ft below it" + (down ? "" : " (gear up)");
      } else if (down) {
        ground::GearInput gi{};
        gi.h_ref_ft = h_ref;
        gi.phi_rad = xc[kPhiRad];
        gi.theta_rad = xc[kThetaRad];
        gi.cg_aft_of_reference_ft = sc.options.mass.cg_aft_of_reference_ft;
        gi.gear_extension = xc[kGear];
        const ground::GearOutput g0 = ground::GearForces(gi);
        if (g0.compression_ft[ground::kNose] > 0.0) {
          why = "the nose gear contact point is " + core::FormatShortest(std::round(g0.compression_ft[ground::kNose] * 100.0) / 100.0) + " ft below it";
        }
      }
      if (!why.empty()) {
        // Runs start in the air: a start on the wheels (a take-off run, a taxi) has no crew or
        // checks behind it yet, so it is refused rather than run without them.
        const YAML::Node where = ini["disturbance"] && (sc.disturbance.h_ft != 0.0 || sc.disturbance.theta_deg != 0.0 || sc.disturbance.phi_deg != 0.0)
                                     ? ini["disturbance"]
                                     : (ini["trim"] ? ini["trim"] : ini["state"]);
        Throw(where["altitude_ft"] ? where["altitude_ft"] : where, "altitude_ft",
              "the initial state is on or below the runway surface (elevation " + core::FormatShortest(sc.env.runway_elevation_ft) + " ft): " + why +
                  "; runs start in the air");
      }
    }
    return sc;
  } catch (const Fail& f) {
    // yaml-cpp marks an empty document at -1; report such errors at 1:1.
    err->line = std::max(1, f.mark.line + 1);
    err->column = std::max(1, f.mark.column + 1);
    err->key = f.key;
    err->message = f.message;
  } catch (const YAML::Exception& e) {
    err->line = std::max(1, e.mark.line + 1);
    err->column = std::max(1, e.mark.column + 1);
    err->message = "YAML: " + e.msg;
  }
  return std::nullopt;
}

void ApplyDisturbance(const Scenario::Disturbance& d, StateVector* x) noexcept {
  (*x)[kThetaRad] += DegToRad(d.theta_deg);
  (*x)[kPsiRad] += DegToRad(d.psi_deg);
  (*x)[kPhiRad] += DegToRad(d.phi_deg);
  (*x)[kAltitudeFt] += d.h_ft;
  (*x)[kEastFt] += d.east_ft;
  (*x)[kNorthFt] += d.north_ft;
}

Controls ControlsAt(const Scenario& sc, const Controls& base_u, double t) noexcept {
  Controls u = base_u;
  for (const InputEvent& e : sc.inputs) {
    if (t < e.start_s) continue;
    const double tau = t - e.start_s;
    double base = 0.0;
    switch (e.channel) {
      case Channel::kElevator: base = base_u.elevator_deg; break;
      case Channel::kStabilizer: base = base_u.stabilizer_cmd_deg; break;
      case Channel::kAileron: base = base_u.aileron_deg; break;
      case Channel::kRudder: base = base_u.rudder_deg; break;
      case Channel::kSpoiler: base = base_u.spoiler_deg; break;
      case Channel::kAirbrake: base = base_u.airbrake_cmd_deg; break;
      case Channel::kThrottle: base = base_u.throttle[e.engine > 0 ? e.engine - 1 : 0]; break;
      case Channel::kFlaps: base = base_u.flap_cmd_deg; break;
      case Channel::kGear: base = base_u.gear_cmd; break;
      case Channel::kColumn: base = base_u.column_in; break;
      case Channel::kWheel: base = base_u.wheel_deg; break;
      case Channel::kPedal: base = base_u.pedal_in; break;
    }
    const double span = e.to ? *e.to - base : e.amplitude;
    double delta = 0.0;
    switch (e.shape) {
      case Shape::kStep: delta = span; break;
      case Shape::kRamp: delta = span * std::fmin(1.0, tau / e.duration_s); break;
      case Shape::kDoublet: delta = tau < 0.5 * e.duration_s ? span : (tau < e.duration_s ? -span : 0.0); break;
    }
    namespace tc = b720::tables::controls;
    switch (e.channel) {
      case Channel::kElevator: u.elevator_deg += delta; break;
      case Channel::kStabilizer: u.stabilizer_cmd_deg += delta; break;
      case Channel::kAileron: u.aileron_deg += delta; break;
      case Channel::kRudder: u.rudder_deg += delta; break;
      case Channel::kSpoiler: u.spoiler_deg += delta; break;
      case Channel::kAirbrake: u.airbrake_cmd_deg += delta; break;
      case Channel::kFlaps: u.flap_cmd_deg += delta; break;
      case Channel::kGear: u.gear_cmd += delta; break;
      case Channel::kThrottle:
        for (int i = 0; i < 4; ++i) {
          if (e.engine == 0 || e.engine == i + 1) u.throttle[i] += delta;
        }
        break;
      // Cockpit controls: through the flight-control system in cockpit mode; in direct mode
      // through the approach-configuration linkage gains (Tables 16, 17, 22).
      case Channel::kColumn:
        if (u.cockpit) u.column_in += delta;
        else u.elevator_deg += delta * tc::kElevTabPerColumnDegPerIn * tc::kElevatorPerTabDegPerDeg;
        break;
      case Channel::kWheel:
        if (u.cockpit) u.wheel_deg += delta;
        else u.aileron_deg += delta * tc::kAilTabPerWheelDegPerDeg * tc::kAileronPerTabDegPerDeg;
        break;
      case Channel::kPedal:
        if (u.cockpit) u.pedal_in += delta;
        else u.rudder_deg += delta * tc::kRudderPerPedalDegPerIn;
        break;
    }
  }
  // Keep commands inside their physical ranges (comparisons, not the out-of-line std::fmin/fmax;
  // the scenario parser has already refused non-finite numbers).
  using tables::ClampTo;
  for (double& th : u.throttle) th = ClampTo(th, 0.0, 1.0);
  u.gear_cmd = ClampTo(u.gear_cmd, 0.0, 1.0);
  namespace te = b720::tables::aircraft;
  u.flap_cmd_deg = ClampTo(u.flap_cmd_deg, te::kEnvelopeFlapMinDeg, te::kEnvelopeFlapMaxDeg);
  // Surfaces, stabilizer and speed brakes inside their travel (tables/controls): an input asking
  // for more gets the stop, and the CSV shows the stop.
  auto clamp = [](double* v, Channel c) {
    const Travel tr = TravelOf(c);
    *v = ClampTo(*v, tr.lo, tr.hi);
  };
  clamp(&u.elevator_deg, Channel::kElevator);
  clamp(&u.aileron_deg, Channel::kAileron);
  clamp(&u.rudder_deg, Channel::kRudder);
  clamp(&u.spoiler_deg, Channel::kSpoiler);
  clamp(&u.stabilizer_cmd_deg, Channel::kStabilizer);
  clamp(&u.airbrake_cmd_deg, Channel::kAirbrake);
  clamp(&u.pedal_in, Channel::kPedal);
  clamp(&u.column_in, Channel::kColumn);
  clamp(&u.wheel_deg, Channel::kWheel);
  return u;
}


std::string ConditionsText(const Scenario& sc) {
  std::string s;
  char b[160];
  auto add = [&](const char* text) { s += (s.empty() ? "" : ", ") + std::string(text); };
  const environment::WindField& w = sc.env.wind;
  const environment::SteadyWind steady{w.steady_north_fps, w.steady_east_fps};
  const double speed_kt = environment::WindSpeedKt(steady);
  if (speed_kt > 0.0) {
    const double from_deg = environment::WindFromDeg(steady);
    std::snprintf(b, sizeof(b), "wind %03.0f/%.0f kt", from_deg, speed_kt);
    add(b);
    if (w.shear.model != environment::WindShear::Model::kNone) add(w.shear.model == environment::WindShear::Model::kLog ? "log shear" : "power-law shear");
  } else {
    add("calm");
  }
  if (w.steady_down_fps != 0.0) {
    std::snprintf(b, sizeof(b), "vertical wind %+.1f ft/s", -w.steady_down_fps);
    add(b);
  }
  if (w.microburst.on) {
    std::snprintf(b, sizeof(b), "microburst %.0f kt", w.microburst.max_outflow_kt);
    add(b);
  }
  if (sc.turbulence.on) {
    static const char* const kIntensity[] = {"light", "moderate", "severe"};
    if (sc.turbulence.sigma_fps) std::snprintf(b, sizeof(b), "turbulence sigma %.1f ft/s (seed %llu)", *sc.turbulence.sigma_fps, static_cast<unsigned long long>(sc.turbulence.seed));
    else if (sc.turbulence.w20_kt) std::snprintf(b, sizeof(b), "turbulence W20 %.0f kt (seed %llu)", *sc.turbulence.w20_kt, static_cast<unsigned long long>(sc.turbulence.seed));
    else std::snprintf(b, sizeof(b), "%s turbulence (seed %llu)", kIntensity[static_cast<int>(sc.turbulence.intensity)], static_cast<unsigned long long>(sc.turbulence.seed));
    add(b);
  }
  if (!sc.gusts.empty()) {
    std::snprintf(b, sizeof(b), "%zu discrete gust%s", sc.gusts.size(), sc.gusts.size() == 1 ? "" : "s");
    add(b);
  }
  std::snprintf(b, sizeof(b), "ISA %+.0f degC", units::DegRToDegC(sc.env.delta_t_degR));
  add(b);
  std::snprintf(b, sizeof(b), "%.0f lbf, cg %.3g MAC", sc.options.mass.weight_lbf, sc.options.mass.cg_mac);
  add(b);
  for (int i = 0; i < 4; ++i) {
    if (sc.u0.engine_failed[i]) {
      std::snprintf(b, sizeof(b), "engine %d failed", i + 1);
      add(b);
    }
  }
  for (const ScenarioEvent& e : sc.events) {
    for (const EventAction& a : e.actions) {
      if (a.kind == EventAction::kEngineFail) {
        std::snprintf(b, sizeof(b), "engine %.0f fails (event, line %d)", a.value, e.line);
        add(b);
      } else if (a.kind == EventAction::kGoAround) {
        std::snprintf(b, sizeof(b), "go-around (event, line %d)", e.line);
        add(b);
      }
    }
  }
  if (sc.pilot.decision_height.on) {
    std::snprintf(b, sizeof(b), "decision height %.0f ft", sc.pilot.decision_height.height_ft);
    add(b);
  }
  if (sc.pilot.decrab.on) {
    std::snprintf(b, sizeof(b), "decrab at %.0f ft", sc.pilot.decrab.height_ft);
    add(b);
  }
  return s;
}

}  // namespace b720::sim
