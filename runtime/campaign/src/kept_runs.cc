// SPDX-License-Identifier: MIT
#include "b720/campaign/kept_runs.h"

#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <sstream>
#include <thread>

#include "b720/campaign/campaign_yaml.h"
#include "b720/output/run_files.h"
#include "b720/scenario/yaml_read.h"
#include "b720/tables/common/run_limits_constants.h"

namespace b720::campaign {
namespace {

using yamlread::Got;

[[noreturn]] void Throw(const YAML::Node& n, const std::string& msg) { yamlread::Throw(n, "", msg); }

/// The outcomes a run may be kept for: every judged outcome but interrupted (never a campaign's
/// result); a scenario_refused run has no trajectory.
std::string Keepable() {
  std::string s;
  for (int k = 0; k < kScenarioRefused; ++k) {
    if (k == static_cast<int>(landing::Outcome::kInterrupted)) continue;
    (s += s.empty() ? "" : ", ") += CampaignOutcomeName(k);
  }
  return s;
}

/// The outcome `name` stands for, or why it cannot be kept.
int KeptOutcome(const std::string& name, std::string* why) {
  for (int k = 0; k < kCampaignOutcomes; ++k) {
    if (name != CampaignOutcomeName(k)) continue;
    if (k == kScenarioRefused) *why = "a scenario_refused run was never flown, so it has no trajectory to keep (runs.csv gives its message)";
    else if (k == static_cast<int>(landing::Outcome::kInterrupted)) *why = "an interrupted run is not a result, so it is not kept";
    else return k;
    return -1;
  }
  *why = "unknown outcome '" + name + "' (one of " + Keepable() + ")";
  return -1;
}

void AddOutcome(std::vector<int>* v, int k) {
  if (std::find(v->begin(), v->end(), k) == v->end()) v->push_back(k);
  std::sort(v->begin(), v->end());
}

const long kMaxKeep = static_cast<long>(tables::common::kCampaignKeepMax);

}  // namespace

void ParseKeep(const YAML::Node& root, Campaign* c) {
  if (!root["keep"]) return;
  const YAML::Node k = root["keep"];
  if (!k.IsMap()) Throw(k, "keep must be a mapping {outcomes: [OUTCOME, ...], max: N} (got " + Got(k) + ")");
  yamlread::Keys(k, "keep", {"outcomes", "max"}, yamlread::Values::kPresent);
  if (!k["outcomes"]) Throw(k, "keep needs outcomes: the outcomes whose runs are kept (" + Keepable() + ")");
  const YAML::Node os = k["outcomes"];
  if (!os.IsSequence() || os.size() == 0) Throw(os, "keep outcomes is a list of one or more outcomes, such as [crashed] (got " + Got(os) + ")");
  for (const YAML::Node& o : os) {
    const std::string name = detail::ScalarText(o, "keep outcome");
    std::string why;
    const int n = KeptOutcome(name, &why);
    if (n < 0) Throw(o, "keep outcome: " + why);
    AddOutcome(&c->keep.outcomes, n);
  }
  c->keep.max = k["max"] ? static_cast<long>(detail::WholeNumber(k["max"], "keep max", 1, static_cast<std::uint64_t>(kMaxKeep),
                                                                  ", the most tables/common/run_limits.yaml campaign_keep_max allows"))
                         : static_cast<long>(tables::common::kCampaignKeepDefault);
}

std::string KeepFromCommandLine(const std::string& outcomes, long max, Keep* k) {
  if (!outcomes.empty()) {
    Keep fresh;
    std::size_t at = 0;
    for (;;) {
      const std::size_t comma = outcomes.find(',', at);
      const std::string name = outcomes.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
      std::string why;
      const int n = name.empty() ? -1 : KeptOutcome(name, &why);
      if (n < 0) return "--keep " + outcomes + ": " + (name.empty() ? "an empty outcome (give OUTCOME[,OUTCOME], one of " + Keepable() + ")" : why);
      AddOutcome(&fresh.outcomes, n);
      if (comma == std::string::npos) break;
      at = comma + 1;
    }
    fresh.max = k->max > 0 ? k->max : static_cast<long>(tables::common::kCampaignKeepDefault);
    *k = fresh;
  }
  if (max >= 0) {
    if (max < 1 || max > kMaxKeep) return "--keep-max " + std::to_string(max) + ": give 1 to " + std::to_string(kMaxKeep) + " (tables/common/run_limits.yaml campaign_keep_max)";
    if (k->outcomes.empty()) return "--keep-max needs the outcomes to keep: --keep OUTCOME[,OUTCOME], or keep: in the campaign file";
    k->max = max;
  }
  return "";
}

std::vector<long> RunsToKeep(const Campaign& c, const std::vector<RunRecord>& done) {
  std::vector<long> v;
  for (const RunRecord& r : done) {
    if (static_cast<long>(v.size()) >= c.keep.max) break;
    if (std::binary_search(c.keep.outcomes.begin(), c.keep.outcomes.end(), r.outcome)) v.push_back(r.run);
  }
  return v;
}

std::string KeptRunName(long run) {
  char b[32];
  std::snprintf(b, sizeof b, "run-%06ld", run);
  return b;
}

bool WriteKeptRuns(const Campaign& c, const std::vector<long>& runs, const std::vector<int>& expected, const std::string& dir, int threads,
                   bool* interrupted, std::string* err) {
  *interrupted = false;
  if (::mkdir(dir.c_str(), 0777) != 0 && errno != EEXIST) {
    *err = dir + ": " + std::strerror(errno);
    return false;
  }
  std::atomic<std::size_t> next{0};
  std::mutex m;
  std::vector<std::string> errors(runs.size());  // by the runs' order: the lowest failing run is said
  bool cut = false;
  const auto worker = [&] {
    const RunBuilder builder(c);
    for (;;) {
      const std::size_t k = next.fetch_add(1);
      if (k >= runs.size()) return;
      const std::string stem = dir + "/" + KeptRunName(runs[k]);
      std::string why;
      sim::ScenarioError se;
      const std::optional<sim::Scenario> sc = builder.Build(DrawRun(c, runs[k]), &se);
      if (!sc) {
        why = se.Format();
      } else {
        sim::RunOptions ro;
        ro.csv_path = stem + ".csv";
        ro.summary_path = stem + ".summary.json";
        std::ostringstream said;  // b720 run's report; only a failure is passed on
        const sim::RunResult res = sim::RunScenarioToFiles(*sc, ro, said);
        if (res.exit_code == 2) {
          why = said.str();
          while (!why.empty() && why.back() == '\n') why.pop_back();
        } else if (res.outcome.outcome == landing::Outcome::kInterrupted) {
          const std::lock_guard<std::mutex> lock(m);
          cut = true;
          next.store(runs.size());
          return;
        } else if (static_cast<int>(res.outcome.outcome) != expected[k]) {
          why = std::string("flown again it ended ") + landing::OutcomeName(res.outcome.outcome) + ", not " + CampaignOutcomeName(expected[k]) +
                " as in the campaign: a run is not the same flown twice (a bug: please report it)";
        }
      }
      if (!why.empty()) {
        const std::lock_guard<std::mutex> lock(m);
        errors[k] = "kept run " + std::to_string(runs[k]) + ": " + why;
        next.store(runs.size());
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(runs.size())));
  for (int i = 0; i < n; ++i) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (cut) {
    // Remove what the cut flights wrote: a kept run is whole or absent.
    for (const long r : runs) {
      for (const char* ext : {".csv", ".summary.json"}) (void)std::remove((dir + "/" + KeptRunName(r) + ext).c_str());
    }
    (void)::rmdir(dir.c_str());
    *interrupted = true;
    *err = "interrupted while the kept runs were flown again";
    return false;
  }
  for (const std::string& e : errors) {
    if (!e.empty()) {
      *err = e;
      return false;
    }
  }
  return true;
}

}  // namespace b720::campaign
