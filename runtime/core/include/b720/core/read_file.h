// SPDX-License-Identifier: MIT
#pragma once

// The one bounded file reader: a scenario, a campaign or a base scenario is a page of text, so a
// file larger than the bound (or /dev/zero) is refused after reading one byte past it, never held
// in memory whole.

#include <cstddef>
#include <string>

namespace b720::core {

enum class ReadStatus { kOk, kDirectory, kUnreadable, kTooLarge };

struct ReadResult {
  ReadStatus status;
  int error_number = 0;  ///< errno of kUnreadable
};

/// Reads `path` into *text: all of it when it holds at most `max_bytes`; otherwise the first
/// max_bytes + 1 bytes and kTooLarge.
[[nodiscard]] ReadResult ReadFileBounded(const std::string& path, std::size_t max_bytes, std::string* text);

}  // namespace b720::core
