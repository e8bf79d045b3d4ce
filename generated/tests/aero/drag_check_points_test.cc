// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aero/drag.yaml   Template: check_points_test.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Check points: every table at its breakpoints, cell midpoints and outside its
// range, every formula across its domain and branches, every constant. Expected
// values come from the independent Python reference evaluator (b720gen/interp.py).

#include <cmath>

#include <gtest/gtest.h>

#include "b720/tables/aero/drag.h"

namespace {

void ExpectClose(double got, double want) { EXPECT_NEAR(got, want, 1e-12 * (1.0 + std::fabs(want))); }

}  // namespace

TEST(DragCheckPoints, CdBasic) {
  using namespace b720::tables::aero;
  ExpectClose(CdBasic(0.0, 0.0, 0.0), 0.017774);
  ExpectClose(CdBasic(0.0, 0.0, 1.0), 0.022773);
  ExpectClose(CdBasic(0.0, 20.0, 0.0), 0.04515);
  ExpectClose(CdBasic(0.0, 20.0, 1.0), 0.04815);
  ExpectClose(CdBasic(0.0, 30.0, 0.0), 0.070755);
  ExpectClose(CdBasic(0.0, 30.0, 1.0), 0.073755);
  ExpectClose(CdBasic(0.0, 40.0, 0.0), 0.09604);
  ExpectClose(CdBasic(0.0, 40.0, 1.0), 0.09904);
  ExpectClose(CdBasic(0.0, 50.0, 0.0), 0.124125);
  ExpectClose(CdBasic(0.0, 50.0, 1.0), 0.127125);
  ExpectClose(CdBasic(0.2, 0.0, 0.0), 0.016642);
  ExpectClose(CdBasic(0.2, 0.0, 1.0), 0.021642);
  ExpectClose(CdBasic(0.2, 20.0, 0.0), 0.03675);
  ExpectClose(CdBasic(0.2, 20.0, 1.0), 0.03975);
  ExpectClose(CdBasic(0.2, 30.0, 0.0), 0.059595);
  ExpectClose(CdBasic(0.2, 30.0, 1.0), 0.062595);
  ExpectClose(CdBasic(0.2, 40.0, 0.0), 0.08196);
  ExpectClose(CdBasic(0.2, 40.0, 1.0), 0.08496);
  ExpectClose(CdBasic(0.2, 50.0, 0.0), 0.106965);
  ExpectClose(CdBasic(0.2, 50.0, 1.0), 0.109965);
  ExpectClose(CdBasic(0.4, 0.0, 0.0), 0.020037);
  ExpectClose(CdBasic(0.4, 0.0, 1.0), 0.025038);
  ExpectClose(CdBasic(0.4, 20.0, 0.0), 0.03315);
  ExpectClose(CdBasic(0.4, 20.0, 1.0), 0.03615);
  ExpectClose(CdBasic(0.4, 30.0, 0.0), 0.053395);
  ExpectClose(CdBasic(0.4, 30.0, 1.0), 0.056395);
  ExpectClose(CdBasic(0.4, 40.0, 0.0), 0.073);
  ExpectClose(CdBasic(0.4, 40.0, 1.0), 0.076);
  ExpectClose(CdBasic(0.4, 50.0, 0.0), 0.095085);
  ExpectClose(CdBasic(0.4, 50.0, 1.0), 0.098085);
  ExpectClose(CdBasic(0.6, 0.0, 0.0), 0.027962);
  ExpectClose(CdBasic(0.6, 0.0, 1.0), 0.032961);
  ExpectClose(CdBasic(0.6, 20.0, 0.0), 0.03435);
  ExpectClose(CdBasic(0.6, 20.0, 1.0), 0.03735);
  ExpectClose(CdBasic(0.6, 30.0, 0.0), 0.052155);
  ExpectClose(CdBasic(0.6, 30.0, 1.0), 0.055155);
  ExpectClose(CdBasic(0.6, 40.0, 0.0), 0.06916);
  ExpectClose(CdBasic(0.6, 40.0, 1.0), 0.07216);
  ExpectClose(CdBasic(0.6, 50.0, 0.0), 0.088485);
  ExpectClose(CdBasic(0.6, 50.0, 1.0), 0.091485);
  ExpectClose(CdBasic(0.8, 0.0, 0.0), 0.040413);
  ExpectClose(CdBasic(0.8, 0.0, 1.0), 0.045414);
  ExpectClose(CdBasic(0.8, 20.0, 0.0), 0.04035);
  ExpectClose(CdBasic(0.8, 20.0, 1.0), 0.04335);
  ExpectClose(CdBasic(0.8, 30.0, 0.0), 0.055875);
  ExpectClose(CdBasic(0.8, 30.0, 1.0), 0.058875);
  ExpectClose(CdBasic(0.8, 40.0, 0.0), 0.07044);
  ExpectClose(CdBasic(0.8, 40.0, 1.0), 0.07344);
  ExpectClose(CdBasic(0.8, 50.0, 0.0), 0.087165);
  ExpectClose(CdBasic(0.8, 50.0, 1.0), 0.090165);
  ExpectClose(CdBasic(1.0, 0.0, 0.0), 0.057394);
  ExpectClose(CdBasic(1.0, 0.0, 1.0), 0.062393);
  ExpectClose(CdBasic(1.0, 20.0, 0.0), 0.05115);
  ExpectClose(CdBasic(1.0, 20.0, 1.0), 0.05415);
  ExpectClose(CdBasic(1.0, 30.0, 0.0), 0.064555);
  ExpectClose(CdBasic(1.0, 30.0, 1.0), 0.067555);
  ExpectClose(CdBasic(1.0, 40.0, 0.0), 0.07684);
  ExpectClose(CdBasic(1.0, 40.0, 1.0), 0.07984);
  ExpectClose(CdBasic(1.0, 50.0, 0.0), 0.091125);
  ExpectClose(CdBasic(1.0, 50.0, 1.0), 0.094125);
  ExpectClose(CdBasic(1.2, 0.0, 0.0), 0.086902);
  ExpectClose(CdBasic(1.2, 0.0, 1.0), 0.083902);
  ExpectClose(CdBasic(1.2, 20.0, 0.0), 0.06875);
  ExpectClose(CdBasic(1.2, 20.0, 1.0), 0.06975);
  ExpectClose(CdBasic(1.2, 30.0, 0.0), 0.078195);
  ExpectClose(CdBasic(1.2, 30.0, 1.0), 0.081195);
  ExpectClose(CdBasic(1.2, 40.0, 0.0), 0.08836);
  ExpectClose(CdBasic(1.2, 40.0, 1.0), 0.09136);
  ExpectClose(CdBasic(1.2, 50.0, 0.0), 0.100365);
  ExpectClose(CdBasic(1.2, 50.0, 1.0), 0.103365);
  ExpectClose(CdBasic(1.4, 0.0, 0.0), 0.136937);
  ExpectClose(CdBasic(1.4, 0.0, 1.0), 0.117938);
  ExpectClose(CdBasic(1.4, 20.0, 0.0), 0.10515);
  ExpectClose(CdBasic(1.4, 20.0, 1.0), 0.09065);
  ExpectClose(CdBasic(1.4, 30.0, 0.0), 0.104795);
  ExpectClose(CdBasic(1.4, 30.0, 1.0), 0.099795);
  ExpectClose(CdBasic(1.4, 40.0, 0.0), 0.1095);
  ExpectClose(CdBasic(1.4, 40.0, 1.0), 0.108);
  ExpectClose(CdBasic(1.4, 50.0, 0.0), 0.116885);
  ExpectClose(CdBasic(1.4, 50.0, 1.0), 0.117885);
  ExpectClose(CdBasic(1.6, 0.0, 0.0), 0.207502);
  ExpectClose(CdBasic(1.6, 0.0, 1.0), 0.172502);
  ExpectClose(CdBasic(1.6, 20.0, 0.0), 0.16235);
  ExpectClose(CdBasic(1.6, 20.0, 1.0), 0.12785);
  ExpectClose(CdBasic(1.6, 30.0, 0.0), 0.152355);
  ExpectClose(CdBasic(1.6, 30.0, 1.0), 0.127855);
  ExpectClose(CdBasic(1.6, 40.0, 0.0), 0.15126);
  ExpectClose(CdBasic(1.6, 40.0, 1.0), 0.13176);
  ExpectClose(CdBasic(1.6, 50.0, 0.0), 0.152685);
  ExpectClose(CdBasic(1.6, 50.0, 1.0), 0.138185);
  ExpectClose(CdBasic(1.8, 0.0, 0.0), 0.298594);
  ExpectClose(CdBasic(1.8, 0.0, 1.0), 0.247594);
  ExpectClose(CdBasic(1.8, 20.0, 0.0), 0.24035);
  ExpectClose(CdBasic(1.8, 20.0, 1.0), 0.18585);
  ExpectClose(CdBasic(1.8, 30.0, 0.0), 0.220875);
  ExpectClose(CdBasic(1.8, 30.0, 1.0), 0.176375);
  ExpectClose(CdBasic(1.8, 40.0, 0.0), 0.21414);
  ExpectClose(CdBasic(1.8, 40.0, 1.0), 0.17464);
  ExpectClose(CdBasic(1.8, 50.0, 0.0), 0.209765);
  ExpectClose(CdBasic(1.8, 50.0, 1.0), 0.175265);
  ExpectClose(CdBasic(0.1, 10.0, 0.5), 0.031078875);
  ExpectClose(CdBasic(0.1, 25.0, 0.5), 0.0545625);
  ExpectClose(CdBasic(0.1, 35.0, 0.5), 0.0785875);
  ExpectClose(CdBasic(0.1, 45.0, 0.5), 0.1037725);
  ExpectClose(CdBasic(0.30000000000000004, 10.0, 0.5), 0.028644875);
  ExpectClose(CdBasic(0.30000000000000004, 25.0, 0.5), 0.047222499999999994);
  ExpectClose(CdBasic(0.30000000000000004, 35.0, 0.5), 0.06848749999999999);
  ExpectClose(CdBasic(0.30000000000000004, 45.0, 0.5), 0.09075249999999999);
  ExpectClose(CdBasic(0.5, 10.0, 0.5), 0.03087475);
  ExpectClose(CdBasic(0.5, 25.0, 0.5), 0.0447625);
  ExpectClose(CdBasic(0.5, 35.0, 0.5), 0.0634275);
  ExpectClose(CdBasic(0.5, 45.0, 0.5), 0.08293249999999999);
  ExpectClose(CdBasic(0.7, 10.0, 0.5), 0.03776874999999999);
  ExpectClose(CdBasic(0.7, 25.0, 0.5), 0.047182499999999995);
  ExpectClose(CdBasic(0.7, 35.0, 0.5), 0.0634075);
  ExpectClose(CdBasic(0.7, 45.0, 0.5), 0.0803125);
  ExpectClose(CdBasic(0.9, 10.0, 0.5), 0.04932675);
  ExpectClose(CdBasic(0.9, 25.0, 0.5), 0.0544825);
  ExpectClose(CdBasic(0.9, 35.0, 0.5), 0.0684275);
  ExpectClose(CdBasic(0.9, 45.0, 0.5), 0.0828925);
  ExpectClose(CdBasic(1.1, 10.0, 0.5), 0.06679887500000001);
  ExpectClose(CdBasic(1.1, 25.0, 0.5), 0.06691250000000001);
  ExpectClose(CdBasic(1.1, 35.0, 0.5), 0.07848750000000002);
  ExpectClose(CdBasic(1.1, 45.0, 0.5), 0.09067249999999999);
  ExpectClose(CdBasic(1.2999999999999998, 10.0, 0.5), 0.09499737499999998);
  ExpectClose(CdBasic(1.2999999999999998, 25.0, 0.5), 0.08728499999999997);
  ExpectClose(CdBasic(1.2999999999999998, 35.0, 0.5), 0.09514999999999998);
  ExpectClose(CdBasic(1.2999999999999998, 45.0, 0.5), 0.10446499999999999);
  ExpectClose(CdBasic(1.5, 10.0, 0.5), 0.140109875);
  ExpectClose(CdBasic(1.5, 25.0, 0.5), 0.12134999999999999);
  ExpectClose(CdBasic(1.5, 35.0, 0.5), 0.12316499999999998);
  ExpectClose(CdBasic(1.5, 45.0, 0.5), 0.12827);
  ExpectClose(CdBasic(1.7000000000000002, 10.0, 0.5), 0.20532400000000006);
  ExpectClose(CdBasic(1.7000000000000002, 25.0, 0.5), 0.1742325);
  ExpectClose(CdBasic(1.7000000000000002, 35.0, 0.5), 0.16865750000000002);
  ExpectClose(CdBasic(1.7000000000000002, 45.0, 0.5), 0.16846250000000002);
  ExpectClose(CdBasic(-0.45, 35.0, 0.5), 0.11329250000000002);
  ExpectClose(CdBasic(2.25, 35.0, 0.5), 0.3218325000000001);
  ExpectClose(CdBasic(0.9, -12.5, 0.5), 0.051403500000000005);
  ExpectClose(CdBasic(0.9, 62.5, 0.5), 0.090645);
  ExpectClose(CdBasic(0.9, 35.0, -0.25), 0.0669275);
  ExpectClose(CdBasic(0.9, 35.0, 1.25), 0.0699275);
}

