// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/environment/turbulence.yaml   Template: check_points_test.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Check points: every table at its breakpoints, cell midpoints and outside its
// range, every formula across its domain and branches, every constant. Expected
// values come from the independent Python reference evaluator (b720gen/interp.py).

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "b720/tables/environment/turbulence.h"

namespace {

void ExpectClose(double got, double want) { EXPECT_NEAR(got, want, 1e-12 * (1.0 + std::fabs(want))); }

}  // namespace

TEST(TurbulenceCheckPoints, TurbulenceW20Light) {
  using namespace b720::tables::environment;
  ExpectClose(kTurbulenceW20LightKt, 15.0);
}

TEST(TurbulenceCheckPoints, TurbulenceW20Moderate) {
  using namespace b720::tables::environment;
  ExpectClose(kTurbulenceW20ModerateKt, 30.0);
}

TEST(TurbulenceCheckPoints, TurbulenceW20Severe) {
  using namespace b720::tables::environment;
  ExpectClose(kTurbulenceW20SevereKt, 45.0);
}

TEST(TurbulenceCheckPoints, TurbulenceSigmaWPerW20) {
  using namespace b720::tables::environment;
  ExpectClose(kTurbulenceSigmaWPerW20, 0.1);
}

TEST(TurbulenceCheckPoints, TurbulenceLawOffset) {
  using namespace b720::tables::environment;
  ExpectClose(kTurbulenceLawOffset, 0.177);
}

TEST(TurbulenceCheckPoints, TurbulenceLawSlope) {
  using namespace b720::tables::environment;
  ExpectClose(kTurbulenceLawSlopePerFt, 0.000823);
}

TEST(TurbulenceCheckPoints, TurbulenceScaleExponent) {
  using namespace b720::tables::environment;
  ExpectClose(kTurbulenceScaleExponent, 1.2);
}

TEST(TurbulenceCheckPoints, TurbulenceIntensityExponent) {
  using namespace b720::tables::environment;
  ExpectClose(kTurbulenceIntensityExponent, 0.4);
}

TEST(TurbulenceCheckPoints, TurbulenceLowAltitudeCeiling) {
  using namespace b720::tables::environment;
  ExpectClose(kTurbulenceLowAltitudeCeilingFt, 1000.0);
}

TEST(TurbulenceCheckPoints, TurbulenceMediumAltitudeFloor) {
  using namespace b720::tables::environment;
  ExpectClose(kTurbulenceMediumAltitudeFloorFt, 2000.0);
}

TEST(TurbulenceCheckPoints, TurbulenceMinimumHeight) {
  using namespace b720::tables::environment;
  ExpectClose(kTurbulenceMinimumHeightFt, 10.0);
}

TEST(TurbulenceCheckPoints, TurbulenceMinimumAirspeed) {
  using namespace b720::tables::environment;
  ExpectClose(kTurbulenceMinimumAirspeedFps, 10.0);
}

TEST(TurbulenceCheckPoints, TurbulenceLowScaleLengthUv) {
  using namespace b720::tables::environment;
  ExpectClose(TurbulenceLowScaleLengthUv(10.0), 75.63910961811749);
  ExpectClose(TurbulenceLowScaleLengthUv(1000.0), 1000.0);
  ExpectClose(TurbulenceLowScaleLengthUv(505.0), 946.1591860262873);
  ExpectClose(TurbulenceLowScaleLengthUv(307.0), 846.0329032384026);
}

TEST(TurbulenceCheckPoints, TurbulenceLowIntensityRatioUv) {
  using namespace b720::tables::environment;
  ExpectClose(TurbulenceLowIntensityRatioUv(10.0), 1.9629781673305167);
  ExpectClose(TurbulenceLowIntensityRatioUv(1000.0), 1.0);
  ExpectClose(TurbulenceLowIntensityRatioUv(505.0), 1.2327952263216329);
  ExpectClose(TurbulenceLowIntensityRatioUv(307.0), 1.4020052052348388);
}

TEST(TurbulenceCheckPoints, TurbulenceHighScaleLength) {
  using namespace b720::tables::environment;
  ExpectClose(kTurbulenceHighScaleLengthFt, 1750.0);
}

TEST(TurbulenceCheckPoints, TurbulencePoeExponentLight) {
  using namespace b720::tables::environment;
  ExpectClose(kTurbulencePoeExponentLight, 2.0);
}

TEST(TurbulenceCheckPoints, TurbulencePoeExponentModerate) {
  using namespace b720::tables::environment;
  ExpectClose(kTurbulencePoeExponentModerate, 3.0);
}

