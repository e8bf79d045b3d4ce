// SPDX-License-Identifier: MIT
// Mode logic: every row of report Table 23 is reachable and permitted, every interlock of
// the AUTOPILOT OPERATION text refuses with a reason, and nothing else is permitted.

#include "b720/autopilot/mode_logic.h"

#include <cmath>

#include <gtest/gtest.h>

#include <vector>

#include "b720/autopilot/autopilot.h"
#include "approach_sensors.h"
#include "b720/tables/aero/stall.h"
#include "b720/tables/autopilot/autopilot_constants.h"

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
  ap.SetFlareTrigger(FlareTrigger::kInnerMarker);  // these cases check the report's mode logic (Table 23)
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
  // Beyond the threshold the mode deactivates itself, alerts and arms again (issue 24): LOCALIZER
  // stays selected and the capture path flies back to the beam.
  EXPECT_EQ(ap.roll_mode(), RollMode::kLocalizerArmed);
  EXPECT_TRUE(ap.selection().localizer);
  ASSERT_EQ(ap.alerts().size(), 1u);
  EXPECT_EQ(ap.alerts()[0].what, "localizer lost");
}

// The localizer is lost in a steep bank toward it, in the landing (below the gates' floor,
// radio height 0 here): the roll channel rolls wings level and holds the heading it had then,
// never the 30 deg it was commanding; LOCALIZER stays armed, the loss alerts, and the beam is
// captured again when the error is back inside the threshold with the track near the course.
TEST(AutopilotModesTest, LosingTheLocalizerInTheLandingRollsWingsLevelAlertsAndReArms) {
  Autopilot ap;
  ap.SetFlareTrigger(FlareTrigger::kInnerMarker);  // these cases check the report's mode logic (Table 23)
  Sensors s{};
  s.psi_deg = 45.0;
  s.ils.loc_error_deg = -1.5;
  s.track_error_deg = 5.0;
  ap.Engage(true, true, true, s);
  ASSERT_EQ(ap.Select(Selector::kLocalizer, true, s), "");
  ap.Update(s, 0.01);
  ASSERT_EQ(ap.roll_mode(), RollMode::kLocalizer);
  s.track_error_deg = 45.0;
  ap.Update(s, 0.01);
  EXPECT_DOUBLE_EQ(ap.phi_cmd_deg(), -30.0);  // the turn onto the course, at the bank limit
  s.t_s = 1.0;
  s.phi_deg = -30.0;
  s.ils.loc_error_deg = 1.9;  // overshot beyond the threshold
  ap.Update(s, 0.01);
  EXPECT_EQ(ap.roll_mode(), RollMode::kLocalizerArmed);
  EXPECT_TRUE(ap.selection().localizer);
  EXPECT_FALSE(ap.loc_capturing());
  ASSERT_EQ(ap.alerts().size(), 1u);
  EXPECT_EQ(ap.alerts()[0].what, "localizer lost");
  EXPECT_NEAR(ap.phi_cmd_deg(), 0.0, 1e-9);  // heading error zero: wings level
  const ServoCommands c = ap.Update(s, 0.01);
  EXPECT_GT(c.aileron_deg, 0.0);  // rolling right, out of the left bank
  s.psi_deg = 40.0;  // the heading drifts 5 deg left: the hold turns back right
  s.t_s = 2.0;
  ap.Update(s, 0.01);
  EXPECT_GT(ap.phi_cmd_deg(), 0.0);
  // Back inside the threshold, tracking near the course: captured again without a reselect.
  s.ils.loc_error_deg = 0.5;
  s.track_error_deg = 2.0;
  s.t_s = 3.0;
  ap.Update(s, 0.01);
  EXPECT_EQ(ap.roll_mode(), RollMode::kLocalizer);
}

/// LOCALIZER, ALT HOLD and GS AUTO selected on both beams' centres at pitch `theta_deg`: glide-slope
/// track once a previous sample exists (the second update).
Sensors OnTheGlideslope(Autopilot* ap, double theta_deg) {
  Sensors s{};
  s.ils.range_to_gs_ft = 20000.0;
  s.theta_deg = theta_deg;
  ap->Engage(true, true, true, s);
  EXPECT_EQ(ap->Select(Selector::kLocalizer, true, s), "");
  EXPECT_EQ(ap->Select(Selector::kAltHold, true, s), "");
  EXPECT_EQ(ap->Select(Selector::kGsAuto, true, s), "");
  ap->Update(s, 0.01);
  ap->Update(s, 0.01);
  EXPECT_EQ(ap->pitch_mode(), PitchMode::kGlideslope);
  return s;
}