TEST(DragCheckPoints, DcdMach) {
  using namespace b720::tables::aero;
  ExpectClose(kDcdMach, 0.0);
}

TEST(DragCheckPoints, DcdGroundEffectBar) {
  using namespace b720::tables::aero;
  ExpectClose(DcdGroundEffectBar(0.0, 0.0), -0.0);
  ExpectClose(DcdGroundEffectBar(0.0, 30.0), -0.0);
  ExpectClose(DcdGroundEffectBar(0.0, 50.0), -0.0);
  ExpectClose(DcdGroundEffectBar(0.2, 0.0), -0.000718);
  ExpectClose(DcdGroundEffectBar(0.2, 30.0), -0.000786);
  ExpectClose(DcdGroundEffectBar(0.2, 50.0), -0.000837);
  ExpectClose(DcdGroundEffectBar(0.4, 0.0), -0.002872);
  ExpectClose(DcdGroundEffectBar(0.4, 30.0), -0.003145);
  ExpectClose(DcdGroundEffectBar(0.4, 50.0), -0.003348);
  ExpectClose(DcdGroundEffectBar(0.6, 0.0), -0.006461);
  ExpectClose(DcdGroundEffectBar(0.6, 30.0), -0.007077);
  ExpectClose(DcdGroundEffectBar(0.6, 50.0), -0.007534);
  ExpectClose(DcdGroundEffectBar(0.8, 0.0), -0.011486);
  ExpectClose(DcdGroundEffectBar(0.8, 30.0), -0.012582);
  ExpectClose(DcdGroundEffectBar(0.8, 50.0), -0.013394);
  ExpectClose(DcdGroundEffectBar(1.0, 0.0), -0.017947);
  ExpectClose(DcdGroundEffectBar(1.0, 30.0), -0.019659);
  ExpectClose(DcdGroundEffectBar(1.0, 50.0), -0.020928);
  ExpectClose(DcdGroundEffectBar(1.2, 0.0), -0.025844);
  ExpectClose(DcdGroundEffectBar(1.2, 30.0), -0.02831);
  ExpectClose(DcdGroundEffectBar(1.2, 50.0), -0.030136);
  ExpectClose(DcdGroundEffectBar(1.4, 0.0), -0.035176);
  ExpectClose(DcdGroundEffectBar(1.4, 30.0), -0.038532);
  ExpectClose(DcdGroundEffectBar(1.4, 50.0), -0.041018);
  ExpectClose(DcdGroundEffectBar(1.6, 0.0), -0.045945);
  ExpectClose(DcdGroundEffectBar(1.6, 30.0), -0.050328);
  ExpectClose(DcdGroundEffectBar(1.6, 50.0), -0.053575);
  ExpectClose(DcdGroundEffectBar(1.8, 0.0), -0.058149);
  ExpectClose(DcdGroundEffectBar(1.8, 30.0), -0.063696);
  ExpectClose(DcdGroundEffectBar(1.8, 50.0), -0.067806);
  ExpectClose(DcdGroundEffectBar(0.1, 15.0), -0.00037600000000000003);
  ExpectClose(DcdGroundEffectBar(0.1, 40.0), -0.00040574999999999997);
  ExpectClose(DcdGroundEffectBar(0.30000000000000004, 15.0), -0.0018802500000000004);
  ExpectClose(DcdGroundEffectBar(0.30000000000000004, 40.0), -0.0020290000000000004);
  ExpectClose(DcdGroundEffectBar(0.5, 15.0), -0.00488875);
  ExpectClose(DcdGroundEffectBar(0.5, 40.0), -0.0052759999999999994);
  ExpectClose(DcdGroundEffectBar(0.7, 15.0), -0.009401499999999997);
  ExpectClose(DcdGroundEffectBar(0.7, 40.0), -0.010146749999999998);
  ExpectClose(DcdGroundEffectBar(0.9, 15.0), -0.0154185);
  ExpectClose(DcdGroundEffectBar(0.9, 40.0), -0.01664075);
  ExpectClose(DcdGroundEffectBar(1.1, 15.0), -0.022940000000000002);
  ExpectClose(DcdGroundEffectBar(1.1, 40.0), -0.024758250000000002);
  ExpectClose(DcdGroundEffectBar(1.2999999999999998, 15.0), -0.031965499999999994);
  ExpectClose(DcdGroundEffectBar(1.2999999999999998, 40.0), -0.034498999999999995);
  ExpectClose(DcdGroundEffectBar(1.5, 15.0), -0.04249525);
  ExpectClose(DcdGroundEffectBar(1.5, 40.0), -0.045863249999999994);
  ExpectClose(DcdGroundEffectBar(1.7000000000000002, 15.0), -0.05452950000000001);
  ExpectClose(DcdGroundEffectBar(1.7000000000000002, 40.0), -0.05885125000000001);
  ExpectClose(DcdGroundEffectBar(-0.45, 40.0), 0.0018258749999999998);
  ExpectClose(DcdGroundEffectBar(2.25, 40.0), -0.09679987500000002);
  ExpectClose(DcdGroundEffectBar(0.9, -12.5), -0.0147165);
  ExpectClose(DcdGroundEffectBar(0.9, 62.5), -0.017161);
}