TEST(TurbulenceCheckPoints, TurbulencePoeExponentSevere) {
  using namespace b720::tables::environment;
  ExpectClose(kTurbulencePoeExponentSevere, 5.0);
}

TEST(TurbulenceCheckPoints, TurbulenceSigmaPoe) {
  using namespace b720::tables::environment;
  ExpectClose(TurbulenceSigmaPoe(0.69897, 500.0), 3.2);
  ExpectClose(TurbulenceSigmaPoe(0.69897, 1750.0), 2.2);
  ExpectClose(TurbulenceSigmaPoe(0.69897, 3750.0), 1.5);
  ExpectClose(TurbulenceSigmaPoe(0.69897, 7500.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(0.69897, 15000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(0.69897, 25000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(0.69897, 35000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(0.69897, 45000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(0.69897, 55000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(0.69897, 65000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(0.69897, 75000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(0.69897, 80000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(1.0, 500.0), 4.2);
  ExpectClose(TurbulenceSigmaPoe(1.0, 1750.0), 3.6);
  ExpectClose(TurbulenceSigmaPoe(1.0, 3750.0), 3.3);
  ExpectClose(TurbulenceSigmaPoe(1.0, 7500.0), 1.6);
  ExpectClose(TurbulenceSigmaPoe(1.0, 15000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(1.0, 25000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(1.0, 35000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(1.0, 45000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(1.0, 55000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(1.0, 65000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(1.0, 75000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(1.0, 80000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(2.0, 500.0), 6.6);
  ExpectClose(TurbulenceSigmaPoe(2.0, 1750.0), 6.9);
  ExpectClose(TurbulenceSigmaPoe(2.0, 3750.0), 7.4);
  ExpectClose(TurbulenceSigmaPoe(2.0, 7500.0), 6.7);
  ExpectClose(TurbulenceSigmaPoe(2.0, 15000.0), 4.6);
  ExpectClose(TurbulenceSigmaPoe(2.0, 25000.0), 2.7);
  ExpectClose(TurbulenceSigmaPoe(2.0, 35000.0), 0.4);
  ExpectClose(TurbulenceSigmaPoe(2.0, 45000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(2.0, 55000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(2.0, 65000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(2.0, 75000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(2.0, 80000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(3.0, 500.0), 8.6);
  ExpectClose(TurbulenceSigmaPoe(3.0, 1750.0), 9.6);
  ExpectClose(TurbulenceSigmaPoe(3.0, 3750.0), 10.6);
  ExpectClose(TurbulenceSigmaPoe(3.0, 7500.0), 10.1);
  ExpectClose(TurbulenceSigmaPoe(3.0, 15000.0), 8.0);
  ExpectClose(TurbulenceSigmaPoe(3.0, 25000.0), 6.6);
  ExpectClose(TurbulenceSigmaPoe(3.0, 35000.0), 5.0);
  ExpectClose(TurbulenceSigmaPoe(3.0, 45000.0), 4.2);
  ExpectClose(TurbulenceSigmaPoe(3.0, 55000.0), 2.7);
  ExpectClose(TurbulenceSigmaPoe(3.0, 65000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(3.0, 75000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(3.0, 80000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(4.0, 500.0), 11.8);
  ExpectClose(TurbulenceSigmaPoe(4.0, 1750.0), 13.0);
  ExpectClose(TurbulenceSigmaPoe(4.0, 3750.0), 16.0);
  ExpectClose(TurbulenceSigmaPoe(4.0, 7500.0), 15.1);
  ExpectClose(TurbulenceSigmaPoe(4.0, 15000.0), 11.6);
  ExpectClose(TurbulenceSigmaPoe(4.0, 25000.0), 9.7);
  ExpectClose(TurbulenceSigmaPoe(4.0, 35000.0), 8.1);
  ExpectClose(TurbulenceSigmaPoe(4.0, 45000.0), 8.2);
  ExpectClose(TurbulenceSigmaPoe(4.0, 55000.0), 7.9);
  ExpectClose(TurbulenceSigmaPoe(4.0, 65000.0), 4.9);
  ExpectClose(TurbulenceSigmaPoe(4.0, 75000.0), 3.2);
  ExpectClose(TurbulenceSigmaPoe(4.0, 80000.0), 2.1);
  ExpectClose(TurbulenceSigmaPoe(5.0, 500.0), 15.6);
  ExpectClose(TurbulenceSigmaPoe(5.0, 1750.0), 17.6);
  ExpectClose(TurbulenceSigmaPoe(5.0, 3750.0), 23.0);
  ExpectClose(TurbulenceSigmaPoe(5.0, 7500.0), 23.6);
  ExpectClose(TurbulenceSigmaPoe(5.0, 15000.0), 22.1);
  ExpectClose(TurbulenceSigmaPoe(5.0, 25000.0), 20.0);
  ExpectClose(TurbulenceSigmaPoe(5.0, 35000.0), 16.0);
  ExpectClose(TurbulenceSigmaPoe(5.0, 45000.0), 15.1);
  ExpectClose(TurbulenceSigmaPoe(5.0, 55000.0), 12.1);
  ExpectClose(TurbulenceSigmaPoe(5.0, 65000.0), 7.9);
  ExpectClose(TurbulenceSigmaPoe(5.0, 75000.0), 6.2);
  ExpectClose(TurbulenceSigmaPoe(5.0, 80000.0), 5.1);
  ExpectClose(TurbulenceSigmaPoe(6.0, 500.0), 18.7);
  ExpectClose(TurbulenceSigmaPoe(6.0, 1750.0), 21.5);
  ExpectClose(TurbulenceSigmaPoe(6.0, 3750.0), 28.4);
  ExpectClose(TurbulenceSigmaPoe(6.0, 7500.0), 30.2);
  ExpectClose(TurbulenceSigmaPoe(6.0, 15000.0), 30.7);
  ExpectClose(TurbulenceSigmaPoe(6.0, 25000.0), 31.0);
  ExpectClose(TurbulenceSigmaPoe(6.0, 35000.0), 25.2);
  ExpectClose(TurbulenceSigmaPoe(6.0, 45000.0), 23.1);
  ExpectClose(TurbulenceSigmaPoe(6.0, 55000.0), 17.5);
  ExpectClose(TurbulenceSigmaPoe(6.0, 65000.0), 10.7);
  ExpectClose(TurbulenceSigmaPoe(6.0, 75000.0), 8.4);
  ExpectClose(TurbulenceSigmaPoe(6.0, 80000.0), 7.2);
  ExpectClose(TurbulenceSigmaPoe(0.849485, 1125.0), 3.3000000000000007);
  ExpectClose(TurbulenceSigmaPoe(0.849485, 2750.0), 2.6500000000000004);
  ExpectClose(TurbulenceSigmaPoe(0.849485, 5625.0), 1.6000000000000003);
  ExpectClose(TurbulenceSigmaPoe(0.849485, 11250.0), 0.4000000000000002);
  ExpectClose(TurbulenceSigmaPoe(0.849485, 20000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(0.849485, 30000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(0.849485, 40000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(0.849485, 50000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(0.849485, 60000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(0.849485, 70000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(0.849485, 77500.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(1.5, 1125.0), 5.325);
  ExpectClose(TurbulenceSigmaPoe(1.5, 2750.0), 5.300000000000001);
  ExpectClose(TurbulenceSigmaPoe(1.5, 5625.0), 4.75);
  ExpectClose(TurbulenceSigmaPoe(1.5, 11250.0), 3.225);
  ExpectClose(TurbulenceSigmaPoe(1.5, 20000.0), 1.825);
  ExpectClose(TurbulenceSigmaPoe(1.5, 30000.0), 0.775);
  ExpectClose(TurbulenceSigmaPoe(1.5, 40000.0), 0.1);
  ExpectClose(TurbulenceSigmaPoe(1.5, 50000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(1.5, 60000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(1.5, 70000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(1.5, 77500.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(2.5, 1125.0), 7.925);
  ExpectClose(TurbulenceSigmaPoe(2.5, 2750.0), 8.625);
  ExpectClose(TurbulenceSigmaPoe(2.5, 5625.0), 8.7);
  ExpectClose(TurbulenceSigmaPoe(2.5, 11250.0), 7.3500000000000005);
  ExpectClose(TurbulenceSigmaPoe(2.5, 20000.0), 5.475);
  ExpectClose(TurbulenceSigmaPoe(2.5, 30000.0), 3.675);
  ExpectClose(TurbulenceSigmaPoe(2.5, 40000.0), 2.4);
  ExpectClose(TurbulenceSigmaPoe(2.5, 50000.0), 1.725);
  ExpectClose(TurbulenceSigmaPoe(2.5, 60000.0), 0.675);
  ExpectClose(TurbulenceSigmaPoe(2.5, 70000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(2.5, 77500.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(3.5, 1125.0), 10.75);
  ExpectClose(TurbulenceSigmaPoe(3.5, 2750.0), 12.3);
  ExpectClose(TurbulenceSigmaPoe(3.5, 5625.0), 12.95);
  ExpectClose(TurbulenceSigmaPoe(3.5, 11250.0), 11.2);
  ExpectClose(TurbulenceSigmaPoe(3.5, 20000.0), 8.975);
  ExpectClose(TurbulenceSigmaPoe(3.5, 30000.0), 7.35);
  ExpectClose(TurbulenceSigmaPoe(3.5, 40000.0), 6.374999999999999);
  ExpectClose(TurbulenceSigmaPoe(3.5, 50000.0), 5.75);
  ExpectClose(TurbulenceSigmaPoe(3.5, 60000.0), 3.875);
  ExpectClose(TurbulenceSigmaPoe(3.5, 70000.0), 2.0250000000000004);
  ExpectClose(TurbulenceSigmaPoe(3.5, 77500.0), 1.3250000000000002);
  ExpectClose(TurbulenceSigmaPoe(4.5, 1125.0), 14.5);
  ExpectClose(TurbulenceSigmaPoe(4.5, 2750.0), 17.4);
  ExpectClose(TurbulenceSigmaPoe(4.5, 5625.0), 19.425);
  ExpectClose(TurbulenceSigmaPoe(4.5, 11250.0), 18.1);
  ExpectClose(TurbulenceSigmaPoe(4.5, 20000.0), 15.85);
  ExpectClose(TurbulenceSigmaPoe(4.5, 30000.0), 13.45);
  ExpectClose(TurbulenceSigmaPoe(4.5, 40000.0), 11.85);
  ExpectClose(TurbulenceSigmaPoe(4.5, 50000.0), 10.825);
  ExpectClose(TurbulenceSigmaPoe(4.5, 60000.0), 8.2);
  ExpectClose(TurbulenceSigmaPoe(4.5, 70000.0), 5.550000000000001);
  ExpectClose(TurbulenceSigmaPoe(4.5, 77500.0), 4.15);
  ExpectClose(TurbulenceSigmaPoe(5.5, 1125.0), 18.35);
  ExpectClose(TurbulenceSigmaPoe(5.5, 2750.0), 22.625);
  ExpectClose(TurbulenceSigmaPoe(5.5, 5625.0), 26.299999999999997);
  ExpectClose(TurbulenceSigmaPoe(5.5, 11250.0), 26.65);
  ExpectClose(TurbulenceSigmaPoe(5.5, 20000.0), 25.950000000000003);
  ExpectClose(TurbulenceSigmaPoe(5.5, 30000.0), 23.05);
  ExpectClose(TurbulenceSigmaPoe(5.5, 40000.0), 19.85);
  ExpectClose(TurbulenceSigmaPoe(5.5, 50000.0), 16.95);
  ExpectClose(TurbulenceSigmaPoe(5.5, 60000.0), 12.05);
  ExpectClose(TurbulenceSigmaPoe(5.5, 70000.0), 8.3);
  ExpectClose(TurbulenceSigmaPoe(5.5, 77500.0), 6.7250000000000005);
  ExpectClose(TurbulenceSigmaPoe(-0.6262875, 30000.0), 0.0);
  ExpectClose(TurbulenceSigmaPoe(7.3252575, 30000.0), 28.1);
  ExpectClose(TurbulenceSigmaPoe(3.5, -19375.0), 10.2);
  ExpectClose(TurbulenceSigmaPoe(3.5, 99875.0), 1.05);
}

TEST(TurbulenceCheckPoints, TurbulenceRollSpectrumFactor) {
  using namespace b720::tables::environment;
  ExpectClose(kTurbulenceRollSpectrumFactor, 0.8);
}

TEST(TurbulenceCheckPoints, TurbulenceRollSpectrumExponent) {
  using namespace b720::tables::environment;
  ExpectClose(kTurbulenceRollSpectrumExponent, 0.3333333333333333);
}

TEST(TurbulenceCheckPoints, TurbulencePitchLagSpanFactor) {
  using namespace b720::tables::environment;
  ExpectClose(kTurbulencePitchLagSpanFactor, 4.0);
}

TEST(TurbulenceCheckPoints, TurbulenceYawLagSpanFactor) {
  using namespace b720::tables::environment;
  ExpectClose(kTurbulenceYawLagSpanFactor, 3.0);
}

TEST(TurbulenceCheckPoints, TurbulenceCoefficientTolerance) {
  using namespace b720::tables::environment;
  ExpectClose(kTurbulenceCoefficientTolerance, 0.001);
}
