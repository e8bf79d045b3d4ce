// SPDX-License-Identifier: MIT
#include "b720/core/read_file.h"

#include <cerrno>
#include <filesystem>
#include <fstream>

namespace b720::core {

ReadResult ReadFileBounded(const std::string& path, std::size_t max_bytes, std::string* text) {
  text->clear();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return {ReadStatus::kDirectory};
  std::ifstream f(path, std::ios::binary);
  if (!f) return {ReadStatus::kUnreadable, errno};
  char buf[65536];
  while (text->size() <= max_bytes && (f.read(buf, sizeof buf) || f.gcount() > 0)) text->append(buf, static_cast<std::size_t>(f.gcount()));
  if (f.bad()) return {ReadStatus::kUnreadable, errno};
  if (text->size() > max_bytes) {
    text->resize(max_bytes + 1);
    return {ReadStatus::kTooLarge};
  }
  return {ReadStatus::kOk};
}

}  // namespace b720::core
