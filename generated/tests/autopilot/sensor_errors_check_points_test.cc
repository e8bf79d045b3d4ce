// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/sensor_errors.yaml   Template: check_points_test.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Check points: every table at its breakpoints, cell midpoints and outside its
// range, every formula across its domain and branches, every constant. Expected
// values come from the independent Python reference evaluator (b720gen/interp.py).

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "b720/tables/autopilot/sensor_errors.h"

namespace {

void ExpectClose(double got, double want) { EXPECT_NEAR(got, want, 1e-12 * (1.0 + std::fabs(want))); }

}  // namespace

TEST(SensorErrorsCheckPoints, RadioAltimeterNoiseCorrelation) {
  using namespace b720::tables::autopilot;
  ExpectClose(kRadioAltimeterNoiseCorrelationS, 0.1);
}

TEST(SensorErrorsCheckPoints, IlsReceiverNoiseCorrelation) {
  using namespace b720::tables::autopilot;
  ExpectClose(kIlsReceiverNoiseCorrelationS, 0.5);
}

TEST(SensorErrorsCheckPoints, IlsReceiverFullScale) {
  using namespace b720::tables::autopilot;
  ExpectClose(kIlsReceiverFullScale, 150.0);
}

TEST(SensorErrorsCheckPoints, BeamBendCorrelationLength) {
  using namespace b720::tables::autopilot;
  ExpectClose(kBeamBendCorrelationLengthFt, 1000.0);
}

TEST(SensorErrorsCheckPoints, BeamBendGridBeforeThreshold) {
  using namespace b720::tables::autopilot;
  ExpectClose(kBeamBendGridBeforeThresholdFt, 152000.0);
}

TEST(SensorErrorsCheckPoints, BeamBendGridPastThreshold) {
  using namespace b720::tables::autopilot;
  ExpectClose(kBeamBendGridPastThresholdFt, 21000.0);
}

TEST(SensorErrorsCheckPoints, BeamBendNodesPerLength) {
  using namespace b720::tables::autopilot;
  ExpectClose(kBeamBendNodesPerLength, 48.0);
}
