// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aero/side.yaml   Template: check_points_test.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Check points: every table at its breakpoints, cell midpoints and outside its
// range, every formula across its domain and branches, every constant. Expected
// values come from the independent Python reference evaluator (b720gen/interp.py).

#include <cmath>

#include <gtest/gtest.h>

#include "b720/tables/aero/side.h"

namespace {

void ExpectClose(double got, double want) { EXPECT_NEAR(got, want, 1e-12 * (1.0 + std::fabs(want))); }

}  // namespace

TEST(SideCheckPoints, CySideslip) {
  using namespace b720::tables::aero;
  ExpectClose(CySideslip(0.0, 0.0), -0.0125);
  ExpectClose(CySideslip(0.0, 30.0), -0.012875);
  ExpectClose(CySideslip(0.0, 50.0), -0.013125);
  ExpectClose(CySideslip(0.4, 0.0), -0.0129);
  ExpectClose(CySideslip(0.4, 30.0), -0.013287);
  ExpectClose(CySideslip(0.4, 50.0), -0.013545);
  ExpectClose(CySideslip(0.8, 0.0), -0.0133);
  ExpectClose(CySideslip(0.8, 30.0), -0.013699);
  ExpectClose(CySideslip(0.8, 50.0), -0.013965);
  ExpectClose(CySideslip(1.2, 0.0), -0.0137);
  ExpectClose(CySideslip(1.2, 30.0), -0.014111);
  ExpectClose(CySideslip(1.2, 50.0), -0.014385);
  ExpectClose(CySideslip(1.6, 0.0), -0.0141);
  ExpectClose(CySideslip(1.6, 30.0), -0.014523);
  ExpectClose(CySideslip(1.6, 50.0), -0.014805);
  ExpectClose(CySideslip(0.2, 15.0), -0.012890500000000001);
  ExpectClose(CySideslip(0.2, 40.0), -0.013208000000000001);
  ExpectClose(CySideslip(0.6000000000000001, 15.0), -0.0132965);
  ExpectClose(CySideslip(0.6000000000000001, 40.0), -0.013624);
  ExpectClose(CySideslip(1.0, 15.0), -0.0137025);
  ExpectClose(CySideslip(1.0, 40.0), -0.01404);
  ExpectClose(CySideslip(1.4, 15.0), -0.0141085);
  ExpectClose(CySideslip(1.4, 40.0), -0.014456);
  ExpectClose(CySideslip(-0.4, 40.0), -0.013);
  ExpectClose(CySideslip(2.0, 40.0), -0.014664);
  ExpectClose(CySideslip(1.0, -12.5), -0.0135);
  ExpectClose(CySideslip(1.0, 62.5), -0.014175);
}

