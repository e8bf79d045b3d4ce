// SPDX-License-Identifier: MIT
#include "b720/core/utf8.h"

namespace b720::core {

Utf8Sequence DecodeUtf8(std::string_view s, std::size_t i) noexcept {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned c = b(i);
  if (c < 0x80) return {Utf8::kValid, 1};
  std::size_t len = 0;
  unsigned lo = 0x80, hi = 0xBF;  // the second byte's range
  if (c >= 0xC2 && c <= 0xDF) len = 2;
  else if (c == 0xE0) len = 3, lo = 0xA0;
  else if (c >= 0xE1 && c <= 0xEC) len = 3;
  else if (c == 0xED) len = 3, hi = 0x9F;
  else if (c >= 0xEE && c <= 0xEF) len = 3;
  else if (c == 0xF0) len = 4, lo = 0x90;
  else if (c >= 0xF1 && c <= 0xF3) len = 4;
  else if (c == 0xF4) len = 4, hi = 0x8F;
  else return {Utf8::kInvalid, 0};
  for (std::size_t k = 1; k < len; ++k) {
    if (i + k >= s.size()) return {Utf8::kUnfinished, 0};
    const unsigned t = b(i + k);
    if (t < (k == 1 ? lo : 0x80) || t > (k == 1 ? hi : 0xBF)) return {Utf8::kInvalid, 0};
  }
  return {Utf8::kValid, len};
}

std::size_t FirstInvalidUtf8(std::string_view s) noexcept {
  for (std::size_t i = 0; i < s.size();) {
    const Utf8Sequence d = DecodeUtf8(s, i);
    if (d.kind != Utf8::kValid) return i;
    i += d.len;
  }
  return std::string::npos;
}

}  // namespace b720::core
