// SPDX-License-Identifier: MIT
#include "b720/core/format.h"

#include <charconv>
#include <cmath>

namespace b720::core {

std::string FormatNumber(double v) {
  if (!std::isfinite(v)) return "null";
  return FormatShortest(v);
}

std::string FormatShortest(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

void AppendNumberOrEmpty(std::string* out, double v) {
  if (!std::isfinite(v)) return;
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  out->append(buf, r.ptr);
}

std::string FormatForMessage(double v) {
  char b[64];
  if (v == 0.0 || (std::fabs(v) >= 1e-4 && std::fabs(v) < 1e15)) {
    const auto r = std::to_chars(b, b + sizeof b, v, std::chars_format::fixed);
    return std::string(b, r.ptr);
  }
  return FormatNumber(v);
}

}  // namespace b720::core
