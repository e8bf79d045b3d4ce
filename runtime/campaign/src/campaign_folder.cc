// SPDX-License-Identifier: MIT
#include "b720/campaign/campaign_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <vector>

#include "b720/output/output_file.h"

namespace b720::campaign {
namespace {

namespace fs = std::filesystem;

constexpr const char* kNothing = "; nothing was written";

/// ".NAME.SUFFIX", the hidden names beside the folder (appended: GCC 12's -Wrestrict misfires
/// on "." + name).
std::string Beside(const std::string& name, const char* suffix) {
  std::string s(1, '.');
  s.append(name).push_back('.');
  return s.append(suffix);
}

bool IsOutput(const std::string& name) {
  for (const char* o : CampaignFolder::kOutputs) {
    if (name == o) return true;
  }
  return false;
}

/// write(2) until all of it is written: a signal (the campaign takes several) may cut it short.
bool WriteAll(int fd, const char* p, std::size_t n) noexcept {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      if (w == 0) errno = EIO;
      return false;
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

bool SyncPath(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
}

/// A kept run's file name: run-NNNNNN.csv or run-NNNNNN.summary.json (kept_runs.h), digits only.
bool IsKeptRunFile(const std::string& name) {
  if (name.rfind("run-", 0) != 0) return false;
  std::size_t i = 4;
  while (i < name.size() && name[i] >= '0' && name[i] <= '9') ++i;
  const std::string rest = name.substr(i);
  return i > 4 && (rest == ".csv" || rest == ".summary.json");
}

/// Why `dir/runs` is not a kept-runs folder a campaign may replace (empty: it is).
std::string NotKeptRuns(const fs::path& runs) {
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(runs, ec)) {
    const std::string name = e.path().filename().string();
    if (!IsKeptRunFile(name) || !fs::is_regular_file(e.symlink_status(ec))) return "holds '" + name + "', which no campaign writes";
  }
  return ec ? ec.message() : "";
}

/// Removes a folder holding at most a campaign's outputs; false if anything else is in it.
bool RemoveOutputsFolder(const std::string& dir) noexcept {
  for (const char* o : CampaignFolder::kOutputs) ::unlink((dir + "/" + o).c_str());
  const std::string runs = dir + "/" + CampaignFolder::kKeptRuns;
  std::error_code ec;
  std::vector<std::string> kept;
  for (const fs::directory_entry& e : fs::directory_iterator(runs, ec)) {
    if (IsKeptRunFile(e.path().filename().string())) kept.push_back(e.path().string());
  }
  for (const std::string& k : kept) ::unlink(k.c_str());
  ::rmdir(runs.c_str());
  return ::rmdir(dir.c_str()) == 0;
}

/// Takes the lock file `path`: flock on it, and the file still the one at `path` (a holder
/// removes it before it lets go, so a lock taken on a removed file is taken again). -1 with
/// errno EWOULDBLOCK when another campaign holds it.
int TakeLock(const std::string& path) {
  for (;;) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0600);
    if (fd < 0) return -1;
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      ::close(fd);
      errno = e;
      return -1;
    }
    struct stat held {}, now {};
    if (::fstat(fd, &held) == 0 && ::lstat(path.c_str(), &now) == 0 && held.st_dev == now.st_dev && held.st_ino == now.st_ino) return fd;
    ::close(fd);
  }
}

}  // namespace

