// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/autopilot.yaml   Template: check_points_test.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Check points: every table at its breakpoints, cell midpoints and outside its
// range, every formula across its domain and branches, every constant. Expected
// values come from the independent Python reference evaluator (b720gen/interp.py).

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "b720/tables/autopilot/autopilot.h"

namespace {

void ExpectClose(double got, double want) { EXPECT_NEAR(got, want, 1e-12 * (1.0 + std::fabs(want))); }

}  // namespace

TEST(AutopilotCheckPoints, ApElevatorPerServo) {
  using namespace b720::tables::autopilot;
  ExpectClose(kApElevatorPerServoDegPerDeg, 0.26);
}

TEST(AutopilotCheckPoints, BankLimitAttitude) {
  using namespace b720::tables::autopilot;
  ExpectClose(kBankLimitAttitudeDeg, 35.0);
}

TEST(AutopilotCheckPoints, BankLimitLocalizer) {
  using namespace b720::tables::autopilot;
  ExpectClose(kBankLimitLocalizerDeg, 30.0);
}

TEST(AutopilotCheckPoints, BankLimitGlideslope) {
  using namespace b720::tables::autopilot;
  ExpectClose(kBankLimitGlideslopeDeg, 17.0);
}

TEST(AutopilotCheckPoints, BankLimitFlare) {
  using namespace b720::tables::autopilot;
  ExpectClose(kBankLimitFlareDeg, 5.0);
}

TEST(AutopilotCheckPoints, FlareBankFadeHeight) {
  using namespace b720::tables::autopilot;
  ExpectClose(kFlareBankFadeHeightFt, 25.0);
}

TEST(AutopilotCheckPoints, FlareBankFloor) {
  using namespace b720::tables::autopilot;
  ExpectClose(kFlareBankFloorDeg, 1.0);
}

TEST(AutopilotCheckPoints, BankLimitReductionDelay) {
  using namespace b720::tables::autopilot;
  ExpectClose(kBankLimitReductionDelayS, 60.0);
}

TEST(AutopilotCheckPoints, PitchLimit) {
  using namespace b720::tables::autopilot;
  ExpectClose(kPitchLimitDeg, 17.0);
}

TEST(AutopilotCheckPoints, LocIntegratorWindow) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocIntegratorWindowDeg, 0.267);
}

TEST(AutopilotCheckPoints, LocCaptureThreshold) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocCaptureThresholdDeg, 1.75);
}

TEST(AutopilotCheckPoints, RollCommandRate) {
  using namespace b720::tables::autopilot;
  ExpectClose(kRollCommandRateDegps, 3.0);
}

TEST(AutopilotCheckPoints, PitchCommandRate) {
  using namespace b720::tables::autopilot;
  ExpectClose(kPitchCommandRateDegps, 1.0);
}

TEST(AutopilotCheckPoints, RollAttitudeGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kRollAttitudeGainDegPerDeg, 10.0);
}

TEST(AutopilotCheckPoints, RollRateGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kRollRateGainDegPerDegps, 5.0);
}

TEST(AutopilotCheckPoints, RollAttitudeGainLocalizer) {
  using namespace b720::tables::autopilot;
  ExpectClose(kRollAttitudeGainLocalizerDegPerDeg, 20.0);
}

TEST(AutopilotCheckPoints, RollRateGainLocalizer) {
  using namespace b720::tables::autopilot;
  ExpectClose(kRollRateGainLocalizerDegPerDegps, 15.0);
}

TEST(AutopilotCheckPoints, RollIntegratorGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kRollIntegratorGainDegPerDegS, 0.5);
}

TEST(AutopilotCheckPoints, RollIntegratorBand) {
  using namespace b720::tables::autopilot;
  ExpectClose(kRollIntegratorBandDeg, 5.0);
}

TEST(AutopilotCheckPoints, RollIntegratorLimit) {
  using namespace b720::tables::autopilot;
  ExpectClose(kRollIntegratorLimitDeg, 30.0);
}

