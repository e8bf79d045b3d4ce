// SPDX-License-Identifier: MIT
#pragma once

// The one UTF-8 decoder: well-formed UTF-8 as Unicode 15 table 3-7 (RFC 3629) defines it, where
// the second byte's range depends on the first, which rules out overlong forms, surrogates and
// code points above U+10FFFF. The scenario and campaign loaders refuse text that is not; the JSON
// writer and the terminal escaper pass well-formed sequences and replace or escape the rest.

#include <cstddef>
#include <string>
#include <string_view>

namespace b720::core {

enum class Utf8 {
  kValid,       ///< a well-formed sequence of `len` bytes
  kInvalid,     ///< the byte at i starts no well-formed sequence
  kUnfinished,  ///< a sequence that would be well-formed but the text ends inside it
};

struct Utf8Sequence {
  Utf8 kind;
  std::size_t len;  ///< bytes of a valid sequence, 0 otherwise
};

/// The sequence starting at s[i] (i < s.size()).
[[nodiscard]] Utf8Sequence DecodeUtf8(std::string_view s, std::size_t i) noexcept;

/// Position of the first byte that starts no well-formed sequence (an unfinished one at the end
/// counts), or std::string::npos when all of `s` is well-formed UTF-8.
[[nodiscard]] std::size_t FirstInvalidUtf8(std::string_view s) noexcept;

}  // namespace b720::core
