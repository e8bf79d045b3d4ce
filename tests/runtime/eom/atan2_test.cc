// SPDX-License-Identifier: MIT
// Atan2Of against long double atan2l where its fdlibm polynomial serves (x > 0, |y| < 0.4375 x),
// beside glibc's std::atan2 on the same points; exactly std::atan2 elsewhere; special values.

#include "b720/core/atan2.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace {

using b720::eom::Atan2Of;

double UlpError(double got, long double want) {
  const double w = static_cast<double>(want);
  const double ulp = std::nextafter(std::fabs(w), std::numeric_limits<double>::infinity()) - std::fabs(w);
  return static_cast<double>(std::fabs(static_cast<long double>(got) - want) / ulp);
}

TEST(Atan2Test, WithinTwoUlpsWhereThePolynomialServes) {
  std::mt19937_64 rng(27);
  std::uniform_real_distribution<double> speed(1.0, 1000.0), ratio(-0.4375, 0.4375);
  double worst = 0.0, worst_libm = 0.0, worst_apart = 0.0;
  for (int i = 0; i < 1000000; ++i) {
    // Half the ratios spread over the range, half toward zero (small angles, the usual ones).
    const double x = speed(rng), q = i % 2 == 0 ? ratio(rng) : ratio(rng) * std::ldexp(1.0, -(i % 40));
    const double y = q * x;
    const long double want = atan2l(static_cast<long double>(y), static_cast<long double>(x));
    const double got = Atan2Of(y, x), libm = std::atan2(y, x);
    worst = std::fmax(worst, UlpError(got, want));
    worst_libm = std::fmax(worst_libm, UlpError(libm, want));
    worst_apart = std::fmax(worst_apart, UlpError(got, libm));
  }
  EXPECT_LT(worst, 2.0);
  EXPECT_LE(worst_apart, 2.0);
  RecordProperty("max_ulp_atan2of", std::to_string(worst));
  RecordProperty("max_ulp_std_atan2", std::to_string(worst_libm));
  RecordProperty("max_ulp_apart", std::to_string(worst_apart));
  std::printf("Atan2Of %.3f ulp, std::atan2 %.3f ulp from atan2l; %.1f ulp apart at most\n", worst, worst_libm, worst_apart);
}

TEST(Atan2Test, ElsewhereIsLibm) {
  const double inf = std::numeric_limits<double>::infinity();
  for (const double y : {0.4375, -0.4375, 0.5, -3.0, 1.0, 100.0, 0.0, -0.0, inf, -inf}) {
    for (const double x : {1.0, 0.0, -0.0, -1.0, -100.0, -inf}) {
      if (x > 0.0 && std::fabs(y) < 0.4375 * x) continue;
      EXPECT_EQ(Atan2Of(y, x), std::atan2(y, x)) << y << " " << x;
      EXPECT_EQ(std::signbit(Atan2Of(y, x)), std::signbit(std::atan2(y, x))) << y << " " << x;
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(Atan2Of(nan, 1.0)));
  EXPECT_TRUE(std::isnan(Atan2Of(1.0, nan)));
}

TEST(Atan2Test, SpecialValues) {
  EXPECT_EQ(Atan2Of(0.0, 5.0), 0.0);
  EXPECT_FALSE(std::signbit(Atan2Of(0.0, 5.0)));
  EXPECT_TRUE(std::signbit(Atan2Of(-0.0, 5.0)));
  EXPECT_EQ(Atan2Of(1e-300, 1.0), 1e-300);
  EXPECT_EQ(Atan2Of(3.0, std::numeric_limits<double>::infinity()), 0.0);
  EXPECT_TRUE(std::signbit(Atan2Of(-3.0, std::numeric_limits<double>::infinity())));
  // Odd in y.
  for (const double y : {0.001, 0.1, 0.3, 0.43}) EXPECT_EQ(Atan2Of(-y, 1.0), -Atan2Of(y, 1.0));
}

}  // namespace