std::optional<CampaignFolder> CampaignFolder::Prepare(const std::string& dir, const std::vector<std::string>& inputs, std::string* err) {
  const std::string o = "-o " + dir;
  std::error_code ec;
  const fs::path given(dir);
  fs::path target;
  const fs::file_status link = fs::symlink_status(given, ec);
  const fs::file_status st = fs::status(given, ec);
  if (fs::is_symlink(link) && !fs::exists(st)) {
    *err = o + " is a symbolic link to '" + fs::read_symlink(given, ec).string() + "', which does not exist: make that folder, or give another" + kNothing;
    return std::nullopt;
  }
  if (fs::exists(st) && !fs::is_directory(st)) {
    *err = o + " exists and is not a folder" + kNothing;
    return std::nullopt;
  }
  // The folder renamed into place is the one DIR names: a symlink's target (the link stays).
  target = fs::exists(st) ? fs::canonical(given, ec) : fs::absolute(given, ec).lexically_normal();
  if (!target.has_filename()) target = target.parent_path();
  if (ec || target == target.root_path()) {
    *err = o + ": " + (ec ? ec.message() : std::string("the root cannot be a campaign's folder")) + kNothing;
    return std::nullopt;
  }
  const fs::path parent = target.parent_path();
  const std::string name = target.filename().string();
  if (fs::create_directories(parent, ec); ec) {
    *err = o + ": " + ec.message();
    return std::nullopt;
  }
  {
    // The outputs never replace the campaign or its scenario (an -o naming their folder).
    const std::string its = o + ": its ";
    std::vector<std::pair<std::string, std::string>> outs;
    for (const char* f : kOutputs) outs.emplace_back(its + f, (given / f).string());
    if (const std::string why = output::CheckTargets(inputs, outs); !why.empty()) {
      *err = why + kNothing;
      return std::nullopt;
    }
  }
  CampaignFolder f;
  f.target_ = target.string();
  f.lock_ = (parent / Beside(name, "b720-lock")).string();
  f.lock_fd_ = TakeLock(f.lock_);
  if (f.lock_fd_ < 0) {
    const bool held = errno == EWOULDBLOCK;
    *err = o + (held ? ": another campaign is writing it (it holds " + f.lock_ + ")" : ": cannot take the lock " + f.lock_ + ": " + std::strerror(errno)) + kNothing;
    f.lock_.clear();  // not ours to remove
    return std::nullopt;
  }
  // Under the lock: what the folder holds now is what the rename replaces.
  if (fs::is_directory(st)) {
    for (const fs::directory_entry& e : fs::directory_iterator(target, ec)) {
      const std::string entry = e.path().filename().string();
      const fs::file_status es = e.symlink_status(ec);
      if (IsOutput(entry) && fs::is_regular_file(es)) continue;
      const std::string shown = (given / entry).string();
      if (entry == kKeptRuns && fs::is_directory(es)) {
        const std::string why = NotKeptRuns(e.path());
        if (why.empty()) continue;
        *err = shown + " " + why + ": a campaign replaces its folder whole and would drop it" + kNothing;
        return std::nullopt;
      }
      if (IsOutput(entry)) {
        *err = shown + (fs::is_directory(es) ? ": it is a directory" : ": not a regular file; a campaign replaces its folder whole and would drop it") + kNothing;
      } else {
        *err = o + " holds '" + entry + "', which no campaign writes: a campaign replaces its folder whole; give a new or empty folder, or an earlier campaign's" +
               kNothing;
      }
      return std::nullopt;
    }
    if (ec) {
      *err = o + ": " + ec.message() + kNothing;
      return std::nullopt;
    }
    struct stat ts {};
    if (::stat(f.target_.c_str(), &ts) == 0) f.mode_ = ts.st_mode & 07777;
  } else {
    const mode_t mask = ::umask(0);  // read it: a new folder gets the umask's default mode
    ::umask(mask);
    f.mode_ = 0777 & ~mask;
  }
  std::string tmpl = (parent / Beside(name, "b720-partial-XXXXXX")).string();
  if (!::mkdtemp(tmpl.data())) {
    *err = o + ": cannot make its partial folder " + tmpl + ": " + std::strerror(errno) + kNothing;
    return std::nullopt;
  }
  f.partial_ = tmpl;
  f.runs_fd_ = ::open((f.partial_ + "/runs.csv").c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (f.runs_fd_ < 0) {
    *err = f.partial_ + "/runs.csv: " + std::strerror(errno) + kNothing;
    f.Discard();
    return std::nullopt;
  }
  return f;
}

CampaignFolder::CampaignFolder(CampaignFolder&& o) noexcept
    : target_(std::move(o.target_)), partial_(std::move(o.partial_)), lock_(std::move(o.lock_)), failed_(std::move(o.failed_)), note_(std::move(o.note_)),
      lock_fd_(o.lock_fd_), runs_fd_(o.runs_fd_), runs_bytes_(o.runs_bytes_), errno_(o.errno_), mode_(o.mode_) {
  o.lock_fd_ = o.runs_fd_ = -1;
  o.lock_.clear();
}

CampaignFolder::~CampaignFolder() {
  if (runs_fd_ >= 0) ::close(runs_fd_);
  // A partial folder kept (a failed write) is readable as DIR would have been (mkdtemp made it 0700).
  if (!partial_.empty()) ::chmod(partial_.c_str(), mode_);
  // Removed while still held: a campaign that opened it meanwhile finds its lock stale and retries.
  if (lock_fd_ >= 0) {
    ::unlink(lock_.c_str());
    ::close(lock_fd_);
  }
}

bool CampaignFolder::Fail(const std::string& file, int e) noexcept {
  if (failed_.empty()) {
    failed_ = file;
    errno_ = e;
  }
  return false;
}

bool CampaignFolder::AppendRuns(const std::string& bytes) noexcept {
  if (!failed_.empty()) return false;
  if (!WriteAll(runs_fd_, bytes.data(), bytes.size())) {
    const int e = errno;
    // A row cut by a full disk is taken back: the file ends with the last whole row.
    if (::ftruncate(runs_fd_, runs_bytes_) == 0) ::lseek(runs_fd_, runs_bytes_, SEEK_SET);
    return Fail(partial_ + "/runs.csv", e);
  }
  runs_bytes_ += static_cast<off_t>(bytes.size());
  return true;
}

bool CampaignFolder::Write(const std::string& name, const std::string& text) noexcept {
  const std::string path = partial_ + "/" + name;
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) return Fail(path, errno);
  const bool ok = WriteAll(fd, text.data(), text.size()) && ::fsync(fd) == 0;
  const int e = errno;
  if (::close(fd) != 0 && ok) return Fail(path, errno);
  return ok ? true : Fail(path, e);
}

