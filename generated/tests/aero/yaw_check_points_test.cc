// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aero/yaw.yaml   Template: check_points_test.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Check points: every table at its breakpoints, cell midpoints and outside its
// range, every formula across its domain and branches, every constant. Expected
// values come from the independent Python reference evaluator (b720gen/interp.py).

#include <cmath>

#include <gtest/gtest.h>

#include "b720/tables/aero/yaw.h"

namespace {

void ExpectClose(double got, double want) { EXPECT_NEAR(got, want, 1e-12 * (1.0 + std::fabs(want))); }

}  // namespace

TEST(YawCheckPoints, CnSideslip) {
  using namespace b720::tables::aero;
  ExpectClose(CnSideslip(0.0, 0.0, 0.0), 0.002);
  ExpectClose(CnSideslip(0.0, 0.0, 1.0), 0.0019);
  ExpectClose(CnSideslip(0.0, 30.0, 0.0), 0.00188);
  ExpectClose(CnSideslip(0.0, 30.0, 1.0), 0.00178);
  ExpectClose(CnSideslip(0.0, 50.0, 0.0), 0.0018);
  ExpectClose(CnSideslip(0.0, 50.0, 1.0), 0.0017);
  ExpectClose(CnSideslip(0.4, 0.0, 0.0), 0.00188);
  ExpectClose(CnSideslip(0.4, 0.0, 1.0), 0.00178);
  ExpectClose(CnSideslip(0.4, 30.0, 0.0), 0.001767);
  ExpectClose(CnSideslip(0.4, 30.0, 1.0), 0.001667);
  ExpectClose(CnSideslip(0.4, 50.0, 0.0), 0.001692);
  ExpectClose(CnSideslip(0.4, 50.0, 1.0), 0.001592);
  ExpectClose(CnSideslip(0.8, 0.0, 0.0), 0.00176);
  ExpectClose(CnSideslip(0.8, 0.0, 1.0), 0.00166);
  ExpectClose(CnSideslip(0.8, 30.0, 0.0), 0.001654);
  ExpectClose(CnSideslip(0.8, 30.0, 1.0), 0.001554);
  ExpectClose(CnSideslip(0.8, 50.0, 0.0), 0.001584);
  ExpectClose(CnSideslip(0.8, 50.0, 1.0), 0.001484);
  ExpectClose(CnSideslip(1.2, 0.0, 0.0), 0.00164);
  ExpectClose(CnSideslip(1.2, 0.0, 1.0), 0.00154);
  ExpectClose(CnSideslip(1.2, 30.0, 0.0), 0.001542);
  ExpectClose(CnSideslip(1.2, 30.0, 1.0), 0.001442);
  ExpectClose(CnSideslip(1.2, 50.0, 0.0), 0.001476);
  ExpectClose(CnSideslip(1.2, 50.0, 1.0), 0.001376);
  ExpectClose(CnSideslip(1.6, 0.0, 0.0), 0.00152);
  ExpectClose(CnSideslip(1.6, 0.0, 1.0), 0.00142);
  ExpectClose(CnSideslip(1.6, 30.0, 0.0), 0.001429);
  ExpectClose(CnSideslip(1.6, 30.0, 1.0), 0.001329);
  ExpectClose(CnSideslip(1.6, 50.0, 0.0), 0.001368);
  ExpectClose(CnSideslip(1.6, 50.0, 1.0), 0.001268);
  ExpectClose(CnSideslip(0.2, 15.0, 0.5), 0.00183175);
  ExpectClose(CnSideslip(0.2, 40.0, 0.5), 0.00173475);
  ExpectClose(CnSideslip(0.6000000000000001, 15.0, 0.5), 0.00171525);
  ExpectClose(CnSideslip(0.6000000000000001, 40.0, 0.5), 0.00162425);
  ExpectClose(CnSideslip(1.0, 15.0, 0.5), 0.001599);
  ExpectClose(CnSideslip(1.0, 40.0, 0.5), 0.0015140000000000002);
  ExpectClose(CnSideslip(1.4, 15.0, 0.5), 0.0014827499999999997);
  ExpectClose(CnSideslip(1.4, 40.0, 0.5), 0.00140375);
  ExpectClose(CnSideslip(-0.4, 40.0, 0.5), 0.00179);
  ExpectClose(CnSideslip(2.0, 40.0, 0.5), 0.0013485);
  ExpectClose(CnSideslip(1.0, -12.5, 0.5), 0.00165);
  ExpectClose(CnSideslip(1.0, 62.5, 0.5), 0.00148);
  ExpectClose(CnSideslip(1.0, 40.0, -0.25), 0.0015639999999999999);
  ExpectClose(CnSideslip(1.0, 40.0, 1.25), 0.001464);
}

