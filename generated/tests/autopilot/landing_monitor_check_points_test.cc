// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/landing_monitor.yaml   Template: check_points_test.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Check points: every table at its breakpoints, cell midpoints and outside its
// range, every formula across its domain and branches, every constant. Expected
// values come from the independent Python reference evaluator (b720gen/interp.py).

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "b720/tables/autopilot/landing_monitor.h"

namespace {

void ExpectClose(double got, double want) { EXPECT_NEAR(got, want, 1e-12 * (1.0 + std::fabs(want))); }

}  // namespace

TEST(LandingMonitorCheckPoints, LandingMonitorCeilingHeight) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLandingMonitorCeilingHeightFt, 300.0);
}

TEST(LandingMonitorCheckPoints, LandingCommitHeight) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLandingCommitHeightFt, 50.0);
}

TEST(LandingMonitorCheckPoints, LandingMonitorGlidepathFloorHeight) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLandingMonitorGlidepathFloorHeightFt, 100.0);
}

TEST(LandingMonitorCheckPoints, LandingMonitorGlidepathDeviation) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLandingMonitorGlidepathDeviationFt, 55.0);
}

TEST(LandingMonitorCheckPoints, LandingMonitorSink) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLandingMonitorSinkFps, 26.5);
}

TEST(LandingMonitorCheckPoints, LandingMonitorBank) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLandingMonitorBankDeg, 9.6);
}

TEST(LandingMonitorCheckPoints, LandingMonitorLateral) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLandingMonitorLateralFt, 40.0);
}

TEST(LandingMonitorCheckPoints, LandingMonitorAlphaExcess) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLandingMonitorAlphaExcessDeg, 1.0);
}

TEST(LandingMonitorCheckPoints, LandingMonitorPersistence) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLandingMonitorPersistenceS, 0.5);
}

TEST(LandingMonitorCheckPoints, LandingMonitorGlidepathPersistence) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLandingMonitorGlidepathPersistenceS, 1.0);
}

TEST(LandingMonitorCheckPoints, LandingMonitorTailwind) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLandingMonitorTailwindKt, 20.0);
}

TEST(LandingMonitorCheckPoints, LandingMonitorTailwindFilter) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLandingMonitorTailwindFilterS, 5.0);
}

TEST(LandingMonitorCheckPoints, LandingMonitorTailwindPersistence) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLandingMonitorTailwindPersistenceS, 3.0);
}