TEST(DragCheckPoints, DcdAirbrakeFlapsUp) {
  using namespace b720::tables::aero;
  ExpectClose(DcdAirbrakeFlapsUp(0.0, 0.0), 0.0);
  ExpectClose(DcdAirbrakeFlapsUp(0.0, 0.2), 0.0);
  ExpectClose(DcdAirbrakeFlapsUp(0.0, 0.4), 0.0);
  ExpectClose(DcdAirbrakeFlapsUp(0.0, 0.6), 0.0);
  ExpectClose(DcdAirbrakeFlapsUp(0.0, 0.8), 0.0);
  ExpectClose(DcdAirbrakeFlapsUp(20.0, 0.0), 0.005);
  ExpectClose(DcdAirbrakeFlapsUp(20.0, 0.2), 0.0055);
  ExpectClose(DcdAirbrakeFlapsUp(20.0, 0.4), 0.006);
  ExpectClose(DcdAirbrakeFlapsUp(20.0, 0.6), 0.007);
  ExpectClose(DcdAirbrakeFlapsUp(20.0, 0.8), 0.0082);
  ExpectClose(DcdAirbrakeFlapsUp(40.0, 0.0), 0.0116);
  ExpectClose(DcdAirbrakeFlapsUp(40.0, 0.2), 0.0131);
  ExpectClose(DcdAirbrakeFlapsUp(40.0, 0.4), 0.0144);
  ExpectClose(DcdAirbrakeFlapsUp(40.0, 0.6), 0.0165);
  ExpectClose(DcdAirbrakeFlapsUp(40.0, 0.8), 0.03);
  ExpectClose(DcdAirbrakeFlapsUp(60.0, 0.0), 0.02);
  ExpectClose(DcdAirbrakeFlapsUp(60.0, 0.2), 0.022);
  ExpectClose(DcdAirbrakeFlapsUp(60.0, 0.4), 0.0245);
  ExpectClose(DcdAirbrakeFlapsUp(60.0, 0.6), 0.031);
  ExpectClose(DcdAirbrakeFlapsUp(60.0, 0.8), 0.0415);
  ExpectClose(DcdAirbrakeFlapsUp(10.0, 0.1), 0.0026249999999999997);
  ExpectClose(DcdAirbrakeFlapsUp(10.0, 0.30000000000000004), 0.002875);
  ExpectClose(DcdAirbrakeFlapsUp(10.0, 0.5), 0.0032500000000000003);
  ExpectClose(DcdAirbrakeFlapsUp(10.0, 0.7), 0.0037999999999999996);
  ExpectClose(DcdAirbrakeFlapsUp(30.0, 0.1), 0.008799999999999999);
  ExpectClose(DcdAirbrakeFlapsUp(30.0, 0.30000000000000004), 0.00975);
  ExpectClose(DcdAirbrakeFlapsUp(30.0, 0.5), 0.010975);
  ExpectClose(DcdAirbrakeFlapsUp(30.0, 0.7), 0.015424999999999996);
  ExpectClose(DcdAirbrakeFlapsUp(50.0, 0.1), 0.016675);
  ExpectClose(DcdAirbrakeFlapsUp(50.0, 0.30000000000000004), 0.0185);
  ExpectClose(DcdAirbrakeFlapsUp(50.0, 0.5), 0.0216);
  ExpectClose(DcdAirbrakeFlapsUp(50.0, 0.7), 0.029749999999999995);
  ExpectClose(DcdAirbrakeFlapsUp(-15.0, 0.5), 0.0);
  ExpectClose(DcdAirbrakeFlapsUp(75.0, 0.5), 0.02775);
  ExpectClose(DcdAirbrakeFlapsUp(30.0, -0.2), 0.0083);
  ExpectClose(DcdAirbrakeFlapsUp(30.0, 1.0), 0.0191);
}

