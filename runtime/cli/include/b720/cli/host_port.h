// SPDX-License-Identifier: MIT
#pragma once

// HOST:PORT as `b720 fly` and `b720 replay` take it (--fdm-out): the port 1 .. 65535.

#include <charconv>
#include <cstdint>
#include <string>

namespace b720::cli {

[[nodiscard]] inline bool SplitHostPort(const std::string& s, std::string* host, std::uint16_t* port) {
  const auto colon = s.rfind(':');
  if (colon == std::string::npos || colon == 0) return false;
  int p = 0;
  const auto r = std::from_chars(s.data() + colon + 1, s.data() + s.size(), p);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || p < 1 || p > 65535) return false;
  *host = s.substr(0, colon);
  *port = static_cast<std::uint16_t>(p);
  return true;
}

}  // namespace b720::cli
