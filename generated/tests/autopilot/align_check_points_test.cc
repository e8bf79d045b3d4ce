// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/align.yaml   Template: check_points_test.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Check points: every table at its breakpoints, cell midpoints and outside its
// range, every formula across its domain and branches, every constant. Expected
// values come from the independent Python reference evaluator (b720gen/interp.py).

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "b720/tables/autopilot/align.h"

namespace {

void ExpectClose(double got, double want) { EXPECT_NEAR(got, want, 1e-12 * (1.0 + std::fabs(want))); }

}  // namespace

TEST(AlignCheckPoints, AlignHeight) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAlignHeightFt, 20.0);
}

TEST(AlignCheckPoints, AlignDecrabRate) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAlignDecrabRateDegps, 4.0);
}

TEST(AlignCheckPoints, AlignHeadingGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAlignHeadingGainDegPerDeg, 6.0);
}

TEST(AlignCheckPoints, AlignYawRateGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAlignYawRateGainDegPerDegps, 15.0);
}

TEST(AlignCheckPoints, AlignRudderServoLimit) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAlignRudderServoLimitDeg, 100.0);
}

TEST(AlignCheckPoints, AlignBankLimit) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAlignBankLimitDeg, 2.5);
}

TEST(AlignCheckPoints, BankEnvelopeLead) {
  using namespace b720::tables::autopilot;
  ExpectClose(kBankEnvelopeLeadS, 0.3);
}

TEST(AlignCheckPoints, BankEnvelopeGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kBankEnvelopeGainDegPerDeg, 5.0);
}

TEST(AlignCheckPoints, AlignRudderBankLimit) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAlignRudderBankLimitDeg, 3.0);
}

TEST(AlignCheckPoints, AlignBankRelaxGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAlignBankRelaxGainPerS, 2.0);
}

TEST(AlignCheckPoints, AlignAileronServoLimit) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAlignAileronServoLimitDeg, 158.0);
}

TEST(AlignCheckPoints, AlignAileronRelaxFraction) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAlignAileronRelaxFraction, 0.6);
}

TEST(AlignCheckPoints, AlignTimeToContact) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAlignTimeToContactS, 4.0);
}

TEST(AlignCheckPoints, AlignSinkFloor) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAlignSinkFloorFps, 1.0);
}

TEST(AlignCheckPoints, AlignSideslipAileronGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAlignSideslipAileronGainDegPerDeg, 12.0);
}

TEST(AlignCheckPoints, AlignYawRateAileronGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAlignYawRateAileronGainDegPerDegps, 6.0);
}

TEST(AlignCheckPoints, AlignAileronServoRateLimit) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAlignAileronServoRateLimitDegps, 200.0);
}

TEST(AlignCheckPoints, AlignRollGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAlignRollGainDegPerDeg, 20.0);
}

TEST(AlignCheckPoints, AlignRollRateGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAlignRollRateGainDegPerDegps, 30.0);
}

TEST(AlignCheckPoints, AlignResidualCrab) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAlignResidualCrabDeg, 3.0);
}

TEST(AlignCheckPoints, AlignUpwindBankPerCrab) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAlignUpwindBankPerCrabDegPerDeg, 0.5);
}
