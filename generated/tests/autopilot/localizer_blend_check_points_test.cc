// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/localizer_blend.yaml   Template: check_points_test.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Check points: every table at its breakpoints, cell midpoints and outside its
// range, every formula across its domain and branches, every constant. Expected
// values come from the independent Python reference evaluator (b720gen/interp.py).

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "b720/tables/autopilot/localizer_blend.h"

namespace {

void ExpectClose(double got, double want) { EXPECT_NEAR(got, want, 1e-12 * (1.0 + std::fabs(want))); }

}  // namespace

TEST(LocalizerBlendCheckPoints, LocalizerBlendTimeConstant) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocalizerBlendTimeConstantS, 5.0);
}

TEST(LocalizerBlendCheckPoints, LocalizerBlendTopHeight) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocalizerBlendTopHeightFt, 300.0);
}

TEST(LocalizerBlendCheckPoints, LocalizerBlendBottomHeight) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocalizerBlendBottomHeightFt, 200.0);
}

TEST(LocalizerBlendCheckPoints, LocalizerBlendConvergence) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocalizerBlendConvergenceS, 5.0);
}

TEST(LocalizerBlendCheckPoints, LocalizerBlendRudderTrackGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocalizerBlendRudderTrackGain, 1.0);
}

TEST(LocalizerBlendCheckPoints, LocalizerBlendHeadingLimit) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocalizerBlendHeadingLimitDeg, 3.0);
}

TEST(LocalizerBlendCheckPoints, LocalizerBlendHeadingRate) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocalizerBlendHeadingRateDegps, 1.0);
}
