// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aero/hinge.yaml   Template: check_points_test.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Check points: every table at its breakpoints, cell midpoints and outside its
// range, every formula across its domain and branches, every constant. Expected
// values come from the independent Python reference evaluator (b720gen/interp.py).

#include <cmath>

#include <gtest/gtest.h>

#include "b720/tables/aero/hinge.h"

namespace {

void ExpectClose(double got, double want) { EXPECT_NEAR(got, want, 1e-12 * (1.0 + std::fabs(want))); }

}  // namespace

TEST(HingeCheckPoints, ChElevatorAlpha) {
  using namespace b720::tables::aero;
  ExpectClose(kChElevatorAlphaPerDeg, -0.0025);
}

TEST(HingeCheckPoints, ChElevatorDelta) {
  using namespace b720::tables::aero;
  ExpectClose(kChElevatorDeltaPerDeg, -0.006);
}

TEST(HingeCheckPoints, ChElevatorTab) {
  using namespace b720::tables::aero;
  ExpectClose(kChElevatorTabPerDeg, 0.01);
}

TEST(HingeCheckPoints, ChElevatorRate) {
  using namespace b720::tables::aero;
  ExpectClose(kChElevatorRateSPerDeg, -0.00012);
}

TEST(HingeCheckPoints, ChAileronBeta) {
  using namespace b720::tables::aero;
  ExpectClose(kChAileronBetaPerDeg, -0.0002);
}

TEST(HingeCheckPoints, ChAileronRollRate) {
  using namespace b720::tables::aero;
  ExpectClose(kChAileronRollRateSPerDeg, -0.0001);
}

TEST(HingeCheckPoints, ChAileronDelta) {
  using namespace b720::tables::aero;
  ExpectClose(kChAileronDeltaPerDeg, -0.0055);
}

TEST(HingeCheckPoints, ChAileronTab) {
  using namespace b720::tables::aero;
  ExpectClose(kChAileronTabPerDeg, 0.006985);
}

TEST(HingeCheckPoints, ChAileronRate) {
  using namespace b720::tables::aero;
  ExpectClose(kChAileronRateSPerDeg, -0.0001);
}

TEST(HingeCheckPoints, ChRudderBeta) {
  using namespace b720::tables::aero;
  ExpectClose(kChRudderBetaPerDeg, -0.003);
}

TEST(HingeCheckPoints, ChRudderYawRate) {
  using namespace b720::tables::aero;
  ExpectClose(kChRudderYawRateSPerDeg, -0.0002);
}

TEST(HingeCheckPoints, ChRudderDelta) {
  using namespace b720::tables::aero;
  ExpectClose(kChRudderDeltaPerDeg, -0.005);
}

TEST(HingeCheckPoints, ChRudderTab) {
  using namespace b720::tables::aero;
  ExpectClose(kChRudderTabPerDeg, 0.004);
}

TEST(HingeCheckPoints, ChRudderRate) {
  using namespace b720::tables::aero;
  ExpectClose(kChRudderRateSPerDeg, -0.00015);
}
