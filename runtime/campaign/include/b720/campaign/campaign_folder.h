// SPDX-License-Identifier: MIT
#pragma once

// The folder a campaign writes (-o DIR), made so that it survives a failure: the outputs are built
// in a fresh folder beside DIR (`.NAME.b720-partial-XXXXXX`), runs.csv written as the runs finish,
// and only when every output is written and fsync'ed is that folder renamed into place, replacing
// an earlier campaign's folder whole (renameat2 RENAME_EXCHANGE), so DIR never mixes two
// campaigns' files. A lock beside DIR (`.NAME.b720-lock`, flock, removed by its holder) refuses a
// second campaign writing DIR at the same time. A campaign killed or failing midway leaves DIR as
// it was and what it wrote in the partial folder, whose name says so.

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace b720::campaign {

class CampaignFolder {
 public:
  /// What a campaign folder holds; a folder holding anything else is not replaced.
  static constexpr const char* kOutputs[] = {"runs.csv", "summary.json", "campaign.yaml", "scenario.yaml"};
  /// The folder of the kept runs (kept_runs.h), holding only run-NNNNNN.csv and
  /// run-NNNNNN.summary.json files.
  static constexpr const char* kKeptRuns = "runs";

  /// Checks `dir` (missing, or a folder holding at most an earlier campaign's outputs, none of
  /// them one of `inputs`), takes the lock and makes the partial folder with runs.csv open. On
  /// failure returns nullopt with `err` (the message after "error: "); nothing is left behind.
  static std::optional<CampaignFolder> Prepare(const std::string& dir, const std::vector<std::string>& inputs, std::string* err);

  CampaignFolder(CampaignFolder&& o) noexcept;
  CampaignFolder& operator=(CampaignFolder&&) = delete;
  CampaignFolder(const CampaignFolder&) = delete;
  ~CampaignFolder();  ///< releases the lock; an uncommitted partial folder stays (Discard removes it)

  /// Appends to runs.csv (written at once, no buffer kept). False on a failed write, with
  /// failed_file() and error() saying which and why, and the bytes of this call taken back;
  /// every later write fails too.
  bool AppendRuns(const std::string& bytes) noexcept;
  /// Writes `name` (one of kOutputs but runs.csv) in the partial folder, fsync'ed.
  bool Write(const std::string& name, const std::string& text) noexcept;
  /// fsyncs runs.csv and the folder, and renames it into place (the earlier one removed). False
  /// with `err`; the partial folder then stays.
  bool Commit(std::string* err);
  /// Removes the partial folder (nothing worth keeping was written).
  void Discard() noexcept;

  const std::string& partial() const { return partial_; }
  /// Where the kept runs are written (made by the writer; synced and committed with the rest).
  std::string kept_runs() const { return partial_ + "/" + kKeptRuns; }
  /// The folder renamed into place (absolute; a symlinked -o resolved).
  const std::string& target() const { return target_; }
  const std::string& failed_file() const { return failed_; }
  int error() const { return errno_; }
  /// Said after a commit when the earlier folder could not be removed (where it was left).
  const std::string& note() const { return note_; }

 private:
  CampaignFolder() = default;
  bool Fail(const std::string& file, int e) noexcept;
  std::string target_;   ///< the folder renamed into place (a symlinked -o resolved)
  std::string partial_;  ///< the fresh folder beside it
  std::string lock_;     ///< the lock file beside it
  std::string failed_;   ///< the file whose write failed
  std::string note_;
  int lock_fd_ = -1, runs_fd_ = -1;
  off_t runs_bytes_ = 0;  ///< runs.csv's whole rows so far
  int errno_ = 0;
  unsigned mode_ = 0755;  ///< the folder's mode: the replaced folder's, or the umask's default
};

}  // namespace b720::campaign
