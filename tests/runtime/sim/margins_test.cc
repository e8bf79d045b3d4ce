// SPDX-License-Identifier: MIT
// The autopilot loop margins (b720 margins) at the approach point: the LOCALIZER track loop's
// row responds to the ground speed and the height as its law does, and its loop is stable.

#include "b720/analysis/margins.h"

#include <cmath>

#include <gtest/gtest.h>

#include "b720/analysis/linearize.h"
#include "b720/analysis/trim.h"
#include "b720/core/units.h"
#include "../../common/reference_conditions.h"

namespace {

using namespace b720::sim;
using namespace b720::eom;

struct Point {
  Linearization lin;
  double h_ft, vg_fps;
};

Point Approach(double altitude_ft) {
  TrimRequest r = b720::testing::ApproachTrim();
  r.altitude_ft = altitude_ft;
  const TrimResult t = Trim(r);
  EXPECT_TRUE(t.converged) << t.message;
  return {Linearize(t.x, t.u, Environment{}), altitude_ft, t.x[kTrueAirspeedFps] * std::cos(t.y.gamma_rad)};
}

TEST(MarginsTest, LocalizerTrackLoopIsStableWithAPhaseMargin) {
  const Point p = Approach(1500.0);
  const LoopMargins m = LocalizerTrackMargins(p.lin, p.h_ft, p.vg_fps);
  EXPECT_EQ(m.loop, "localizer track (with roll loop)");
  EXPECT_LT(m.max_closed_loop_re, 0.0);
  EXPECT_GT(m.phase_margin_deg, 0.0);
  EXPECT_TRUE(std::isfinite(m.gain_crossover_radps));
}

TEST(MarginsTest, LocalizerTrackLoopsPathDampingFallsWithTheGroundSpeed) {
  // The law damps the path on the track's angle: a tailwind (more ground speed for the same
  // cross-track speed) makes that term, and the loop's crossover, smaller.
  const Point p = Approach(1500.0);
  const double kt = b720::units::kFpsPerKt;
  const LoopMargins head = LocalizerTrackMargins(p.lin, p.h_ft, p.vg_fps - 20.0 * kt);
  const LoopMargins tail = LocalizerTrackMargins(p.lin, p.h_ft, p.vg_fps + 20.0 * kt);
  EXPECT_GT(head.gain_crossover_radps, tail.gain_crossover_radps);
}

TEST(MarginsTest, LocalizerTrackLoopStiffensNearTheAntenna) {
  // Below the desensitization's floor (0.5 from 750 ft) the angle per foot grows as the range
  // shrinks: the stiffer offset term costs phase, so the margin falls toward 50 ft.
  const Point hi = Approach(750.0), lo = Approach(50.0);
  const LoopMargins m_hi = LocalizerTrackMargins(hi.lin, hi.h_ft, hi.vg_fps);
  const LoopMargins m_lo = LocalizerTrackMargins(lo.lin, lo.h_ft, lo.vg_fps);
  EXPECT_LT(m_lo.phase_margin_deg, m_hi.phase_margin_deg);
}

TEST(MarginsTest, LocalizerTrackLoopHoldsFortyFiveDegreesOnTheApproachAndAtFiftyFeet) {
  // Issue 24's 45 deg: the roll loop under LOCALIZER (autopilot.yaml roll_attitude_gain_localizer)
  // is faster than the track loop around it. With the other modes' 10 / 5 it held 37 / 21 deg.
  for (const double h_ft : {1500.0, 300.0, 50.0}) {
    const Point p = Approach(h_ft);
    const LoopMargins m = LocalizerTrackMargins(p.lin, p.h_ft, p.vg_fps);
    EXPECT_GE(m.phase_margin_deg, 45.0) << h_ft << " ft";
    EXPECT_GE(m.gain_margin_db, 6.0) << h_ft << " ft";
  }
}

TEST(MarginsTest, TheFlaresAndTheAlignsRollLawAreStableWithAMarginWhereTheyFly) {
  // The roll law flown below the flare's engagement (align.yaml's 20 / 30) at 50 ft, and at the
  // align's 20 ft that loop with the align's sideslip and yaw-rate feed-forward and its rudder
  // law closed. Measured here (140 KEAS 175k): flare 53.8 deg at 50 ft; at 20 ft flare 58.5, align
  // 88.8 deg (the five tuning points at 20 ft: flare 42.1-83.6, align 84.3-93.8): floors below
  // those, against losing more.
  const Point p = Approach(50.0);
  const std::vector<LoopMargins> ms = FlareLocalizerMargins(p.lin, p.h_ft, p.vg_fps);
  ASSERT_EQ(ms.size(), 1u);  // above the align's height, no align row
  EXPECT_LT(ms[0].max_closed_loop_re, 0.0);
  EXPECT_GE(ms[0].phase_margin_deg, 45.0);
  EXPECT_GE(ms[0].gain_margin_db, 6.0);
  EXPECT_NE(ms[0].phase_margin_deg, LocalizerTrackMargins(p.lin, p.h_ft, p.vg_fps).phase_margin_deg);  // not the above-the-flare loop
  const Point low = Approach(20.0);
  const std::vector<LoopMargins> al = FlareLocalizerMargins(low.lin, low.h_ft, low.vg_fps);
  ASSERT_EQ(al.size(), 2u);
  EXPECT_EQ(al[1].loop, "localizer track, align (+ beta, r, rudder law)");
  for (const LoopMargins& m : al) {
    EXPECT_LT(m.max_closed_loop_re, 0.0) << m.loop;
    EXPECT_GE(m.phase_margin_deg, 50.0) << m.loop;
    EXPECT_GE(m.gain_margin_db, 6.0) << m.loop;
  }
  EXPECT_NE(al[1].phase_margin_deg, al[0].phase_margin_deg);
}

}  // namespace
