// SPDX-License-Identifier: MIT
#include "b720/output/output_file.h"

#include <fcntl.h>
#include <limits.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace b720::output {
namespace {

std::string DirOf(const std::string& p) {
  const std::size_t s = p.rfind('/');
  return s == std::string::npos ? std::string(".") : (s == 0 ? std::string("/") : p.substr(0, s));
}

std::string BaseOf(const std::string& p) {
  const std::size_t s = p.rfind('/');
  return s == std::string::npos ? p : p.substr(s + 1);
}

/// The file a path finally names: symlinks followed (the target may not exist yet, its
/// directory must). Empty when the directory cannot be resolved.
std::string Resolve(const std::string& path) {
  char buf[PATH_MAX];
  if (::realpath(path.c_str(), buf) != nullptr) return buf;
  // Not there (yet), or a dangling link: resolve the directory and keep the name; a dangling
  // link is followed by name.
  std::string p = path;
  for (int hops = 0; hops < 40; ++hops) {
    char link[PATH_MAX];
    const ssize_t n = ::readlink(p.c_str(), link, sizeof link - 1);
    if (n < 0) break;
    link[n] = '\0';
    p = link[0] == '/' ? std::string(link) : DirOf(p) + "/" + link;
  }
  if (::realpath(DirOf(p).c_str(), buf) == nullptr) return {};
  return std::string(buf) + "/" + BaseOf(p);
}

unsigned UmaskDefaultMode() {
  const mode_t m = ::umask(0);
  ::umask(m);
  return 0666u & ~static_cast<unsigned>(m);
}

}  // namespace

std::optional<OutputFile> OutputFile::Open(const std::string& path, std::string* err) {
  OutputFile f;
  f.path_ = path;
  if (path == "-") {
    f.fd_ = STDOUT_FILENO;
    f.owns_fd_ = false;
    return f;
  }
  f.final_ = Resolve(path);
  if (f.final_.empty()) {
    *err = "cannot write '" + path + "': its directory " + DirOf(path) + " does not exist";
    return std::nullopt;
  }
  struct stat st {};
  if (::stat(f.final_.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) {
      *err = "cannot write '" + path + "': it is a directory";
      return std::nullopt;
    }
    if (!S_ISREG(st.st_mode)) {
      // A FIFO or a device: written in place, never replaced.
      f.fd_ = ::open(f.final_.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
      if (f.fd_ < 0) {
        *err = "cannot write '" + path + "': " + std::strerror(errno);
        return std::nullopt;
      }
      return f;
    }
    f.mode_ = static_cast<unsigned>(st.st_mode) & 07777u;
  } else {
    f.mode_ = UmaskDefaultMode();
  }
  std::string tmpl = DirOf(f.final_) + "/." + BaseOf(f.final_) + ".b720-XXXXXX";
  std::vector<char> t(tmpl.begin(), tmpl.end());
  t.push_back('\0');
  f.fd_ = ::mkostemp(t.data(), O_CLOEXEC);
  if (f.fd_ < 0) {
    *err = "cannot write '" + path + "': cannot create a file in " + DirOf(f.final_) + ": " + std::strerror(errno);
    return std::nullopt;
  }
  f.tmp_ = t.data();
  return f;
}

OutputFile::OutputFile(OutputFile&& o) noexcept
    : path_(std::move(o.path_)), final_(std::move(o.final_)), tmp_(std::move(o.tmp_)), fd_(o.fd_), owns_fd_(o.owns_fd_),
      committed_(o.committed_), errno_(o.errno_), mode_(o.mode_) {
  o.fd_ = -1;
  o.tmp_.clear();
  o.committed_ = true;
}

OutputFile::~OutputFile() { Abandon(); }

bool OutputFile::Write(const char* data, std::size_t n) noexcept {
  while (n > 0) {
    const ssize_t w = ::write(fd_, data, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      errno_ = errno;
      return false;
    }
    data += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

bool OutputFile::Commit(std::string* err) {
  if (tmp_.empty()) {  // standard output, FIFO, device: written in place
    committed_ = true;
    const bool ok = !owns_fd_ || ::close(fd_) == 0;
    fd_ = -1;
    if (!ok) *err = "writing '" + path_ + "' failed: " + std::strerror(errno);
    return ok;
  }
  bool ok = ::fchmod(fd_, static_cast<mode_t>(mode_)) == 0 && ::fsync(fd_) == 0;
  ok = (::close(fd_) == 0) && ok;
  fd_ = -1;
  if (ok) ok = ::rename(tmp_.c_str(), final_.c_str()) == 0;
  if (!ok) {
    *err = "writing '" + path_ + "' failed: " + std::strerror(errno);
    ::unlink(tmp_.c_str());
    tmp_.clear();
    return false;
  }
  tmp_.clear();
  committed_ = true;
  // The rename is durable once the directory is.
  const int dfd = ::open(DirOf(final_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
  return true;
}

void OutputFile::Abandon() noexcept {
  if (fd_ >= 0 && owns_fd_) ::close(fd_);
  fd_ = -1;
  if (!tmp_.empty()) ::unlink(tmp_.c_str());
  tmp_.clear();
}

std::string CheckTargets(const std::vector<std::string>& inputs, const std::vector<std::pair<std::string, std::string>>& outputs) {
  struct Id {
    std::string label, path, resolved;
    bool exists;
    dev_t dev;
    ino_t ino;
  };
  auto id_of = [](const std::string& label, const std::string& p) {
    Id id{label, p, Resolve(p), false, 0, 0};
    struct stat st {};
    if (::stat(p.c_str(), &st) == 0) {
      id.exists = true;
      id.dev = st.st_dev;
      id.ino = st.st_ino;
    }
    return id;
  };
  std::vector<Id> outs, ins;
  int to_stdout = 0;
  for (const auto& [label, p] : outputs) {
    if (p.empty()) continue;
    if (p == "-") {
      if (++to_stdout > 1) return "two outputs on standard output ('-')";
      continue;
    }
    outs.push_back(id_of(label, p));
  }
  for (const auto& p : inputs) ins.push_back(id_of("the input", p));
  auto same = [](const Id& a, const Id& b) {
    if (a.exists && b.exists) return a.dev == b.dev && a.ino == b.ino;
    return !a.resolved.empty() && a.resolved == b.resolved;
  };
  for (std::size_t i = 0; i < outs.size(); ++i) {
    for (std::size_t j = i + 1; j < outs.size(); ++j) {
      if (same(outs[i], outs[j])) return outs[i].label + " and " + outs[j].label + " name the same file ('" + outs[i].path + "')";
    }
    for (const Id& in : ins) {
      if (same(outs[i], in)) return outs[i].label + " '" + outs[i].path + "' is the input '" + in.path + "': it would be overwritten";
    }
    struct stat st {};
    if (outs[i].exists && ::stat(outs[i].path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(outs[i].path.c_str(), W_OK) != 0) {
      return outs[i].label + " '" + outs[i].path + "' is not writable: " + std::strerror(errno);
    }
  }
  return {};
}

}  // namespace b720::output
