// SPDX-License-Identifier: MIT
// The glide-slope track's vertical-speed path (glideslope_damper.h): a downdraft that starts the
// aircraft sinking through the path pitches up at once; a steady offset (the beam's true angle,
// a slow return to the beam) washes out and is left to the beam loop.
#include "b720/autopilot/glideslope_damper.h"

#include <gtest/gtest.h>

#include <cmath>

#include "b720/core/units.h"
#include "b720/tables/autopilot/glideslope_damper_constants.h"
#include "b720/tables/autopilot/ils_constants.h"

namespace b720::autopilot {
namespace {
namespace t = b720::tables::autopilot;

constexpr double kVgFps = 230.0, kDt = 0.01;
double PathSinkFps() { return kVgFps * std::tan(units::DegToRad(t::kGlideslopeAngleDeg)); }

TEST(GlideslopeDamperTest, OnThePathItCommandsNothing) {
  GlideslopeDamper d;
  for (int i = 0; i < 1000; ++i) EXPECT_NEAR(d.CommandDeg(-PathSinkFps(), kVgFps, kDt), 0.0, 1e-12);
}

TEST(GlideslopeDamperTest, ADowndraftPitchesUpAtOnceAndTheSteadyPartWashesOut) {
  GlideslopeDamper d;
  for (int i = 0; i < 1000; ++i) d.CommandDeg(-PathSinkFps(), kVgFps, kDt);
  // 4 ft/s more sink than the path's, held: at once about the gain's worth of nose up...
  const double first = d.CommandDeg(-PathSinkFps() - 4.0, kVgFps, kDt);
  EXPECT_GT(first, 0.9 * 4.0 * t::kGlideslopeDamperGainDegPerFps);
  // ...then, the offset held for five washout time constants, almost nothing (e^-5).
  double last = first;
  const int n = static_cast<int>(5.0 * t::kGlideslopeDamperWashoutS / kDt);
  for (int i = 0; i < n; ++i) {
    const double c = d.CommandDeg(-PathSinkFps() - 4.0, kVgFps, kDt);
    EXPECT_LE(c, last + 1e-12);
    last = c;
  }
  EXPECT_LT(last, 0.01 * first);
  EXPECT_GT(last, 0.0);
  // An updraft is met the other way: nose down.
  EXPECT_LT(d.CommandDeg(-PathSinkFps() + 4.0, kVgFps, kDt), -0.9 * 4.0 * t::kGlideslopeDamperGainDegPerFps);
}

TEST(GlideslopeDamperTest, TheFirstCallAfterResetStartsFromTheSinkItHas) {
  // Engaged while sinking 3 ft/s faster than the path (a capture): no step at the engagement.
  GlideslopeDamper d;
  EXPECT_NEAR(d.CommandDeg(-PathSinkFps() - 3.0, kVgFps, kDt), 0.0, 1e-12);
  for (int i = 0; i < 100; ++i) d.CommandDeg(-PathSinkFps() + 2.0, kVgFps, kDt);
  d.Reset();
  EXPECT_NEAR(d.CommandDeg(-PathSinkFps() - 3.0, kVgFps, kDt), 0.0, 1e-12);
}

}  // namespace
}  // namespace b720::autopilot
