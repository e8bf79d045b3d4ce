// SPDX-License-Identifier: MIT
// WrapDeg180 against std::remainder(x, 360), bit for bit: a dense grid over +-1,000 deg, the
// neighbours of every boundary (+-0, +-180, +-360, +-540) and of a spread of magnitudes, NaN and
// the infinities.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "b720/core/wrap_deg.h"

namespace b720::core {
namespace {

// The bits of both, NaN's payload aside (any NaN in gives a NaN out either way).
::testing::AssertionResult SameBits(double x) {
  const double want = std::remainder(x, 360.0), got = WrapDeg180(x);
  if (std::isnan(want) && std::isnan(got)) return ::testing::AssertionSuccess();
  if (std::bit_cast<std::uint64_t>(want) == std::bit_cast<std::uint64_t>(got)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "x " << x << ": std::remainder " << want << ", WrapDeg180 " << got;
}

TEST(WrapDegTest, DenseGridMatchesRemainderBits) {
  int n = 0;
  for (int i = -64000; i <= 64000; ++i) {  // every 1/64 deg over +-1,000: hits each boundary exactly
    const double x = i / 64.0;
    ASSERT_TRUE(SameBits(x));
    ASSERT_TRUE(SameBits(x + 1.0 / 3.0));  // and values off the binary grid
    n += 2;
  }
  EXPECT_EQ(n, 2 * 128001);
}

TEST(WrapDegTest, BoundariesAndTheirNeighbours) {
  const double inf = std::numeric_limits<double>::infinity();
  for (const double b : {0.0, 180.0, 360.0, 540.0, 720.0, 900.0}) {
    for (const double s : {1.0, -1.0}) {
      double up = s * b, down = s * b;
      for (int k = 0; k < 64; ++k) {  // 64 ulps each way
        ASSERT_TRUE(SameBits(up));
        ASSERT_TRUE(SameBits(down));
        up = std::nextafter(up, inf);
        down = std::nextafter(down, -inf);
      }
    }
  }
  // The signs of zero: -0 stays -0, and -360 gives -0 (x + 360 would give +0).
  EXPECT_TRUE(std::signbit(WrapDeg180(-0.0)));
  EXPECT_TRUE(std::signbit(WrapDeg180(-360.0)));
  EXPECT_FALSE(std::signbit(WrapDeg180(360.0)));
  EXPECT_EQ(WrapDeg180(540.0), -180.0);  // 1.5 rounds to the even 2
  EXPECT_EQ(WrapDeg180(-540.0), 180.0);
  EXPECT_EQ(WrapDeg180(180.0), 180.0);
  EXPECT_EQ(WrapDeg180(-180.0), -180.0);
  EXPECT_TRUE(std::isnan(WrapDeg180(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(std::isnan(WrapDeg180(inf)));
  EXPECT_TRUE(std::isnan(WrapDeg180(-inf)));
  EXPECT_TRUE(SameBits(std::numeric_limits<double>::denorm_min()));
  EXPECT_TRUE(SameBits(-std::numeric_limits<double>::denorm_min()));
  EXPECT_TRUE(SameBits(std::numeric_limits<double>::max()));
}

TEST(WrapDegTest, RandomMagnitudesMatchRemainderBits) {
  std::mt19937_64 rng(720);
  std::uniform_real_distribution<double> near(-1100.0, 1100.0);
  std::uniform_int_distribution<std::uint64_t> bits;
  for (int i = 0; i < 200000; ++i) {
    ASSERT_TRUE(SameBits(near(rng)));
    ASSERT_TRUE(SameBits(std::bit_cast<double>(bits(rng))));  // any double, NaNs included
  }
}

}  // namespace
}  // namespace b720::core
