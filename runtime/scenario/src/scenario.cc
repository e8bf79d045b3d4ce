// SPDX-License-Identifier: MIT
#include "b720/scenario/scenario.h"

#include "b720/scenario/read_parts.h"
#include "b720/scenario/event_names.h"

#include <algorithm>
#include <cassert>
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
#include "b720/tables/autopilot/retard_constants.h"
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
using namespace scenario_read;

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
    Keys(root, "the scenario", {"name", "description", "initial", "environment", "simulation", "inputs", "golden", "model", "pilot", "autopilot", "events", "sensors"});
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
                              "microburst", "gusts", "turbulence", "runway", "ils", "wind_model"});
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
      if (e["wind_model"]) {
        ParseWindModel(e, from_deg, &sc);  // the wind, its shear and the turbulence from W20
      } else {
        if (e["wind_shear"]) ParseShear(e["wind_shear"], &sc.env.wind.shear);
        if (e["turbulence"]) ParseTurbulence(e["turbulence"], &sc.turbulence);
      }
      if (e["microburst"]) ParseMicroburst(e["microburst"], &sc.env.wind.microburst);
      if (e["gusts"]) ParseGusts(e["gusts"], &sc);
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
        Keys(il, "environment.ils", {"localizer_offset_ft", "glideslope_angle_error_deg", "threshold_crossing_height_ft", "beam_bends"});
        sc.runway.localizer_offset_ft = Num(il, "localizer_offset_ft", -lim::kScenarioLocalizerOffsetMaxFt, lim::kScenarioLocalizerOffsetMaxFt, 0.0);
        sc.runway.glideslope_angle_error_deg = Num(il, "glideslope_angle_error_deg", -lim::kScenarioGlideslopeAngleErrorMaxDeg, lim::kScenarioGlideslopeAngleErrorMaxDeg, 0.0);
        ParseIlsInstallation(il, &sc);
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
      Keys(p, "pilot", {"speed_hold_keas", "speeds_at_weight_lbf", "engine_out_rudder", "decision_height", "decrab", "retard"});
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
      if (p["retard"]) {
        const YAML::Node rt = p["retard"];
        Keys(rt, "pilot.retard", {"height_ft"});
        sc.pilot.retard.on = true;
        sc.pilot.retard.height_ft = Num(rt, "height_ft", 0.0, lim::kScenarioRetardHeightMaxFt, b720::tables::autopilot::kRetardHeightFt);
      }
      if (sc.pilot.decrab.on && sc.pilot.decision_height.on && sc.pilot.decision_height.height_ft <= sc.pilot.decrab.height_ft) {
        Throw(p["decision_height"]["height_ft"], "height_ft",
              "the decision height (" + core::FormatShortest(sc.pilot.decision_height.height_ft) + " ft) must be above the decrab height (" +
                  core::FormatShortest(sc.pilot.decrab.height_ft) + " ft): under the decrab the autopilot no longer tracks the localizer");
      }
    }
    if (root["autopilot"]) {
      const YAML::Node a = root["autopilot"];
      Keys(a, "autopilot", {"flare"});
      if (a["flare"]) {
        const YAML::Node f = a["flare"];
        Keys(f, "autopilot.flare", {"trigger"});
        if (f["trigger"]) sc.autopilot.flare_on_radio_height = Str(f, "trigger", {"radio_height", "inner_marker"}, "radio_height") == "radio_height";
      }
    }
    if (root["events"]) ParseEvents(root["events"], &sc);
    if (root["sensors"]) ParseSensors(root["sensors"], &sc);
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
  Controls u;
  ControlsAt(sc, base_u, t, &u);
  return u;
}

void ControlsAt(const Scenario& sc, const Controls& base_u, double t, Controls* out) noexcept {
  assert(out != &base_u);  // base_u is read after *out is written
  Controls& u = *out;
  u = base_u;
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
  if (sc.wind_model_w20_kt) add("MIL-F-8785C wind model");
  if (sc.sensors.any()) add("sensor errors");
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
  if (sc.pilot.retard.on) {
    std::snprintf(b, sizeof(b), "retard at %.0f ft", sc.pilot.retard.height_ft);
    add(b);
  }
  if (sc.autopilot.flare_on_radio_height) add(*sc.autopilot.flare_on_radio_height ? "flare on radio height" : "flare at the inner marker");
  return s;
}

}  // namespace b720::sim
