// SPDX-License-Identifier: MIT
// The localizer's complementary path (localizer_blend.h): a drift the inertial speed sees moves the
// estimate at once, a jump of the beam alone (noise, a bend) reaches it only slowly, a steady
// error of the inertial speed is taken out by the beam; the flare's rudder path asks for the
// heading that turns the track back toward the centreline, rate limited and bounded.
#include "b720/autopilot/localizer_blend.h"

#include <gtest/gtest.h>

#include <cmath>

#include "b720/core/units.h"
#include "b720/tables/autopilot/localizer_blend_constants.h"

namespace b720::autopilot {
namespace {
namespace t = b720::tables::autopilot;

constexpr double kVgFps = 215.0, kDt = 0.01;
double TrackDeg(double cross_fps) { return units::RadToDeg(std::asin(cross_fps / kVgFps)); }
int Steps(double s) { return static_cast<int>(s / kDt); }

TEST(LocalizerBlendTest, AGustsDriftIsSeenAtOnce) {
  LocalizerBlend b;
  double y_ft = 0.0;
  for (int i = 0; i < Steps(30.0); ++i) b.Update(y_ft, 0.0, kVgFps, kDt);
  // A side gust sets up 10 ft/s of drift: after 1 s the aircraft is 10 ft off, and the estimate
  // has most of it (the beam alone would have a filter's lag on it).
  for (int i = 0; i < Steps(1.0); ++i) {
    y_ft += 10.0 * kDt;
    b.Update(y_ft, TrackDeg(10.0), kVgFps, kDt);
  }
  EXPECT_GT(b.offset_ft(), 0.9 * y_ft);
  EXPECT_NEAR(b.rate_fps(), 10.0, 1.0);
}

TEST(LocalizerBlendTest, ABeamJumpAloneReachesTheEstimateSlowly) {
  LocalizerBlend b;
  for (int i = 0; i < Steps(30.0); ++i) b.Update(0.0, 0.0, kVgFps, kDt);
  // The beam says 20 ft right, the inertial speed says the aircraft has not moved: a bend.
  for (int i = 0; i < Steps(0.5); ++i) b.Update(20.0, 0.0, kVgFps, kDt);
  EXPECT_LT(b.offset_ft(), 0.25 * 20.0);
  // Held for ten time constants, the beam wins (the course's bend is where the beam is).
  for (int i = 0; i < Steps(10.0 * t::kLocalizerBlendTimeConstantS); ++i) b.Update(20.0, 0.0, kVgFps, kDt);
  EXPECT_NEAR(b.offset_ft(), 20.0, 0.5);
}

TEST(LocalizerBlendTest, ASteadyInertialErrorIsTakenOutByTheBeam) {
  LocalizerBlend b;
  // On the centreline, the inertial speed 2 ft/s in error (the course not quite the runway's).
  for (int i = 0; i < Steps(20.0 * t::kLocalizerBlendTimeConstantS); ++i) b.Update(0.0, TrackDeg(2.0), kVgFps, kDt);
  EXPECT_NEAR(b.offset_ft(), 0.0, 0.5);
  EXPECT_NEAR(b.rate_fps(), 0.0, 0.1);
}

TEST(LocalizerBlendTest, TheLawTakesTheBeamAboveTheBlendAndTheBlendBelow) {
  LocalizerBlend b;
  for (int i = 0; i < Steps(30.0); ++i) b.Update(0.0, 0.0, kVgFps, kDt);
  b.Update(20.0, 0.0, kVgFps, kDt);  // a beam jump the blend has not followed
  const double range_ft = 10000.0, beam_deg = units::RadToDeg(std::atan(20.0 / range_ft));
  EXPECT_DOUBLE_EQ(b.LawErrorDeg(beam_deg, range_ft, t::kLocalizerBlendTopHeightFt + 1.0), beam_deg);
  EXPECT_LT(std::fabs(b.LawErrorDeg(beam_deg, range_ft, t::kLocalizerBlendBottomHeightFt - 1.0)), 0.1 * beam_deg);
}

// The heights' weight as tables/autopilot/localizer_blend.yaml sets it, and a top height of 0
// turning the blend off (docs/autoland.md's "top height 0"), not leaving it whole below the bottom.
TEST(LocalizerBlendTest, TheWeightFadesInBetweenTheHeightsAndATopOfZeroTurnsItOff) {
  EXPECT_EQ(LocalizerBlendWeight(350.0, 200.0, 300.0), 0.0);
  EXPECT_EQ(LocalizerBlendWeight(250.0, 200.0, 300.0), 0.5);
  EXPECT_EQ(LocalizerBlendWeight(150.0, 200.0, 300.0), 1.0);
  for (double h_ft : {0.0, 50.0, 150.0, 250.0}) EXPECT_EQ(LocalizerBlendWeight(h_ft, 200.0, 0.0), 0.0) << h_ft;
}

TEST(LocalizerBlendTest, TheFlareRudderPathTurnsTheTrackBackBoundedAndRateLimited) {
  LocalizerBlend b;
  for (int i = 0; i < Steps(30.0); ++i) b.Update(100.0, 0.0, kVgFps, kDt);  // 100 ft right, not closing
  b.StartFlare();
  const double first = b.FlareHeadingOffsetDeg(kVgFps, kDt);
  EXPECT_LT(first, 0.0);  // right of the centreline: nose left
  EXPECT_GE(first, -t::kLocalizerBlendHeadingRateDegps * kDt - 1e-12);  // no step at the flare's start
  double last = first;
  for (int i = 0; i < Steps(20.0); ++i) last = b.FlareHeadingOffsetDeg(kVgFps, kDt);
  EXPECT_NEAR(last, -t::kLocalizerBlendHeadingLimitDeg, 1e-9);
  // Already closing faster than the convergence asks: the heading moves back the other way.
  for (int i = 0; i < Steps(1.0); ++i) b.Update(100.0 - 40.0 * (i + 1) * kDt, TrackDeg(-40.0), kVgFps, kDt);
  const double before = b.FlareHeadingOffsetDeg(kVgFps, kDt);
  for (int i = 0; i < Steps(1.0); ++i) b.Update(60.0 - 40.0 * (i + 1) * kDt, TrackDeg(-40.0), kVgFps, kDt);
  EXPECT_GT(b.FlareHeadingOffsetDeg(kVgFps, kDt), before);
}

}  // namespace
}  // namespace b720::autopilot
