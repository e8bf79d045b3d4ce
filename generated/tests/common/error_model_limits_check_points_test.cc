// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/common/error_model_limits.yaml   Template: check_points_test.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Check points: every table at its breakpoints, cell midpoints and outside its
// range, every formula across its domain and branches, every constant. Expected
// values come from the independent Python reference evaluator (b720gen/interp.py).

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "b720/tables/common/error_model_limits.h"

namespace {

void ExpectClose(double got, double want) { EXPECT_NEAR(got, want, 1e-12 * (1.0 + std::fabs(want))); }

}  // namespace

TEST(ErrorModelLimitsCheckPoints, ScenarioRadioAltimeterBiasMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioRadioAltimeterBiasMaxFt, 100.0);
}

TEST(ErrorModelLimitsCheckPoints, ScenarioRadioAltimeterScaleErrorMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioRadioAltimeterScaleErrorMax, 0.5);
}

TEST(ErrorModelLimitsCheckPoints, ScenarioRadioAltimeterNoiseMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioRadioAltimeterNoiseMaxFt, 50.0);
}

TEST(ErrorModelLimitsCheckPoints, ScenarioIlsCurrentMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioIlsCurrentMax, 150.0);
}

TEST(ErrorModelLimitsCheckPoints, ScenarioSensorCorrelationMin) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioSensorCorrelationMinS, 0.01);
}

TEST(ErrorModelLimitsCheckPoints, ScenarioSensorCorrelationMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioSensorCorrelationMaxS, 100.0);
}

TEST(ErrorModelLimitsCheckPoints, ScenarioBeamBendLengthMin) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioBeamBendLengthMinFt, 100.0);
}

TEST(ErrorModelLimitsCheckPoints, ScenarioBeamBendLengthMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioBeamBendLengthMaxFt, 20000.0);
}

TEST(ErrorModelLimitsCheckPoints, ScenarioThresholdCrossingHeightMin) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioThresholdCrossingHeightMinFt, 20.0);
}

TEST(ErrorModelLimitsCheckPoints, ScenarioThresholdCrossingHeightMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioThresholdCrossingHeightMaxFt, 150.0);
}

TEST(ErrorModelLimitsCheckPoints, ScenarioEventHeightMax) {
  using namespace b720::tables::common;
  ExpectClose(kScenarioEventHeightMaxFt, 20000.0);
}
