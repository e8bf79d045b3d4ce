// SPDX-License-Identifier: MIT
// Each report formula against a hand computation at two or more points. The expected
// numbers were worked out by hand from the report's printed formulas (Tables 4, 6, 7,
// text), not from tables/*.yaml.

#include <gtest/gtest.h>

#include "b720/tables/aero/lift.h"
#include "b720/tables/aero/pitch.h"
#include "b720/tables/aero/roll.h"
#include "b720/tables/atmosphere/atmosphere.h"
#include "b720/tables/controls/aileron.h"

namespace {

using namespace b720::tables;

constexpr double kTol = 1e-12;

TEST(LiftFormulaTest, GroundEffect) {
  // K (.0125 + .009 dF + .004 alpha): K=1, dF=50, alpha=4 -> .0125 + .45 + .016 = .4785
  EXPECT_NEAR(aero::DclGroundEffect(1.0, 50.0, 4.0), 0.4785, kTol);
  // K=.5, dF=30, alpha=2 -> .5 (.0125 + .27 + .008) = .14525
  EXPECT_NEAR(aero::DclGroundEffect(0.5, 30.0, 2.0), 0.14525, kTol);
}

TEST(PitchFormulaTest, MachAltitudeTerms) {
  EXPECT_NEAR(aero::Dcm0MachAltitude(0.4, 0.0), 0.006, kTol);       // .015 x 1 x .4
  EXPECT_NEAR(aero::Dcm0MachAltitude(0.2, 10000.0), 0.0015, kTol);  // .015 x .5 x .2
  // text reading: (.022M - .0018) - h/20000 (.01M - .0005)
  EXPECT_NEAR(aero::DcmAlpha(0.4, 0.0), 0.007, kTol);
  EXPECT_NEAR(aero::DcmAlpha(0.4, 20000.0), 0.0035, kTol);
  // corrected stabilizer power .01M - .03065
  EXPECT_NEAR(aero::CmStabilizer(0.4), -0.02665, kTol);
  EXPECT_NEAR(aero::CmStabilizer(0.2), -0.02865, kTol);
}

TEST(PitchFormulaTest, Elevator) {
  // de = -10, Ve = 100: [.1352 - .003167] x .98 = .12939234
  EXPECT_NEAR(aero::DcmElevator(-10.0, 100.0), 0.12939234, 1e-12);
  // de = 5, Ve = 250: [-.0676 + .000395875] x (.98 - .10005) = -0.0591364...
  EXPECT_NEAR(aero::DcmElevator(5.0, 250.0), (-0.0676 + 0.000395875) * 0.87995, 1e-14);
}

TEST(PitchFormulaTest, CgShiftGroundGearDampingThrust) {
  // dF = 0, M = .2, h = 0: .0136 - .13 = -.1164
  EXPECT_NEAR(aero::DcmCgShift(0.2, 0.0, 0.0), -0.1164, kTol);
  // dF = 50, M = .2, h = 20000: (-.1164 - (.0096 - .007)) (1 + 7.8 - 2.6) = -.119 x 6.2 = -.7378
  EXPECT_NEAR(aero::DcmCgShift(0.2, 20000.0, 50.0), -0.7378, 1e-12);
  // Table 6 reading: K (.0208 - .14604 CL + .04476 CL^2) at K 1, CL 1: -.08048
  EXPECT_NEAR(aero::DcmGroundEffect(1.0, 1.0), -0.08048, kTol);
  EXPECT_NEAR(aero::DcmGroundEffect(0.5, 0.0), 0.0104, kTol);
  EXPECT_NEAR(aero::DcmGear(50.0), -0.001, kTol);
  EXPECT_NEAR(aero::DcmGear(0.0), 0.014, kTol);
  EXPECT_NEAR(aero::CmAlphaDot(0.4, 0.0), -0.08, kTol);
  EXPECT_NEAR(aero::CmAlphaDot(0.3, 20000.0), -0.096, kTol);
  EXPECT_NEAR(aero::CmThetaDot(0.4, 0.0), -0.25 + 0.104 * 0.4, kTol);
  EXPECT_NEAR(aero::CmThetaDot(0.2, 20000.0), -0.242, kTol);
  // .0321 x 8000/40000 + .0462 x 8000/40000 = .00642 + .00924
  EXPECT_NEAR(aero::DcmThrust(4000.0, 4000.0, 4000.0, 4000.0, 200.0), 0.01566, kTol);
  EXPECT_NEAR(aero::DcmThrust(10000.0, 0.0, 0.0, 0.0, 100.0), 0.0321, kTol);
}

TEST(RollFormulaTest, DampingAndCrossDerivatives) {
  EXPECT_NEAR(aero::ClRollRate(200.0), (0.0744 - 0.436) / 57.3, kTol);
  EXPECT_NEAR(aero::ClRollRate(100.0), (0.0372 - 0.436) / 57.3, kTol);
  EXPECT_NEAR(aero::ClYawRate(1.0, 50.0), (0.054 + 0.23 + 0.025) / 57.3, kTol);
  EXPECT_NEAR(aero::ClYawRate(0.5, 0.0), 0.169 / 57.3, kTol);
  // text sign: .00065 + .000006 dF - .0004 CL
  EXPECT_NEAR(aero::ClRudder(50.0, 1.0), 0.00055, kTol);
  EXPECT_NEAR(aero::ClRudder(0.0, 0.5), 0.00045, kTol);
}

TEST(RollFormulaTest, AileronsBothBranches) {
  // inboard, CL .5, dF 0: .00058 x (1 - .05435)
  EXPECT_NEAR(aero::ClAileronInboard(0.5, 0.0), 0.00058 * 0.94565, 1e-15);
  // inboard, CL 1.0, dF 50: (.00058 + .00054) x (.9 - .2) = .000784
  EXPECT_NEAR(aero::ClAileronInboard(1.0, 50.0), 0.000784, 1e-15);
  EXPECT_NEAR(aero::ClAileronInboard(2.0, 50.0), 0.00112 * 0.2, 1e-15);  // clamped at CL 1.2
  EXPECT_NEAR(aero::ClAileronOutboard(0.8), 0.00145, kTol);
  EXPECT_NEAR(aero::ClAileronOutboard(1.55), 0.00145 * (1 - 0.439), 1e-15);
  EXPECT_NEAR(aero::AileronAeroelasticInboard(200.0), 0.54, kTol);
  EXPECT_NEAR(aero::AileronAeroelasticInboard(100.0), 0.725, kTol);
  EXPECT_NEAR(aero::AileronAeroelasticOutboard(200.0), 0.235, kTol);
  EXPECT_NEAR(aero::AileronAeroelasticOutboard(100.0), 0.55, kTol);
  EXPECT_NEAR(aero::AileronOutboardRatio(10.0), 0.5, kTol);
  EXPECT_NEAR(aero::AileronOutboardRatio(50.0), 1.33, kTol);
  EXPECT_NEAR(aero::AileronOutboardRatio(0.0), 0.0, kTol);
}

TEST(WheelForceTest, BothFlapLaws) {
  // flaps up, q 100, dw 50 (inside dw1 81.5): .00151 x 100 x 50 = 7.55
  EXPECT_NEAR(controls::WheelAeroForceFlapsUp(100.0, 50.0, 81.5, 100.0), 7.55, 1e-12);
  // flaps up, dw 90: 100 (.00151 x 81.5 + .0032 x 8.5) = 15.0265
  EXPECT_NEAR(controls::WheelAeroForceFlapsUp(100.0, 90.0, 81.5, 100.0), 15.0265, 1e-12);
  // flaps 50, q 60, dw 80 (dw1 73.5, dw2 93): 60 (.0023 x 73.5 + .00708 x 6.5) = 12.9042
  EXPECT_NEAR(controls::WheelAeroForceFlapsDown(60.0, 80.0, 73.5, 93.0), 12.9042, 1e-12);
  // flaps 30, q 80, dw 95 (dw1 82, dw2 97.5): 80 (.0023 x 82 + .00708 x 13) = 22.4512
  EXPECT_NEAR(controls::WheelAeroForceFlapsDown(80.0, 95.0, 82.0, 97.5), 22.4512, 1e-12);
  EXPECT_NEAR(controls::WheelStopAngle(50.0), 73.5, kTol);
  EXPECT_NEAR(controls::WheelTabStopAngle(30.0), 97.5, kTol);
}

TEST(AtmosphereTest, MatchesUs1976ToFourFigures) {
  // public-facts.md section 6 (geopotential altitude).
  struct Row { double h, t, p, rho, a; };
  const Row rows[] = {{0, 518.670, 2116.217, 2.376891e-3, 1116.450},
                      {10000, 483.008, 1455.332, 1.755285e-3, 1077.386},
                      {20000, 447.347, 972.494, 1.266435e-3, 1036.850}};
  for (const auto& r : rows) {
    EXPECT_NEAR(atmosphere::AtmosphereTemperature(r.h, 0.0), r.t, r.t * 1e-4);
    EXPECT_NEAR(atmosphere::AtmospherePressure(r.h), r.p, r.p * 1e-4);
    EXPECT_NEAR(atmosphere::AtmosphereDensity(r.h, 0.0), r.rho, r.rho * 1e-4);
    EXPECT_NEAR(atmosphere::AtmosphereSoundSpeed(r.h, 0.0), r.a, r.a * 1e-4);
  }
  // A +18 degR day at sea level: same pressure, density lower by 518.67/536.67.
  EXPECT_NEAR(atmosphere::AtmosphereDensity(0.0, 18.0), 2.376891e-3 * 518.67 / 536.67, 2.3e-7);
}

}  // namespace
