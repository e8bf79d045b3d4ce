// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/ground/landing.yaml   Template: check_points_test.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Check points: every table at its breakpoints, cell midpoints and outside its
// range, every formula across its domain and branches, every constant. Expected
// values come from the independent Python reference evaluator (b720gen/interp.py).

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "b720/tables/ground/landing.h"

namespace {

void ExpectClose(double got, double want) { EXPECT_NEAR(got, want, 1e-12 * (1.0 + std::fabs(want))); }

}  // namespace

TEST(LandingCheckPoints, TouchdownDistanceMin) {
  using namespace b720::tables::ground;
  ExpectClose(kTouchdownDistanceMinFt, 200.0);
}

TEST(LandingCheckPoints, TouchdownDistanceMax) {
  using namespace b720::tables::ground;
  ExpectClose(kTouchdownDistanceMaxFt, 2700.0);
}

TEST(LandingCheckPoints, TouchdownLateralMax) {
  using namespace b720::tables::ground;
  ExpectClose(kTouchdownLateralMaxFt, 27.0);
}

TEST(LandingCheckPoints, TouchdownSinkMax) {
  using namespace b720::tables::ground;
  ExpectClose(kTouchdownSinkMaxFps, 10.0);
}

TEST(LandingCheckPoints, TouchdownSinkStructural) {
  using namespace b720::tables::ground;
  ExpectClose(kTouchdownSinkStructuralFps, 12.0);
}

TEST(LandingCheckPoints, TouchdownBankMax) {
  using namespace b720::tables::ground;
  ExpectClose(kTouchdownBankMaxDeg, 5.0);
}

TEST(LandingCheckPoints, TouchdownPitchMin) {
  using namespace b720::tables::ground;
  ExpectClose(kTouchdownPitchMinDeg, 0.0);
}

TEST(LandingCheckPoints, TouchdownPitchMax) {
  using namespace b720::tables::ground;
  ExpectClose(kTouchdownPitchMaxDeg, 8.0);
}

TEST(LandingCheckPoints, TouchdownSpeedMin) {
  using namespace b720::tables::ground;
  ExpectClose(kTouchdownSpeedMinKt, 110.0);
}

TEST(LandingCheckPoints, TouchdownSpeedReferenceWeight) {
  using namespace b720::tables::ground;
  ExpectClose(kTouchdownSpeedReferenceWeightLbf, 185000.0);
}

TEST(LandingCheckPoints, GlideslopeMonitorFloorHeight) {
  using namespace b720::tables::ground;
  ExpectClose(kGlideslopeMonitorFloorHeightFt, 100.0);
}

TEST(LandingCheckPoints, ApproachMonitorTopHeight) {
  using namespace b720::tables::ground;
  ExpectClose(kApproachMonitorTopHeightFt, 1000.0);
}

TEST(LandingCheckPoints, TouchdownSpeedMax) {
  using namespace b720::tables::ground;
  ExpectClose(kTouchdownSpeedMaxKt, 160.0);
}

TEST(LandingCheckPoints, TouchdownLoadFactorMax) {
  using namespace b720::tables::ground;
  ExpectClose(kTouchdownLoadFactorMax, 2.5);
}

TEST(LandingCheckPoints, TouchdownSideLoadRatioMax) {
  using namespace b720::tables::ground;
  ExpectClose(kTouchdownSideLoadRatioMax, 0.7);
}

TEST(LandingCheckPoints, TouchdownNoseGearFirstMax) {
  using namespace b720::tables::ground;
  ExpectClose(kTouchdownNoseGearFirstMax, 0.0);
}

TEST(LandingCheckPoints, OutboardGearEdgeMargin) {
  using namespace b720::tables::ground;
  ExpectClose(kOutboardGearEdgeMarginFt, 5.0);
}

TEST(LandingCheckPoints, NacelleClearanceMin) {
  using namespace b720::tables::ground;
  ExpectClose(kNacelleClearanceMinFt, 1.0);
}

TEST(LandingCheckPoints, WingtipClearanceMin) {
  using namespace b720::tables::ground;
  ExpectClose(kWingtipClearanceMinFt, 1.0);
}

TEST(LandingCheckPoints, SinkGateHighHeight) {
  using namespace b720::tables::ground;
  ExpectClose(kSinkGateHighHeightFt, 100.0);
}

TEST(LandingCheckPoints, SinkGateMiddleHeight) {
  using namespace b720::tables::ground;
  ExpectClose(kSinkGateMiddleHeightFt, 50.0);
}

TEST(LandingCheckPoints, SinkGateLowHeight) {
  using namespace b720::tables::ground;
  ExpectClose(kSinkGateLowHeightFt, 20.0);
}
