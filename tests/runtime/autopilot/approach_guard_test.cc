// SPDX-License-Identifier: MIT
// The approach's guards (issue 24 items 6 and 7) on synthetic sensor sequences: the localizer
// capture path, the loss that alerts and re-arms, the gates that ask for a go-around with their
// reason, the glide-slope capture from above and its limiter, the wind-shear F-factor and escape.

#include "b720/autopilot/approach_guard.h"

#include <cmath>

#include <gtest/gtest.h>

#include "b720/autopilot/autopilot.h"
#include "b720/tables/aircraft/aircraft_constants.h"
#include "b720/tables/autopilot/approach_guard_constants.h"
#include "b720/tables/autopilot/landing_monitor_constants.h"
#include "b720/tables/autopilot/autopilot_constants.h"

namespace {

using namespace b720::autopilot;
namespace t = b720::tables::autopilot;

constexpr double kVgFps = 300.0;  // a ground speed for the bench (about 178 kt)

double RadiusFt() {
  return kVgFps * kVgFps / (b720::tables::aircraft::kGravityFps2 * std::tan(t::kLocCaptureBankDeg * M_PI / 180.0));
}

/// Airborne above the approach gate (below the go-around's level-off), 8 nmi from the localizer,
/// at the bench's ground speed.
Sensors High() {
  Sensors s{};
  s.h_radio_ft = 1200.0;
  s.h_ft = 1200.0;
  s.loc_range_ft = 60000.0;
  s.ils.range_to_gs_ft = 50000.0;
  s.ground_speed_fps = kVgFps;
  s.tas_fps = kVgFps;
  s.alpha_warning_deg = 9.0;
  return s;
}

/// Localizer track on the centreline with ALT HOLD and GS AUTO armed (below the glide slope by
/// default).
Sensors Tracking(Autopilot* ap, double gs_error_deg = -0.5) {
  Sensors s = High();
  s.ils.gs_error_deg = gs_error_deg;
  s.ils.gs_dots = std::fmax(-2.0, std::fmin(2.0, gs_error_deg / 0.35));  // the receiver, clipped at full scale
  ap->Engage(true, true, true, s);
  EXPECT_EQ(ap->Select(Selector::kLocalizer, true, s), "");
  EXPECT_EQ(ap->Select(Selector::kAltHold, true, s), "");
  EXPECT_EQ(ap->Select(Selector::kGsAuto, true, s), "");
  ap->Update(s, 0.01);
  EXPECT_EQ(ap->roll_mode(), RollMode::kLocalizer);
  return s;
}

TEST(LocalizerCaptureTest, StartsWhenTheArcAndItsLeadReachTheCourse) {
  const double arc_ft = RadiusFt();  // a 90 deg turn needs one radius
  const double lead_ft = t::kLocCaptureLeadS * kVgFps;
  EXPECT_TRUE(LocalizerCapture::ShouldStart(-(arc_ft + lead_ft) + 10.0, 90.0, kVgFps));
  EXPECT_FALSE(LocalizerCapture::ShouldStart(-(arc_ft + lead_ft) - 10.0, 90.0, kVgFps));
  EXPECT_FALSE(LocalizerCapture::ShouldStart(-1000.0, -90.0, kVgFps));  // flying away from the course
  EXPECT_TRUE(LocalizerCapture::ShouldStart(arc_ft, -90.0, kVgFps));    // from the right, closing
  // A 30 deg intercept starts much nearer: R (1 - cos 30) plus the lead.
  EXPECT_FALSE(LocalizerCapture::ShouldStart(-0.5 * arc_ft, 30.0, kVgFps));
}

TEST(LocalizerCaptureTest, FliesTheArcsBankAndCorrectsTheTrackOntoIt) {
  LocalizerCapture c;
  c.Start(90.0);
  // On the arc from the left (its track at this offset), the path's bank turns left onto the course.
  const double d_ft = 0.5 * RadiusFt();
  const double chi_deg = std::acos(1.0 - d_ft / RadiusFt()) * 180.0 / M_PI;
  const double y_ft = -(d_ft + t::kLocCaptureLeadS * kVgFps * std::sin(chi_deg * M_PI / 180.0));
  EXPECT_NEAR(c.BankDeg(y_ft, chi_deg, kVgFps), -t::kLocCaptureBankDeg, 1e-6);
  // Steeper than the path: more bank toward the course; shallower: less.
  EXPECT_LT(c.BankDeg(y_ft, chi_deg + 5.0, kVgFps), -t::kLocCaptureBankDeg);
  EXPECT_GT(c.BankDeg(y_ft, chi_deg - 5.0, kVgFps), -t::kLocCaptureBankDeg);
  // Far out, beyond the arc: the straight line at the path's largest angle, no bank on it.
  c.Start(30.0);
  EXPECT_NEAR(c.BankDeg(-5.0 * RadiusFt(), 30.0, kVgFps), 0.0, 1e-9);
}

TEST(ApproachGuardTest, ALossAboveTheGateAlertsReArmsAndCapturesAgain) {
  Autopilot ap;
  Sensors s = Tracking(&ap);
  s.ils.gs_error_deg = 0.0;
  s.t_s = 0.01;
  ap.Update(s, 0.01);
  ASSERT_EQ(ap.pitch_mode(), PitchMode::kGlideslope);
  s.t_s = 1.0;
  s.ils.loc_error_deg = 2.0;  // beyond the threshold, right of the course
  s.track_error_deg = 20.0;   // and moving away
  ap.Update(s, 0.01);
  ASSERT_EQ(ap.alerts().size(), 1u);
  EXPECT_EQ(ap.alerts()[0].what, "localizer lost");
  EXPECT_EQ(ap.roll_mode(), RollMode::kLocalizerArmed);
  EXPECT_TRUE(ap.loc_capturing());
  EXPECT_TRUE(ap.selection().localizer && ap.selection().gs_auto && ap.selection().alt_hold);
  EXPECT_EQ(ap.pitch_mode(), PitchMode::kAltitudeHold);  // levels off, GS AUTO armed again
  EXPECT_TRUE(ap.go_around_request().empty());           // above the gate: no go-around
  EXPECT_LT(ap.phi_cmd_deg(), 0.0);                      // turning back left, toward the course
  s.t_s = 2.0;
  s.ils.loc_error_deg = 0.5;
  s.track_error_deg = -5.0;
  ap.Update(s, 0.01);
  EXPECT_EQ(ap.roll_mode(), RollMode::kLocalizer);
}

TEST(ApproachGuardTest, ALossBelowTheGateAsksForAGoAroundWithItsReason) {
  Autopilot ap;
  Sensors s = Tracking(&ap);
  s.h_radio_ft = 0.8 * t::kApproachGateHeightFt;
  s.t_s = 1.0;
  s.ils.loc_error_deg = 2.0;
  ap.Update(s, 0.01);
  EXPECT_NE(ap.go_around_request().find("localizer lost below"), std::string::npos) << ap.go_around_request();
  ASSERT_EQ(ap.GoAround(s), "");
  EXPECT_EQ(ap.pitch_mode(), PitchMode::kGoAround);
  EXPECT_EQ(ap.go_around_reason(), ap.alerts().back().why);
  EXPECT_TRUE(ap.guarded_go_around());
  EXPECT_TRUE(ap.go_around_request().empty());
}

TEST(ApproachGuardTest, TheLandingMonitorAsksForAGoAroundBelowTheGatesNotBelowTheCommitHeight) {
  // On the glide slope at 200 ft a downdraft's sink past the monitor's limit: the go-around with
  // the monitor's reason; the same sink below the commit height lands.
  for (const double h_ft : {200.0, 0.6 * t::kLandingCommitHeightFt}) {
    Autopilot ap;
    Sensors s = Tracking(&ap, 0.0);
    s.t_s = 1.0;
    ap.Update(s, 0.01);
    ASSERT_EQ(ap.pitch_mode(), PitchMode::kGlideslope);
    s.h_radio_ft = s.h_ft = h_ft;
    s.h_dot_fps = -(t::kLandingMonitorSinkFps + 4.0);
    for (int i = 0; i < 200 && ap.go_around_request().empty(); ++i) {
      s.t_s += 0.01;
      ap.Update(s, 0.01);
    }
    if (h_ft > t::kLandingCommitHeightFt) {
      EXPECT_NE(ap.go_around_request().find("landing monitor: sink"), std::string::npos) << ap.go_around_request();
      EXPECT_EQ(ap.alerts().back().what, "go-around");
    } else {
      EXPECT_EQ(ap.go_around_request(), "") << "at " << h_ft << " ft";
    }
  }
}

TEST(ApproachGuardTest, NoGlideslopeCaptureByTheGateAsksForAGoAroundButNotOnTheRunway) {
  Autopilot ap;
  Sensors s = Tracking(&ap);  // below the glide slope, never crossing it
  s.t_s = 1.0;
  ap.Update(s, 0.01);
  EXPECT_TRUE(ap.go_around_request().empty());
  s.h_radio_ft = 0.9 * t::kApproachGateHeightFt;
  s.t_s = 2.0;
  ap.Update(s, 0.01);
  EXPECT_NE(ap.go_around_request().find("no glide-slope capture"), std::string::npos) << ap.go_around_request();
  Autopilot ground;
  Sensors g = Tracking(&ground);
  g.h_radio_ft = 0.0;
  g.t_s = 1.0;
  ground.Update(g, 0.01);
  EXPECT_TRUE(ground.go_around_request().empty());
}

TEST(ApproachGuardTest, GsAutoCapturesFromAboveWithAPitchRateLimit) {
  Autopilot ap;
  Sensors s = Tracking(&ap, 0.7);  // two dots above: level flight only moves away from the beam
  // Captured from above at the first update, at the attitude it had (0 deg here).
  ASSERT_EQ(ap.pitch_mode(), PitchMode::kGlideslope);
  EXPECT_FALSE(ap.selection().alt_hold);
  const double theta0 = s.theta_deg;
  for (int i = 0; i < 100; ++i) {
    s.t_s += 0.01;
    ap.Update(s, 0.01);
  }
  // One second: no more than the limiter's rate (the unlimited law asks for the pitch limit).
  EXPECT_GE(ap.theta_cmd_deg(), theta0 - t::kGsLimitPitchRateDegps * 1.01 - 1e-6);
  EXPECT_LT(ap.theta_cmd_deg(), theta0);
  double lowest = 1e3;
  for (int i = 0; i < 6000; ++i) {
    s.t_s += 0.01;
    ap.Update(s, 0.01);
    lowest = std::fmin(lowest, ap.theta_cmd_deg());
  }
  EXPECT_GE(lowest, theta0 - t::kGsLimitPitchDownDeg - 1e-6);  // bounded, a minute on
}

TEST(ApproachGuardTest, GsManFromAboveIsBoundedNearItsEngagementAttitude) {
  Autopilot ap;
  Sensors s = High();
  s.theta_deg = 3.0;
  s.ils.gs_error_deg = 1.05;  // three dots above
  s.ils.gs_dots = 2.0;
  ap.Engage(true, true, true, s);
  ASSERT_EQ(ap.Select(Selector::kGsMan, true, s), "");
  ASSERT_EQ(ap.pitch_mode(), PitchMode::kGlideslope);
  double lowest = 1e3;
  for (int i = 0; i < 12000; ++i) {
    s.t_s = 0.01 * i;
    ap.Update(s, 0.01);
    lowest = std::fmin(lowest, ap.theta_cmd_deg());
  }
  EXPECT_GE(lowest, s.theta_deg - t::kGsLimitPitchDownDeg - 1e-6);
  EXPECT_LT(lowest, s.theta_deg - 1.0);  // it does pitch down toward the beam
}

TEST(ShearMonitorTest, TheFFactorIsTheTailwindRateOverGLessTheUpdraftOverAirspeed) {
  const double g = b720::tables::aircraft::kGravityFps2;
  double f = 0.0;
  // A tailwind growing at 0.12 g, level, heading north: the airspeed falls, the ground speed holds.
  ShearMonitor m;
  for (int i = 0; i < 3000; ++i) f = m.Update({250.0, 0.0, 250.0 - 0.12 * g * 0.01 * i, 0.0, 0.0, 0.0, 0.0, 0.0}, 0.01);
  EXPECT_NEAR(f, 0.12, 0.005);
  EXPECT_GT(m.above_s(), t::kShearAlertSustainS);
  // A 25 ft/s downdraft at 250 ft/s, the air path level (the aircraft sinks with the air): F 0.1.
  ShearMonitor d;
  for (int i = 0; i < 3000; ++i) f = d.Update({250.0, 0.0, 250.0, -25.0, 0.0, 0.0, 0.0, 0.0}, 0.01);
  EXPECT_NEAR(f, 0.1, 0.005);
  // A rate-one turn in a steady 25 kt wind from the west: the ground speed swings, the air does
  // not change, no shear.
  ShearMonitor turn;
  double worst = 0.0;
  for (int i = 0; i < 12000; ++i) {
    const double psi = 3.0 * 0.01 * i * M_PI / 180.0;
    f = turn.Update({250.0 * std::cos(psi), 250.0 * std::sin(psi) + 42.2, 250.0, 0.0, 3.0, 3.0, 25.0, psi * 180.0 / M_PI}, 0.01);
    if (i > 500) worst = std::fmax(worst, std::fabs(f));
  }
  EXPECT_LT(worst, 0.01);
  // Steady flight down the glide slope in still air: no shear.
  ShearMonitor calm;
  const double gamma = -3.0 * M_PI / 180.0;
  for (int i = 0; i < 3000; ++i) f = calm.Update({250.0 * std::cos(gamma), 0.0, 250.0, 250.0 * std::sin(gamma), 2.0, 5.0, 0.0, 0.0}, 0.01);
  EXPECT_NEAR(f, 0.0, 1e-9);
}

TEST(ApproachGuardTest, SustainedShearOnTheApproachAsksForTheEscapeHeldBelowTheStallWarning) {
  Autopilot ap;
  Sensors s = Tracking(&ap);
  const double g = b720::tables::aircraft::kGravityFps2;
  for (int i = 1; i < 1500 && ap.go_around_request().empty(); ++i) {
    s.t_s = 0.01 * i;
    s.tas_fps = kVgFps - 0.2 * g * s.t_s;  // a 0.2 g tailwind shear: the airspeed falls
    s.vn_fps = kVgFps;
    ap.Update(s, 0.01);
  }
  ASSERT_NE(ap.go_around_request().find("wind shear"), std::string::npos);
  EXPECT_EQ(ap.alerts().back().what, "wind-shear escape");
  ASSERT_EQ(ap.GoAround(s), "");
  EXPECT_TRUE(ap.shear_escape());
  // At the stall warning's alpha the command is held below the attitude by the margin.
  s.alpha_deg = s.alpha_warning_deg;
  s.theta_deg = 4.0;
  for (int i = 0; i < 1000; ++i) {
    s.t_s += 0.01;
    ap.Update(s, 0.01);
  }
  EXPECT_NEAR(ap.theta_cmd_deg(), s.theta_deg - t::kShearEscapeAlphaMarginDeg, 1e-6);
}

}  // namespace
