// SPDX-License-Identifier: MIT
#pragma once

// Philox4x32-10 (Salmon, Moraes, Dror and Shaw, "Parallel Random Numbers: As Easy as 1, 2, 3",
// SC11): a counter-based generator. Its output is a pure function of (counter, key), so run i of
// a campaign draws the same numbers whichever thread or process flies it and in whatever order.
// Checked against Random123's known-answer vectors (tests/runtime/campaign/philox_test.cc).

#include <array>
#include <cstdint>

namespace b720::campaign {

using PhiloxCounter = std::array<std::uint32_t, 4>;
using PhiloxKey = std::array<std::uint32_t, 2>;

[[nodiscard]] constexpr PhiloxCounter Philox4x32(PhiloxCounter c, PhiloxKey k) noexcept {
  constexpr std::uint32_t kM0 = 0xD2511F53u, kM1 = 0xCD9E8D57u;  // round multipliers
  constexpr std::uint32_t kW0 = 0x9E3779B9u, kW1 = 0xBB67AE85u;  // Weyl key increments
  for (int round = 0; round < 10; ++round) {
    if (round > 0) {
      k[0] += kW0;
      k[1] += kW1;
    }
    const std::uint64_t p0 = static_cast<std::uint64_t>(kM0) * c[0];
    const std::uint64_t p1 = static_cast<std::uint64_t>(kM1) * c[2];
    c = {static_cast<std::uint32_t>(p1 >> 32) ^ c[1] ^ k[0], static_cast<std::uint32_t>(p1),
         static_cast<std::uint32_t>(p0 >> 32) ^ c[3] ^ k[1], static_cast<std::uint32_t>(p0)};
  }
  return c;
}

/// A uniform double in (0, 1), never 0 or 1 (so its logarithm is finite), from 52 random bits:
/// (k + 1/2) / 2^52 is exact for every k (with 53 bits the top one would round up to 1).
[[nodiscard]] constexpr double UnitOpen(std::uint32_t hi, std::uint32_t lo) noexcept {
  const std::uint64_t bits = ((static_cast<std::uint64_t>(hi) << 32) | lo) >> 12;
  return (static_cast<double>(bits) + 0.5) * 0x1.0p-52;
}

}  // namespace b720::campaign
