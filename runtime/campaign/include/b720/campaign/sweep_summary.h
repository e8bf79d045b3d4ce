// SPDX-License-Identifier: MIT
#pragma once

// summary.json's "sweep" block: per sweep point, its values, its outcome counts with their
// Wilson 95 % intervals, and the means of the metrics over its runs.

#include <vector>

#include "b720/campaign/campaign.h"
#include "b720/campaign/run_record.h"
#include "b720/output/json.h"

namespace b720::campaign {

/// Writes `"sweep": {...}` into the open object `w` (nothing without a sweep). `done`: the runs
/// flown, in run order.
void SweepSummaryJson(const Campaign& c, const std::vector<RunRecord>& done, sim::JsonWriter* w);

}  // namespace b720::campaign
