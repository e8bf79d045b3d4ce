// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/approach_guard.yaml   Template: check_points_test.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Check points: every table at its breakpoints, cell midpoints and outside its
// range, every formula across its domain and branches, every constant. Expected
// values come from the independent Python reference evaluator (b720gen/interp.py).

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "b720/tables/autopilot/approach_guard.h"

namespace {

void ExpectClose(double got, double want) { EXPECT_NEAR(got, want, 1e-12 * (1.0 + std::fabs(want))); }

}  // namespace

TEST(ApproachGuardCheckPoints, LocCaptureBank) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocCaptureBankDeg, 20.0);
}

TEST(ApproachGuardCheckPoints, LocCaptureTrackGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocCaptureTrackGainDegPerDeg, 2.0);
}

TEST(ApproachGuardCheckPoints, LocCaptureLead) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocCaptureLeadS, 4.0);
}

TEST(ApproachGuardCheckPoints, LocCaptureHandoverTrack) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocCaptureHandoverTrackDeg, 10.0);
}

TEST(ApproachGuardCheckPoints, LocReinterceptAngle) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocReinterceptAngleDeg, 30.0);
}

TEST(ApproachGuardCheckPoints, GsLimitPitchRate) {
  using namespace b720::tables::autopilot;
  ExpectClose(kGsLimitPitchRateDegps, 0.5);
}

TEST(ApproachGuardCheckPoints, GsLimitPitchDown) {
  using namespace b720::tables::autopilot;
  ExpectClose(kGsLimitPitchDownDeg, 5.0);
}

TEST(ApproachGuardCheckPoints, GsLimitSinkExtra) {
  using namespace b720::tables::autopilot;
  ExpectClose(kGsLimitSinkExtraFps, 15.0);
}

TEST(ApproachGuardCheckPoints, GsLimitSinkGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kGsLimitSinkGainDegPerFps, 0.1);
}

TEST(ApproachGuardCheckPoints, GsLimitFullDots) {
  using namespace b720::tables::autopilot;
  ExpectClose(kGsLimitFullDots, 1.0);
}

TEST(ApproachGuardCheckPoints, GsLimitPitchUp) {
  using namespace b720::tables::autopilot;
  ExpectClose(kGsLimitPitchUpDeg, 3.0);
}

TEST(ApproachGuardCheckPoints, GsLimitRelease) {
  using namespace b720::tables::autopilot;
  ExpectClose(kGsLimitRelease, 0.3);
}

TEST(ApproachGuardCheckPoints, GsAboveCaptureMax) {
  using namespace b720::tables::autopilot;
  ExpectClose(kGsAboveCaptureMaxDeg, 3.0);
}

TEST(ApproachGuardCheckPoints, ApproachGateHeight) {
  using namespace b720::tables::autopilot;
  ExpectClose(kApproachGateHeightFt, 1000.0);
}

TEST(ApproachGuardCheckPoints, ApproachGateFloorHeight) {
  using namespace b720::tables::autopilot;
  ExpectClose(kApproachGateFloorHeightFt, 50.0);
}

TEST(ApproachGuardCheckPoints, ApproachDeviationGateHeight) {
  using namespace b720::tables::autopilot;
  ExpectClose(kApproachDeviationGateHeightFt, 1000.0);
}

TEST(ApproachGuardCheckPoints, ApproachDeviationFloorHeight) {
  using namespace b720::tables::autopilot;
  ExpectClose(kApproachDeviationFloorHeightFt, 500.0);
}

TEST(ApproachGuardCheckPoints, ApproachLocalizerDeviationMax) {
  using namespace b720::tables::autopilot;
  ExpectClose(kApproachLocalizerDeviationMax, 1.0);
}

TEST(ApproachGuardCheckPoints, ApproachGlideslopeDeviationMax) {
  using namespace b720::tables::autopilot;
  ExpectClose(kApproachGlideslopeDeviationMax, 2.0);
}

TEST(ApproachGuardCheckPoints, ShearFilterTime) {
  using namespace b720::tables::autopilot;
  ExpectClose(kShearFilterTimeS, 3.0);
}

TEST(ApproachGuardCheckPoints, ShearAlertFFactor) {
  using namespace b720::tables::autopilot;
  ExpectClose(kShearAlertFFactor, 0.105);
}

TEST(ApproachGuardCheckPoints, ShearAlertSustain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kShearAlertSustainS, 2.0);
}

TEST(ApproachGuardCheckPoints, ShearAlertCeilingHeight) {
  using namespace b720::tables::autopilot;
  ExpectClose(kShearAlertCeilingHeightFt, 1500.0);
}

TEST(ApproachGuardCheckPoints, ShearAlertFloorHeight) {
  using namespace b720::tables::autopilot;
  ExpectClose(kShearAlertFloorHeightFt, 50.0);
}

TEST(ApproachGuardCheckPoints, ShearEscapePitch) {
  using namespace b720::tables::autopilot;
  ExpectClose(kShearEscapePitchDeg, 10.0);
}

TEST(ApproachGuardCheckPoints, ShearEscapePitchRate) {
  using namespace b720::tables::autopilot;
  ExpectClose(kShearEscapePitchRateDegps, 2.0);
}

TEST(ApproachGuardCheckPoints, ShearEscapeAlphaMargin) {
  using namespace b720::tables::autopilot;
  ExpectClose(kShearEscapeAlphaMarginDeg, 1.0);
}

TEST(ApproachGuardCheckPoints, ShearEscapeThrottle) {
  using namespace b720::tables::autopilot;
  ExpectClose(kShearEscapeThrottle, 1.0);
}

TEST(ApproachGuardCheckPoints, GoAroundLevelOffHeight) {
  using namespace b720::tables::autopilot;
  ExpectClose(kGoAroundLevelOffHeightFt, 2000.0);
}

TEST(ApproachGuardCheckPoints, PanelAlertsMax) {
  using namespace b720::tables::autopilot;
  ExpectClose(kPanelAlertsMax, 4.0);
}