TEST(AutopilotCheckPoints, HeadingGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kHeadingGainDegPerDeg, 1.2);
}

TEST(AutopilotCheckPoints, HeadingIntegratorGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kHeadingIntegratorGainDegPerDegS, 0.02);
}

TEST(AutopilotCheckPoints, HeadingIntegratorBand) {
  using namespace b720::tables::autopilot;
  ExpectClose(kHeadingIntegratorBandDeg, 3.0);
}

TEST(AutopilotCheckPoints, LocGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocGainDegPerDeg, 40.0);
}

TEST(AutopilotCheckPoints, LocIntegratorGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocIntegratorGainDegPerDegS, 0.05);
}

TEST(AutopilotCheckPoints, LocPathDampingGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocPathDampingGainDegPerDeg, 4.0);
}

TEST(AutopilotCheckPoints, LocCoursePresetGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocCoursePresetGainDegPerDeg, 1.0);
}

TEST(AutopilotCheckPoints, PitchAttitudeGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kPitchAttitudeGainDegPerDeg, 6.0);
}

TEST(AutopilotCheckPoints, PitchRateGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kPitchRateGainDegPerDegps, 4.0);
}

TEST(AutopilotCheckPoints, PitchRateWashout) {
  using namespace b720::tables::autopilot;
  ExpectClose(kPitchRateWashoutS, 2.0);
}

TEST(AutopilotCheckPoints, AltitudeGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAltitudeGainDegPerFt, 0.03);
}

TEST(AutopilotCheckPoints, AltitudeIntegratorGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAltitudeIntegratorGainDegPerFtS, 0.0008);
}

TEST(AutopilotCheckPoints, GlideslopeGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kGlideslopeGainDegPerFt, 0.03);
}

TEST(AutopilotCheckPoints, GlideslopeCapturePitchStep) {
  using namespace b720::tables::autopilot;
  ExpectClose(kGlideslopeCapturePitchStepDeg, -3.0);
}

TEST(AutopilotCheckPoints, FlareFinalAltitude) {
  using namespace b720::tables::autopilot;
  ExpectClose(kFlareFinalAltitudeFt, -20.0);
}

TEST(AutopilotCheckPoints, FlareTimeConstant) {
  using namespace b720::tables::autopilot;
  ExpectClose(kFlareTimeConstantS, 10.0);
}

TEST(AutopilotCheckPoints, FlareGroundEffectElevator) {
  using namespace b720::tables::autopilot;
  ExpectClose(FlareGroundEffectElevator(0.0), -20.0);
  ExpectClose(FlareGroundEffectElevator(5.0), -18.8);
  ExpectClose(FlareGroundEffectElevator(10.0), -16.8);
  ExpectClose(FlareGroundEffectElevator(20.0), -11.6);
  ExpectClose(FlareGroundEffectElevator(30.0), -6.6);
  ExpectClose(FlareGroundEffectElevator(40.0), -2.8);
  ExpectClose(FlareGroundEffectElevator(60.0), 0.0);
  ExpectClose(FlareGroundEffectElevator(2.5), -19.4);
  ExpectClose(FlareGroundEffectElevator(7.5), -17.8);
  ExpectClose(FlareGroundEffectElevator(15.0), -14.2);
  ExpectClose(FlareGroundEffectElevator(25.0), -9.1);
  ExpectClose(FlareGroundEffectElevator(35.0), -4.699999999999999);
  ExpectClose(FlareGroundEffectElevator(50.0), -1.4);
  ExpectClose(FlareGroundEffectElevator(-15.0), -20.0);
  ExpectClose(FlareGroundEffectElevator(75.0), 0.0);
}

TEST(AutopilotCheckPoints, FlareGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kFlareGainDegPerFt, 0.15);
}

TEST(AutopilotCheckPoints, FlareRateGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kFlareRateGainDegPerFps, 0.5);
}

TEST(AutopilotCheckPoints, YawDamperGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kYawDamperGainDegPerDegps, 2.0);
}

