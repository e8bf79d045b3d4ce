// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/glideslope_damper.yaml   Template: check_points_test.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Check points: every table at its breakpoints, cell midpoints and outside its
// range, every formula across its domain and branches, every constant. Expected
// values come from the independent Python reference evaluator (b720gen/interp.py).

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "b720/tables/autopilot/glideslope_damper.h"

namespace {

void ExpectClose(double got, double want) { EXPECT_NEAR(got, want, 1e-12 * (1.0 + std::fabs(want))); }

}  // namespace

TEST(GlideslopeDamperCheckPoints, GlideslopeDamperGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kGlideslopeDamperGainDegPerFps, 0.3);
}

TEST(GlideslopeDamperCheckPoints, GlideslopeDamperWashout) {
  using namespace b720::tables::autopilot;
  ExpectClose(kGlideslopeDamperWashoutS, 5.0);
}
