// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/common/input_limits.yaml   Template: check_points_test.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Check points: every table at its breakpoints, cell midpoints and outside its
// range, every formula across its domain and branches, every constant. Expected
// values come from the independent Python reference evaluator (b720gen/interp.py).

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "b720/tables/common/input_limits.h"

namespace {

void ExpectClose(double got, double want) { EXPECT_NEAR(got, want, 1e-12 * (1.0 + std::fabs(want))); }

}  // namespace

TEST(InputLimitsCheckPoints, SiteElevationMin) {
  using namespace b720::tables::common;
  ExpectClose(kSiteElevationMinFt, -1500.0);
}

TEST(InputLimitsCheckPoints, SiteElevationMax) {
  using namespace b720::tables::common;
  ExpectClose(kSiteElevationMaxFt, 15000.0);
}

TEST(InputLimitsCheckPoints, ReplayRecordMax) {
  using namespace b720::tables::common;
  ExpectClose(kReplayRecordMaxMb, 1000.0);
}

TEST(InputLimitsCheckPoints, ReplayLineMax) {
  using namespace b720::tables::common;
  ExpectClose(kReplayLineMaxBytes, 65536.0);
}
