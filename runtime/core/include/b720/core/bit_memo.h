// SPDX-License-Identifier: MIT
#pragma once

// A one-entry memo keyed on the exact bits of N doubles: what a step recomputes from inputs that
// rarely change (the runway's terms, the configuration's) is reused while every input keeps its
// bits, so the result is the one a fresh computation gives, byte for byte. Trivially
// constructible, so a `thread_local BitMemo` is zero-initialized (not valid) with no per-access
// initialization guard.

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace b720::core {

template <std::size_t N, class T>
struct BitMemo {
  std::uint64_t key[N];
  bool valid;
  T value;

  /// The value for `inputs`: the held one while they keep their bits, else compute() stored.
  template <class Compute>
  const T& Get(const double (&inputs)[N], Compute&& compute) {
    std::uint64_t k[N];
    std::memcpy(k, inputs, sizeof k);
    if (!valid || std::memcmp(k, key, sizeof k) != 0) {
      value = compute();
      std::memcpy(key, k, sizeof k);
      valid = true;
    }
    return value;
  }
};

}  // namespace b720::core