TEST(DragCheckPoints, DcdAirbrakeFlapsDown) {
  using namespace b720::tables::aero;
  ExpectClose(DcdAirbrakeFlapsDown(0.0, 30.0), 0.0);
  ExpectClose(DcdAirbrakeFlapsDown(0.0, 40.0), 0.0);
  ExpectClose(DcdAirbrakeFlapsDown(0.0, 50.0), 0.0);
  ExpectClose(DcdAirbrakeFlapsDown(20.0, 30.0), 0.01);
  ExpectClose(DcdAirbrakeFlapsDown(20.0, 40.0), 0.0105);
  ExpectClose(DcdAirbrakeFlapsDown(20.0, 50.0), 0.011);
  ExpectClose(DcdAirbrakeFlapsDown(40.0, 30.0), 0.024);
  ExpectClose(DcdAirbrakeFlapsDown(40.0, 40.0), 0.0252);
  ExpectClose(DcdAirbrakeFlapsDown(40.0, 50.0), 0.0264);
  ExpectClose(DcdAirbrakeFlapsDown(60.0, 30.0), 0.04);
  ExpectClose(DcdAirbrakeFlapsDown(60.0, 40.0), 0.042);
  ExpectClose(DcdAirbrakeFlapsDown(60.0, 50.0), 0.044);
  ExpectClose(DcdAirbrakeFlapsDown(10.0, 35.0), 0.005125);
  ExpectClose(DcdAirbrakeFlapsDown(10.0, 45.0), 0.005375);
  ExpectClose(DcdAirbrakeFlapsDown(30.0, 35.0), 0.017425);
  ExpectClose(DcdAirbrakeFlapsDown(30.0, 45.0), 0.018275);
  ExpectClose(DcdAirbrakeFlapsDown(50.0, 35.0), 0.0328);
  ExpectClose(DcdAirbrakeFlapsDown(50.0, 45.0), 0.0344);
  ExpectClose(DcdAirbrakeFlapsDown(-15.0, 45.0), 0.0);
  ExpectClose(DcdAirbrakeFlapsDown(75.0, 45.0), 0.043);
  ExpectClose(DcdAirbrakeFlapsDown(30.0, 25.0), 0.017);
  ExpectClose(DcdAirbrakeFlapsDown(30.0, 55.0), 0.0187);
}

