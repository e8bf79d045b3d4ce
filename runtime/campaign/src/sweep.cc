// SPDX-License-Identifier: MIT
#include "b720/campaign/sweep.h"

#include <map>
#include <set>

#include "b720/campaign/campaign_yaml.h"
#include "b720/core/format.h"
#include "b720/scenario/scenario.h"
#include "b720/scenario/yaml_read.h"
#include "b720/tables/common/run_limits_constants.h"

namespace b720::campaign {
namespace {

using namespace detail;
using yamlread::Got;

[[noreturn]] void Throw(const YAML::Node& n, const std::string& msg) { yamlread::Throw(n, "", msg); }

const char* const kAxisForms = "{path: P, values: [v, ...]} or {paths: [P, Q], values: [[p, q], ...]}";

std::string Line(const YAML::Mark& m) { return std::to_string(m.line + 1); }
std::string LineColumn(const YAML::Mark& m) { return std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1); }

}  // namespace

void ParseSweep(const YAML::Node& root, const YAML::Node& base, Campaign* c) {
  const YAML::Node rpp = root["runs_per_point"];
  if (!root["sweep"]) {
    if (rpp) Throw(rpp, "runs_per_point belongs to a sweep: without sweep, give runs");
    c->runs_per_point = c->runs;
    c->points = 1;
    return;
  }
  const YAML::Node sw = root["sweep"];
  if (!sw.IsSequence()) Throw(sw, std::string("sweep must be a list of axes, each ") + kAxisForms + " (got " + Got(sw) + ")");
  if (sw.size() == 0) Throw(sw, "sweep is empty: list at least one axis, or leave sweep out");
  // A path is swept once, and not dispersed too: run i would set it twice.
  std::map<std::string, YAML::Mark> dispersed, swept;
  for (const Dispersion& d : c->dispersions) {
    YAML::Mark m;
    m.line = d.line - 1;
    m.column = d.column - 1;
    dispersed.emplace(d.path, m);
  }
  const double max_runs = tables::common::kCampaignRunsMax;
  long points = 1;
  for (const YAML::Node& entry : sw) {
    yamlread::Keys(entry, "a sweep axis", {"path", "paths", "values"}, yamlread::Values::kPresent);
    SweepAxis ax;
    ax.line = entry.Mark().line + 1;
    ax.column = entry.Mark().column + 1;
    if (entry["path"] && entry["paths"]) Throw(entry, "a sweep axis gives both path and paths: one path is path: P, several swept together paths: [P, Q]");
    std::vector<YAML::Node> path_nodes;
    if (entry["path"]) {
      path_nodes.push_back(entry["path"]);
    } else if (entry["paths"]) {
      const YAML::Node ps = entry["paths"];
      if (!ps.IsSequence() || ps.size() == 0) Throw(ps, "sweep paths is a list of scenario paths swept together (got " + Got(ps) + ")");
      for (const YAML::Node& p : ps) path_nodes.push_back(p);
    } else {
      Throw(entry, std::string("a sweep axis needs path (or paths): ") + kAxisForms);
    }
    for (const YAML::Node& pn : path_nodes) {
      if (!pn.IsScalar() || pn.Scalar().empty()) Throw(pn, "a swept path must be text such as environment.wind_speed_kt (got " + Got(pn) + ")");
      std::vector<PathStep> steps = ParsePath(pn.Scalar(), pn);
      const std::string path = StepsText(steps, steps.size());
      if (path == "environment.turbulence.seed") {
        Throw(pn, "sweep 'environment.turbulence.seed': the campaign sets each run's turbulence seed itself, from the campaign's seed and the run number; leave it out");
      }
      if (const auto it = dispersed.find(path); it != dispersed.end()) {
        Throw(pn, "'" + path + "' is both swept and dispersed (its dispersion at line " + Line(it->second) +
                      "): a run would set it twice; sweep it, or disperse it, not both");
      }
      if (const auto it = swept.find(path); it != swept.end()) Throw(pn, "'" + path + "' is swept twice (first at line " + Line(it->second) + ")");
      swept.emplace(path, pn.Mark());
      if (path.rfind("environment.turbulence.", 0) == 0) c->turbulence = true;
      if (path == "sensors.seed") Throw(pn, "sweep 'sensors.seed': the campaign sets each run's sensor-noise seed itself; leave it out");
      if (path.rfind("sensors.", 0) == 0 || path.rfind("environment.ils.beam_bends.", 0) == 0) c->sensor_noise = true;
      ax.paths.push_back(path);
      ax.steps.push_back(std::move(steps));
    }
    const std::string what = "sweep '" + ax.paths[0] + (ax.paths.size() > 1 ? "' (with " + std::to_string(ax.paths.size() - 1) + " more)" : "'");
    if (!entry["values"]) Throw(entry, what + " needs values: the list of values swept");
    const YAML::Node vs = entry["values"];
    if (!vs.IsSequence()) Throw(vs, what + " values must be a list (got " + Got(vs) + ")");
    if (vs.size() == 0) Throw(vs, what + " values is empty: list at least one value");
    std::map<std::vector<std::string>, YAML::Mark> seen;
    for (const YAML::Node& v : vs) {
      std::vector<std::string> tuple;
      if (ax.paths.size() == 1) {
        tuple.push_back(ScalarText(v, what + " value"));
      } else {
        if (!v.IsSequence() || v.size() != ax.paths.size()) {
          Throw(v, what + ": a value of " + std::to_string(ax.paths.size()) + " paths swept together is a list of " + std::to_string(ax.paths.size()) +
                       " values, one per path (got " + (v.IsSequence() ? std::to_string(v.size()) + (v.size() == 1 ? " value" : " values") : Got(v)) + ")");
        }
        for (const YAML::Node& x : v) tuple.push_back(ScalarText(x, what + " value"));
      }
      // Compared as numbers where they are numbers: 5 and 5.0, 10 and 1e1, 0 and -0 are one value.
      std::vector<std::string> key = tuple;
      for (std::string& x : key) {
        double num = 0.0;
        if (yamlread::ParseNumber(x, &num)) x = core::FormatNumber(num == 0.0 ? 0.0 : num);
      }
      if (const auto it = seen.find(key); it != seen.end()) Throw(v, what + " lists a value twice (first at " + LineColumn(it->second) + ")");
      seen.emplace(key, v.Mark());
      // The scenario loader is the schema, as for a dispersion's ends: the value set on the base
      // alone and loaded; what it refuses, the campaign refuses here, at the value.
      YAML::Node trial = YAML::Clone(base);
      for (std::size_t k = 0; k < ax.paths.size(); ++k) {
        const std::string why = SetAt(trial, ax.steps[k], tuple[k]);
        if (!why.empty()) Throw(path_nodes[k], "sweep '" + ax.paths[k] + "': in the base scenario " + c->scenario_path + ", " + why);
      }
      sim::ScenarioError se;
      if (!sim::LoadScenarioNode(trial, c->scenario_path, &se)) {
        if (se.message.rfind("unknown key", 0) == 0) {
          // Which of the paths: the key the loader names, else the first.
          std::size_t k = 0;
          for (std::size_t j = 0; j < ax.paths.size(); ++j) {
            if (!se.key.empty() && ax.paths[j].size() >= se.key.size() && ax.paths[j].compare(ax.paths[j].size() - se.key.size(), se.key.size(), se.key) == 0) k = j;
          }
          Throw(path_nodes[k], "'" + ax.paths[k] + "' is not a path of the scenario schema: " + se.message);
        }
        Throw(v, what + " value " + (v.IsScalar() ? v.Scalar() : "[" + [&] {
          std::string s;
          for (const auto& t : tuple) s += (s.empty() ? "" : ", ") + t;
          return s;
        }() + "]") + ": the base scenario " + c->scenario_path + " refuses it: " + se.message);
      }
      ax.values.push_back(std::move(tuple));
    }
    points *= static_cast<long>(ax.values.size());
    if (points > static_cast<long>(tables::common::kCampaignSweepPointsMax)) {
      Throw(vs, "the sweep has more than " + std::to_string(static_cast<long>(tables::common::kCampaignSweepPointsMax)) +
                    " points (tables/common/run_limits.yaml campaign_sweep_points_max)");
    }
    c->sweep.push_back(std::move(ax));
  }
  if (!rpp) Throw(root, "missing required key 'runs_per_point' (how many runs each of the sweep's " + std::to_string(points) + " points flies)");
  const long limit = static_cast<long>(max_runs) / points;
  c->runs_per_point = static_cast<long>(WholeNumber(rpp, "runs_per_point", 1, static_cast<std::uint64_t>(limit),
                                                     " (campaign_runs_max of tables/common/run_limits.yaml over the sweep's " + std::to_string(points) + " points)"));
  c->points = points;
  const long runs = points * c->runs_per_point;
  if (root["runs"] && c->runs != runs) {
    Throw(root["runs"], "runs " + std::to_string(c->runs) + " disagrees with the sweep: " + std::to_string(points) + " points x runs_per_point " +
                            std::to_string(c->runs_per_point) + " = " + std::to_string(runs) + " runs; leave runs out (the sweep sets it) or give " + std::to_string(runs));
  }
  c->runs = runs;
}

long PointOf(const Campaign& c, long run) noexcept { return c.sweep.empty() || c.runs_per_point <= 0 ? 0 : run / c.runs_per_point; }

std::vector<std::string> PointValues(const Campaign& c, long point) {
  std::vector<std::string> v;
  // Row-major, the first axis outermost: the last axis varies fastest.
  std::vector<std::size_t> idx(c.sweep.size());
  long rest = point;
  for (std::size_t a = c.sweep.size(); a-- > 0;) {
    const long n = static_cast<long>(c.sweep[a].values.size());
    idx[a] = static_cast<std::size_t>(rest % n);
    rest /= n;
  }
  for (std::size_t a = 0; a < c.sweep.size(); ++a) {
    for (const std::string& t : c.sweep[a].values[idx[a]]) v.push_back(t);
  }
  return v;
}

std::vector<std::string> SweptPaths(const Campaign& c) {
  std::vector<std::string> p;
  for (const SweepAxis& a : c.sweep) p.insert(p.end(), a.paths.begin(), a.paths.end());
  return p;
}

}  // namespace b720::campaign
