// SPDX-License-Identifier: MIT
#include "b720/core/format.h"

#include <charconv>
#include <cmath>

namespace b720::sim {

std::string FormatNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

}  // namespace b720::sim
