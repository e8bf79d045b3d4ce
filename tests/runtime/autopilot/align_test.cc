// SPDX-License-Identifier: MIT
// The runway align's yaw law and the bank envelope (runtime/autopilot/src/align.cc), driven without flying.
#include "b720/autopilot/align.h"

#include <cmath>

#include <gtest/gtest.h>

#include "b720/autopilot/autopilot.h"
#include "approach_sensors.h"
#include "b720/tables/aero/stall.h"
#include "b720/tables/autopilot/align_constants.h"
#include "b720/tables/autopilot/autopilot_constants.h"

namespace b720::autopilot {
namespace {

namespace t = b720::tables::autopilot;

TEST(BankEnvelopeTest, ActsOnlyBeyondTheLimitAndAgainstTheBank) {
  EXPECT_EQ(BankEnvelopeAileronDeg(1.0, 0.0, 2.5), 0.0);
  // Inside the limit but rolling out of it fast: the led bank is beyond, the aileron opposes.
  EXPECT_LT(BankEnvelopeAileronDeg(2.0, 10.0, 2.5), 0.0);
  EXPECT_GT(BankEnvelopeAileronDeg(-4.0, 0.0, 2.5), 0.0);
  EXPECT_DOUBLE_EQ(BankExcessDeg(-4.0, 0.0, 2.5), -1.5);
}

TEST(AileronExcessTest, CountsTheDemandPastTheMarginAsBankOnTheSideItIsRolledTo) {
  const double margin_deg = t::kAlignAileronRelaxFraction * t::kAlignAileronServoLimitDeg;
  EXPECT_EQ(AileronExcessBankDeg(0.0), 0.0);
  EXPECT_EQ(AileronExcessBankDeg(0.99 * margin_deg), 0.0);
  EXPECT_EQ(AileronExcessBankDeg(-0.99 * margin_deg), 0.0);
  // A full left wheel (-) against a roll to the right: a bank excess to the right (+), by the
  // bank error the align's roll gain would turn into that much servo.
  EXPECT_NEAR(AileronExcessBankDeg(-margin_deg - 20.0), 20.0 / t::kAlignRollGainDegPerDeg, 1e-12);
  EXPECT_LT(AileronExcessBankDeg(margin_deg + 5.0), 0.0);
}

TEST(UpwindBankTest, PutsTheUpwindWingDownInProportionToTheCrab) {
  EXPECT_EQ(UpwindBankDeg(0.0), 0.0);
  // Crabbed nose right (+), into a wind from the right: the right wing down (+ bank).
  EXPECT_GT(UpwindBankDeg(7.0), 0.0);
  EXPECT_LT(UpwindBankDeg(-7.0), 0.0);
  EXPECT_NEAR(UpwindBankDeg(-10.0), -2.0 * UpwindBankDeg(5.0), 1e-12);
}

TEST(RunwayAlignTest, TakesTheCrabOffAtItsRateAndKeepsTheResidualTowardTheWind) {
  RunwayAlign a;
  EXPECT_FALSE(a.on());
  a.Engage(-11.0);  // crabbed nose left, into a wind from the left
  // At engagement the command is the crab: no rudder step.
  EXPECT_NEAR(a.RudderServoDeg(-11.0, 0.0, 0.0, 0.0), 0.0, 1e-12);
  // Held at the crab, the command moves right toward the residual: nose-right (-) rudder.
  double servo = 0.0;
  for (int i = 0; i < 1000; ++i) servo = a.RudderServoDeg(-11.0, 0.0, 0.0, 0.01);
  EXPECT_LT(servo, 0.0);
  // Once the nose is at the residual crab, no more rudder is asked for (the rest stays).
  EXPECT_NEAR(a.RudderServoDeg(-t::kAlignResidualCrabDeg, 0.0, 0.0, 0.01), 0.0, 1e-9);
  // A bank beyond the limit to the right (the slip from the left rolling it) gives crab back:
  // nose-left (+) rudder.
  EXPECT_GT(a.RudderServoDeg(-t::kAlignResidualCrabDeg, 0.0, 1.0, 0.01), 0.0);
  a.Disengage();
  EXPECT_FALSE(a.on());
}


// The autopilot flown on sensors alone down to the align (LOCALIZER track, FLARE), crabbed
// crab_deg nose right into a wind from the right; returned with the align just engaged, with
// the sensors of its last step.
struct InAlign {
  Autopilot ap;
  Sensors s;
};

InAlign InTheAlign(double crab_deg) {
  InAlign in;
  in.s = testing::ApproachSensors(300.0);
  in.s.ils.course_error_deg = crab_deg;
  in.s.psi_deg = crab_deg;
  testing::EngageApproach(&in.ap, in.s);
  testing::Descend(&in.ap, &in.s, 15.0, [&] { return in.ap.align_engaged(); });
  EXPECT_EQ(in.ap.roll_mode(), RollMode::kLocalizer);
  EXPECT_EQ(in.ap.pitch_mode(), PitchMode::kFlare);
  EXPECT_TRUE(in.ap.align_engaged());
  return in;
}

// The rudder servo after 1 s of the align (its time carried on from the descent) held at the crab
// at 15 ft, 4 ft/s down, wings level, with the slip beta_deg (+ nose left of the air path): the
// roll channel's aileron demand is align_sideslip_aileron_gain x beta plus its bank terms.
double RudderAfterOneSecond(InAlign in, double beta_deg) {
  Sensors& s = in.s;
  s.h_ft = s.h_radio_ft = 15.0;
  s.h_dot_fps = -4.0;
  s.beta_deg = beta_deg;
  ServoCommands c;
  for (int i = 0; i < 100; ++i) {
    s.t_s += 0.01;
    c = in.ap.Update(s, 0.01);
  }
  EXPECT_TRUE(in.ap.align_engaged());
  return c.rudder_deg;
}

TEST(AutopilotAlignTest, TheWheelsGivingBackDemandMovesTheHeadingCommandBackTowardTheCrab) {
  const double crab_deg = 8.0;
  const InAlign in = InTheAlign(crab_deg);
  const double margin_deg = t::kAlignAileronRelaxFraction * t::kAlignAileronServoLimitDeg;
  // No slip: the demand is inside the margin and the command moves from the crab toward the
  // crab kept, nose-left (+) rudder on the nose still at the crab.
  const double free_deg = RudderAfterOneSecond(in, 0.0);
  EXPECT_GT(free_deg, 1.0);
  // The slip's roll (+ beta, right wheel) held past the margin: the command goes back toward the
  // crab instead, so the rudder asks for less nose-left than without it (none at the crab).
  const double beta_past_deg = 1.5 * margin_deg / t::kAlignSideslipAileronGainDegPerDeg;
  const double held_deg = RudderAfterOneSecond(in, beta_past_deg);
  EXPECT_LT(held_deg, 0.5 * free_deg);
  EXPECT_NEAR(held_deg, 0.0, 1e-9);
  // A demand past the margin the other way (left wheel, rolled toward the upwind side) does not
  // speed the decrab: the rudder is the no-slip one.
  // (twice the margin's slip: the bank terms' right wheel is taken off first)
  const double other_deg = RudderAfterOneSecond(in, -2.0 * margin_deg / t::kAlignSideslipAileronGainDegPerDeg);
  EXPECT_NEAR(other_deg, free_deg, 1e-9);
}

}  // namespace
}  // namespace b720::autopilot
