// SPDX-License-Identifier: MIT
// environment: wind shear, microburst, turbulence, gusts.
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
  if (const YAML::Node sn = n["seed"]) t->seed = ParseSeed(sn);
}

std::uint64_t ParseSeed(const YAML::Node& sn) {
  // Read as an integer (a double would merge seeds above 2^53): 0 .. 2^64 - 1.
  const std::string text = sn.IsScalar() && sn.Tag() == "?" ? sn.Scalar() : std::string();
  std::uint64_t v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size()) {
    Throw(sn, "seed", "seed must be a whole number from 0 to 18446744073709551615" + (text.empty() ? std::string() : " (got '" + text + "')"));
  }
  return v;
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

}  // namespace b720::sim::scenario_read
