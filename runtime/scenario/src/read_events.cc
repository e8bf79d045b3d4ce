// SPDX-License-Identifier: MIT
// inputs and events: the channels, the actions, the conditions.
#include "b720/scenario/read_parts.h"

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
#include "b720/tables/common/error_model_limits_constants.h"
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

namespace b720::sim::scenario_read {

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
    Keys(w, "event.when", {"t_s", "altitude_below_ft", "altitude_above_ft", "height_below_ft", "range_to_threshold_below_ft", "marker", "mode_engaged"});
    if (w.size() != 1) Throw(w, "when", "event.when takes exactly one condition");
    if (w["t_s"]) {
      ev.when = {EventCondition::kTime, Num(w, "t_s", 0.0, sc->duration_s)};
      OnStep(w["t_s"], "t_s", ev.when.value, *sc);
    }
    else if (w["altitude_below_ft"]) ev.when = {EventCondition::kAltitudeBelow, Num(w, "altitude_below_ft", lim::kScenarioAltitudeMinFt, lim::kScenarioAltitudeMaxFt)};
    else if (w["altitude_above_ft"]) ev.when = {EventCondition::kAltitudeAbove, Num(w, "altitude_above_ft", lim::kScenarioAltitudeMinFt, lim::kScenarioAltitudeMaxFt)};
    // The main gear's height above the runway, as the radio altimeter would read it without error.
    else if (w["height_below_ft"]) ev.when = {EventCondition::kHeightBelow, Num(w, "height_below_ft", 0.0, tables::common::kScenarioEventHeightMaxFt)};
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

}  // namespace b720::sim::scenario_read