// In the landing (radio height 0 here) glide-slope track goes with the localizer to pitch
// attitude hold; above the approach gate it goes to ALT HOLD with GS AUTO armed again
// (approach_guard_test.cc).
TEST(AutopilotModesTest, LosingTheLocalizerInGlideslopeTrackLeavesItForPitchAttitude) {
  Autopilot ap;
  ap.SetFlareTrigger(FlareTrigger::kInnerMarker);  // these cases check the report's mode logic (Table 23)
  Sensors s = OnTheGlideslope(&ap, -1.0);
  s.ils.loc_error_deg = 2.5;
  s.t_s = 1.0;
  ap.Update(s, 0.01);
  EXPECT_EQ(ap.pitch_mode(), PitchMode::kAttitude);
  EXPECT_FALSE(ap.selection().gs_auto);
  EXPECT_TRUE(Permitted(ap.selection()));
  EXPECT_FALSE(ap.alerts().empty());
}

TEST(AutopilotModesTest, DeselectingGsAutoLeavesGlideslopeTrackAndNoFlareFollows) {
  Autopilot ap;
  ap.SetFlareTrigger(FlareTrigger::kInnerMarker);  // these cases check the report's mode logic (Table 23)
  Sensors s = OnTheGlideslope(&ap, -0.5);
  s.t_s = 1.0;
  ASSERT_EQ(ap.Select(Selector::kGsAuto, false, s), "");
  EXPECT_EQ(ap.pitch_mode(), PitchMode::kAttitude);
  ap.Update(s, 0.01);
  EXPECT_DOUBLE_EQ(ap.theta_cmd_deg(), -0.5);  // holds the attitude it had
  s.ils.last_marker_passed = b720::ils::Marker::kInner;
  s.t_s = 2.0;
  ap.Update(s, 0.01);
  EXPECT_EQ(ap.pitch_mode(), PitchMode::kAttitude);  // no flare without glide-slope track
}

TEST(AutopilotModesTest, FlareNeedsThePitchChannel) {
  Autopilot ap;
  ap.SetFlareTrigger(FlareTrigger::kInnerMarker);  // these cases check the report's mode logic (Table 23)
  Sensors s{};
  s.ils.range_to_gs_ft = 20000.0;
  ap.Engage(true, true, true, s);
  ASSERT_EQ(ap.Select(Selector::kLocalizer, true, s), "");
  ASSERT_EQ(ap.Select(Selector::kGsMan, true, s), "");
  ap.Update(s, 0.01);
  ASSERT_EQ(ap.pitch_mode(), PitchMode::kGlideslope);
  ap.Engage(false, true, true, s);
  s.ils.last_marker_passed = b720::ils::Marker::kInner;
  s.t_s = 1.0;
  ap.Update(s, 0.01);
  EXPECT_NE(ap.pitch_mode(), PitchMode::kFlare);
  EXPECT_LT(ap.flare_engaged_t(), 0.0);
}

TEST(AutopilotModesTest, GoAroundPitchesUpWingsLevelWithEverySelectorOff) {
  Autopilot ap;
  ap.SetFlareTrigger(FlareTrigger::kInnerMarker);  // these cases check the report's mode logic (Table 23)
  Sensors s{};
  s.ils.range_to_gs_ft = 5000.0;
  // The approach's angle of attack and speed, far from the pitch protection's ceiling.
  s.alpha_deg = 4.0;
  s.alpha_warning_deg = b720::tables::aero::StallWarningAlpha(50.0);
  s.ve_kt = 140.0;
  s.theta_deg = 0.0;
  s.psi_deg = 10.0;
  s.phi_deg = 3.0;
  EXPECT_NE(ap.GoAround(s), "");  // refused: channels not engaged
  ap.Engage(true, true, true, s);
  ASSERT_EQ(ap.Select(Selector::kLocalizer, true, s), "");
  ASSERT_EQ(ap.Select(Selector::kGsMan, true, s), "");
  ap.Update(s, 0.01);
  ASSERT_EQ(ap.pitch_mode(), PitchMode::kGlideslope);
  s.t_s = 1.0;
  ASSERT_EQ(ap.GoAround(s), "");
  EXPECT_EQ(ap.pitch_mode(), PitchMode::kGoAround);
  EXPECT_EQ(ap.roll_mode(), RollMode::kHeading);
  EXPECT_FALSE(ap.selection().localizer || ap.selection().gs_man || ap.selection().gs_auto || ap.selection().alt_hold);
  EXPECT_TRUE(ap.selection().manual);  // the report's heading hold
  EXPECT_DOUBLE_EQ(ap.go_around_t(), 1.0);
  // The attitude follows the command exactly here, so the integral stays near zero: the command
  // rotates at the go-around rate to the go-around attitude.
  namespace t = b720::tables::autopilot;
  const double ramp_s = t::kGoAroundPitchDeg / t::kGoAroundPitchRateDegps;
  for (int i = 0; i < static_cast<int>(std::lround(50.0 * ramp_s)); ++i) {
    ap.Update(s, 0.01);
    s.theta_deg = ap.theta_cmd_deg();
  }
  EXPECT_NEAR(ap.theta_cmd_deg(), 0.5 * t::kGoAroundPitchDeg, 0.05);
  for (int i = 0; i < static_cast<int>(std::lround(100.0 * ramp_s)); ++i) {
    ap.Update(s, 0.01);
    s.theta_deg = ap.theta_cmd_deg();
  }
  EXPECT_NEAR(ap.theta_cmd_deg(), t::kGoAroundPitchDeg, 0.05);
  // Held 3 deg low (go-around thrust's pitch-up, reversed here), the integral raises the command.
  s.theta_deg = t::kGoAroundPitchDeg - 3.0;
  for (int i = 0; i < 100; ++i) ap.Update(s, 0.01);
  EXPECT_GT(ap.theta_cmd_deg(), t::kGoAroundPitchDeg + 0.5);
  EXPECT_NEAR(ap.phi_cmd_deg(), 0.0, 1e-3);  // heading held at 10 deg: wings level
  // The inner marker during the climb does nothing.
  s.ils.last_marker_passed = b720::ils::Marker::kInner;
  ap.Update(s, 0.01);
  EXPECT_EQ(ap.pitch_mode(), PitchMode::kGoAround);
  // ALT HOLD ends it.
  ASSERT_EQ(ap.Select(Selector::kAltHold, true, s), "");
  EXPECT_EQ(ap.pitch_mode(), PitchMode::kAltitudeHold);
}

