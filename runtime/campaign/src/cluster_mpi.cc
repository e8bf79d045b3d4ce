// SPDX-License-Identifier: MIT
// The cluster of an MPI build (-DB720_MPI=ON): the ranks of MPI_COMM_WORLD.
#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "b720/campaign/cluster.h"

namespace b720::campaign {

namespace {

/// Started by a launcher (mpirun, mpiexec, srun): each of them leaves its mark in the
/// environment. Without one the process is alone, and MPI's singleton start (half a second with
/// Open MPI 4.1) is skipped.
bool Launched() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE", "MPI_LOCALNRANKS"}) {
    if (std::getenv(v)) return true;
  }
  return false;
}

bool g_mpi = false;  // MPI_Init was called (a process starts MPI at most once)

}  // namespace

Cluster::Cluster() {
  if (!Launched()) return;
  g_mpi = true;
  int provided = 0;
  // Worker threads never call MPI; the calling thread does all of it.
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Cluster::~Cluster() {
  if (g_mpi) MPI_Finalize();
}

std::string Cluster::Describe() const {
  if (!g_mpi) return "MPI build, not started by mpirun or srun: this process alone";
  char version[MPI_MAX_LIBRARY_VERSION_STRING];
  int len = 0;
  MPI_Get_library_version(version, &len);
  std::string v(version, static_cast<std::size_t>(len));
  if (const auto comma = v.find(','); comma != std::string::npos) v.resize(comma);
  return v + ", " + std::to_string(size_) + (size_ == 1 ? " rank" : " ranks");
}

std::vector<long> Cluster::MyRuns(long runs) const {
  std::vector<long> v;
  for (long i = rank_; i < runs; i += size_) v.push_back(i);
  return v;
}

std::vector<RunRecord> Cluster::Gather(const std::vector<RunRecord>& mine, std::size_t dispersions) const {
  if (!g_mpi) {
    std::vector<RunRecord> all;
    for (const RunRecord& r : mine) {
      if (r.run >= 0) all.push_back(r);
    }
    return all;  // MyRuns gave 0 .. runs - 1 in order
  }
  std::string bytes;
  for (const RunRecord& r : mine) {
    if (r.run < 0) continue;
    AppendRecord(r, &bytes);
  }
  // Counts are ints in MPI-3's Gatherv: a rank's share is refused above 2 GB rather than cut.
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    std::fprintf(stderr, "b720 campaign: rank %d: %zu bytes of records exceed one MPI message (2 GB); use more ranks\n", rank_, bytes.size());
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  const int n = static_cast<int>(bytes.size());
  std::vector<int> sizes(rank_ == 0 ? size_ : 0), offsets(rank_ == 0 ? size_ : 0);
  MPI_Gather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::string all_bytes;
  if (rank_ == 0) {
    long total = 0;
    for (int r = 0; r < size_; ++r) {
      offsets[r] = static_cast<int>(total);
      total += sizes[r];
    }
    if (total > std::numeric_limits<int>::max()) {
      std::fprintf(stderr, "b720 campaign: %ld bytes of records exceed one MPI gather (2 GB)\n", total);
      MPI_Abort(MPI_COMM_WORLD, 2);
    }
    all_bytes.resize(static_cast<std::size_t>(total));
  }
  MPI_Gatherv(bytes.data(), n, MPI_BYTE, all_bytes.data(), sizes.data(), offsets.data(), MPI_BYTE, 0, MPI_COMM_WORLD);
  std::vector<RunRecord> all;
  if (rank_ != 0) return all;
  std::size_t pos = 0;
  while (pos < all_bytes.size()) {
    RunRecord r;
    if (!ReadRecord(all_bytes, &pos, dispersions, &r)) {
      std::fprintf(stderr, "b720 campaign: a gathered record is cut short at byte %zu\n", pos);
      MPI_Abort(MPI_COMM_WORLD, 2);
    }
    all.push_back(std::move(r));
  }
  std::sort(all.begin(), all.end(), [](const RunRecord& a, const RunRecord& b) { return a.run < b.run; });
  return all;
}

bool Cluster::Any(bool mine) const {
  if (!g_mpi) return mine;
  int in = mine ? 1 : 0, out = 0;
  MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return out != 0;
}

void Cluster::Barrier() const {
  if (g_mpi) MPI_Barrier(MPI_COMM_WORLD);
}

}  // namespace b720::campaign
