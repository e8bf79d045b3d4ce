// SPDX-License-Identifier: MIT
// The flare's thrust-pitch compensation (thrust_pitch.h): off outside FLARE; in it, the thrust
// change since the engagement is met by the elevator that cancels its moment at the model's own
// thrust-moment and elevator-power data (tables/aero/pitch.yaml), nose up when the thrust falls.
#include "b720/autopilot/thrust_pitch.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "b720/tables/aero/pitch.h"
#include "b720/tables/controls/elevator_constants.h"
#include "b720/tables/autopilot/thrust_pitch_constants.h"

namespace b720::autopilot {
namespace {
namespace t = b720::tables::autopilot;

constexpr std::array<double, 4> kApproachLbf{3800.0, 3800.0, 3800.0, 3800.0};
constexpr std::array<double, 4> kIdleLbf{1000.0, 1000.0, 1000.0, 1000.0};
constexpr double kDtS = 0.01;

TEST(ThrustPitchTest, OutsideTheFlareItCommandsNothing) {
  ThrustPitchCompensation c;
  EXPECT_EQ(c.ServoDeg(false, kApproachLbf, 136.0, kDtS), 0.0);
  EXPECT_EQ(c.ServoDeg(false, kIdleLbf, 136.0, kDtS), 0.0);
}

TEST(ThrustPitchTest, TheThrustAtTheEngagementIsTheReference) {
  ThrustPitchCompensation c;
  EXPECT_EQ(c.ServoDeg(true, kApproachLbf, 136.0, kDtS), 0.0);
  EXPECT_EQ(c.ServoDeg(true, kApproachLbf, 120.0, kDtS), 0.0);  // a speed change alone moves nothing
}

TEST(ThrustPitchTest, TheRetardIsMetNoseUpByTheMomentItTakesAway) {
  ThrustPitchCompensation c;
  c.ServoDeg(true, kApproachLbf, 136.0, kDtS);
  const double servo_deg = c.ServoDeg(true, kIdleLbf, 136.0, kDtS);
  ASSERT_GT(t::kThrustPitchCompensationScale, 0.0);
  EXPECT_LT(servo_deg, 0.0);  // trailing edge up: nose up
  // The elevator's moment cancels the scaled loss of the thrust's moment.
  const double lost = tables::aero::DcmThrust(1000, 1000, 1000, 1000, 136.0) - tables::aero::DcmThrust(3800, 3800, 3800, 3800, 136.0);
  const double elevator_deg = servo_deg * tables::controls::kElevatorPerServoDegPerDeg;
  EXPECT_NEAR(tables::aero::DcmElevator(1.0, 136.0) * elevator_deg + t::kThrustPitchCompensationScale * lost, 0.0, 1e-9);
}

TEST(ThrustPitchTest, TheFeedForwardFollowsTheSpeed) {
  // The same retard at two speeds: the moment lost and the elevator's power both go with the
  // dynamic pressure, but not alike (dcm_thrust as 1 / Ve^2, dcm_elevator's aeroelastic factor
  // linearly), so the servo at each speed is that speed's own cancellation, and the slower one
  // asks for more (about (150 / 110)^2 of it). A compensation figured at one fixed speed fails.
  ASSERT_GT(t::kThrustPitchCompensationScale, 0.0);
  double servo_deg[2];
  const double ve_kt[2] = {110.0, 150.0};
  for (int i = 0; i < 2; ++i) {
    ThrustPitchCompensation c;
    c.ServoDeg(true, kApproachLbf, ve_kt[i], kDtS);
    servo_deg[i] = c.ServoDeg(true, kIdleLbf, ve_kt[i], kDtS);
    const double lost = tables::aero::DcmThrust(1000, 1000, 1000, 1000, ve_kt[i]) - tables::aero::DcmThrust(3800, 3800, 3800, 3800, ve_kt[i]);
    const double elevator_deg = servo_deg[i] * tables::controls::kElevatorPerServoDegPerDeg;
    EXPECT_NEAR(tables::aero::DcmElevator(1.0, ve_kt[i]) * elevator_deg + t::kThrustPitchCompensationScale * lost, 0.0, 1e-9) << ve_kt[i];
  }
  EXPECT_GT(servo_deg[0] / servo_deg[1], 1.5);
}

TEST(ThrustPitchTest, LeavingTheFlareFadesItOutAndForgetsTheReference) {
  ThrustPitchCompensation c;
  c.ServoDeg(true, kApproachLbf, 136.0, kDtS);
  const double last_deg = c.ServoDeg(true, kIdleLbf, 136.0, kDtS);
  ASSERT_LT(last_deg, -0.5);
  // A go-around: no step, a ramp to 0 over the fade time (the elevator's old step was all of it).
  const int steps = static_cast<int>(std::lround(t::kThrustPitchFadeS / kDtS));
  double prev_deg = last_deg;
  for (int i = 1; i <= steps + 2; ++i) {
    const double now_deg = c.ServoDeg(false, kIdleLbf, 136.0, kDtS);
    EXPECT_LE(std::fabs(now_deg - prev_deg), std::fabs(last_deg) * kDtS / t::kThrustPitchFadeS * (1.0 + 1e-9)) << i;
    if (i == steps / 2) {
      EXPECT_NEAR(now_deg, 0.5 * last_deg, std::fabs(last_deg) * 2.0 * kDtS / t::kThrustPitchFadeS);
    }
    prev_deg = now_deg;
  }
  EXPECT_EQ(prev_deg, 0.0);
  EXPECT_EQ(c.ServoDeg(true, kIdleLbf, 136.0, kDtS), 0.0);  // a second flare starts from its own thrust
}

TEST(ThrustPitchTest, BelowTheDataSpeedTheFeedForwardStopsGrowing) {
  ThrustPitchCompensation a, b;
  a.ServoDeg(true, kApproachLbf, t::kThrustPitchSpeedMinKt, kDtS);
  b.ServoDeg(true, kApproachLbf, 0.5 * t::kThrustPitchSpeedMinKt, kDtS);
  EXPECT_DOUBLE_EQ(a.ServoDeg(true, kIdleLbf, t::kThrustPitchSpeedMinKt, kDtS), b.ServoDeg(true, kIdleLbf, 0.5 * t::kThrustPitchSpeedMinKt, kDtS));
}

}  // namespace
}  // namespace b720::autopilot