bool CampaignFolder::Commit(std::string* err) {
  auto fail = [&](const std::string& what) {
    *err = what + ": " + std::strerror(errno);
    return false;
  };
  if (!failed_.empty()) return fail(failed_);
  if (::fsync(runs_fd_) != 0) return fail(partial_ + "/runs.csv");
  const int fd = runs_fd_;
  runs_fd_ = -1;
  if (::close(fd) != 0) return fail(partial_ + "/runs.csv");
  if (std::error_code ec; fs::is_directory(kept_runs(), ec) && (::chmod(kept_runs().c_str(), mode_) != 0 || !SyncPath(kept_runs()))) return fail(kept_runs());
  if (::chmod(partial_.c_str(), mode_) != 0 || !SyncPath(partial_)) return fail(partial_);
  struct stat ts {};
  if (::lstat(target_.c_str(), &ts) != 0) {
    if (::rename(partial_.c_str(), target_.c_str()) != 0) return fail("renaming " + partial_ + " to " + target_);
  } else if (::renameat2(AT_FDCWD, partial_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
    // One step: a reader sees the earlier campaign's folder or this one. The earlier now has
    // the partial name.
    if (!RemoveOutputsFolder(partial_)) note_ = "the earlier outputs' folder was left at " + partial_;
  } else if (errno == EINVAL || errno == ENOSYS || errno == ENOTSUP) {
    // No exchange on this file system: the earlier folder steps aside, then this one comes in
    // (DIR is missing for a moment, never mixed).
    const fs::path t(target_);
    std::string aside = (t.parent_path() / Beside(t.filename().string(), "b720-earlier-XXXXXX")).string();
    if (!::mkdtemp(aside.data())) return fail(aside);
    if (::rename(target_.c_str(), aside.c_str()) != 0) {
      const int e = errno;
      ::rmdir(aside.c_str());
      errno = e;
      return fail("renaming " + target_ + " aside");
    }
    if (::rename(partial_.c_str(), target_.c_str()) != 0) {
      const int e = errno;
      ::rename(aside.c_str(), target_.c_str());  // put the earlier one back
      errno = e;
      return fail("renaming " + partial_ + " to " + target_);
    }
    if (!RemoveOutputsFolder(aside)) note_ = "the earlier outputs' folder was left at " + aside;
  } else {
    return fail("renaming " + partial_ + " to " + target_);
  }
  partial_.clear();
  SyncPath(fs::path(target_).parent_path().string());
  return true;
}

void CampaignFolder::Discard() noexcept {
  if (runs_fd_ >= 0) ::close(runs_fd_);
  runs_fd_ = -1;
  if (!partial_.empty()) RemoveOutputsFolder(partial_);
  partial_.clear();
}

}  // namespace b720::campaign
