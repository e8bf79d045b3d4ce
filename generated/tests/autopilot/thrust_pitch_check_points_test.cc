// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/thrust_pitch.yaml   Template: check_points_test.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Check points: every table at its breakpoints, cell midpoints and outside its
// range, every formula across its domain and branches, every constant. Expected
// values come from the independent Python reference evaluator (b720gen/interp.py).

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "b720/tables/autopilot/thrust_pitch.h"

namespace {

void ExpectClose(double got, double want) { EXPECT_NEAR(got, want, 1e-12 * (1.0 + std::fabs(want))); }

}  // namespace

TEST(ThrustPitchCheckPoints, ThrustPitchCompensationScale) {
  using namespace b720::tables::autopilot;
  ExpectClose(kThrustPitchCompensationScale, 0.5);
}

TEST(ThrustPitchCheckPoints, ThrustPitchSpeedMin) {
  using namespace b720::tables::autopilot;
  ExpectClose(kThrustPitchSpeedMinKt, 60.0);
}

TEST(ThrustPitchCheckPoints, ThrustPitchFade) {
  using namespace b720::tables::autopilot;
  ExpectClose(kThrustPitchFadeS, 2.0);
}