TEST(YawCheckPoints, CnSideslipRate) {
  using namespace b720::tables::aero;
  ExpectClose(kCnSideslipRatePerDeg, 0.0003);
}

TEST(YawCheckPoints, CnRollRate) {
  using namespace b720::tables::aero;
  ExpectClose(CnRollRate(0.0, 0.0), -0.000349);
  ExpectClose(CnRollRate(0.0, 30.0), -0.000391);
  ExpectClose(CnRollRate(0.0, 50.0), -0.000419);
  ExpectClose(CnRollRate(0.4, 0.0), -0.001047);
  ExpectClose(CnRollRate(0.4, 30.0), -0.001173);
  ExpectClose(CnRollRate(0.4, 50.0), -0.001257);
  ExpectClose(CnRollRate(0.8, 0.0), -0.001745);
  ExpectClose(CnRollRate(0.8, 30.0), -0.001955);
  ExpectClose(CnRollRate(0.8, 50.0), -0.002094);
  ExpectClose(CnRollRate(1.2, 0.0), -0.002443);
  ExpectClose(CnRollRate(1.2, 30.0), -0.002736);
  ExpectClose(CnRollRate(1.2, 50.0), -0.002932);
  ExpectClose(CnRollRate(1.6, 0.0), -0.003141);
  ExpectClose(CnRollRate(1.6, 30.0), -0.003518);
  ExpectClose(CnRollRate(1.6, 50.0), -0.00377);
  ExpectClose(CnRollRate(0.2, 15.0), -0.00074);
  ExpectClose(CnRollRate(0.2, 40.0), -0.00081);
  ExpectClose(CnRollRate(0.6000000000000001, 15.0), -0.00148);
  ExpectClose(CnRollRate(0.6000000000000001, 40.0), -0.00161975);
  ExpectClose(CnRollRate(1.0, 15.0), -0.00221975);
  ExpectClose(CnRollRate(1.0, 40.0), -0.00242925);
  ExpectClose(CnRollRate(1.4, 15.0), -0.0029594999999999995);
  ExpectClose(CnRollRate(1.4, 40.0), -0.0032389999999999997);
  ExpectClose(CnRollRate(-0.4, 40.0), -0.000405);
  ExpectClose(CnRollRate(2.0, 40.0), -0.0036439999999999997);
  ExpectClose(CnRollRate(1.0, -12.5), -0.002094);
  ExpectClose(CnRollRate(1.0, 62.5), -0.002513);
}

