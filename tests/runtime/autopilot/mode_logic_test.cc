// SPDX-License-Identifier: MIT
// Mode logic: every row of report Table 23 is reachable and permitted, every interlock of
// the AUTOPILOT OPERATION text refuses with a reason, and nothing else is permitted.

#include "b720/autopilot/mode_logic.h"

#include <gtest/gtest.h>

#include "b720/autopilot/autopilot.h"

namespace {

using namespace b720::autopilot;

Selection Make(bool manual, bool loc, bool alt, bool gs_auto, bool gs_man) { return Selection{manual, loc, alt, gs_auto, gs_man}; }

TEST(ModeLogicTest, EveryTable23RowIsPermitted) {
  EXPECT_TRUE(Permitted(Make(0, 0, 0, 0, 0)));  // None Selected
  EXPECT_TRUE(Permitted(Make(1, 0, 0, 0, 0)));  // MANUAL
  EXPECT_TRUE(Permitted(Make(1, 0, 1, 0, 0)));  // MANUAL, ALT HOLD
  EXPECT_TRUE(Permitted(Make(0, 1, 0, 0, 0)));  // LOCALIZER
  EXPECT_TRUE(Permitted(Make(0, 1, 1, 0, 0)));  // LOCALIZER, ALT HOLD
  EXPECT_TRUE(Permitted(Make(0, 1, 1, 1, 0)));  // LOCALIZER, ALT HOLD, GS AUTO
  EXPECT_TRUE(Permitted(Make(0, 1, 0, 0, 1)));  // LOCALIZER, GS MAN
  EXPECT_TRUE(Permitted(Make(0, 0, 0, 0, 1)));  // GS MAN
}

TEST(ModeLogicTest, NothingOutsideTheTableIsPermitted) {
  int permitted = 0;
  for (int k = 0; k < 32; ++k) permitted += Permitted(Make(k & 16, k & 8, k & 4, k & 2, k & 1)) ? 1 : 0;
  EXPECT_EQ(permitted, 9);  // the eight rows plus LOCALIZER + GS AUTO (text: ALT HOLD 'generally' also)
  EXPECT_FALSE(Permitted(Make(0, 0, 1, 0, 0)));  // ALT HOLD alone is no Table 23 row
  EXPECT_FALSE(Permitted(Make(1, 1, 0, 0, 0)));
  EXPECT_FALSE(Permitted(Make(0, 1, 1, 1, 1)));
}

TEST(ModeLogicTest, RowsAreReachableBySwitchSequences) {
  Selection s;
  EXPECT_EQ(Request(&s, Selector::kManual, true, false), "");
  EXPECT_EQ(Request(&s, Selector::kAltHold, true, false), "");
  EXPECT_TRUE(s.manual && s.alt_hold);
  s = {};
  EXPECT_EQ(Request(&s, Selector::kLocalizer, true, false), "");
  EXPECT_EQ(Request(&s, Selector::kAltHold, true, false), "");
  EXPECT_EQ(Request(&s, Selector::kGsAuto, true, false), "");
  EXPECT_TRUE(s.localizer && s.alt_hold && s.gs_auto);
  s = {};
  EXPECT_EQ(Request(&s, Selector::kGsMan, true, false), "");
  EXPECT_TRUE(s.gs_man);
}

TEST(ModeLogicTest, ManualExcludesLocalizerAndGlideslope) {
  Selection s;
  ASSERT_EQ(Request(&s, Selector::kManual, true, false), "");
  for (Selector x : {Selector::kLocalizer, Selector::kGsAuto, Selector::kGsMan}) {
    const Selection before = s;
    const std::string why = Request(&s, x, true, false);
    EXPECT_NE(why.find("MANUAL"), std::string::npos) << why;
    EXPECT_EQ(s.localizer, before.localizer);
    EXPECT_FALSE(s.gs_auto || s.gs_man);
  }
  Selection l;
  ASSERT_EQ(Request(&l, Selector::kLocalizer, true, false), "");
  EXPECT_NE(Request(&l, Selector::kManual, true, false), "");
  EXPECT_FALSE(l.manual);
}

TEST(ModeLogicTest, GsAutoRequiresLocalizer) {
  Selection s;
  const std::string why = Request(&s, Selector::kGsAuto, true, false);
  EXPECT_NE(why.find("LOCALIZER"), std::string::npos) << why;
  EXPECT_FALSE(s.gs_auto);
  ASSERT_EQ(Request(&s, Selector::kLocalizer, true, false), "");
  ASSERT_EQ(Request(&s, Selector::kGsAuto, true, false), "");
  // ... and LOCALIZER cannot be dropped from under it.
  EXPECT_NE(Request(&s, Selector::kLocalizer, false, false), "");
  EXPECT_TRUE(s.localizer);
}

TEST(ModeLogicTest, GsManDisengagesAltHold) {
  Selection s;
  ASSERT_EQ(Request(&s, Selector::kLocalizer, true, false), "");
  ASSERT_EQ(Request(&s, Selector::kAltHold, true, false), "");
  ASSERT_EQ(Request(&s, Selector::kGsMan, true, false), "");
  EXPECT_TRUE(s.gs_man);
  EXPECT_FALSE(s.alt_hold);
  EXPECT_NE(Request(&s, Selector::kAltHold, true, true), "");  // not while GS track is engaged
}

TEST(AutopilotModesTest, LocalizerArmsThenTracksAndDeactivatesBeyondThreshold) {
  Autopilot ap;
  Sensors s{};
  s.ils.loc_error_deg = 3.0;  // beyond the capture threshold
  ap.Engage(true, true, true, s);
  ASSERT_EQ(ap.Select(Selector::kLocalizer, true, s), "");
  ap.Update(s, 0.01);
  EXPECT_EQ(ap.roll_mode(), RollMode::kLocalizerArmed);
  s.ils.loc_error_deg = 0.5;
  s.t_s = 1.0;
  ap.Update(s, 0.01);
  EXPECT_EQ(ap.roll_mode(), RollMode::kLocalizer);
  EXPECT_DOUBLE_EQ(ap.bank_limit_deg(), 30.0);
  s.ils.loc_error_deg = 2.0;
  s.t_s = 2.0;
  ap.Update(s, 0.01);
  EXPECT_EQ(ap.roll_mode(), RollMode::kAttitude);
  EXPECT_FALSE(ap.selection().localizer);
}

TEST(AutopilotModesTest, GsAutoSwitchesFromAltHoldAtCentrelineThenFlaresAtInnerMarker) {
  Autopilot ap;
  Sensors s{};
  s.ils.gs_error_deg = -0.5;  // below the path
  s.ils.range_to_gs_ft = 40000.0;
  ap.Engage(true, true, true, s);
  ASSERT_EQ(ap.Select(Selector::kLocalizer, true, s), "");
  ASSERT_EQ(ap.Select(Selector::kAltHold, true, s), "");
  ASSERT_EQ(ap.Select(Selector::kGsAuto, true, s), "");
  ap.Update(s, 0.01);
  EXPECT_EQ(ap.pitch_mode(), PitchMode::kAltitudeHold);
  s.t_s = 1.0;
  s.ils.gs_error_deg = -0.2;
  ap.Update(s, 0.01);
  EXPECT_EQ(ap.pitch_mode(), PitchMode::kAltitudeHold);
  s.t_s = 2.0;
  s.ils.gs_error_deg = 0.001;  // crossed the centreline
  ap.Update(s, 0.01);
  EXPECT_EQ(ap.pitch_mode(), PitchMode::kGlideslope);
  EXPECT_FALSE(ap.selection().alt_hold);
  EXPECT_DOUBLE_EQ(ap.gs_engaged_t(), 2.0);
  // Bank limit in LOCALIZER drops to 17 deg 60 s after GS track engaged.
  s.t_s = 61.9;
  ap.Update(s, 0.01);
  EXPECT_DOUBLE_EQ(ap.bank_limit_deg(), 30.0);
  s.t_s = 62.0;
  ap.Update(s, 0.01);
  EXPECT_DOUBLE_EQ(ap.bank_limit_deg(), 17.0);
  s.ils.last_marker_passed = b720::ils::Marker::kInner;
  s.t_s = 63.0;
  ap.Update(s, 0.01);
  EXPECT_EQ(ap.pitch_mode(), PitchMode::kFlare);
}

TEST(AutopilotModesTest, RefusalsAreLogged) {
  Autopilot ap;
  Sensors s{};
  EXPECT_NE(ap.Select(Selector::kGsAuto, true, s), "");
  ASSERT_FALSE(ap.events().empty());
  EXPECT_NE(ap.events().back().what.find("refused"), std::string::npos);
}

}  // namespace