TEST(DragCheckPoints, DcdGear) {
  using namespace b720::tables::aero;
  ExpectClose(kDcdGear, 0.0221);
}

TEST(DragCheckPoints, DcdSideslip) {
  using namespace b720::tables::aero;
  ExpectClose(DcdSideslip(-20.0, 0.0), 0.076);
  ExpectClose(DcdSideslip(-20.0, 15.0), 0.09);
  ExpectClose(DcdSideslip(-20.0, 25.0), 0.099);
  ExpectClose(DcdSideslip(-15.0, 0.0), 0.041);
  ExpectClose(DcdSideslip(-15.0, 15.0), 0.054);
  ExpectClose(DcdSideslip(-15.0, 25.0), 0.0625);
  ExpectClose(DcdSideslip(-10.0, 0.0), 0.017);
  ExpectClose(DcdSideslip(-10.0, 15.0), 0.027);
  ExpectClose(DcdSideslip(-10.0, 25.0), 0.036);
  ExpectClose(DcdSideslip(-5.0, 0.0), 0.004);
  ExpectClose(DcdSideslip(-5.0, 15.0), 0.011);
  ExpectClose(DcdSideslip(-5.0, 25.0), 0.02);
  ExpectClose(DcdSideslip(0.0, 0.0), 0.0);
  ExpectClose(DcdSideslip(0.0, 15.0), 0.004);
  ExpectClose(DcdSideslip(0.0, 25.0), 0.0125);
  ExpectClose(DcdSideslip(5.0, 0.0), 0.004);
  ExpectClose(DcdSideslip(5.0, 15.0), 0.008);
  ExpectClose(DcdSideslip(5.0, 25.0), 0.014);
  ExpectClose(DcdSideslip(10.0, 0.0), 0.018);
  ExpectClose(DcdSideslip(10.0, 15.0), 0.02);
  ExpectClose(DcdSideslip(10.0, 25.0), 0.023);
  ExpectClose(DcdSideslip(15.0, 0.0), 0.042);
  ExpectClose(DcdSideslip(15.0, 15.0), 0.04);
  ExpectClose(DcdSideslip(15.0, 25.0), 0.039);
  ExpectClose(DcdSideslip(20.0, 0.0), 0.076);
  ExpectClose(DcdSideslip(20.0, 15.0), 0.068);
  ExpectClose(DcdSideslip(20.0, 25.0), 0.062);
  ExpectClose(DcdSideslip(-17.5, 7.5), 0.06525);
  ExpectClose(DcdSideslip(-17.5, 20.0), 0.076375);
  ExpectClose(DcdSideslip(-12.5, 7.5), 0.03475);
  ExpectClose(DcdSideslip(-12.5, 20.0), 0.044875);
  ExpectClose(DcdSideslip(-7.5, 7.5), 0.01475);
  ExpectClose(DcdSideslip(-7.5, 20.0), 0.0235);
  ExpectClose(DcdSideslip(-2.5, 7.5), 0.00475);
  ExpectClose(DcdSideslip(-2.5, 20.0), 0.011875);
  ExpectClose(DcdSideslip(2.5, 7.5), 0.004);
  ExpectClose(DcdSideslip(2.5, 20.0), 0.009625);
  ExpectClose(DcdSideslip(7.5, 7.5), 0.0125);
  ExpectClose(DcdSideslip(7.5, 20.0), 0.01625);
  ExpectClose(DcdSideslip(12.5, 7.5), 0.03);
  ExpectClose(DcdSideslip(12.5, 20.0), 0.0305);
  ExpectClose(DcdSideslip(17.5, 7.5), 0.05650000000000001);
  ExpectClose(DcdSideslip(17.5, 20.0), 0.052250000000000005);
  ExpectClose(DcdSideslip(-30.0, 20.0), 0.0945);
  ExpectClose(DcdSideslip(30.0, 20.0), 0.065);
  ExpectClose(DcdSideslip(2.5, -6.25), 0.002);
  ExpectClose(DcdSideslip(2.5, 31.25), 0.013250000000000001);
}