TEST(SideCheckPoints, CyRollRate) {
  using namespace b720::tables::aero;
  ExpectClose(CyRollRate(0.0, 0.0, 0.2, 0.0), -0.000852);
  ExpectClose(CyRollRate(0.0, 0.0, 0.2, 20000.0), -0.000863);
  ExpectClose(CyRollRate(0.0, 0.0, 0.4, 0.0), -0.00079);
  ExpectClose(CyRollRate(0.0, 0.0, 0.4, 20000.0), -0.000835);
  ExpectClose(CyRollRate(0.0, 30.0, 0.2, 0.0), -0.000852);
  ExpectClose(CyRollRate(0.0, 30.0, 0.2, 20000.0), -0.000863);
  ExpectClose(CyRollRate(0.0, 30.0, 0.4, 0.0), -0.00079);
  ExpectClose(CyRollRate(0.0, 30.0, 0.4, 20000.0), -0.000835);
  ExpectClose(CyRollRate(0.0, 50.0, 0.2, 0.0), -0.000852);
  ExpectClose(CyRollRate(0.0, 50.0, 0.2, 20000.0), -0.000863);
  ExpectClose(CyRollRate(0.0, 50.0, 0.4, 0.0), -0.00079);
  ExpectClose(CyRollRate(0.0, 50.0, 0.4, 20000.0), -0.000835);
  ExpectClose(CyRollRate(0.4, 0.0, 0.2, 0.0), 0.000852);
  ExpectClose(CyRollRate(0.4, 0.0, 0.2, 20000.0), 0.000863);
  ExpectClose(CyRollRate(0.4, 0.0, 0.4, 0.0), 0.00079);
  ExpectClose(CyRollRate(0.4, 0.0, 0.4, 20000.0), 0.000835);
  ExpectClose(CyRollRate(0.4, 30.0, 0.2, 0.0), 0.000852);
  ExpectClose(CyRollRate(0.4, 30.0, 0.2, 20000.0), 0.000863);
  ExpectClose(CyRollRate(0.4, 30.0, 0.4, 0.0), 0.00079);
  ExpectClose(CyRollRate(0.4, 30.0, 0.4, 20000.0), 0.000835);
  ExpectClose(CyRollRate(0.4, 50.0, 0.2, 0.0), 0.000852);
  ExpectClose(CyRollRate(0.4, 50.0, 0.2, 20000.0), 0.000863);
  ExpectClose(CyRollRate(0.4, 50.0, 0.4, 0.0), 0.00079);
  ExpectClose(CyRollRate(0.4, 50.0, 0.4, 20000.0), 0.000835);
  ExpectClose(CyRollRate(0.8, 0.0, 0.2, 0.0), 0.002556);
  ExpectClose(CyRollRate(0.8, 0.0, 0.2, 20000.0), 0.002589);
  ExpectClose(CyRollRate(0.8, 0.0, 0.4, 0.0), 0.00237);
  ExpectClose(CyRollRate(0.8, 0.0, 0.4, 20000.0), 0.002504);
  ExpectClose(CyRollRate(0.8, 30.0, 0.2, 0.0), 0.002556);
  ExpectClose(CyRollRate(0.8, 30.0, 0.2, 20000.0), 0.002589);
  ExpectClose(CyRollRate(0.8, 30.0, 0.4, 0.0), 0.00237);
  ExpectClose(CyRollRate(0.8, 30.0, 0.4, 20000.0), 0.002504);
  ExpectClose(CyRollRate(0.8, 50.0, 0.2, 0.0), 0.002556);
  ExpectClose(CyRollRate(0.8, 50.0, 0.2, 20000.0), 0.002589);
  ExpectClose(CyRollRate(0.8, 50.0, 0.4, 0.0), 0.00237);
  ExpectClose(CyRollRate(0.8, 50.0, 0.4, 20000.0), 0.002504);
  ExpectClose(CyRollRate(1.2, 0.0, 0.2, 0.0), 0.00426);
  ExpectClose(CyRollRate(1.2, 0.0, 0.2, 20000.0), 0.004315);
  ExpectClose(CyRollRate(1.2, 0.0, 0.4, 0.0), 0.003949);
  ExpectClose(CyRollRate(1.2, 0.0, 0.4, 20000.0), 0.004173);
  ExpectClose(CyRollRate(1.2, 30.0, 0.2, 0.0), 0.00426);
  ExpectClose(CyRollRate(1.2, 30.0, 0.2, 20000.0), 0.004315);
  ExpectClose(CyRollRate(1.2, 30.0, 0.4, 0.0), 0.003949);
  ExpectClose(CyRollRate(1.2, 30.0, 0.4, 20000.0), 0.004173);
  ExpectClose(CyRollRate(1.2, 50.0, 0.2, 0.0), 0.00426);
  ExpectClose(CyRollRate(1.2, 50.0, 0.2, 20000.0), 0.004315);
  ExpectClose(CyRollRate(1.2, 50.0, 0.4, 0.0), 0.003949);
  ExpectClose(CyRollRate(1.2, 50.0, 0.4, 20000.0), 0.004173);
  ExpectClose(CyRollRate(1.6, 0.0, 0.2, 0.0), 0.005963);
  ExpectClose(CyRollRate(1.6, 0.0, 0.2, 20000.0), 0.006042);
  ExpectClose(CyRollRate(1.6, 0.0, 0.4, 0.0), 0.005529);
  ExpectClose(CyRollRate(1.6, 0.0, 0.4, 20000.0), 0.005842);
  ExpectClose(CyRollRate(1.6, 30.0, 0.2, 0.0), 0.005963);
  ExpectClose(CyRollRate(1.6, 30.0, 0.2, 20000.0), 0.006042);
  ExpectClose(CyRollRate(1.6, 30.0, 0.4, 0.0), 0.005529);
  ExpectClose(CyRollRate(1.6, 30.0, 0.4, 20000.0), 0.005842);
  ExpectClose(CyRollRate(1.6, 50.0, 0.2, 0.0), 0.005963);
  ExpectClose(CyRollRate(1.6, 50.0, 0.2, 20000.0), 0.006042);
  ExpectClose(CyRollRate(1.6, 50.0, 0.4, 0.0), 0.005529);
  ExpectClose(CyRollRate(1.6, 50.0, 0.4, 20000.0), 0.005842);
  ExpectClose(CyRollRate(0.2, 15.0, 0.30000000000000004, 10000.0), 0.0);
  ExpectClose(CyRollRate(0.2, 40.0, 0.30000000000000004, 10000.0), 0.0);
  ExpectClose(CyRollRate(0.6000000000000001, 15.0, 0.30000000000000004, 10000.0), 0.0016698750000000001);
  ExpectClose(CyRollRate(0.6000000000000001, 40.0, 0.30000000000000004, 10000.0), 0.0016698750000000001);
  ExpectClose(CyRollRate(1.0, 15.0, 0.30000000000000004, 10000.0), 0.0033395);
  ExpectClose(CyRollRate(1.0, 40.0, 0.30000000000000004, 10000.0), 0.0033395);
  ExpectClose(CyRollRate(1.4, 15.0, 0.30000000000000004, 10000.0), 0.005009124999999999);
  ExpectClose(CyRollRate(1.4, 40.0, 0.30000000000000004, 10000.0), 0.005009124999999999);
  ExpectClose(CyRollRate(-0.4, 40.0, 0.30000000000000004, 10000.0), -0.000835);
  ExpectClose(CyRollRate(2.0, 40.0, 0.30000000000000004, 10000.0), 0.005843999999999999);
  ExpectClose(CyRollRate(1.0, -12.5, 0.30000000000000004, 10000.0), 0.0033395);
  ExpectClose(CyRollRate(1.0, 62.5, 0.30000000000000004, 10000.0), 0.0033395);
  ExpectClose(CyRollRate(1.0, 40.0, 0.15000000000000002, 10000.0), 0.00343);
  ExpectClose(CyRollRate(1.0, 40.0, 0.45, 10000.0), 0.003249);
  ExpectClose(CyRollRate(1.0, 40.0, 0.30000000000000004, -5000.0), 0.00328375);
  ExpectClose(CyRollRate(1.0, 40.0, 0.30000000000000004, 25000.0), 0.00339525);
}

