// SPDX-License-Identifier: MIT
// The stall (tables/aero/stall.yaml, analysis/stall.h): lift falling past CLmax, the increments
// zero inside the report's data, the warning's angle against Table 10, the warning logged once
// per entry, and the trim refusing a lift beyond CLmax.

#include "b720/analysis/stall.h"

#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "b720/aircraft/mass_properties.h"
#include "b720/analysis/trim.h"
#include "b720/run/stall_warning.h"
#include "b720/tables/aero/lift.h"
#include "b720/tables/aero/stall.h"
#include "b720/tables/aircraft/mass_constants.h"

namespace {

namespace ta = b720::tables::aero;
using b720::sim::FindStall;
using b720::sim::StallWarning;

constexpr double kFlaps[] = {0.0, 30.0, 50.0};

b720::eom::ModelOptions Loading(double weight_lbf) {
  b720::eom::ModelOptions opt;
  opt.mass = b720::aircraft::MakeMassProperties(weight_lbf, b720::tables::aircraft::kCgPosition);
  return opt;
}

TEST(StallTablesTest, IncrementsAreZeroInsideTheLiftData) {
  for (double f : kFlaps) {
    for (double a = -4.0; a <= 16.0; a += 0.25) {
      EXPECT_EQ(ta::DclStall(a, f), 0.0) << "alpha " << a << " flaps " << f;
      EXPECT_EQ(ta::DcdStall(a, f), 0.0) << "alpha " << a << " flaps " << f;
      EXPECT_EQ(ta::DcmStall(a), 0.0) << "alpha " << a;
      // +0.0, not -0.0: the build-ups look the increments up only past 16 deg and add +0.0 below,
      // which is the same sum bit for bit only if the tables give +0.0 there (issue 27).
      EXPECT_FALSE(std::signbit(ta::DclStall(a, f)) || std::signbit(ta::DcdStall(a, f)) || std::signbit(ta::DcmStall(a)))
          << "alpha " << a << " flaps " << f;
    }
  }
}

TEST(StallTablesTest, BasicLiftPeaksAtTheChosenClmaxThenFalls) {
  // CLmax where Table 10 flattens (stall.yaml dcl_stall basis): 1.28, 1.65, 1.75.
  const double cl_max[] = {1.28, 1.65, 1.75};
  for (int k = 0; k < 3; ++k) {
    const double f = kFlaps[k];
    double best = -1.0, best_a = 0.0;
    for (double a = 0.0; a <= 30.0; a += 0.05) {
      const double cl = ta::ClBasic(a, f) + ta::DclStall(a, f);
      if (cl > best) best = cl, best_a = a;
    }
    EXPECT_NEAR(best, cl_max[k], 1e-9) << "flaps " << f;
    EXPECT_LE(best_a, 17.0 + 1e-9);
    // Past the break the lift only falls, to about 3/4 of CLmax at 30 deg, and drag rises.
    double prev = ta::ClBasic(17.0, f) + ta::DclStall(17.0, f), prev_cd = ta::DcdStall(17.0, f);
    for (double a = 17.5; a <= 30.0; a += 0.5) {
      const double cl = ta::ClBasic(a, f) + ta::DclStall(a, f);
      EXPECT_LT(cl, prev) << "alpha " << a << " flaps " << f;
      EXPECT_GT(ta::DcdStall(a, f), prev_cd);
      prev = cl;
      prev_cd = ta::DcdStall(a, f);
    }
    EXPECT_LT(prev, 0.8 * cl_max[k]);
    // The warning's angle is where the basic lift is CLmax / 1.07^2 (a 1-g speed 7 % above the stall).
    EXPECT_NEAR(ta::ClBasic(ta::StallWarningAlpha(f), f), cl_max[k] / (1.07 * 1.07), 2e-3) << "flaps " << f;
  }
}

TEST(FindStallTest, ModelLiftPastClmaxFalls) {
  const auto opt = Loading(175000.0);
  const auto sp = FindStall(1500.0, 50.0, true, opt);
  ASSERT_TRUE(sp.found);
  EXPECT_GT(sp.cl_max, 1.5);
  EXPECT_LT(sp.cl_max, 1.75);
  EXPECT_GT(sp.alpha_deg, 12.0);
  EXPECT_LE(sp.alpha_deg, 17.0);
  EXPECT_LT(sp.cl_last, sp.cl_max - 0.3);
  // The trimmed lift falls beyond the stall alpha.
  double prev = b720::sim::TrimmedLiftAt(1500.0, 50.0, true, sp.alpha_deg + 1.0, sp.vs1g_keas, opt);
  for (double a = sp.alpha_deg + 2.0; a <= 30.0; a += 1.0) {
    const double cl = b720::sim::TrimmedLiftAt(1500.0, 50.0, true, a, sp.vs1g_keas, opt);
    EXPECT_LT(cl, prev) << "alpha " << a;
    prev = cl;
  }
  // Heavier, faster: Vs1g goes with the root of the weight.
  const auto heavy = FindStall(1500.0, 50.0, true, Loading(175000.0 * 1.21));
  EXPECT_NEAR(heavy.vs1g_keas / sp.vs1g_keas, 1.1, 0.01);
}

TEST(StallWarningTest, FiresOncePerEntry) {
  StallWarning w;
  const double on = b720::sim::StallWarningAlphaDeg(50.0);
  const double hyst = ta::kStallWarningHysteresisDeg;
  EXPECT_FALSE(w.Update(0.0, on - 2.0, 50.0));
  EXPECT_TRUE(w.Update(1.0, on + 0.1, 50.0));
  EXPECT_TRUE(w.Update(1.1, on + 0.5, 50.0));
  // Chatter about the angle, within the hysteresis: still the one entry.
  EXPECT_TRUE(w.Update(1.2, on - 0.5 * hyst, 50.0));
  EXPECT_TRUE(w.Update(1.3, on + 0.2, 50.0));
  ASSERT_EQ(w.events().size(), 1u);
  EXPECT_EQ(w.events()[0].t_s, 1.0);
  EXPECT_NE(w.events()[0].what.find("stall warning"), std::string::npos);
  // Back below by more than the hysteresis, then in again: a second entry.
  EXPECT_FALSE(w.Update(2.0, on - hyst - 0.1, 50.0));
  EXPECT_FALSE(w.Update(2.1, on - 0.1, 50.0));
  EXPECT_TRUE(w.Update(3.0, on + 0.1, 50.0));
  EXPECT_EQ(w.events().size(), 2u);
  EXPECT_EQ(w.events()[1].t_s, 3.0);
}

TEST(StallWarningTest, AngleFollowsTheFlaps) {
  // More flap, more lift at a given alpha: the warning comes at a smaller angle.
  EXPECT_GT(b720::sim::StallWarningAlphaDeg(0.0), b720::sim::StallWarningAlphaDeg(30.0));
  EXPECT_GT(b720::sim::StallWarningAlphaDeg(30.0), b720::sim::StallWarningAlphaDeg(50.0));
  StallWarning w;
  EXPECT_FALSE(w.Update(0.0, 10.0, 0.0));  // below flaps 0's angle
  EXPECT_TRUE(w.Update(0.1, 10.0, 50.0));  // past flaps 50's
}

TEST(StallWarningTest, KeptAngleIsTheTablesBitForBit) {
  // The angle is kept per thread while the flaps keep their bits (issue 27): asked at flaps that
  // repeat, alternate by one ulp and move, each answer is the table's own, bit for bit.
  const double flaps[] = {50.0, 50.0, std::nextafter(50.0, 0.0), 50.0, 30.0, 30.0, 0.0, 12.5, 12.5, 50.0, -0.0, 0.0};
  for (const double f : flaps) {
    const double kept = b720::sim::StallWarningAlphaDeg(f), table = ta::StallWarningAlpha(f);
    EXPECT_EQ(std::memcmp(&kept, &table, sizeof kept), 0) << "flaps " << f;
  }
}

TEST(TrimStallTest, RefusesALiftBeyondClmax) {
  b720::sim::TrimRequest r;
  r.altitude_ft = 1500.0;
  r.keas = 100.0;
  r.flaps_deg = 50.0;
  r.gear_down = true;
  const auto opt = Loading(175000.0);
  const auto t = b720::sim::Trim(r, opt);
  EXPECT_FALSE(t.converged);
  EXPECT_NE(t.message.find("beyond CLmax"), std::string::npos) << t.message;
  EXPECT_NE(t.message.find("at flaps 50"), std::string::npos) << t.message;
  EXPECT_NE(t.message.find("KEAS at this weight"), std::string::npos) << t.message;
  // Above the stall speed it trims.
  const auto sp = FindStall(1500.0, 50.0, true, opt);
  r.keas = 1.3 * sp.vs1g_keas;
  const auto ok = b720::sim::Trim(r, opt);
  EXPECT_TRUE(ok.converged) << ok.message;
}

}  // namespace
