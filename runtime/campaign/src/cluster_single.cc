// SPDX-License-Identifier: MIT
// The cluster of a build without MPI: this process alone.
#include <algorithm>

#include "b720/campaign/cluster.h"

namespace b720::campaign {

Cluster::Cluster() = default;
Cluster::~Cluster() = default;
std::string Cluster::Describe() const { return "no MPI in this build (configure with -DB720_MPI=ON)"; }

std::vector<long> Cluster::MyRuns(long runs) const {
  std::vector<long> v;
  v.reserve(static_cast<std::size_t>(runs));
  for (long i = 0; i < runs; ++i) v.push_back(i);
  return v;
}

std::vector<RunRecord> Cluster::Gather(const std::vector<RunRecord>& mine, std::size_t) const {
  std::vector<RunRecord> all;
  for (const RunRecord& r : mine) {
    if (r.run >= 0) all.push_back(r);
  }
  std::sort(all.begin(), all.end(), [](const RunRecord& a, const RunRecord& b) { return a.run < b.run; });
  return all;
}

bool Cluster::Any(bool mine) const { return mine; }

void Cluster::Barrier() const {}

}  // namespace b720::campaign
