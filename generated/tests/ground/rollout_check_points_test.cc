// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/ground/rollout.yaml   Template: check_points_test.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Check points: every table at its breakpoints, cell midpoints and outside its
// range, every formula across its domain and branches, every constant. Expected
// values come from the independent Python reference evaluator (b720gen/interp.py).

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "b720/tables/ground/rollout.h"

namespace {

void ExpectClose(double got, double want) { EXPECT_NEAR(got, want, 1e-12 * (1.0 + std::fabs(want))); }

}  // namespace

TEST(RolloutCheckPoints, LandingLoadWindow) {
  using namespace b720::tables::ground;
  ExpectClose(kLandingLoadWindowS, 1.5);
}

TEST(RolloutCheckPoints, RolloutSpeedBrake) {
  using namespace b720::tables::ground;
  ExpectClose(kRolloutSpeedBrakeDeg, 60.0);
}

TEST(RolloutCheckPoints, GroundSpoilerRate) {
  using namespace b720::tables::ground;
  ExpectClose(kGroundSpoilerRateDegps, 60.0);
}

TEST(RolloutCheckPoints, RolloutBrakeFraction) {
  using namespace b720::tables::ground;
  ExpectClose(kRolloutBrakeFraction, 0.5);
}

TEST(RolloutCheckPoints, RolloutBrakeDelay) {
  using namespace b720::tables::ground;
  ExpectClose(kRolloutBrakeDelayS, 1.0);
}

TEST(RolloutCheckPoints, RolloutSteerCrossGain) {
  using namespace b720::tables::ground;
  ExpectClose(kRolloutSteerCrossGainDegPerFt, 0.08);
}

TEST(RolloutCheckPoints, RolloutInterceptLimit) {
  using namespace b720::tables::ground;
  ExpectClose(kRolloutInterceptLimitDeg, 5.0);
}

TEST(RolloutCheckPoints, RolloutSteerHeadingGain) {
  using namespace b720::tables::ground;
  ExpectClose(kRolloutSteerHeadingGainDegPerDeg, 1.0);
}

TEST(RolloutCheckPoints, RolloutSteerYawRateGain) {
  using namespace b720::tables::ground;
  ExpectClose(kRolloutSteerYawRateGainDegPerDegps, 0.5);
}

TEST(RolloutCheckPoints, RolloutRudderPerSteer) {
  using namespace b720::tables::ground;
  ExpectClose(kRolloutRudderPerSteerDegPerDeg, 3.0);
}

TEST(RolloutCheckPoints, RolloutSteerLimit) {
  using namespace b720::tables::ground;
  ExpectClose(kRolloutSteerLimitDeg, 7.0);
}

TEST(RolloutCheckPoints, RolloutStopGroundSpeed) {
  using namespace b720::tables::ground;
  ExpectClose(kRolloutStopGroundSpeedKt, 3.0);
}

TEST(RolloutCheckPoints, RolloutMinAirspeed) {
  using namespace b720::tables::ground;
  ExpectClose(kRolloutMinAirspeedKt, 2.0);
}

TEST(RolloutCheckPoints, RolloutWheelBankGain) {
  using namespace b720::tables::ground;
  ExpectClose(kRolloutWheelBankGainDegPerDeg, 20.0);
}

TEST(RolloutCheckPoints, RolloutWheelRollRateGain) {
  using namespace b720::tables::ground;
  ExpectClose(kRolloutWheelRollRateGainDegPerDegps, 8.0);
}

TEST(RolloutCheckPoints, RolloutWheelSideslipGain) {
  using namespace b720::tables::ground;
  ExpectClose(kRolloutWheelSideslipGainDegPerDeg, 5.0);
}

TEST(RolloutCheckPoints, RolloutLateralMax) {
  using namespace b720::tables::ground;
  ExpectClose(kRolloutLateralMaxFt, 27.0);
}

TEST(RolloutCheckPoints, RolloutLeftRunwayMax) {
  using namespace b720::tables::ground;
  ExpectClose(kRolloutLeftRunwayMax, 0.0);
}

TEST(RolloutCheckPoints, RolloutSteerIntegralRate) {
  using namespace b720::tables::ground;
  ExpectClose(kRolloutSteerIntegralRatePerS, 0.2);
}

TEST(RolloutCheckPoints, RolloutSteerIntegralLimit) {
  using namespace b720::tables::ground;
  ExpectClose(kRolloutSteerIntegralLimitDeg, 0.75);
}

TEST(RolloutCheckPoints, RolloutSteerIntegralGate) {
  using namespace b720::tables::ground;
  ExpectClose(kRolloutSteerIntegralGateDegps, 0.5);
}

TEST(RolloutCheckPoints, RolloutStoppedOnRunwayMin) {
  using namespace b720::tables::ground;
  ExpectClose(kRolloutStoppedOnRunwayMin, 1.0);
}
