// SPDX-License-Identifier: MIT
#pragma once

// Flies a campaign's runs on N threads. The runs share nothing mutable: each thread has its own
// run builder (its own parsed base scenario) and writes only its runs' records; the order the
// threads take runs in changes nothing in them.

#include <array>
#include <csignal>
#include <functional>
#include <vector>

#include "b720/campaign/campaign.h"
#include "b720/campaign/run_record.h"

namespace b720::campaign {

struct Progress {
  long done = 0, total = 0;
  std::array<long, kCampaignOutcomes> outcomes{};
  double elapsed_s = 0.0;
  bool stopping = false;  ///< an interrupt came: the runs in flight finish, no new one starts
};

struct ExecuteOptions {
  int threads = 1;
  /// Non-zero: start no new run (the first interrupt).
  const volatile std::sig_atomic_t* stop_taking = nullptr;
  /// Non-zero: cut the runs in flight short too (a second interrupt); they count as not flown.
  const volatile int* stop_now = nullptr;
  /// Called on the calling thread every `progress_interval_s` and once at the end.
  std::function<void(const Progress&)> progress;
  double progress_interval_s = 0.25;
  /// Given each record in `runs` order as soon as it and every one before it are done (on a worker
  /// thread, one call at a time; a run finished early waits for the runs before it), then after
  /// the last run the ones left past a gap an interrupt made. False (an output could not be
  /// written) stops the campaign as an interrupt would, and no record is given after it.
  std::function<bool(const RunRecord&)> in_order;
};

/// Flies the runs numbered in `runs`; returns their records in that order. A run not flown (an
/// interrupt came first) has run == -1.
[[nodiscard]] std::vector<RunRecord> Execute(const Campaign& c, const std::vector<long>& runs, const ExecuteOptions& opt);

}  // namespace b720::campaign