TEST(SideCheckPoints, CyYawRate) {
  using namespace b720::tables::aero;
  ExpectClose(CyYawRate(0.0), 0.003839);
  ExpectClose(CyYawRate(0.4), 0.004188);
  ExpectClose(CyYawRate(0.8), 0.004538);
  ExpectClose(CyYawRate(1.2), 0.004887);
  ExpectClose(CyYawRate(1.6), 0.005236);
  ExpectClose(CyYawRate(0.2), 0.0040135);
  ExpectClose(CyYawRate(0.6000000000000001), 0.0043630000000000006);
  ExpectClose(CyYawRate(1.0), 0.0047125);
  ExpectClose(CyYawRate(1.4), 0.0050615);
  ExpectClose(CyYawRate(-0.4), 0.003839);
  ExpectClose(CyYawRate(2.0), 0.005236);
}

TEST(SideCheckPoints, CyWheel) {
  using namespace b720::tables::aero;
  ExpectClose(CyWheel(0.0, 0.0), 6e-06);
  ExpectClose(CyWheel(0.0, 30.0), 7e-06);
  ExpectClose(CyWheel(0.0, 50.0), 7e-06);
  ExpectClose(CyWheel(0.4, 0.0), 8e-06);
  ExpectClose(CyWheel(0.4, 30.0), 9e-06);
  ExpectClose(CyWheel(0.4, 50.0), 1e-05);
  ExpectClose(CyWheel(0.8, 0.0), 1.1e-05);
  ExpectClose(CyWheel(0.8, 30.0), 1.2e-05);
  ExpectClose(CyWheel(0.8, 50.0), 1.3e-05);
  ExpectClose(CyWheel(1.2, 0.0), 1.3e-05);
  ExpectClose(CyWheel(1.2, 30.0), 1.5e-05);
  ExpectClose(CyWheel(1.2, 50.0), 1.6e-05);
  ExpectClose(CyWheel(1.6, 0.0), 1.6e-05);
  ExpectClose(CyWheel(1.6, 30.0), 1.7e-05);
  ExpectClose(CyWheel(1.6, 50.0), 1.9e-05);
  ExpectClose(CyWheel(0.2, 15.0), 7.5e-06);
  ExpectClose(CyWheel(0.2, 40.0), 8.25e-06);
  ExpectClose(CyWheel(0.6000000000000001, 15.0), 1e-05);
  ExpectClose(CyWheel(0.6000000000000001, 40.0), 1.1e-05);
  ExpectClose(CyWheel(1.0, 15.0), 1.275e-05);
  ExpectClose(CyWheel(1.0, 40.0), 1.4e-05);
  ExpectClose(CyWheel(1.4, 15.0), 1.5249999999999998e-05);
  ExpectClose(CyWheel(1.4, 40.0), 1.675e-05);
  ExpectClose(CyWheel(-0.4, 40.0), 7e-06);
  ExpectClose(CyWheel(2.0, 40.0), 1.8e-05);
  ExpectClose(CyWheel(1.0, -12.5), 1.2e-05);
  ExpectClose(CyWheel(1.0, 62.5), 1.45e-05);
}

TEST(SideCheckPoints, DcyAileron) {
  using namespace b720::tables::aero;
  ExpectClose(kDcyAileronPerDeg, 0.0);
}

TEST(SideCheckPoints, CyRudder) {
  using namespace b720::tables::aero;
  ExpectClose(kCyRudderPerDeg, 0.00394);
}
