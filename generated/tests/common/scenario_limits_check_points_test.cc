// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/common/scenario_limits.yaml   Template: check_points_test.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Check points: every table at its breakpoints, cell midpoints and outside its
// range, every formula across its domain and branches, every constant. Expected
// values come from the independent Python reference evaluator (b720gen/interp.py).

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "b720/tables/common/scenario_limits.h"

namespace {

void ExpectClose(double got, double want) { EXPECT_NEAR(got, want, 1e-12 * (1.0 + std::fabs(want))); }

}  // namespace

TEST(ScenarioLimitsCheckPoints, ScenarioAltitudeMin) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioAltitudeMinFt, -1000.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioAltitudeMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioAltitudeMaxFt, 40000.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioKeasMin) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioKeasMinKt, 60.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioKeasMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioKeasMaxKt, 450.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioMachMin) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioMachMin, 0.05);
}

TEST(ScenarioLimitsCheckPoints, ScenarioMachMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioMachMax, 0.9);
}

TEST(ScenarioLimitsCheckPoints, ScenarioGammaMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioGammaMaxDeg, 10.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioBankMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioBankMaxDeg, 60.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioHeadingMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioHeadingMaxDeg, 360.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioAirspeedMin) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioAirspeedMinKt, 40.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioAirspeedMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioAirspeedMaxKt, 500.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioAlphaMin) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioAlphaMinDeg, -20.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioAlphaMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioAlphaMaxDeg, 30.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioBetaMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioBetaMaxDeg, 30.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioBodyRateMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioBodyRateMaxDegps, 100.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioRollMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioRollMaxDeg, 180.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioPitchMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioPitchMaxDeg, 89.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioThrustMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioThrustMaxLbf, 25000.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioEventTimeMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioEventTimeMaxS, 1000000.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioInputAmplitudeMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioInputAmplitudeMax, 1000000.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioRangeMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioRangeMaxFt, 10000000.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioPositionMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioPositionMaxFt, 10000000.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioSpeedCommandMin) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioSpeedCommandMinKt, 60.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioSpeedCommandMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioSpeedCommandMaxKt, 400.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioWeightMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioWeightMaxLbf, 10000000.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioCgMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioCgMax, 10.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioEngineCount) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioEngineCount, 4.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioShearReferenceHeightMin) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioShearReferenceHeightMinFt, 3.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioShearReferenceHeightMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioShearReferenceHeightMaxFt, 1000.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioShearZ0Min) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioShearZ0MinFt, 0.001);
}

TEST(ScenarioLimitsCheckPoints, ScenarioShearZ0Max) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioShearZ0MaxFt, 2.9);
}

TEST(ScenarioLimitsCheckPoints, ScenarioShearExponentMin) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioShearExponentMin, 0.01);
}

TEST(ScenarioLimitsCheckPoints, ScenarioMicroburstRadiusMin) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioMicroburstRadiusMinFt, 300.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioMicroburstRadiusMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioMicroburstRadiusMaxFt, 30000.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioMicroburstOutflowMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioMicroburstOutflowMaxKt, 100.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioMicroburstAltitudeOfMaxMin) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioMicroburstAltitudeOfMaxMinFt, 30.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioMicroburstAltitudeOfMaxMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioMicroburstAltitudeOfMaxMaxFt, 3000.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioWindSpeedMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioWindSpeedMaxKt, 100.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioTurbulenceSigmaMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioTurbulenceSigmaMaxFps, 100.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioGustAmplitudeMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioGustAmplitudeMaxKt, 100.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioGustLengthMin) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioGustLengthMinFt, 10.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioGustLengthMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioGustLengthMaxFt, 50000.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioToleranceAbsMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioToleranceAbsMax, 1000000000.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioDurationMin) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioDurationMinS, 0.001);
}

TEST(ScenarioLimitsCheckPoints, ScenarioDurationMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioDurationMaxS, 7200.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioDurationDefault) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioDurationDefaultS, 60.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioRateMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioRateMaxHz, 10000.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioRateDefault) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioRateDefaultHz, 100.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioOutputRateMin) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioOutputRateMinHz, 0.001);
}

TEST(ScenarioLimitsCheckPoints, ScenarioOutputRateDefault) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioOutputRateDefaultHz, 10.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioDisturbancePitchMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioDisturbancePitchMaxDeg, 20.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioDisturbanceBankMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioDisturbanceBankMaxDeg, 60.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioDisturbanceHeightMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioDisturbanceHeightMaxFt, 5000.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioDisturbancePositionMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioDisturbancePositionMaxFt, 100000.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioIsaDeviationMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioIsaDeviationMaxDegC, 50.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioDeltaTMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioDeltaTMaxDegR, 90.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioVerticalWindMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioVerticalWindMaxFps, 50.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioRunwayLengthMin) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioRunwayLengthMinFt, 3000.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioRunwayLengthMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioRunwayLengthMaxFt, 20000.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioRunwayLengthDefault) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioRunwayLengthDefaultFt, 10000.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioRunwayWidthMin) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioRunwayWidthMinFt, 75.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioRunwayWidthMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioRunwayWidthMaxFt, 400.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioRunwayWidthDefault) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioRunwayWidthDefaultFt, 150.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioRunwayElevationMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioRunwayElevationMaxFt, 14000.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioLocalizerOffsetMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioLocalizerOffsetMaxFt, 350.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioGlideslopeAngleErrorMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioGlideslopeAngleErrorMaxDeg, 1.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioDecisionHeightMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioDecisionHeightMaxFt, 5000.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioIlsDotsMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioIlsDotsMax, 2.0);
}

TEST(ScenarioLimitsCheckPoints, ScenarioDecrabHeightMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioDecrabHeightMaxFt, 500.0);
}

TEST(ScenarioLimitsCheckPoints, TrimAirspeedMin) {
  using namespace b720::tables::common;
  ExpectClose(kTrimAirspeedMinFps, 10.0);
}

TEST(ScenarioLimitsCheckPoints, TrimBankMax) {
  using namespace b720::tables::common;
  ExpectClose(kTrimBankMaxDeg, 80.0);
}

TEST(ScenarioLimitsCheckPoints, TrimDefaultAltitude) {
  using namespace b720::tables::common;
  ExpectClose(kTrimDefaultAltitudeFt, 20000.0);
}

TEST(ScenarioLimitsCheckPoints, TrimDefaultMach) {
  using namespace b720::tables::common;
  ExpectClose(kTrimDefaultMach, 0.4);
}

TEST(ScenarioLimitsCheckPoints, ScenarioRetardHeightMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioRetardHeightMaxFt, 500.0);
}
