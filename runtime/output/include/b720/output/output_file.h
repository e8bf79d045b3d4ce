// SPDX-License-Identifier: MIT
#pragma once

// Output files that cannot be hijacked or half-written. A regular target is written to a new
// file made with mkstemp (O_CREAT | O_EXCL, an unpredictable name, never through a symlink)
// beside the final file, then flushed, fsync'ed, given the replaced file's mode (or the umask's
// default), renamed over it and the directory fsync'ed: a reader sees the old file or the whole
// new one. A symlinked target is resolved and its final file replaced (the link stays). "-"
// writes to standard output; an existing FIFO or device is written in place, never replaced.

#include <optional>
#include <string>
#include <vector>

namespace b720::output {

class OutputFile {
 public:
  /// Prepares the output for `path`. On failure returns nullopt with `err` saying why.
  static std::optional<OutputFile> Open(const std::string& path, std::string* err);

  OutputFile(OutputFile&& o) noexcept;
  OutputFile& operator=(OutputFile&&) = delete;
  OutputFile(const OutputFile&) = delete;
  ~OutputFile();  ///< a file not committed is removed (its temporary name never survives)

  /// Writes all of it; false (with errno kept in error()) on a short or failed write.
  bool Write(const char* data, std::size_t n) noexcept;
  /// Flushes and puts the file in place. False with `err` on any failure (the temporary removed).
  bool Commit(std::string* err);
  /// Removes the temporary file now (a regular target is left as it was).
  void Abandon() noexcept;

  const std::string& path() const { return path_; }
  int error() const { return errno_; }

 private:
  OutputFile() = default;
  std::string path_;       ///< as given
  std::string final_;      ///< the file that is replaced (symlinks resolved)
  std::string tmp_;        ///< the temporary (empty when written in place)
  int fd_ = -1;
  bool owns_fd_ = true;    ///< false for standard output
  bool committed_ = false;
  int errno_ = 0;
  unsigned mode_ = 0;      ///< the mode the committed file gets
};

/// Before anything is opened: refuses outputs that name each other or an input (the same file
/// by path or by inode), two outputs on standard output, and an existing regular target that is
/// not writable. `inputs` are files the run reads; `outputs` pairs a label ("-o", "--summary")
/// with a path (empty: not asked for). Returns empty or the reason.
[[nodiscard]] std::string CheckTargets(const std::vector<std::string>& inputs,
                                       const std::vector<std::pair<std::string, std::string>>& outputs);

}  // namespace b720::output