TEST(AutopilotModesTest, GsAutoSwitchesFromAltHoldAtCentrelineThenFlaresAtInnerMarker) {
  Autopilot ap;
  ap.SetFlareTrigger(FlareTrigger::kInnerMarker);  // these cases check the report's mode logic (Table 23)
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
  ap.SetFlareTrigger(FlareTrigger::kInnerMarker);  // these cases check the report's mode logic (Table 23)
  Sensors s{};
  EXPECT_NE(ap.Select(Selector::kGsAuto, true, s), "");
  ASSERT_FALSE(ap.events().empty());
  EXPECT_NE(ap.events().back().what.find("refused"), std::string::npos);
}

// A go-around from the flare starts its rotation from the flare's command when the attitude lags
// it (the ground effect's nose-down moment): the nose-up elevator the flare holds is not released.
TEST(AutopilotModesTest, AGoAroundFromTheFlareKeepsTheFlaresCommand) {
  Autopilot ap;
  Sensors s = b720::autopilot::testing::ApproachSensors(300.0);
  s.theta_deg = 0.5;  // the attitude held low: the flare's command rises above it
  b720::autopilot::testing::EngageApproach(&ap, s);
  b720::autopilot::testing::Descend(&ap, &s, 30.0);
  ASSERT_EQ(ap.pitch_mode(), PitchMode::kFlare);
  const double flare_cmd_deg = ap.theta_cmd_deg();
  ASSERT_GT(flare_cmd_deg, s.theta_deg + 1.0);
  ASSERT_EQ(ap.GoAround(s), "");
  s.t_s += 0.01;
  ap.Update(s, 0.01);
  EXPECT_EQ(ap.pitch_mode(), PitchMode::kGoAround);
  // One step of the rotation from the flare's command, not from the 0.5 deg attitude.
  EXPECT_GE(ap.theta_cmd_deg(), flare_cmd_deg - 1e-9);
}

// A pitch channel switched off in FLARE and on again starts without the thrust-pitch
// compensation's memory: the elevator after the re-engagement is that of an approach whose thrust
// never changed (the compensation's last value would otherwise fade in, a nose-up ramp nobody
// commanded). Fails without the reset in Autopilot::Engage.
TEST(AutopilotModesTest, AReEngagedPitchChannelForgetsTheThrustPitchCompensation) {
  auto fly = [](bool retard) {
    Autopilot ap;
    Sensors s = b720::autopilot::testing::ApproachSensors(300.0);
    s.thrust_lbf = {6000.0, 6000.0, 6000.0, 6000.0};
    b720::autopilot::testing::EngageApproach(&ap, s);
    b720::autopilot::testing::Descend(&ap, &s, 40.0);
    EXPECT_EQ(ap.pitch_mode(), PitchMode::kFlare);
    if (retard) s.thrust_lbf = {1000.0, 1000.0, 1000.0, 1000.0};
    b720::autopilot::testing::Descend(&ap, &s, 35.0);
    s.t_s += 0.01;
    ap.Engage(false, true, true, s);
    s.t_s += 0.01;
    ap.Engage(true, true, true, s);
    std::vector<double> elevator_deg;
    for (int i = 0; i < 50; ++i) {
      s.t_s += 0.01;
      elevator_deg.push_back(ap.Update(s, 0.01).elevator_deg);
    }
    return elevator_deg;
  };
  const std::vector<double> retarded = fly(true), steady = fly(false);
  ASSERT_EQ(retarded.size(), steady.size());
  for (std::size_t i = 0; i < retarded.size(); ++i) EXPECT_NEAR(retarded[i], steady[i], 1e-12) << "step " << i;
}

}  // namespace
