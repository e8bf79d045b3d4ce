// SPDX-License-Identifier: MIT
#pragma once

// A campaign's sweep (CAMPAIGN.yaml `sweep:` and `runs_per_point:`): a grid of scenario values,
// each point flown runs_per_point times with the campaign's dispersions. Points are numbered
// row-major, the first axis outermost; runs fly point by point: run i is replicate
// i % runs_per_point of point i / runs_per_point. A run's draws and turbulence seed are those of
// its run number i, as without a sweep (dispersion.h: a draw depends on (seed, i, path) only), so
// each point has its own draws and `b720 campaign --run i` flies run i alone, as the campaign did.

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "b720/campaign/campaign.h"

namespace b720::campaign {

/// Reads `sweep:` and `runs_per_point:` of `root` into `c` (its dispersions already read): each
/// swept value is set on the base scenario `base` and loaded by the scenario loader, which
/// refuses what it would refuse of a run. Sets c->runs, or refuses a `runs:` that disagrees.
/// Throws yamlread::Fail.
void ParseSweep(const YAML::Node& root, const YAML::Node& base, Campaign* c);

/// Run i's point (0 without a sweep).
[[nodiscard]] long PointOf(const Campaign& c, long run) noexcept;

/// A point's values, one per swept path in the order of SweptPaths.
[[nodiscard]] std::vector<std::string> PointValues(const Campaign& c, long point);

/// The swept paths, axis by axis.
[[nodiscard]] std::vector<std::string> SweptPaths(const Campaign& c);

}  // namespace b720::campaign