TEST(YawCheckPoints, CnYawRate) {
  using namespace b720::tables::aero;
  ExpectClose(CnYawRate(0.0, 0.0), -0.002792);
  ExpectClose(CnYawRate(0.0, 30.0), -0.00296);
  ExpectClose(CnYawRate(0.0, 50.0), -0.003072);
  ExpectClose(CnYawRate(0.4, 0.0), -0.002904);
  ExpectClose(CnYawRate(0.4, 30.0), -0.003078);
  ExpectClose(CnYawRate(0.4, 50.0), -0.003194);
  ExpectClose(CnYawRate(0.8, 0.0), -0.003239);
  ExpectClose(CnYawRate(0.8, 30.0), -0.003433);
  ExpectClose(CnYawRate(0.8, 50.0), -0.003563);
  ExpectClose(CnYawRate(1.2, 0.0), -0.003798);
  ExpectClose(CnYawRate(1.2, 30.0), -0.004025);
  ExpectClose(CnYawRate(1.2, 50.0), -0.004177);
  ExpectClose(CnYawRate(1.6, 0.0), -0.004579);
  ExpectClose(CnYawRate(1.6, 30.0), -0.004854);
  ExpectClose(CnYawRate(1.6, 50.0), -0.005037);
  ExpectClose(CnYawRate(0.2, 15.0), -0.0029335);
  ExpectClose(CnYawRate(0.2, 40.0), -0.0030759999999999997);
  ExpectClose(CnYawRate(0.6000000000000001, 15.0), -0.0031634999999999996);
  ExpectClose(CnYawRate(0.6000000000000001, 40.0), -0.003317);
  ExpectClose(CnYawRate(1.0, 15.0), -0.0036237500000000002);
  ExpectClose(CnYawRate(1.0, 40.0), -0.0037995000000000004);
  ExpectClose(CnYawRate(1.4, 15.0), -0.004314);
  ExpectClose(CnYawRate(1.4, 40.0), -0.0045232499999999995);
  ExpectClose(CnYawRate(-0.4, 40.0), -0.003016);
  ExpectClose(CnYawRate(2.0, 40.0), -0.0049455);
  ExpectClose(CnYawRate(1.0, -12.5), -0.0035185);
  ExpectClose(CnYawRate(1.0, 62.5), -0.00387);
}

TEST(YawCheckPoints, CnRudder) {
  using namespace b720::tables::aero;
  ExpectClose(kCnRudderPerDeg, -0.001625);
}

TEST(YawCheckPoints, CnWheel) {
  using namespace b720::tables::aero;
  ExpectClose(CnWheel(0.0, 0.0), 1e-06);
  ExpectClose(CnWheel(0.0, 30.0), 1e-06);
  ExpectClose(CnWheel(0.0, 50.0), 1e-06);
  ExpectClose(CnWheel(0.4, 0.0), -1e-06);
  ExpectClose(CnWheel(0.4, 30.0), -1e-06);
  ExpectClose(CnWheel(0.4, 50.0), -1e-06);
  ExpectClose(CnWheel(0.8, 0.0), -2e-06);
  ExpectClose(CnWheel(0.8, 30.0), -3e-06);
  ExpectClose(CnWheel(0.8, 50.0), -3e-06);
  ExpectClose(CnWheel(1.2, 0.0), -4e-06);
  ExpectClose(CnWheel(1.2, 30.0), -4e-06);
  ExpectClose(CnWheel(1.2, 50.0), -5e-06);
  ExpectClose(CnWheel(1.6, 0.0), -5e-06);
  ExpectClose(CnWheel(1.6, 30.0), -6e-06);
  ExpectClose(CnWheel(1.6, 50.0), -7e-06);
  ExpectClose(CnWheel(0.2, 15.0), 0.0);
  ExpectClose(CnWheel(0.2, 40.0), 0.0);
  ExpectClose(CnWheel(0.6000000000000001, 15.0), -1.75e-06);
  ExpectClose(CnWheel(0.6000000000000001, 40.0), -2.0000000000000003e-06);
  ExpectClose(CnWheel(1.0, 15.0), -3.25e-06);
  ExpectClose(CnWheel(1.0, 40.0), -3.75e-06);
  ExpectClose(CnWheel(1.4, 15.0), -4.7499999999999986e-06);
  ExpectClose(CnWheel(1.4, 40.0), -5.5e-06);
  ExpectClose(CnWheel(-0.4, 40.0), 1e-06);
  ExpectClose(CnWheel(2.0, 40.0), -6.5000000000000004e-06);
  ExpectClose(CnWheel(1.0, -12.5), -3e-06);
  ExpectClose(CnWheel(1.0, 62.5), -4.000000000000001e-06);
}
