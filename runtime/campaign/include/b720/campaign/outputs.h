// SPDX-License-Identifier: MIT
#pragma once

// What a campaign writes: runs.csv (a row per run flown, in run order), summary.json (outcome
// counts, metric statistics, the criteria's fractions outside and their normal-tail estimates)
// and campaign.yaml (the campaign resolved, every default written out, beside a byte copy of
// its base scenario so that the folder runs again as it is). None says how many threads or
// processes flew the runs: the bytes are the same however they were split.

#include <string>
#include <vector>

#include "b720/campaign/campaign.h"
#include "b720/campaign/run_record.h"

namespace b720::campaign {

[[nodiscard]] std::string RunsCsvHeader(const Campaign& c);
void AppendRunsCsvRow(const Campaign& c, const RunRecord& r, std::string* out);

/// `done`: the records of the runs flown, in run order. `interrupted`: the campaign was stopped
/// before every run was flown. `output_error` (when not empty): the write that stopped it, and
/// `done` the rows runs.csv holds.
[[nodiscard]] std::string CampaignSummaryJson(const Campaign& c, const std::vector<RunRecord>& done, bool interrupted, const std::string& output_error = {});

/// `scenario_file`: the name the resolved campaign gives its base scenario (the copy beside it).
[[nodiscard]] std::string ResolvedCampaignYaml(const Campaign& c, const std::string& scenario_file);

}  // namespace b720::campaign
