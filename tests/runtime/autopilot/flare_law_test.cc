// SPDX-License-Identifier: MIT
// The flare law of issue 24 (flare_law.h): tau chosen at the engagement from the sensed sink, no
// pitch-down of the path command, the load-factor term against a downdraft, and the pitch
// protection's ceiling. Behaviour, not constants: each case flies the law against a simple
// point-mass descent or a sensed state and checks what the command does.

#include "b720/autopilot/flare_law.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "b720/autopilot/autopilot.h"
#include "b720/tables/aero/stall.h"
#include "b720/tables/autopilot/autopilot_constants.h"
#include "b720/tables/autopilot/flare_constants.h"

namespace b720::autopilot {
namespace {

namespace t = b720::tables::autopilot;

/// Engaged after 10 s at theta_deg sinking sink_fps steadily (1 g).
FlareLaw Engaged(double h_ft, double sink_fps, double theta_deg) {
  FlareLaw f;
  for (int i = 0; i < 1000; ++i) f.Observe(theta_deg, -sink_fps, 0.01);
  f.Engage(0.0, h_ft, sink_fps);
  return f;
}

TEST(FlareLawTest, TimeConstantMatchesTheSinkAtEngagement) {
  const double hf = t::kFlareFinalAltitudeFt;
  // A sink inside the bounds: the exponential's initial rate is the aircraft's sink.
  const double sink = (60.0 - hf) / (0.5 * (t::kFlareTauMinS + t::kFlareTauMaxS));
  const FlareLaw f = Engaged(60.0, sink, 2.0);
  EXPECT_NEAR((60.0 - hf) / f.tau_s(), sink, 1e-9);
  // A very fast or very slow sink is held to the bounds.
  EXPECT_DOUBLE_EQ(Engaged(60.0, 1000.0, 2.0).tau_s(), t::kFlareTauMinS);
  EXPECT_DOUBLE_EQ(Engaged(60.0, 0.01, 2.0).tau_s(), t::kFlareTauMaxS);
}

TEST(FlareLawTest, NoPitchDownAtEngagementAndTheCommandRisesAsTheSinkIsKept) {
  const double theta0 = 2.5, h0 = 80.0;
  const double sink = (h0 - t::kFlareFinalAltitudeFt) / (0.5 * (t::kFlareTauMinS + t::kFlareTauMaxS));
  FlareLaw f = Engaged(h0, sink, theta0);
  // At the engagement, on the curve's height and sink: no pitch-down; at most the load-factor
  // term's nose up (the curve asks for a little more than 1 g from the start).
  const double c0 = f.Command(0.0, h0, -sink, theta0, 0.01);
  EXPECT_GE(c0, theta0 - 1e-9);
  EXPECT_LE(c0, theta0 + t::kFlareLoadFactorLimitDeg + 1e-9);
  // An aircraft that keeps its sink (does not flare) gets an ever higher command, never lower.
  double h = h0, last = c0;
  for (int i = 1; i <= 300; ++i) {
    h -= sink * 0.01;
    const double c = f.Command(i * 0.01, h, -sink, theta0, 0.01);
    EXPECT_GE(c, last - 1e-9) << "step " << i;
    last = c;
  }
  EXPECT_GT(last, theta0 + 1.0);
}

TEST(FlareLawTest, AboveItsScheduleTheNoseComesDownBoundedAndLessNearTheRunway) {
  // The default schedule is the height's (flare.yaml flare_height_schedule): on the report's
  // clock instead, an updraft that lifted the aircraft left it floating at the engagement attitude.
  ASSERT_GE(t::kFlareHeightSchedule, 0.5);
  const double theta0 = 3.0;
  FlareLaw f = Engaged(80.0, 12.0, theta0);
  // Climbing (an updraft took the sink away) in 1 g with the attitude on its command: the sink
  // owed at this height asks for the nose down, which comes, but no lower than the pitch-down
  // limit and the gust term allow.
  double lowest = theta0;
  for (int i = 1; i <= 300; ++i) {
    const double c = f.Command(i * 0.01, 80.0 + i * 0.05, 5.0, theta0, 0.01);
    EXPECT_GE(c, theta0 - t::kFlarePitchDownLimitDeg - t::kFlareLoadFactorLimitDeg - 1e-9) << "step " << i;
    lowest = std::fmin(lowest, c);
  }
  EXPECT_LT(lowest, theta0 - 0.5 * t::kFlarePitchDownLimitDeg);
  // Level at a few feet (the ground effect took the sink away): the allowance has faded with the
  // height, so the nose stays within a fifth of it (and the gust term) of the engagement attitude.
  const double h_ft = 0.2 * t::kFlarePitchDownFadeHeightFt;
  FlareLaw low = Engaged(80.0, 12.0, theta0);
  for (int i = 1; i <= 300; ++i) {
    const double c = low.Command(i * 0.01, h_ft, 0.0, theta0, 0.01);
    EXPECT_GE(c, theta0 - 0.2 * t::kFlarePitchDownLimitDeg - t::kFlareLoadFactorLimitDeg - 1e-9) << "step " << i;
  }
}

TEST(FlareLawTest, ADowndraftPitchesUpBeforeItBecomesASinkError) {
  const double theta0 = 2.0;
  FlareLaw calm = Engaged(80.0, 12.0, theta0), gust = Engaged(80.0, 12.0, theta0);
  double c_calm = 0.0, c_gust = 0.0;
  // The downdraft: the sink starts to grow at 0.2 g; the same heights, so no height error yet
  // and, over 0.3 s, a sink error of 2 ft/s at most.
  for (int i = 1; i <= 30; ++i) {
    c_calm = calm.Command(i * 0.01, 80.0 - 12.0 * i * 0.01, -12.0, theta0, 0.01);
    c_gust = gust.Command(i * 0.01, 80.0 - 12.0 * i * 0.01, -12.0 - 0.2 * 32.2 * i * 0.01, theta0, 0.01);
  }
  // More than the sink error alone would ask for (its gain times 2 ft/s).
  EXPECT_GT(c_gust - c_calm, t::kFlareRateGainDegPerFps * 2.0 + 0.5);
}

TEST(FlareLawTest, TheAttitudeIntegralOnlyAddsNoseUp) {
  const double theta0 = 2.0;
  FlareLaw low = Engaged(80.0, 12.0, theta0), high = Engaged(80.0, 12.0, theta0);
  double c_low = 0.0, c_high = 0.0;
  for (int i = 1; i <= 200; ++i) {
    const double h = 80.0 - 12.0 * i * 0.01;
    c_low = low.Command(i * 0.01, h, -12.0, theta0 - 2.0, 0.01);   // the nose held below the command
    c_high = high.Command(i * 0.01, h, -12.0, theta0 + 4.0, 0.01); // the nose above it
  }
  EXPECT_GT(c_low, c_high + 0.5);
  EXPECT_GE(c_high, theta0 - t::kFlareLoadFactorLimitDeg);
}

TEST(FlareLawTest, ASlowArrivalIsNeverOwedMoreSinkThanItHas) {
  // flare.yaml flare_sink_cap_sensed: an arrival sinking at half the curve's design sink keeps
  // its sink at its attitude and is never pushed over to meet the curve.
  ASSERT_GE(t::kFlareSinkCapSensed, 0.5);
  const double theta0 = 3.0, h0 = 60.0;
  const double sink = 0.5 * (h0 - t::kFlareFinalAltitudeFt) / t::kFlareTauMaxS;
  FlareLaw f = Engaged(h0, sink, theta0);
  double h = h0;
  for (int i = 1; i <= 300; ++i) {
    h -= sink * 0.01;
    const double c = f.Command(i * 0.01, h, -sink, theta0, 0.01);
    EXPECT_GE(c, theta0 - 1e-9) << "step " << i;
  }
}

TEST(FlareLawTest, AFloaterDoesNotWindTheAttitudeIntegral) {
  // Both held 2 deg below their command at 8 ft: the one sinking faster than the schedule owes
  // gets the integral's nose up, the one floating level (the ground effect) does not. Compared
  // from 2 s on, after the load-factor term's transient (its 0.3 s lag) from the engagement's sink.
  const double theta0 = 3.0, h_ft = 8.0;
  FlareLaw sinking = Engaged(60.0, 12.0, theta0), floating = Engaged(60.0, 12.0, theta0);
  double s1 = 0.0, f1 = 0.0, s3 = 0.0, f3 = 0.0;
  for (int i = 1; i <= 400; ++i) {
    const double s = sinking.Command(i * 0.01, h_ft, -12.0, theta0 - 2.0, 0.01);
    const double f = floating.Command(i * 0.01, h_ft, 0.0, theta0 - 2.0, 0.01);
    if (i == 200) s1 = s, f1 = f;
    s3 = s, f3 = f;
  }
  EXPECT_GT(s3 - s1, 0.3);
  EXPECT_LT(f3 - f1, 0.05);
}

TEST(FlareLawTest, AtTheRunwayTheNoseIsHeldAtTheTouchdownFloor) {
  // Engaged nose-low (a fast arrival at 0 deg) and floating with an updraft's load factor near
  // the runway: the command does not go below the floor faded in toward 0 ft.
  const double theta0 = 0.0;
  FlareLaw f = Engaged(60.0, 12.0, theta0);
  for (int i = 1; i <= 200; ++i) {
    const double h_ft = 1.0;
    const double c = f.Command(i * 0.01, h_ft, 2.0 * i * 0.01, theta0, 0.01);  // rising, an updraft
    const double fade = h_ft / t::kFlarePitchDownFadeHeightFt;
    EXPECT_GE(c, t::kFlareTouchdownAttitudeMinDeg * (1.0 - fade) - 1e-9) << "step " << i;
  }
}

TEST(PitchProtectionTest, CeilingHoldsAlphaBelowTheStallWarning) {
  PitchProtection p;
  const double flap = 50.0, warn = tables::aero::StallWarningAlpha(flap);
  // Steady: the ceiling is the flight path plus the largest alpha allowed, below the warning.
  double c = 0.0;
  for (int i = 0; i < 500; ++i) c = p.CeilingDeg(5.0, 4.0, warn, 140.0, 0.01);
  EXPECT_NEAR(c - (5.0 - 4.0), warn - t::kAlphaProtectionMarginDeg, 1e-6);
  EXPECT_LE(c - (5.0 - 4.0), warn + 1e-9);
  // Slow: the ceiling comes down further.
  PitchProtection slow;
  double cs = 0.0;
  for (int i = 0; i < 500; ++i) cs = slow.CeilingDeg(5.0, 4.0, warn, t::kSpeedProtectionSpeedKt - 10.0, 0.01);
  EXPECT_LT(cs, c - 1.0);
}

TEST(AutopilotFlareTest, RadioHeightTriggerEngagesAtTheHeightNotTheMarker) {
  Autopilot ap;
  ASSERT_EQ(ap.flare_trigger(), DefaultFlareTrigger());
  ap.SetFlareTrigger(FlareTrigger::kRadioHeight);
  Sensors s{};
  s.t_s = 0.0;
  s.theta_deg = 2.0;
  s.h_ft = s.h_radio_ft = 500.0;
  s.h_dot_fps = -12.0;
  s.alpha_deg = 3.0;
  s.ve_kt = 140.0;
  s.alpha_warning_deg = tables::aero::StallWarningAlpha(50.0);
  s.ils.range_to_gs_ft = 10000.0;
  ap.Select(Selector::kGsMan, true, s);
  ap.Engage(true, false, false, s);
  ASSERT_EQ(ap.pitch_mode(), PitchMode::kGlideslope);
  for (double h = 500.0; h > t::kFlareEngageHeightFt + 1.0; h -= 0.12) {
    s.t_s += 0.01;
    s.h_radio_ft = s.h_ft = h;
    ap.Update(s, 0.01);
    ASSERT_EQ(ap.pitch_mode(), PitchMode::kGlideslope) << h;
  }
  s.t_s += 0.01;
  s.h_radio_ft = s.h_ft = t::kFlareEngageHeightFt - 0.1;
  ap.Update(s, 0.01);
  EXPECT_EQ(ap.pitch_mode(), PitchMode::kFlare);
  // The report's trigger: the same descent does not flare without the inner marker.
  Autopilot im;
  im.SetFlareTrigger(FlareTrigger::kInnerMarker);
  s.h_radio_ft = s.h_ft = 500.0;
  im.Select(Selector::kGsMan, true, s);
  im.Engage(true, false, false, s);
  for (double h = 500.0; h > 10.0; h -= 0.12) {
    s.t_s += 0.01;
    s.h_radio_ft = s.h_ft = h;
    im.Update(s, 0.01);
  }
  EXPECT_EQ(im.pitch_mode(), PitchMode::kGlideslope);
}

}  // namespace
}  // namespace b720::autopilot