TEST(AutopilotCheckPoints, YawRateWashout) {
  using namespace b720::tables::autopilot;
  ExpectClose(kYawRateWashoutS, 3.0);
}

TEST(AutopilotCheckPoints, RollToYawCrossfeed) {
  using namespace b720::tables::autopilot;
  ExpectClose(kRollToYawCrossfeedDegPerDeg, 0.1);
}

TEST(AutopilotCheckPoints, ServoLimit) {
  using namespace b720::tables::autopilot;
  ExpectClose(kServoLimitDeg, 40.0);
}

TEST(AutopilotCheckPoints, AileronServoLimit) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAileronServoLimitDeg, 80.0);
}

TEST(AutopilotCheckPoints, AileronServoRateLimit) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAileronServoRateLimitDegps, 80.0);
}

TEST(AutopilotCheckPoints, ServoRateLimit) {
  using namespace b720::tables::autopilot;
  ExpectClose(kServoRateLimitDegps, 40.0);
}

TEST(AutopilotCheckPoints, GlideslopeCaptureHysteresis) {
  using namespace b720::tables::autopilot;
  ExpectClose(kGlideslopeCaptureHysteresisDeg, 0.01);
}

TEST(AutopilotCheckPoints, LocDesensitization) {
  using namespace b720::tables::autopilot;
  ExpectClose(LocDesensitization(0.0), 0.5);
  ExpectClose(LocDesensitization(200.0), 0.5);
  ExpectClose(LocDesensitization(500.0), 0.5);
  ExpectClose(LocDesensitization(750.0), 0.5);
  ExpectClose(LocDesensitization(1000.0), 0.666667);
  ExpectClose(LocDesensitization(1500.0), 1.0);
  ExpectClose(LocDesensitization(2500.0), 1.0);
  ExpectClose(LocDesensitization(100.0), 0.5);
  ExpectClose(LocDesensitization(350.0), 0.5);
  ExpectClose(LocDesensitization(625.0), 0.5);
  ExpectClose(LocDesensitization(875.0), 0.5833335);
  ExpectClose(LocDesensitization(1250.0), 0.8333335);
  ExpectClose(LocDesensitization(2000.0), 1.0);
  ExpectClose(LocDesensitization(-625.0), 0.5);
  ExpectClose(LocDesensitization(3125.0), 1.0);
}

TEST(AutopilotCheckPoints, ServoTimeConstant) {
  using namespace b720::tables::autopilot;
  ExpectClose(kServoTimeConstantS, 0.05);
}

TEST(AutopilotCheckPoints, AutotrimBand) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAutotrimBandDeg, 2.0);
}

TEST(AutopilotCheckPoints, AutotrimRate) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAutotrimRateDegps, 0.15);
}

TEST(AutopilotCheckPoints, GoAroundPitch) {
  using namespace b720::tables::autopilot;
  ExpectClose(kGoAroundPitchDeg, 7.0);
}

TEST(AutopilotCheckPoints, GoAroundPitchRate) {
  using namespace b720::tables::autopilot;
  ExpectClose(kGoAroundPitchRateDegps, 1.0);
}

TEST(AutopilotCheckPoints, GoAroundIntegratorGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kGoAroundIntegratorGainPerS, 0.3);
}

TEST(AutopilotCheckPoints, GoAroundIntegratorLimit) {
  using namespace b720::tables::autopilot;
  ExpectClose(kGoAroundIntegratorLimitDeg, 6.0);
}

TEST(AutopilotCheckPoints, FlareHeadingGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kFlareHeadingGainDegPerDeg, 8.0);
}

TEST(AutopilotCheckPoints, SideslipGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kSideslipGainDegPerDeg, 6.0);
}

TEST(AutopilotCheckPoints, FlareMaxSink) {
  using namespace b720::tables::autopilot;
  ExpectClose(kFlareMaxSinkFps, 15.0);
}

TEST(AutopilotCheckPoints, FlarePitchDownLimit) {
  using namespace b720::tables::autopilot;
  ExpectClose(kFlarePitchDownLimitDeg, 2.0);
}
