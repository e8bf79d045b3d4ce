// The landing monitor: each limit asks for a go-around only after its persistence, only inside
// its window while both beams are tracked, and never below the commit height.
#include "b720/autopilot/landing_monitor.h"

#include <gtest/gtest.h>

#include <string>

#include "b720/tables/autopilot/landing_monitor_constants.h"

namespace b720::autopilot {
namespace {

namespace t = b720::tables::autopilot;

// A tracked approach on the glide path, on the centreline, wings level, well below the stall warning.
LandingMonitorInput OnPath(double t_s, double h_ft) {
  return LandingMonitorInput{t_s, h_ft, -11.0, 0.0, 0.0, 0.0, 4.0, 9.0, 0.0, true, true};
}

// Feeds `in` every 10 ms for `seconds`; returns the first reason given ("" for none).
std::string Feed(LandingMonitor* m, LandingMonitorInput in, double seconds) {
  const double t0 = in.t_s;
  for (int i = 0; i * 0.01 <= seconds; ++i) {
    in.t_s = t0 + i * 0.01;
    std::string why = m->Check(in);
    if (!why.empty()) return why;
  }
  return "";
}

TEST(LandingMonitorTest, OnThePathNothingAsks) {
  LandingMonitor m;
  EXPECT_EQ(Feed(&m, OnPath(0.0, 200.0), 10.0), "");
}

TEST(LandingMonitorTest, SinkBeyondItsLimitAsksOnlyAfterThePersistence) {
  LandingMonitor m;
  LandingMonitorInput in = OnPath(0.0, 200.0);
  in.h_dot_fps = -(t::kLandingMonitorSinkFps + 2.0);
  EXPECT_EQ(Feed(&m, in, 0.8 * t::kLandingMonitorPersistenceS), "");
  in.t_s = 0.8 * t::kLandingMonitorPersistenceS + 0.01;
  const std::string why = Feed(&m, in, t::kLandingMonitorPersistenceS);
  EXPECT_NE(why.find("landing monitor: sink"), std::string::npos) << why;
}

// A tailwind beyond the autoland's limit: not after the other limits' persistence, after its own
// (a gust's along-wind part lasts seconds), and the reason says it.
TEST(LandingMonitorTest, ATailwindBeyondItsLimitAsksAfterItsOwnPersistence) {
  LandingMonitor m;
  LandingMonitorInput in = OnPath(0.0, 200.0);
  in.tailwind_kt = t::kLandingMonitorTailwindKt + 4.0;
  ASSERT_GT(t::kLandingMonitorTailwindPersistenceS, 2.0 * t::kLandingMonitorPersistenceS);
  EXPECT_EQ(Feed(&m, in, 0.9 * t::kLandingMonitorTailwindPersistenceS), "");
  in.t_s = 0.9 * t::kLandingMonitorTailwindPersistenceS + 0.01;
  const std::string why = Feed(&m, in, t::kLandingMonitorTailwindPersistenceS);
  EXPECT_NE(why.find("landing monitor: tailwind"), std::string::npos) << why;
  // Just inside the limit nothing asks, however long.
  LandingMonitor calm;
  in = OnPath(0.0, 200.0);
  in.tailwind_kt = t::kLandingMonitorTailwindKt - 0.5;
  EXPECT_EQ(Feed(&calm, in, 5.0 * t::kLandingMonitorTailwindPersistenceS), "");
}

TEST(LandingMonitorTest, AGustShorterThanThePersistenceRestartsTheTimer) {
  LandingMonitor m;
  LandingMonitorInput gust = OnPath(0.0, 200.0);
  gust.phi_deg = t::kLandingMonitorBankDeg + 3.0;
  for (int k = 0; k < 10; ++k) {
    gust.t_s = k * 2.0 * t::kLandingMonitorPersistenceS;
    EXPECT_EQ(Feed(&m, gust, 0.8 * t::kLandingMonitorPersistenceS), "") << "gust " << k;
    LandingMonitorInput calm = OnPath(gust.t_s + 0.9 * t::kLandingMonitorPersistenceS, 200.0);
    EXPECT_EQ(m.Check(calm), "");
  }
}

TEST(LandingMonitorTest, BelowTheCommitHeightTheLandingIsCommitted) {
  LandingMonitor m;
  LandingMonitorInput in = OnPath(0.0, 0.8 * t::kLandingCommitHeightFt);
  in.h_dot_fps = -(t::kLandingMonitorSinkFps + 10.0);
  in.phi_deg = t::kLandingMonitorBankDeg + 10.0;
  in.lateral_ft = t::kLandingMonitorLateralFt + 20.0;
  in.alpha_deg = in.alpha_warning_deg + t::kLandingMonitorAlphaExcessDeg + 2.0;
  EXPECT_EQ(Feed(&m, in, 5.0), "");
  in.h_radio_ft = 1.2 * t::kLandingCommitHeightFt;  // the same, just above it
  EXPECT_NE(Feed(&m, in, 5.0), "");
}

TEST(LandingMonitorTest, NothingAsksAboveTheCeilingOrWithoutBothBeams) {
  LandingMonitor m;
  LandingMonitorInput in = OnPath(0.0, t::kLandingMonitorCeilingHeightFt + 50.0);
  in.h_dot_fps = -(t::kLandingMonitorSinkFps + 10.0);
  EXPECT_EQ(Feed(&m, in, 5.0), "");
  in.h_radio_ft = 0.5 * t::kLandingMonitorCeilingHeightFt;
  in.tracking = false;
  EXPECT_EQ(Feed(&m, in, 5.0), "");
}

TEST(LandingMonitorTest, TheGlidePathIsJudgedInGlideslopeTrackNotInTheFlare) {
  LandingMonitor m;
  LandingMonitorInput in = OnPath(0.0, 0.5 * (t::kLandingMonitorGlidepathFloorHeightFt + t::kLandingMonitorCeilingHeightFt));
  in.glidepath_above_ft = -(t::kLandingMonitorGlidepathDeviationFt + 10.0);
  in.glideslope_track = false;
  EXPECT_EQ(Feed(&m, in, 5.0), "");
  in.glideslope_track = true;
  const std::string why = Feed(&m, in, 5.0);
  EXPECT_NE(why.find("below the glide path"), std::string::npos) << why;
}

TEST(LandingMonitorTest, AlphaPastTheStallWarningAsks) {
  LandingMonitor m;
  LandingMonitorInput in = OnPath(0.0, 150.0);
  in.alpha_deg = in.alpha_warning_deg + 0.5 * t::kLandingMonitorAlphaExcessDeg;
  EXPECT_EQ(Feed(&m, in, 5.0), "");  // inside the protection's excursion
  in.alpha_deg = in.alpha_warning_deg + 2.0 * t::kLandingMonitorAlphaExcessDeg;
  EXPECT_NE(Feed(&m, in, 5.0).find("alpha"), std::string::npos);
}

}  // namespace
}  // namespace b720::autopilot
