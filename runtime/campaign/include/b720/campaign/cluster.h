// SPDX-License-Identifier: MIT
#pragma once

// The processes a campaign runs on: one (the default build), or the ranks of an MPI job
// (-DB720_MPI=ON, `mpirun -np P b720 campaign ...`). Rank r flies runs r, r + P, r + 2P, ...
// (interleaved, so each rank gets early and late runs alike); rank 0 gathers every record
// and writes the outputs. MPI is used from the calling thread only (MPI_THREAD_FUNNELED).

#include <string>
#include <vector>

#include "b720/campaign/run_record.h"

namespace b720::campaign {

class Cluster {
 public:
  /// Starts MPI when the build has it (MPI_Init_thread); a no-op otherwise.
  Cluster();
  ~Cluster();  ///< MPI_Finalize
  Cluster(const Cluster&) = delete;
  Cluster& operator=(const Cluster&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// "Open MPI 4.1.4, 2 ranks" or "no MPI in this build".
  std::string Describe() const;

  /// This rank's runs of a campaign of `runs`.
  [[nodiscard]] std::vector<long> MyRuns(long runs) const;

  /// Every rank's records (each rank passes its own); rank 0 gets them all, in run order, the
  /// runs not flown left out; other ranks get an empty list. A collective call.
  [[nodiscard]] std::vector<RunRecord> Gather(const std::vector<RunRecord>& mine, std::size_t dispersions) const;

  /// True on every rank when any rank's argument is true (a collective call): one rank
  /// interrupted marks the whole campaign interrupted.
  [[nodiscard]] bool Any(bool mine) const;

  /// Returns on every rank once every rank has called it: no rank ends before rank 0 has written
  /// the outputs (mpirun ends the job at the first rank with a non-zero exit status).
  void Barrier() const;

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace b720::campaign
