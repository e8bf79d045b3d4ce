// SPDX-License-Identifier: MIT
#pragma once

// The runs a campaign keeps whole (CAMPAIGN.yaml `keep: {outcomes: [crashed], max: 50}`, or
// `--keep crashed --keep-max 50`): the first `max` runs, in run order, whose outcome is one of
// those, written to DIR/runs/ as `b720 run` writes a run: run-000123.csv (the trajectory) and
// run-000123.summary.json. The campaign keeps only a record of each run while it flies; the
// kept runs are flown again after it (a run is a pure function of the campaign and its number,
// so the second flight is the first one), which costs max runs at most, whatever the campaign's
// size, and chooses the same runs however many threads or ranks flew it.

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "b720/campaign/campaign.h"
#include "b720/campaign/run_record.h"

namespace b720::campaign {

/// Reads `keep:` of `root` into c->keep. Throws yamlread::Fail.
void ParseKeep(const YAML::Node& root, Campaign* c);

/// `--keep OUTCOME[,OUTCOME]` and `--keep-max N` (`max` < 0: not given): replaces `k` (an empty
/// `outcomes` keeps the file's outcomes, with the new max). Empty, or why the option is refused.
[[nodiscard]] std::string KeepFromCommandLine(const std::string& outcomes, long max, Keep* k);

/// The runs to keep: the first keep.max of `done` (in run order) whose outcome is kept.
[[nodiscard]] std::vector<long> RunsToKeep(const Campaign& c, const std::vector<RunRecord>& done);

/// "run-000123": a kept run's files' stem.
[[nodiscard]] std::string KeptRunName(long run);

/// Flies each of `runs` again on `threads` threads, writing DIR/run-NNNNNN.csv and
/// .summary.json into `dir` (made). `expected` holds each run's outcome from the campaign. False
/// with `err` (a file not written, or a second flight ending differently: the failing run of the
/// lowest number among those flown). An interrupt cuts the flights short: false with
/// `*interrupted` set, and `dir` removed with what it held (a half-written run is no kept run).
[[nodiscard]] bool WriteKeptRuns(const Campaign& c, const std::vector<long>& runs, const std::vector<int>& expected, const std::string& dir, int threads, bool* interrupted,
                                 std::string* err);

}  // namespace b720::campaign
