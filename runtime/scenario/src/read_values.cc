// SPDX-License-Identifier: MIT
// The value readers every part of the scenario loader uses.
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

double Num(const YAML::Node& parent, const std::string& key, double lo, double hi, std::optional<double> def) {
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
int Int(const YAML::Node& parent, const std::string& key, int lo, int hi, std::optional<int> def) {
  const double v = Num(parent, key, lo, hi, def ? std::optional<double>(*def) : std::nullopt);
  if (v != std::floor(v)) Throw(parent[key], key, "'" + key + "' must be a whole number (got '" + parent[key].Scalar() + "')");
  return static_cast<int>(v);
}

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

/// A control setting inside its travel (TravelOf): the one home of those limits.
double NumIn(const YAML::Node& parent, const std::string& key, Channel c) {
  const Travel tr = TravelOf(c);
  return Num(parent, key, tr.lo, tr.hi);
}

}  // namespace b720::sim::scenario_read
