// SPDX-License-Identifier: MIT
// The peaks-over-threshold tail (tails.h) on samples drawn from known distributions: the tail
// probability beyond a limit past most of the sample is recovered within the tolerance the fit's
// own spread allows at k = 500 exceedances, and the bootstrap interval holds the truth.

#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "b720/campaign/dispersion.h"
#include "b720/campaign/philox.h"
#include "b720/campaign/tails.h"

namespace {

using namespace b720::campaign;

/// n uniforms in (0, 1) from Philox at key (seed, 0).
std::vector<double> Uniforms(int n, std::uint32_t seed) {
  std::vector<double> u;
  for (int i = 0; i < n; ++i) {
    const PhiloxCounter c = Philox4x32({static_cast<std::uint32_t>(i), 0u, 0u, 0u}, {seed, 0u});
    u.push_back(UnitOpen(c[0], c[1]));
  }
  return u;
}

TEST(TailsTest, GeneralisedParetoSampleRecoversItsTail) {
  // GPD(xi 0.2, sigma 1) by its inverse: P(Y > 10) = (1 + 0.2 * 10)^-5 = 3^-5.
  std::vector<double> y;
  for (const double u : Uniforms(5000, 1)) y.push_back((std::pow(u, -0.2) - 1.0) / 0.2);
  const double truth = std::pow(3.0, -5.0);
  const TailEstimate t = TailAbove(y, 10.0);
  ASSERT_TRUE(t.ok) << t.why;
  EXPECT_EQ(t.k, 500);
  EXPECT_TRUE(t.extrapolated);
  EXPECT_NEAR(t.xi, 0.2, 0.1);
  EXPECT_NEAR(t.probability / truth, 1.0, 0.3);
  EXPECT_LT(t.lo, truth);
  EXPECT_GT(t.hi, truth);
}

TEST(TailsTest, ExponentialSampleRecoversItsTail) {
  std::vector<double> y;
  for (const double u : Uniforms(5000, 2)) y.push_back(-std::log(u));
  const double truth = std::exp(-7.0);  // beyond the sample's reach: about 5 of 5,000 expected
  const TailEstimate t = TailAbove(y, 7.0);
  ASSERT_TRUE(t.ok) << t.why;
  EXPECT_NEAR(t.xi, 0.0, 0.1);
  EXPECT_NEAR(t.probability / truth, 1.0, 0.5);
  EXPECT_LT(t.lo, truth);
  EXPECT_GT(t.hi, truth);
}

TEST(TailsTest, NormalSampleBothTails) {
  // Box-Muller normals; P(X > 3) = P(X < -3) = 1.35e-3. A normal's tail is the GPD's only in the
  // limit (xi -> 0 slowly from below): a factor of 2 is what the method can promise.
  const std::vector<double> u = Uniforms(10000, 3);
  std::vector<double> x;
  for (std::size_t i = 0; i + 1 < u.size(); i += 2) {
    x.push_back(std::sqrt(-2.0 * std::log(u[i])) * std::cos(2.0 * M_PI * u[i + 1]));
    x.push_back(std::sqrt(-2.0 * std::log(u[i])) * std::sin(2.0 * M_PI * u[i + 1]));
  }
  const double truth = NormalUpperTail(3.0);
  const TailEstimate hi = TailAbove(x, 3.0), lo = TailBelow(x, -3.0);
  ASSERT_TRUE(hi.ok && lo.ok);
  for (const TailEstimate& t : {hi, lo}) {
    EXPECT_GT(t.probability, truth / 2.0);
    EXPECT_LT(t.probability, truth * 2.0);
    EXPECT_LT(t.lo, truth);
    EXPECT_GT(t.hi, truth);
  }
  EXPECT_LT(lo.threshold, 0.0);  // the lower tail's threshold in the values' own sign
}

TEST(TailsTest, LimitInsideTheBodyIsTheSampleFraction) {
  std::vector<double> y;
  for (const double u : Uniforms(1000, 4)) y.push_back(-std::log(u));
  const TailEstimate t = TailAbove(y, 0.5);
  ASSERT_TRUE(t.ok);
  EXPECT_FALSE(t.extrapolated);
  EXPECT_DOUBLE_EQ(t.probability, static_cast<double>(t.observed_above) / 1000.0);
}

TEST(TailsTest, DeterministicWhateverTheOrder) {
  std::vector<double> y;
  for (const double u : Uniforms(400, 5)) y.push_back(-std::log(u));
  const TailEstimate a = TailAbove(y, 6.0);
  std::vector<double> r(y.rbegin(), y.rend());
  const TailEstimate b = TailAbove(r, 6.0);
  EXPECT_EQ(a.probability, b.probability);
  const TailEstimate c = TailAbove(y, 6.0);
  EXPECT_EQ(a.lo, c.lo);
  EXPECT_EQ(a.hi, c.hi);
}

TEST(TailsTest, TooFewValuesOrNoTailIsNotEnoughData) {
  std::vector<double> y(99, 1.0);
  y[0] = 2.0;
  TailEstimate t = TailAbove(y, 3.0);
  EXPECT_FALSE(t.ok);
  EXPECT_NE(t.why.find("not enough data: 99 values, the tail fit needs at least 100"), std::string::npos) << t.why;
  EXPECT_TRUE(std::isnan(t.probability));
  y.push_back(NAN);  // not counted
  EXPECT_FALSE(TailAbove(y, 3.0).ok);
  std::vector<double> hundred;
  for (int i = 0; i < 100; ++i) hundred.push_back(i);  // the least the fit takes: k = 20 of 100
  t = TailAbove(hundred, 150.0, 10);
  ASSERT_TRUE(t.ok) << t.why;
  EXPECT_EQ(t.k, 20);
  EXPECT_EQ(t.threshold, 79.0);
  const TailEstimate flat = TailAbove(std::vector<double>(200, 5.0), 6.0);
  EXPECT_FALSE(flat.ok);
  EXPECT_NE(flat.why.find("all equal"), std::string::npos) << flat.why;
}

}  // namespace
