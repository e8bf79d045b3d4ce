// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/pilot_aid.yaml   Template: check_points_test.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Check points: every table at its breakpoints, cell midpoints and outside its
// range, every formula across its domain and branches, every constant. Expected
// values come from the independent Python reference evaluator (b720gen/interp.py).

#include <cmath>

#include <gtest/gtest.h>

#include "b720/tables/autopilot/pilot_aid.h"

namespace {

void ExpectClose(double got, double want) { EXPECT_NEAR(got, want, 1e-12 * (1.0 + std::fabs(want))); }

}  // namespace

TEST(PilotAidCheckPoints, SpeedHoldGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kSpeedHoldGainPerKt, 0.02);
}

TEST(PilotAidCheckPoints, SpeedHoldIntegralGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kSpeedHoldIntegralGainPerKt, 0.001);
}

TEST(PilotAidCheckPoints, SpeedHoldRateGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kSpeedHoldRateGainPerKt, 0.05);
}

TEST(PilotAidCheckPoints, ThrottleRateLimit) {
  using namespace b720::tables::autopilot;
  ExpectClose(kThrottleRateLimitPerS, 0.25);
}
