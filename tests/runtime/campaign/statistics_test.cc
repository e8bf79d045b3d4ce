// SPDX-License-Identifier: MIT
// The summary's statistics against values computed by hand (numpy's percentile, method
// "linear", gives the same numbers: 1..10 -> p5 1.45, p50 5.5, p95 9.55).

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "b720/campaign/statistics.h"

namespace {

using namespace b720::campaign;

TEST(StatisticsTest, MomentsAndPercentilesOfOneToTen) {
  std::vector<double> v = {7, 3, 10, 1, 5, 2, 9, 4, 8, 6, NAN};  // order and a NaN do not matter
  const Moments m = Describe(v);
  EXPECT_EQ(m.n, 10);
  EXPECT_DOUBLE_EQ(m.mean, 5.5);
  EXPECT_NEAR(m.sd, 3.0276503540974917, 1e-15);
  EXPECT_EQ(m.min, 1.0);
  EXPECT_EQ(m.max, 10.0);
  EXPECT_NEAR(m.percentile[0], 1.09, 1e-12);  // p1
  EXPECT_NEAR(m.percentile[1], 1.45, 1e-12);  // p5
  EXPECT_NEAR(m.percentile[2], 5.5, 1e-12);
  EXPECT_NEAR(m.percentile[3], 9.55, 1e-12);
  EXPECT_NEAR(m.percentile[4], 9.91, 1e-12);
}

TEST(StatisticsTest, EmptyAndSingle) {
  EXPECT_EQ(Describe({}).n, 0);
  EXPECT_TRUE(std::isnan(Describe({}).mean));
  const Moments one = Describe({4.0});
  EXPECT_EQ(one.mean, 4.0);
  EXPECT_TRUE(std::isnan(one.sd));
  EXPECT_EQ(one.percentile[4], 4.0);
}

TEST(StatisticsTest, WilsonIntervalOfNoneInAThousand) {
  const Interval ci = Wilson95(0, 1000);
  EXPECT_EQ(ci.lo, 0.0);
  EXPECT_NEAR(ci.hi, 0.003826, 1e-6);  // z^2 / (n + z^2): the "rule of three" neighbourhood
  const Interval half = Wilson95(50, 100);
  EXPECT_NEAR(half.lo, 0.4038, 1e-4);
  EXPECT_NEAR(half.hi, 0.5962, 1e-4);
}

TEST(StatisticsTest, NormalTailOutsideTwoSidedAndOneSided) {
  EXPECT_NEAR(NormalTailOutside(0, 1, -1.959963984540054, 1.959963984540054), 0.05, 1e-12);
  EXPECT_NEAR(NormalTailOutside(0, 1, NAN, 1.959963984540054), 0.025, 1e-12);
  EXPECT_TRUE(std::isnan(NormalTailOutside(0, 0, -1, 1)));
}

}  // namespace

namespace {

// The zero-event bound against its closed form and the rule of three; the runs a demonstration
// needs are the least n whose bound is within p.
TEST(StatisticsTest, ZeroEventBoundAndTheRunsItNeeds) {
  EXPECT_NEAR(ZeroEventUpper95(1000), 1.0 - std::pow(0.05, 1.0 / 1000.0), 1e-15);
  EXPECT_NEAR(ZeroEventUpper95(1000) * 1000.0, 3.0, 0.01);
  EXPECT_TRUE(std::isnan(ZeroEventUpper95(0)));
  for (const double p : {0.05, 1e-3, 1e-6, 1e-7}) {
    const long n = RunsForZeroEventDemonstration(p);
    EXPECT_LE(ZeroEventUpper95(n), p) << p;
    EXPECT_GT(ZeroEventUpper95(n - 1), p) << p;
  }
  EXPECT_EQ(RunsForZeroEventDemonstration(0.05), 59);
  EXPECT_EQ(RunsForZeroEventDemonstration(1e-6), 2995731);
}

}  // namespace
