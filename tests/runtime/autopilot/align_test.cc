// SPDX-License-Identifier: MIT
// The runway align's yaw law and the bank envelope (runtime/autopilot/src/align.cc), driven without flying.
#include "b720/autopilot/align.h"

#include <cmath>

#include <gtest/gtest.h>

#include "b720/tables/autopilot/align_constants.h"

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

}  // namespace
}  // namespace b720::autopilot
