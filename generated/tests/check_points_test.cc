// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/**/*.yaml   Template: check_points_test.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Check points: every table at its breakpoints, cell midpoints and outside its
// range, every formula across its domain and branches, every constant. Expected
// values come from the independent Python reference evaluator (b720gen/interp.py).

#include <cmath>

#include <gtest/gtest.h>

#include "b720/tables/all.h"

namespace {

void ExpectClose(double got, double want) {
  EXPECT_NEAR(got, want, 1e-12 * (1.0 + std::fabs(want)));
}

}  // namespace

TEST(CheckPoints, CdBasic) {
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

TEST(CheckPoints, DcdMach) {
  using namespace b720::tables::aero;
  ExpectClose(kDcdMach, 0.0);
}

TEST(CheckPoints, DcdGroundEffectBar) {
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

TEST(CheckPoints, DcdAirbrakeFlapsUp) {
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

TEST(CheckPoints, DcdAirbrakeFlapsDown) {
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

TEST(CheckPoints, DcdGear) {
  using namespace b720::tables::aero;
  ExpectClose(kDcdGear, 0.0221);
}

TEST(CheckPoints, DcdSideslip) {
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

TEST(CheckPoints, GroundEffectFactor) {
  using namespace b720::tables::aero;
  ExpectClose(GroundEffectFactor(0.0), 1.0);
  ExpectClose(GroundEffectFactor(5.0), 0.592538);
  ExpectClose(GroundEffectFactor(10.0), 0.382785);
  ExpectClose(GroundEffectFactor(20.0), 0.193298);
  ExpectClose(GroundEffectFactor(30.0), 0.115171);
  ExpectClose(GroundEffectFactor(40.0), 0.0761);
  ExpectClose(GroundEffectFactor(60.0), 0.040157);
  ExpectClose(GroundEffectFactor(80.0), 0.024717);
  ExpectClose(GroundEffectFactor(100.0), 0.016721);
  ExpectClose(GroundEffectFactor(150.0), 0.008014);
  ExpectClose(GroundEffectFactor(200.0), 0.004685);
  ExpectClose(GroundEffectFactor(2.5), 0.796269);
  ExpectClose(GroundEffectFactor(7.5), 0.48766149999999997);
  ExpectClose(GroundEffectFactor(15.0), 0.2880415);
  ExpectClose(GroundEffectFactor(25.0), 0.1542345);
  ExpectClose(GroundEffectFactor(35.0), 0.0956355);
  ExpectClose(GroundEffectFactor(50.0), 0.0581285);
  ExpectClose(GroundEffectFactor(70.0), 0.032437);
  ExpectClose(GroundEffectFactor(90.0), 0.020719);
  ExpectClose(GroundEffectFactor(125.0), 0.0123675);
  ExpectClose(GroundEffectFactor(175.0), 0.0063495);
  ExpectClose(GroundEffectFactor(-50.0), 1.0);
  ExpectClose(GroundEffectFactor(250.0), 0.004685);
}

TEST(CheckPoints, WingHeightOnGround) {
  using namespace b720::tables::aero;
  ExpectClose(kWingHeightOnGroundFt, 12.0);
}

TEST(CheckPoints, ChElevatorAlpha) {
  using namespace b720::tables::aero;
  ExpectClose(kChElevatorAlphaPerDeg, -0.0025);
}

TEST(CheckPoints, ChElevatorDelta) {
  using namespace b720::tables::aero;
  ExpectClose(kChElevatorDeltaPerDeg, -0.006);
}

TEST(CheckPoints, ChElevatorTab) {
  using namespace b720::tables::aero;
  ExpectClose(kChElevatorTabPerDeg, 0.01);
}

TEST(CheckPoints, ChElevatorRate) {
  using namespace b720::tables::aero;
  ExpectClose(kChElevatorRateSPerDeg, -0.00012);
}

TEST(CheckPoints, ChAileronBeta) {
  using namespace b720::tables::aero;
  ExpectClose(kChAileronBetaPerDeg, -0.0002);
}

TEST(CheckPoints, ChAileronRollRate) {
  using namespace b720::tables::aero;
  ExpectClose(kChAileronRollRateSPerDeg, -0.0001);
}

TEST(CheckPoints, ChAileronDelta) {
  using namespace b720::tables::aero;
  ExpectClose(kChAileronDeltaPerDeg, -0.0055);
}

TEST(CheckPoints, ChAileronTab) {
  using namespace b720::tables::aero;
  ExpectClose(kChAileronTabPerDeg, 0.006985);
}

TEST(CheckPoints, ChAileronRate) {
  using namespace b720::tables::aero;
  ExpectClose(kChAileronRateSPerDeg, -0.0001);
}

TEST(CheckPoints, ChRudderBeta) {
  using namespace b720::tables::aero;
  ExpectClose(kChRudderBetaPerDeg, -0.003);
}

TEST(CheckPoints, ChRudderYawRate) {
  using namespace b720::tables::aero;
  ExpectClose(kChRudderYawRateSPerDeg, -0.0002);
}

TEST(CheckPoints, ChRudderDelta) {
  using namespace b720::tables::aero;
  ExpectClose(kChRudderDeltaPerDeg, -0.005);
}

TEST(CheckPoints, ChRudderTab) {
  using namespace b720::tables::aero;
  ExpectClose(kChRudderTabPerDeg, 0.004);
}

TEST(CheckPoints, ChRudderRate) {
  using namespace b720::tables::aero;
  ExpectClose(kChRudderRateSPerDeg, -0.00015);
}

TEST(CheckPoints, ClBasic) {
  using namespace b720::tables::aero;
  ExpectClose(ClBasic(0.0, 0.0), 0.12);
  ExpectClose(ClBasic(0.0, 30.0), 0.575);
  ExpectClose(ClBasic(0.0, 50.0), 0.755);
  ExpectClose(ClBasic(4.0, 0.0), 0.475);
  ExpectClose(ClBasic(4.0, 30.0), 0.93);
  ExpectClose(ClBasic(4.0, 50.0), 1.115);
  ExpectClose(ClBasic(8.0, 0.0), 0.825);
  ExpectClose(ClBasic(8.0, 30.0), 1.29);
  ExpectClose(ClBasic(8.0, 50.0), 1.465);
  ExpectClose(ClBasic(10.0, 0.0), 1.0);
  ExpectClose(ClBasic(10.0, 30.0), 1.45);
  ExpectClose(ClBasic(10.0, 50.0), 1.6);
  ExpectClose(ClBasic(12.0, 0.0), 1.155);
  ExpectClose(ClBasic(12.0, 30.0), 1.57);
  ExpectClose(ClBasic(12.0, 50.0), 1.7);
  ExpectClose(ClBasic(14.0, 0.0), 1.245);
  ExpectClose(ClBasic(14.0, 30.0), 1.635);
  ExpectClose(ClBasic(14.0, 50.0), 1.75);
  ExpectClose(ClBasic(16.0, 0.0), 1.27);
  ExpectClose(ClBasic(16.0, 30.0), 1.645);
  ExpectClose(ClBasic(16.0, 50.0), 1.75);
  ExpectClose(ClBasic(2.0, 15.0), 0.525);
  ExpectClose(ClBasic(2.0, 40.0), 0.84375);
  ExpectClose(ClBasic(6.0, 15.0), 0.8800000000000001);
  ExpectClose(ClBasic(6.0, 40.0), 1.2);
  ExpectClose(ClBasic(9.0, 15.0), 1.14125);
  ExpectClose(ClBasic(9.0, 40.0), 1.45125);
  ExpectClose(ClBasic(11.0, 15.0), 1.2937500000000002);
  ExpectClose(ClBasic(11.0, 40.0), 1.58);
  ExpectClose(ClBasic(13.0, 15.0), 1.40125);
  ExpectClose(ClBasic(13.0, 40.0), 1.6637499999999998);
  ExpectClose(ClBasic(15.0, 15.0), 1.44875);
  ExpectClose(ClBasic(15.0, 40.0), 1.6949999999999998);
  ExpectClose(ClBasic(-4.0, 40.0), 0.3075000000000001);
  ExpectClose(ClBasic(20.0, 40.0), 1.7075000000000005);
  ExpectClose(ClBasic(11.0, -12.5), 1.0775000000000001);
  ExpectClose(ClBasic(11.0, 62.5), 1.65);
}

TEST(CheckPoints, Dcl0MachAltitude) {
  using namespace b720::tables::aero;
  ExpectClose(Dcl0MachAltitude(0.0, 0.0), 0.0);
  ExpectClose(Dcl0MachAltitude(0.0, 10000.0), 0.0);
  ExpectClose(Dcl0MachAltitude(0.0, 20000.0), 0.0);
  ExpectClose(Dcl0MachAltitude(0.2, 0.0), -0.005);
  ExpectClose(Dcl0MachAltitude(0.2, 10000.0), 0.0);
  ExpectClose(Dcl0MachAltitude(0.2, 20000.0), 0.0);
  ExpectClose(Dcl0MachAltitude(0.4, 0.0), -0.02);
  ExpectClose(Dcl0MachAltitude(0.4, 10000.0), -0.015);
  ExpectClose(Dcl0MachAltitude(0.4, 20000.0), -0.005);
  ExpectClose(Dcl0MachAltitude(0.1, 5000.0), -0.00125);
  ExpectClose(Dcl0MachAltitude(0.1, 15000.0), 0.0);
  ExpectClose(Dcl0MachAltitude(0.30000000000000004, 5000.0), -0.010000000000000002);
  ExpectClose(Dcl0MachAltitude(0.30000000000000004, 15000.0), -0.005000000000000001);
  ExpectClose(Dcl0MachAltitude(-0.1, 15000.0), 0.0);
  ExpectClose(Dcl0MachAltitude(0.5, 15000.0), -0.01);
  ExpectClose(Dcl0MachAltitude(0.30000000000000004, -5000.0), -0.0125);
  ExpectClose(Dcl0MachAltitude(0.30000000000000004, 25000.0), -0.0025000000000000005);
}

TEST(CheckPoints, DclaMachAltitude) {
  using namespace b720::tables::aero;
  ExpectClose(DclaMachAltitude(0.0, 0.0), 0.0);
  ExpectClose(DclaMachAltitude(0.0, 10000.0), 0.0);
  ExpectClose(DclaMachAltitude(0.0, 20000.0), 0.0);
  ExpectClose(DclaMachAltitude(0.2, 0.0), -0.004);
  ExpectClose(DclaMachAltitude(0.2, 10000.0), -0.00225);
  ExpectClose(DclaMachAltitude(0.2, 20000.0), -0.001);
  ExpectClose(DclaMachAltitude(0.4, 0.0), -0.0135);
  ExpectClose(DclaMachAltitude(0.4, 10000.0), -0.009);
  ExpectClose(DclaMachAltitude(0.4, 20000.0), -0.005);
  ExpectClose(DclaMachAltitude(0.1, 5000.0), -0.0015625);
  ExpectClose(DclaMachAltitude(0.1, 15000.0), -0.0008125);
  ExpectClose(DclaMachAltitude(0.30000000000000004, 5000.0), -0.0071875);
  ExpectClose(DclaMachAltitude(0.30000000000000004, 15000.0), -0.0043125);
  ExpectClose(DclaMachAltitude(-0.1, 15000.0), 0.0);
  ExpectClose(DclaMachAltitude(0.5, 15000.0), -0.006999999999999999);
  ExpectClose(DclaMachAltitude(0.30000000000000004, -5000.0), -0.00875);
  ExpectClose(DclaMachAltitude(0.30000000000000004, 25000.0), -0.0030000000000000005);
}

TEST(CheckPoints, ClStabilizer) {
  using namespace b720::tables::aero;
  ExpectClose(kClStabilizerPerDeg, 0.01);
}

TEST(CheckPoints, StabilizerReference) {
  using namespace b720::tables::aero;
  ExpectClose(kStabilizerReferenceDeg, -4.0);
}

TEST(CheckPoints, ClElevator) {
  using namespace b720::tables::aero;
  ExpectClose(kClElevatorPerDeg, 0.0042);
}

TEST(CheckPoints, DclGroundEffect) {
  using namespace b720::tables::aero;
  ExpectClose(DclGroundEffect(0.0, 0.0, -5.0), -0.0);
  ExpectClose(DclGroundEffect(1.0, 50.0, 16.0), 0.5265);
  ExpectClose(DclGroundEffect(0.5, 25.0, 5.5), 0.12975);
  ExpectClose(DclGroundEffect(0.3, 15.0, 1.2999999999999998), 0.04581);
}

TEST(CheckPoints, DclAirbrakeInboardFlapsUp) {
  using namespace b720::tables::aero;
  ExpectClose(DclAirbrakeInboardFlapsUp(0.0, 0.2, 0.0), -0.0);
  ExpectClose(DclAirbrakeInboardFlapsUp(0.0, 0.2, 10000.0), -0.0);
  ExpectClose(DclAirbrakeInboardFlapsUp(0.0, 0.2, 20000.0), -0.0);
  ExpectClose(DclAirbrakeInboardFlapsUp(0.0, 0.3, 0.0), -0.0);
  ExpectClose(DclAirbrakeInboardFlapsUp(0.0, 0.3, 10000.0), -0.0);
  ExpectClose(DclAirbrakeInboardFlapsUp(0.0, 0.3, 20000.0), -0.0);
  ExpectClose(DclAirbrakeInboardFlapsUp(0.0, 0.4, 0.0), -0.0);
  ExpectClose(DclAirbrakeInboardFlapsUp(0.0, 0.4, 10000.0), -0.0);
  ExpectClose(DclAirbrakeInboardFlapsUp(0.0, 0.4, 20000.0), -0.0);
  ExpectClose(DclAirbrakeInboardFlapsUp(10.0, 0.2, 0.0), -0.006131);
  ExpectClose(DclAirbrakeInboardFlapsUp(10.0, 0.2, 10000.0), -0.006277);
  ExpectClose(DclAirbrakeInboardFlapsUp(10.0, 0.2, 20000.0), -0.006384);
  ExpectClose(DclAirbrakeInboardFlapsUp(10.0, 0.3, 0.0), -0.005544);
  ExpectClose(DclAirbrakeInboardFlapsUp(10.0, 0.3, 10000.0), -0.005874);
  ExpectClose(DclAirbrakeInboardFlapsUp(10.0, 0.3, 20000.0), -0.006115);
  ExpectClose(DclAirbrakeInboardFlapsUp(10.0, 0.4, 0.0), -0.004723);
  ExpectClose(DclAirbrakeInboardFlapsUp(10.0, 0.4, 10000.0), -0.005309);
  ExpectClose(DclAirbrakeInboardFlapsUp(10.0, 0.4, 20000.0), -0.005737);
  ExpectClose(DclAirbrakeInboardFlapsUp(20.0, 0.2, 0.0), -0.017881);
  ExpectClose(DclAirbrakeInboardFlapsUp(20.0, 0.2, 10000.0), -0.018309);
  ExpectClose(DclAirbrakeInboardFlapsUp(20.0, 0.2, 20000.0), -0.018621);
  ExpectClose(DclAirbrakeInboardFlapsUp(20.0, 0.3, 0.0), -0.01617);
  ExpectClose(DclAirbrakeInboardFlapsUp(20.0, 0.3, 10000.0), -0.017132);
  ExpectClose(DclAirbrakeInboardFlapsUp(20.0, 0.3, 20000.0), -0.017835);
  ExpectClose(DclAirbrakeInboardFlapsUp(20.0, 0.4, 0.0), -0.013775);
  ExpectClose(DclAirbrakeInboardFlapsUp(20.0, 0.4, 10000.0), -0.015485);
  ExpectClose(DclAirbrakeInboardFlapsUp(20.0, 0.4, 20000.0), -0.016734);
  ExpectClose(DclAirbrakeInboardFlapsUp(30.0, 0.2, 0.0), -0.029632);
  ExpectClose(DclAirbrakeInboardFlapsUp(30.0, 0.2, 10000.0), -0.03034);
  ExpectClose(DclAirbrakeInboardFlapsUp(30.0, 0.2, 20000.0), -0.030858);
  ExpectClose(DclAirbrakeInboardFlapsUp(30.0, 0.3, 0.0), -0.026796);
  ExpectClose(DclAirbrakeInboardFlapsUp(30.0, 0.3, 10000.0), -0.02839);
  ExpectClose(DclAirbrakeInboardFlapsUp(30.0, 0.3, 20000.0), -0.029555);
  ExpectClose(DclAirbrakeInboardFlapsUp(30.0, 0.4, 0.0), -0.022827);
  ExpectClose(DclAirbrakeInboardFlapsUp(30.0, 0.4, 10000.0), -0.02566);
  ExpectClose(DclAirbrakeInboardFlapsUp(30.0, 0.4, 20000.0), -0.027731);
  ExpectClose(DclAirbrakeInboardFlapsUp(40.0, 0.2, 0.0), -0.039339);
  ExpectClose(DclAirbrakeInboardFlapsUp(40.0, 0.2, 10000.0), -0.040279);
  ExpectClose(DclAirbrakeInboardFlapsUp(40.0, 0.2, 20000.0), -0.040966);
  ExpectClose(DclAirbrakeInboardFlapsUp(40.0, 0.3, 0.0), -0.035575);
  ExpectClose(DclAirbrakeInboardFlapsUp(40.0, 0.3, 10000.0), -0.037691);
  ExpectClose(DclAirbrakeInboardFlapsUp(40.0, 0.3, 20000.0), -0.039236);
  ExpectClose(DclAirbrakeInboardFlapsUp(40.0, 0.4, 0.0), -0.030305);
  ExpectClose(DclAirbrakeInboardFlapsUp(40.0, 0.4, 10000.0), -0.034066);
  ExpectClose(DclAirbrakeInboardFlapsUp(40.0, 0.4, 20000.0), -0.036815);
  ExpectClose(DclAirbrakeInboardFlapsUp(50.0, 0.2, 0.0), -0.046491);
  ExpectClose(DclAirbrakeInboardFlapsUp(50.0, 0.2, 10000.0), -0.047603);
  ExpectClose(DclAirbrakeInboardFlapsUp(50.0, 0.2, 20000.0), -0.048415);
  ExpectClose(DclAirbrakeInboardFlapsUp(50.0, 0.3, 0.0), -0.042043);
  ExpectClose(DclAirbrakeInboardFlapsUp(50.0, 0.3, 10000.0), -0.044543);
  ExpectClose(DclAirbrakeInboardFlapsUp(50.0, 0.3, 20000.0), -0.04637);
  ExpectClose(DclAirbrakeInboardFlapsUp(50.0, 0.4, 0.0), -0.035815);
  ExpectClose(DclAirbrakeInboardFlapsUp(50.0, 0.4, 10000.0), -0.04026);
  ExpectClose(DclAirbrakeInboardFlapsUp(50.0, 0.4, 20000.0), -0.043508);
  ExpectClose(DclAirbrakeInboardFlapsUp(60.0, 0.2, 0.0), -0.051089);
  ExpectClose(DclAirbrakeInboardFlapsUp(60.0, 0.2, 10000.0), -0.052311);
  ExpectClose(DclAirbrakeInboardFlapsUp(60.0, 0.2, 20000.0), -0.053203);
  ExpectClose(DclAirbrakeInboardFlapsUp(60.0, 0.3, 0.0), -0.046201);
  ExpectClose(DclAirbrakeInboardFlapsUp(60.0, 0.3, 10000.0), -0.048949);
  ExpectClose(DclAirbrakeInboardFlapsUp(60.0, 0.3, 20000.0), -0.050956);
  ExpectClose(DclAirbrakeInboardFlapsUp(60.0, 0.4, 0.0), -0.039357);
  ExpectClose(DclAirbrakeInboardFlapsUp(60.0, 0.4, 10000.0), -0.044242);
  ExpectClose(DclAirbrakeInboardFlapsUp(60.0, 0.4, 20000.0), -0.047811);
  ExpectClose(DclAirbrakeInboardFlapsUp(5.0, 0.25, 5000.0), -0.00297825);
  ExpectClose(DclAirbrakeInboardFlapsUp(5.0, 0.25, 15000.0), -0.00308125);
  ExpectClose(DclAirbrakeInboardFlapsUp(5.0, 0.35, 5000.0), -0.00268125);
  ExpectClose(DclAirbrakeInboardFlapsUp(5.0, 0.35, 15000.0), -0.002879375);
  ExpectClose(DclAirbrakeInboardFlapsUp(15.0, 0.25, 5000.0), -0.01166475);
  ExpectClose(DclAirbrakeInboardFlapsUp(15.0, 0.25, 15000.0), -0.012068375);
  ExpectClose(DclAirbrakeInboardFlapsUp(15.0, 0.35, 5000.0), -0.010501499999999999);
  ExpectClose(DclAirbrakeInboardFlapsUp(15.0, 0.35, 15000.0), -0.011277625);
  ExpectClose(DclAirbrakeInboardFlapsUp(25.0, 0.25, 5000.0), -0.023081249999999998);
  ExpectClose(DclAirbrakeInboardFlapsUp(25.0, 0.25, 15000.0), -0.02388);
  ExpectClose(DclAirbrakeInboardFlapsUp(25.0, 0.35, 5000.0), -0.020779375);
  ExpectClose(DclAirbrakeInboardFlapsUp(25.0, 0.35, 15000.0), -0.02231525);
  ExpectClose(DclAirbrakeInboardFlapsUp(35.0, 0.25, 5000.0), -0.03350525);
  ExpectClose(DclAirbrakeInboardFlapsUp(35.0, 0.25, 15000.0), -0.034664375);
  ExpectClose(DclAirbrakeInboardFlapsUp(35.0, 0.35, 5000.0), -0.030163749999999996);
  ExpectClose(DclAirbrakeInboardFlapsUp(35.0, 0.35, 15000.0), -0.032393);
  ExpectClose(DclAirbrakeInboardFlapsUp(45.0, 0.25, 5000.0), -0.041695499999999996);
  ExpectClose(DclAirbrakeInboardFlapsUp(45.0, 0.25, 15000.0), -0.043137875);
  ExpectClose(DclAirbrakeInboardFlapsUp(45.0, 0.35, 5000.0), -0.037537249999999994);
  ExpectClose(DclAirbrakeInboardFlapsUp(45.0, 0.35, 15000.0), -0.040311124999999996);
  ExpectClose(DclAirbrakeInboardFlapsUp(55.0, 0.25, 5000.0), -0.04740375);
  ExpectClose(DclAirbrakeInboardFlapsUp(55.0, 0.25, 15000.0), -0.04904375);
  ExpectClose(DclAirbrakeInboardFlapsUp(55.0, 0.35, 5000.0), -0.04267625);
  ExpectClose(DclAirbrakeInboardFlapsUp(55.0, 0.35, 15000.0), -0.04582987499999999);
  ExpectClose(DclAirbrakeInboardFlapsUp(-15.0, 0.35, 15000.0), -0.0);
  ExpectClose(DclAirbrakeInboardFlapsUp(75.0, 0.35, 15000.0), -0.04798949999999999);
  ExpectClose(DclAirbrakeInboardFlapsUp(35.0, 0.15000000000000002, 15000.0), -0.035610750000000004);
  ExpectClose(DclAirbrakeInboardFlapsUp(35.0, 0.45, 15000.0), -0.031068);
  ExpectClose(DclAirbrakeInboardFlapsUp(35.0, 0.35, -5000.0), -0.02887575);
  ExpectClose(DclAirbrakeInboardFlapsUp(35.0, 0.35, 25000.0), -0.03333425);
}

TEST(CheckPoints, DclAirbrakeOutboardFlapsUp) {
  using namespace b720::tables::aero;
  ExpectClose(DclAirbrakeOutboardFlapsUp(0.0, 0.2, 0.0), -0.0);
  ExpectClose(DclAirbrakeOutboardFlapsUp(0.0, 0.2, 10000.0), -0.0);
  ExpectClose(DclAirbrakeOutboardFlapsUp(0.0, 0.2, 20000.0), -0.0);
  ExpectClose(DclAirbrakeOutboardFlapsUp(0.0, 0.3, 0.0), -0.0);
  ExpectClose(DclAirbrakeOutboardFlapsUp(0.0, 0.3, 10000.0), -0.0);
  ExpectClose(DclAirbrakeOutboardFlapsUp(0.0, 0.3, 20000.0), -0.0);
  ExpectClose(DclAirbrakeOutboardFlapsUp(0.0, 0.4, 0.0), -0.0);
  ExpectClose(DclAirbrakeOutboardFlapsUp(0.0, 0.4, 10000.0), -0.0);
  ExpectClose(DclAirbrakeOutboardFlapsUp(0.0, 0.4, 20000.0), -0.0);
  ExpectClose(DclAirbrakeOutboardFlapsUp(10.0, 0.2, 0.0), -0.004459);
  ExpectClose(DclAirbrakeOutboardFlapsUp(10.0, 0.2, 10000.0), -0.004565);
  ExpectClose(DclAirbrakeOutboardFlapsUp(10.0, 0.2, 20000.0), -0.004643);
  ExpectClose(DclAirbrakeOutboardFlapsUp(10.0, 0.3, 0.0), -0.004032);
  ExpectClose(DclAirbrakeOutboardFlapsUp(10.0, 0.3, 10000.0), -0.004272);
  ExpectClose(DclAirbrakeOutboardFlapsUp(10.0, 0.3, 20000.0), -0.004447);
  ExpectClose(DclAirbrakeOutboardFlapsUp(10.0, 0.4, 0.0), -0.003435);
  ExpectClose(DclAirbrakeOutboardFlapsUp(10.0, 0.4, 10000.0), -0.003861);
  ExpectClose(DclAirbrakeOutboardFlapsUp(10.0, 0.4, 20000.0), -0.004173);
  ExpectClose(DclAirbrakeOutboardFlapsUp(20.0, 0.2, 0.0), -0.013005);
  ExpectClose(DclAirbrakeOutboardFlapsUp(20.0, 0.2, 10000.0), -0.013315);
  ExpectClose(DclAirbrakeOutboardFlapsUp(20.0, 0.2, 20000.0), -0.013543);
  ExpectClose(DclAirbrakeOutboardFlapsUp(20.0, 0.3, 0.0), -0.01176);
  ExpectClose(DclAirbrakeOutboardFlapsUp(20.0, 0.3, 10000.0), -0.01246);
  ExpectClose(DclAirbrakeOutboardFlapsUp(20.0, 0.3, 20000.0), -0.012971);
  ExpectClose(DclAirbrakeOutboardFlapsUp(20.0, 0.4, 0.0), -0.010018);
  ExpectClose(DclAirbrakeOutboardFlapsUp(20.0, 0.4, 10000.0), -0.011262);
  ExpectClose(DclAirbrakeOutboardFlapsUp(20.0, 0.4, 20000.0), -0.01217);
  ExpectClose(DclAirbrakeOutboardFlapsUp(30.0, 0.2, 0.0), -0.02155);
  ExpectClose(DclAirbrakeOutboardFlapsUp(30.0, 0.2, 10000.0), -0.022065);
  ExpectClose(DclAirbrakeOutboardFlapsUp(30.0, 0.2, 20000.0), -0.022442);
  ExpectClose(DclAirbrakeOutboardFlapsUp(30.0, 0.3, 0.0), -0.019488);
  ExpectClose(DclAirbrakeOutboardFlapsUp(30.0, 0.3, 10000.0), -0.020647);
  ExpectClose(DclAirbrakeOutboardFlapsUp(30.0, 0.3, 20000.0), -0.021494);
  ExpectClose(DclAirbrakeOutboardFlapsUp(30.0, 0.4, 0.0), -0.016602);
  ExpectClose(DclAirbrakeOutboardFlapsUp(30.0, 0.4, 10000.0), -0.018662);
  ExpectClose(DclAirbrakeOutboardFlapsUp(30.0, 0.4, 20000.0), -0.020168);
  ExpectClose(DclAirbrakeOutboardFlapsUp(40.0, 0.2, 0.0), -0.02861);
  ExpectClose(DclAirbrakeOutboardFlapsUp(40.0, 0.2, 10000.0), -0.029294);
  ExpectClose(DclAirbrakeOutboardFlapsUp(40.0, 0.2, 20000.0), -0.029794);
  ExpectClose(DclAirbrakeOutboardFlapsUp(40.0, 0.3, 0.0), -0.025872);
  ExpectClose(DclAirbrakeOutboardFlapsUp(40.0, 0.3, 10000.0), -0.027411);
  ExpectClose(DclAirbrakeOutboardFlapsUp(40.0, 0.3, 20000.0), -0.028536);
  ExpectClose(DclAirbrakeOutboardFlapsUp(40.0, 0.4, 0.0), -0.02204);
  ExpectClose(DclAirbrakeOutboardFlapsUp(40.0, 0.4, 10000.0), -0.024776);
  ExpectClose(DclAirbrakeOutboardFlapsUp(40.0, 0.4, 20000.0), -0.026774);
  ExpectClose(DclAirbrakeOutboardFlapsUp(50.0, 0.2, 0.0), -0.033812);
  ExpectClose(DclAirbrakeOutboardFlapsUp(50.0, 0.2, 10000.0), -0.03462);
  ExpectClose(DclAirbrakeOutboardFlapsUp(50.0, 0.2, 20000.0), -0.035211);
  ExpectClose(DclAirbrakeOutboardFlapsUp(50.0, 0.3, 0.0), -0.030576);
  ExpectClose(DclAirbrakeOutboardFlapsUp(50.0, 0.3, 10000.0), -0.032395);
  ExpectClose(DclAirbrakeOutboardFlapsUp(50.0, 0.3, 20000.0), -0.033724);
  ExpectClose(DclAirbrakeOutboardFlapsUp(50.0, 0.4, 0.0), -0.026047);
  ExpectClose(DclAirbrakeOutboardFlapsUp(50.0, 0.4, 10000.0), -0.02928);
  ExpectClose(DclAirbrakeOutboardFlapsUp(50.0, 0.4, 20000.0), -0.031642);
  ExpectClose(DclAirbrakeOutboardFlapsUp(60.0, 0.2, 0.0), -0.037156);
  ExpectClose(DclAirbrakeOutboardFlapsUp(60.0, 0.2, 10000.0), -0.038044);
  ExpectClose(DclAirbrakeOutboardFlapsUp(60.0, 0.2, 20000.0), -0.038693);
  ExpectClose(DclAirbrakeOutboardFlapsUp(60.0, 0.3, 0.0), -0.033601);
  ExpectClose(DclAirbrakeOutboardFlapsUp(60.0, 0.3, 10000.0), -0.035599);
  ExpectClose(DclAirbrakeOutboardFlapsUp(60.0, 0.3, 20000.0), -0.037059);
  ExpectClose(DclAirbrakeOutboardFlapsUp(60.0, 0.4, 0.0), -0.028623);
  ExpectClose(DclAirbrakeOutboardFlapsUp(60.0, 0.4, 10000.0), -0.032176);
  ExpectClose(DclAirbrakeOutboardFlapsUp(60.0, 0.4, 20000.0), -0.034772);
  ExpectClose(DclAirbrakeOutboardFlapsUp(5.0, 0.25, 5000.0), -0.002166);
  ExpectClose(DclAirbrakeOutboardFlapsUp(5.0, 0.25, 15000.0), -0.0022408750000000002);
  ExpectClose(DclAirbrakeOutboardFlapsUp(5.0, 0.35, 5000.0), -0.00195);
  ExpectClose(DclAirbrakeOutboardFlapsUp(5.0, 0.35, 15000.0), -0.0020941249999999996);
  ExpectClose(DclAirbrakeOutboardFlapsUp(15.0, 0.25, 5000.0), -0.0084835);
  ExpectClose(DclAirbrakeOutboardFlapsUp(15.0, 0.25, 15000.0), -0.008777);
  ExpectClose(DclAirbrakeOutboardFlapsUp(15.0, 0.35, 5000.0), -0.0076375);
  ExpectClose(DclAirbrakeOutboardFlapsUp(15.0, 0.35, 15000.0), -0.008202000000000001);
  ExpectClose(DclAirbrakeOutboardFlapsUp(25.0, 0.25, 5000.0), -0.01678625);
  ExpectClose(DclAirbrakeOutboardFlapsUp(25.0, 0.25, 15000.0), -0.017367125);
  ExpectClose(DclAirbrakeOutboardFlapsUp(25.0, 0.35, 5000.0), -0.015112374999999999);
  ExpectClose(DclAirbrakeOutboardFlapsUp(25.0, 0.35, 15000.0), -0.01622925);
  ExpectClose(DclAirbrakeOutboardFlapsUp(35.0, 0.25, 5000.0), -0.024367124999999996);
  ExpectClose(DclAirbrakeOutboardFlapsUp(35.0, 0.25, 15000.0), -0.025210375);
  ExpectClose(DclAirbrakeOutboardFlapsUp(35.0, 0.35, 5000.0), -0.02193725);
  ExpectClose(DclAirbrakeOutboardFlapsUp(35.0, 0.35, 15000.0), -0.0235585);
  ExpectClose(DclAirbrakeOutboardFlapsUp(45.0, 0.25, 5000.0), -0.030323749999999997);
  ExpectClose(DclAirbrakeOutboardFlapsUp(45.0, 0.25, 15000.0), -0.031373125);
  ExpectClose(DclAirbrakeOutboardFlapsUp(45.0, 0.35, 5000.0), -0.027299625);
  ExpectClose(DclAirbrakeOutboardFlapsUp(45.0, 0.35, 15000.0), -0.029317249999999996);
  ExpectClose(DclAirbrakeOutboardFlapsUp(55.0, 0.25, 5000.0), -0.034475375);
  ExpectClose(DclAirbrakeOutboardFlapsUp(55.0, 0.25, 15000.0), -0.035668125);
  ExpectClose(DclAirbrakeOutboardFlapsUp(55.0, 0.35, 5000.0), -0.031037125);
  ExpectClose(DclAirbrakeOutboardFlapsUp(55.0, 0.35, 15000.0), -0.033330874999999996);
  ExpectClose(DclAirbrakeOutboardFlapsUp(-15.0, 0.35, 15000.0), -0.0);
  ExpectClose(DclAirbrakeOutboardFlapsUp(75.0, 0.35, 15000.0), -0.0349015);
  ExpectClose(DclAirbrakeOutboardFlapsUp(35.0, 0.15000000000000002, 15000.0), -0.02589875);
  ExpectClose(DclAirbrakeOutboardFlapsUp(35.0, 0.45, 15000.0), -0.022595);
  ExpectClose(DclAirbrakeOutboardFlapsUp(35.0, 0.35, -5000.0), -0.0210005);
  ExpectClose(DclAirbrakeOutboardFlapsUp(35.0, 0.35, 25000.0), -0.024243);
}

TEST(CheckPoints, DclAirbrakeFlapsDown) {
  using namespace b720::tables::aero;
  ExpectClose(DclAirbrakeFlapsDown(0.0, 30.0), -0.0);
  ExpectClose(DclAirbrakeFlapsDown(0.0, 40.0), -0.0);
  ExpectClose(DclAirbrakeFlapsDown(0.0, 50.0), -0.0);
  ExpectClose(DclAirbrakeFlapsDown(10.0, 30.0), -0.009);
  ExpectClose(DclAirbrakeFlapsDown(10.0, 40.0), -0.00936);
  ExpectClose(DclAirbrakeFlapsDown(10.0, 50.0), -0.00972);
  ExpectClose(DclAirbrakeFlapsDown(20.0, 30.0), -0.02625);
  ExpectClose(DclAirbrakeFlapsDown(20.0, 40.0), -0.0273);
  ExpectClose(DclAirbrakeFlapsDown(20.0, 50.0), -0.02835);
  ExpectClose(DclAirbrakeFlapsDown(30.0, 30.0), -0.0435);
  ExpectClose(DclAirbrakeFlapsDown(30.0, 40.0), -0.04524);
  ExpectClose(DclAirbrakeFlapsDown(30.0, 50.0), -0.04698);
  ExpectClose(DclAirbrakeFlapsDown(40.0, 30.0), -0.05775);
  ExpectClose(DclAirbrakeFlapsDown(40.0, 40.0), -0.06006);
  ExpectClose(DclAirbrakeFlapsDown(40.0, 50.0), -0.06237);
  ExpectClose(DclAirbrakeFlapsDown(50.0, 30.0), -0.06825);
  ExpectClose(DclAirbrakeFlapsDown(50.0, 40.0), -0.07098);
  ExpectClose(DclAirbrakeFlapsDown(50.0, 50.0), -0.07371);
  ExpectClose(DclAirbrakeFlapsDown(60.0, 30.0), -0.075);
  ExpectClose(DclAirbrakeFlapsDown(60.0, 40.0), -0.078);
  ExpectClose(DclAirbrakeFlapsDown(60.0, 50.0), -0.081);
  ExpectClose(DclAirbrakeFlapsDown(5.0, 35.0), -0.00459);
  ExpectClose(DclAirbrakeFlapsDown(5.0, 45.0), -0.00477);
  ExpectClose(DclAirbrakeFlapsDown(15.0, 35.0), -0.0179775);
  ExpectClose(DclAirbrakeFlapsDown(15.0, 45.0), -0.0186825);
  ExpectClose(DclAirbrakeFlapsDown(25.0, 35.0), -0.0355725);
  ExpectClose(DclAirbrakeFlapsDown(25.0, 45.0), -0.0369675);
  ExpectClose(DclAirbrakeFlapsDown(35.0, 35.0), -0.0516375);
  ExpectClose(DclAirbrakeFlapsDown(35.0, 45.0), -0.0536625);
  ExpectClose(DclAirbrakeFlapsDown(45.0, 35.0), -0.06426000000000001);
  ExpectClose(DclAirbrakeFlapsDown(45.0, 45.0), -0.06678);
  ExpectClose(DclAirbrakeFlapsDown(55.0, 35.0), -0.0730575);
  ExpectClose(DclAirbrakeFlapsDown(55.0, 45.0), -0.0759225);
  ExpectClose(DclAirbrakeFlapsDown(-15.0, 45.0), -0.0);
  ExpectClose(DclAirbrakeFlapsDown(75.0, 45.0), -0.0795);
  ExpectClose(DclAirbrakeFlapsDown(35.0, 25.0), -0.050625);
  ExpectClose(DclAirbrakeFlapsDown(35.0, 55.0), -0.054675);
}

TEST(CheckPoints, CmBasic) {
  using namespace b720::tables::aero;
  ExpectClose(CmBasic(-4.0, 0.0, 0.0), 0.164);
  ExpectClose(CmBasic(-4.0, 0.0, 1.0), 0.156);
  ExpectClose(CmBasic(-4.0, 20.0, 0.0), 0.112);
  ExpectClose(CmBasic(-4.0, 20.0, 1.0), 0.104);
  ExpectClose(CmBasic(-4.0, 30.0, 0.0), 0.08);
  ExpectClose(CmBasic(-4.0, 30.0, 1.0), 0.072);
  ExpectClose(CmBasic(-4.0, 40.0, 0.0), 0.052);
  ExpectClose(CmBasic(-4.0, 40.0, 1.0), 0.044);
  ExpectClose(CmBasic(-4.0, 50.0, 0.0), 0.026);
  ExpectClose(CmBasic(-4.0, 50.0, 1.0), 0.018);
  ExpectClose(CmBasic(0.0, 0.0, 0.0), 0.1);
  ExpectClose(CmBasic(0.0, 0.0, 1.0), 0.092);
  ExpectClose(CmBasic(0.0, 20.0, 0.0), 0.048);
  ExpectClose(CmBasic(0.0, 20.0, 1.0), 0.04);
  ExpectClose(CmBasic(0.0, 30.0, 0.0), 0.016);
  ExpectClose(CmBasic(0.0, 30.0, 1.0), 0.008);
  ExpectClose(CmBasic(0.0, 40.0, 0.0), -0.012);
  ExpectClose(CmBasic(0.0, 40.0, 1.0), -0.02);
  ExpectClose(CmBasic(0.0, 50.0, 0.0), -0.038);
  ExpectClose(CmBasic(0.0, 50.0, 1.0), -0.046);
  ExpectClose(CmBasic(4.0, 0.0, 0.0), 0.036);
  ExpectClose(CmBasic(4.0, 0.0, 1.0), 0.028);
  ExpectClose(CmBasic(4.0, 20.0, 0.0), -0.016);
  ExpectClose(CmBasic(4.0, 20.0, 1.0), -0.024);
  ExpectClose(CmBasic(4.0, 30.0, 0.0), -0.048);
  ExpectClose(CmBasic(4.0, 30.0, 1.0), -0.056);
  ExpectClose(CmBasic(4.0, 40.0, 0.0), -0.076);
  ExpectClose(CmBasic(4.0, 40.0, 1.0), -0.084);
  ExpectClose(CmBasic(4.0, 50.0, 0.0), -0.102);
  ExpectClose(CmBasic(4.0, 50.0, 1.0), -0.11);
  ExpectClose(CmBasic(8.0, 0.0, 0.0), -0.028);
  ExpectClose(CmBasic(8.0, 0.0, 1.0), -0.036);
  ExpectClose(CmBasic(8.0, 20.0, 0.0), -0.08);
  ExpectClose(CmBasic(8.0, 20.0, 1.0), -0.088);
  ExpectClose(CmBasic(8.0, 30.0, 0.0), -0.112);
  ExpectClose(CmBasic(8.0, 30.0, 1.0), -0.12);
  ExpectClose(CmBasic(8.0, 40.0, 0.0), -0.14);
  ExpectClose(CmBasic(8.0, 40.0, 1.0), -0.148);
  ExpectClose(CmBasic(8.0, 50.0, 0.0), -0.166);
  ExpectClose(CmBasic(8.0, 50.0, 1.0), -0.174);
  ExpectClose(CmBasic(10.0, 0.0, 0.0), -0.06);
  ExpectClose(CmBasic(10.0, 0.0, 1.0), -0.068);
  ExpectClose(CmBasic(10.0, 20.0, 0.0), -0.112);
  ExpectClose(CmBasic(10.0, 20.0, 1.0), -0.12);
  ExpectClose(CmBasic(10.0, 30.0, 0.0), -0.144);
  ExpectClose(CmBasic(10.0, 30.0, 1.0), -0.152);
  ExpectClose(CmBasic(10.0, 40.0, 0.0), -0.172);
  ExpectClose(CmBasic(10.0, 40.0, 1.0), -0.18);
  ExpectClose(CmBasic(10.0, 50.0, 0.0), -0.198);
  ExpectClose(CmBasic(10.0, 50.0, 1.0), -0.206);
  ExpectClose(CmBasic(12.0, 0.0, 0.0), -0.08);
  ExpectClose(CmBasic(12.0, 0.0, 1.0), -0.088);
  ExpectClose(CmBasic(12.0, 20.0, 0.0), -0.132);
  ExpectClose(CmBasic(12.0, 20.0, 1.0), -0.14);
  ExpectClose(CmBasic(12.0, 30.0, 0.0), -0.164);
  ExpectClose(CmBasic(12.0, 30.0, 1.0), -0.172);
  ExpectClose(CmBasic(12.0, 40.0, 0.0), -0.192);
  ExpectClose(CmBasic(12.0, 40.0, 1.0), -0.2);
  ExpectClose(CmBasic(12.0, 50.0, 0.0), -0.218);
  ExpectClose(CmBasic(12.0, 50.0, 1.0), -0.226);
  ExpectClose(CmBasic(14.0, 0.0, 0.0), -0.088);
  ExpectClose(CmBasic(14.0, 0.0, 1.0), -0.096);
  ExpectClose(CmBasic(14.0, 20.0, 0.0), -0.14);
  ExpectClose(CmBasic(14.0, 20.0, 1.0), -0.148);
  ExpectClose(CmBasic(14.0, 30.0, 0.0), -0.172);
  ExpectClose(CmBasic(14.0, 30.0, 1.0), -0.18);
  ExpectClose(CmBasic(14.0, 40.0, 0.0), -0.2);
  ExpectClose(CmBasic(14.0, 40.0, 1.0), -0.208);
  ExpectClose(CmBasic(14.0, 50.0, 0.0), -0.226);
  ExpectClose(CmBasic(14.0, 50.0, 1.0), -0.234);
  ExpectClose(CmBasic(16.0, 0.0, 0.0), -0.096);
  ExpectClose(CmBasic(16.0, 0.0, 1.0), -0.104);
  ExpectClose(CmBasic(16.0, 20.0, 0.0), -0.148);
  ExpectClose(CmBasic(16.0, 20.0, 1.0), -0.156);
  ExpectClose(CmBasic(16.0, 30.0, 0.0), -0.18);
  ExpectClose(CmBasic(16.0, 30.0, 1.0), -0.188);
  ExpectClose(CmBasic(16.0, 40.0, 0.0), -0.208);
  ExpectClose(CmBasic(16.0, 40.0, 1.0), -0.216);
  ExpectClose(CmBasic(16.0, 50.0, 0.0), -0.234);
  ExpectClose(CmBasic(16.0, 50.0, 1.0), -0.242);
  ExpectClose(CmBasic(-2.0, 10.0, 0.5), 0.10200000000000001);
  ExpectClose(CmBasic(-2.0, 25.0, 0.5), 0.06);
  ExpectClose(CmBasic(-2.0, 35.0, 0.5), 0.03);
  ExpectClose(CmBasic(-2.0, 45.0, 0.5), 0.0030000000000000027);
  ExpectClose(CmBasic(2.0, 10.0, 0.5), 0.038000000000000006);
  ExpectClose(CmBasic(2.0, 25.0, 0.5), -0.0040000000000000036);
  ExpectClose(CmBasic(2.0, 35.0, 0.5), -0.034);
  ExpectClose(CmBasic(2.0, 45.0, 0.5), -0.061);
  ExpectClose(CmBasic(6.0, 10.0, 0.5), -0.026);
  ExpectClose(CmBasic(6.0, 25.0, 0.5), -0.068);
  ExpectClose(CmBasic(6.0, 35.0, 0.5), -0.098);
  ExpectClose(CmBasic(6.0, 45.0, 0.5), -0.125);
  ExpectClose(CmBasic(9.0, 10.0, 0.5), -0.074);
  ExpectClose(CmBasic(9.0, 25.0, 0.5), -0.11599999999999999);
  ExpectClose(CmBasic(9.0, 35.0, 0.5), -0.146);
  ExpectClose(CmBasic(9.0, 45.0, 0.5), -0.173);
  ExpectClose(CmBasic(11.0, 10.0, 0.5), -0.1);
  ExpectClose(CmBasic(11.0, 25.0, 0.5), -0.14200000000000002);
  ExpectClose(CmBasic(11.0, 35.0, 0.5), -0.172);
  ExpectClose(CmBasic(11.0, 45.0, 0.5), -0.199);
  ExpectClose(CmBasic(13.0, 10.0, 0.5), -0.114);
  ExpectClose(CmBasic(13.0, 25.0, 0.5), -0.156);
  ExpectClose(CmBasic(13.0, 35.0, 0.5), -0.186);
  ExpectClose(CmBasic(13.0, 45.0, 0.5), -0.21300000000000002);
  ExpectClose(CmBasic(15.0, 10.0, 0.5), -0.122);
  ExpectClose(CmBasic(15.0, 25.0, 0.5), -0.16399999999999998);
  ExpectClose(CmBasic(15.0, 35.0, 0.5), -0.194);
  ExpectClose(CmBasic(15.0, 45.0, 0.5), -0.221);
  ExpectClose(CmBasic(-9.0, 35.0, 0.5), 0.14200000000000002);
  ExpectClose(CmBasic(21.0, 35.0, 0.5), -0.21800000000000008);
  ExpectClose(CmBasic(9.0, -12.5, 0.5), -0.048);
  ExpectClose(CmBasic(9.0, 62.5, 0.5), -0.186);
  ExpectClose(CmBasic(9.0, 35.0, -0.25), -0.142);
  ExpectClose(CmBasic(9.0, 35.0, 1.25), -0.15);
}

TEST(CheckPoints, Dcm0MachAltitude) {
  using namespace b720::tables::aero;
  ExpectClose(Dcm0MachAltitude(0.0, 0.0), 0.0);
  ExpectClose(Dcm0MachAltitude(0.5, 20000.0), 0.0);
  ExpectClose(Dcm0MachAltitude(0.25, 10000.0), 0.001875);
  ExpectClose(Dcm0MachAltitude(0.15, 6000.0), 0.0015749999999999998);
}

TEST(CheckPoints, DcmAlpha) {
  using namespace b720::tables::aero;
  ExpectClose(DcmAlpha(0.0, 0.0), -0.0018);
  ExpectClose(DcmAlpha(0.5, 20000.0), 0.004699999999999999);
  ExpectClose(DcmAlpha(0.25, 10000.0), 0.0026999999999999997);
  ExpectClose(DcmAlpha(0.15, 6000.0), 0.0011999999999999997);
}

TEST(CheckPoints, CmStabilizer) {
  using namespace b720::tables::aero;
  ExpectClose(CmStabilizer(0.0), -0.03065);
  ExpectClose(CmStabilizer(0.5), -0.02565);
  ExpectClose(CmStabilizer(0.25), -0.02815);
  ExpectClose(CmStabilizer(0.15), -0.02915);
}

TEST(CheckPoints, DcmElevator) {
  using namespace b720::tables::aero;
  ExpectClose(DcmElevator(-23.5, 60.0), 0.278466885261765);
  ExpectClose(DcmElevator(15.0, 400.0), -0.1498276613625);
  ExpectClose(DcmElevator(-4.25, 230.0), 0.05111126965235016);
  ExpectClose(DcmElevator(-11.950000000000001, 162.0), 0.14657853374587232);
}

TEST(CheckPoints, DcmCgShift) {
  using namespace b720::tables::aero;
  ExpectClose(DcmCgShift(0.0, 0.0, 0.0), -0.13);
  ExpectClose(DcmCgShift(0.5, 20000.0, 50.0), -0.7006000000000001);
  ExpectClose(DcmCgShift(0.25, 10000.0, 25.0), -0.490875);
  ExpectClose(DcmCgShift(0.15, 6000.0, 15.0), -0.37228516);
}

TEST(CheckPoints, DcmAlphaCgShift) {
  using namespace b720::tables::aero;
  ExpectClose(DcmAlphaCgShift(0.15, 0.0), -0.0862);
  ExpectClose(DcmAlphaCgShift(0.15, 10000.0), -0.0877);
  ExpectClose(DcmAlphaCgShift(0.15, 20000.0), -0.0885);
  ExpectClose(DcmAlphaCgShift(0.2, 0.0), -0.085);
  ExpectClose(DcmAlphaCgShift(0.2, 10000.0), -0.0866);
  ExpectClose(DcmAlphaCgShift(0.2, 20000.0), -0.088);
  ExpectClose(DcmAlphaCgShift(0.3, 0.0), -0.0805);
  ExpectClose(DcmAlphaCgShift(0.3, 10000.0), -0.0835);
  ExpectClose(DcmAlphaCgShift(0.3, 20000.0), -0.086);
  ExpectClose(DcmAlphaCgShift(0.4, 0.0), -0.0756);
  ExpectClose(DcmAlphaCgShift(0.4, 10000.0), -0.08);
  ExpectClose(DcmAlphaCgShift(0.4, 20000.0), -0.084);
  ExpectClose(DcmAlphaCgShift(0.175, 5000.0), -0.08637500000000001);
  ExpectClose(DcmAlphaCgShift(0.175, 15000.0), -0.0877);
  ExpectClose(DcmAlphaCgShift(0.25, 5000.0), -0.0839);
  ExpectClose(DcmAlphaCgShift(0.25, 15000.0), -0.08602499999999999);
  ExpectClose(DcmAlphaCgShift(0.35, 5000.0), -0.0799);
  ExpectClose(DcmAlphaCgShift(0.35, 15000.0), -0.083375);
  ExpectClose(DcmAlphaCgShift(0.0875, 15000.0), -0.0881);
  ExpectClose(DcmAlphaCgShift(0.4625, 15000.0), -0.082);
  ExpectClose(DcmAlphaCgShift(0.25, -5000.0), -0.08275);
  ExpectClose(DcmAlphaCgShift(0.25, 25000.0), -0.087);
}

TEST(CheckPoints, DcmGroundEffect) {
  using namespace b720::tables::aero;
  ExpectClose(DcmGroundEffect(0.0, 0.0), 0.0);
  ExpectClose(DcmGroundEffect(1.0, 2.0), -0.09224000000000002);
  ExpectClose(DcmGroundEffect(0.5, 1.0), -0.04024000000000001);
  ExpectClose(DcmGroundEffect(0.3, 0.6), -0.015213119999999998);
}

TEST(CheckPoints, DcmAirbrakeInboardFlapsUp) {
  using namespace b720::tables::aero;
  ExpectClose(DcmAirbrakeInboardFlapsUp(0.0, 0.2, 0.0), -0.0);
  ExpectClose(DcmAirbrakeInboardFlapsUp(0.0, 0.2, 10000.0), -0.0);
  ExpectClose(DcmAirbrakeInboardFlapsUp(0.0, 0.2, 20000.0), -0.0);
  ExpectClose(DcmAirbrakeInboardFlapsUp(0.0, 0.3, 0.0), -0.0);
  ExpectClose(DcmAirbrakeInboardFlapsUp(0.0, 0.3, 10000.0), -0.0);
  ExpectClose(DcmAirbrakeInboardFlapsUp(0.0, 0.3, 20000.0), -0.0);
  ExpectClose(DcmAirbrakeInboardFlapsUp(0.0, 0.4, 0.0), -0.0);
  ExpectClose(DcmAirbrakeInboardFlapsUp(0.0, 0.4, 10000.0), -0.0);
  ExpectClose(DcmAirbrakeInboardFlapsUp(0.0, 0.4, 20000.0), -0.0);
  ExpectClose(DcmAirbrakeInboardFlapsUp(10.0, 0.2, 0.0), -0.003344);
  ExpectClose(DcmAirbrakeInboardFlapsUp(10.0, 0.2, 10000.0), -0.003424);
  ExpectClose(DcmAirbrakeInboardFlapsUp(10.0, 0.2, 20000.0), -0.003482);
  ExpectClose(DcmAirbrakeInboardFlapsUp(10.0, 0.3, 0.0), -0.003024);
  ExpectClose(DcmAirbrakeInboardFlapsUp(10.0, 0.3, 10000.0), -0.003204);
  ExpectClose(DcmAirbrakeInboardFlapsUp(10.0, 0.3, 20000.0), -0.003335);
  ExpectClose(DcmAirbrakeInboardFlapsUp(10.0, 0.4, 0.0), -0.002576);
  ExpectClose(DcmAirbrakeInboardFlapsUp(10.0, 0.4, 10000.0), -0.002896);
  ExpectClose(DcmAirbrakeInboardFlapsUp(10.0, 0.4, 20000.0), -0.003129);
  ExpectClose(DcmAirbrakeInboardFlapsUp(20.0, 0.2, 0.0), -0.009753);
  ExpectClose(DcmAirbrakeInboardFlapsUp(20.0, 0.2, 10000.0), -0.009987);
  ExpectClose(DcmAirbrakeInboardFlapsUp(20.0, 0.2, 20000.0), -0.010157);
  ExpectClose(DcmAirbrakeInboardFlapsUp(20.0, 0.3, 0.0), -0.00882);
  ExpectClose(DcmAirbrakeInboardFlapsUp(20.0, 0.3, 10000.0), -0.009345);
  ExpectClose(DcmAirbrakeInboardFlapsUp(20.0, 0.3, 20000.0), -0.009728);
  ExpectClose(DcmAirbrakeInboardFlapsUp(20.0, 0.4, 0.0), -0.007514);
  ExpectClose(DcmAirbrakeInboardFlapsUp(20.0, 0.4, 10000.0), -0.008446);
  ExpectClose(DcmAirbrakeInboardFlapsUp(20.0, 0.4, 20000.0), -0.009128);
  ExpectClose(DcmAirbrakeInboardFlapsUp(30.0, 0.2, 0.0), -0.016163);
  ExpectClose(DcmAirbrakeInboardFlapsUp(30.0, 0.2, 10000.0), -0.016549);
  ExpectClose(DcmAirbrakeInboardFlapsUp(30.0, 0.2, 20000.0), -0.016831);
  ExpectClose(DcmAirbrakeInboardFlapsUp(30.0, 0.3, 0.0), -0.014616);
  ExpectClose(DcmAirbrakeInboardFlapsUp(30.0, 0.3, 10000.0), -0.015486);
  ExpectClose(DcmAirbrakeInboardFlapsUp(30.0, 0.3, 20000.0), -0.016121);
  ExpectClose(DcmAirbrakeInboardFlapsUp(30.0, 0.4, 0.0), -0.012451);
  ExpectClose(DcmAirbrakeInboardFlapsUp(30.0, 0.4, 10000.0), -0.013997);
  ExpectClose(DcmAirbrakeInboardFlapsUp(30.0, 0.4, 20000.0), -0.015126);
  ExpectClose(DcmAirbrakeInboardFlapsUp(40.0, 0.2, 0.0), -0.021458);
  ExpectClose(DcmAirbrakeInboardFlapsUp(40.0, 0.2, 10000.0), -0.02197);
  ExpectClose(DcmAirbrakeInboardFlapsUp(40.0, 0.2, 20000.0), -0.022345);
  ExpectClose(DcmAirbrakeInboardFlapsUp(40.0, 0.3, 0.0), -0.019404);
  ExpectClose(DcmAirbrakeInboardFlapsUp(40.0, 0.3, 10000.0), -0.020559);
  ExpectClose(DcmAirbrakeInboardFlapsUp(40.0, 0.3, 20000.0), -0.021402);
  ExpectClose(DcmAirbrakeInboardFlapsUp(40.0, 0.4, 0.0), -0.01653);
  ExpectClose(DcmAirbrakeInboardFlapsUp(40.0, 0.4, 10000.0), -0.018582);
  ExpectClose(DcmAirbrakeInboardFlapsUp(40.0, 0.4, 20000.0), -0.020081);
  ExpectClose(DcmAirbrakeInboardFlapsUp(50.0, 0.2, 0.0), -0.025359);
  ExpectClose(DcmAirbrakeInboardFlapsUp(50.0, 0.2, 10000.0), -0.025965);
  ExpectClose(DcmAirbrakeInboardFlapsUp(50.0, 0.2, 20000.0), -0.026408);
  ExpectClose(DcmAirbrakeInboardFlapsUp(50.0, 0.3, 0.0), -0.022932);
  ExpectClose(DcmAirbrakeInboardFlapsUp(50.0, 0.3, 10000.0), -0.024296);
  ExpectClose(DcmAirbrakeInboardFlapsUp(50.0, 0.3, 20000.0), -0.025293);
  ExpectClose(DcmAirbrakeInboardFlapsUp(50.0, 0.4, 0.0), -0.019535);
  ExpectClose(DcmAirbrakeInboardFlapsUp(50.0, 0.4, 10000.0), -0.02196);
  ExpectClose(DcmAirbrakeInboardFlapsUp(50.0, 0.4, 20000.0), -0.023732);
  ExpectClose(DcmAirbrakeInboardFlapsUp(60.0, 0.2, 0.0), -0.027867);
  ExpectClose(DcmAirbrakeInboardFlapsUp(60.0, 0.2, 10000.0), -0.028533);
  ExpectClose(DcmAirbrakeInboardFlapsUp(60.0, 0.2, 20000.0), -0.02902);
  ExpectClose(DcmAirbrakeInboardFlapsUp(60.0, 0.3, 0.0), -0.0252);
  ExpectClose(DcmAirbrakeInboardFlapsUp(60.0, 0.3, 10000.0), -0.026699);
  ExpectClose(DcmAirbrakeInboardFlapsUp(60.0, 0.3, 20000.0), -0.027794);
  ExpectClose(DcmAirbrakeInboardFlapsUp(60.0, 0.4, 0.0), -0.021467);
  ExpectClose(DcmAirbrakeInboardFlapsUp(60.0, 0.4, 10000.0), -0.024132);
  ExpectClose(DcmAirbrakeInboardFlapsUp(60.0, 0.4, 20000.0), -0.026079);
  ExpectClose(DcmAirbrakeInboardFlapsUp(5.0, 0.25, 5000.0), -0.0016245);
  ExpectClose(DcmAirbrakeInboardFlapsUp(5.0, 0.25, 15000.0), -0.0016806249999999998);
  ExpectClose(DcmAirbrakeInboardFlapsUp(5.0, 0.35, 5000.0), -0.0014624999999999998);
  ExpectClose(DcmAirbrakeInboardFlapsUp(5.0, 0.35, 15000.0), -0.0015704999999999998);
  ExpectClose(DcmAirbrakeInboardFlapsUp(15.0, 0.25, 5000.0), -0.006362625);
  ExpectClose(DcmAirbrakeInboardFlapsUp(15.0, 0.25, 15000.0), -0.00658275);
  ExpectClose(DcmAirbrakeInboardFlapsUp(15.0, 0.35, 5000.0), -0.005728125000000001);
  ExpectClose(DcmAirbrakeInboardFlapsUp(15.0, 0.35, 15000.0), -0.006151375);
  ExpectClose(DcmAirbrakeInboardFlapsUp(25.0, 0.25, 5000.0), -0.012589875);
  ExpectClose(DcmAirbrakeInboardFlapsUp(25.0, 0.25, 15000.0), -0.013025499999999999);
  ExpectClose(DcmAirbrakeInboardFlapsUp(25.0, 0.35, 5000.0), -0.011334375);
  ExpectClose(DcmAirbrakeInboardFlapsUp(25.0, 0.35, 15000.0), -0.012172124999999999);
  ExpectClose(DcmAirbrakeInboardFlapsUp(35.0, 0.25, 5000.0), -0.018275625);
  ExpectClose(DcmAirbrakeInboardFlapsUp(35.0, 0.25, 15000.0), -0.018907874999999998);
  ExpectClose(DcmAirbrakeInboardFlapsUp(35.0, 0.35, 5000.0), -0.016453125);
  ExpectClose(DcmAirbrakeInboardFlapsUp(35.0, 0.35, 15000.0), -0.017669249999999997);
  ExpectClose(DcmAirbrakeInboardFlapsUp(45.0, 0.25, 5000.0), -0.022742875);
  ExpectClose(DcmAirbrakeInboardFlapsUp(45.0, 0.25, 15000.0), -0.02352975);
  ExpectClose(DcmAirbrakeInboardFlapsUp(45.0, 0.35, 5000.0), -0.02047475);
  ExpectClose(DcmAirbrakeInboardFlapsUp(45.0, 0.35, 15000.0), -0.021988124999999997);
  ExpectClose(DcmAirbrakeInboardFlapsUp(55.0, 0.25, 5000.0), -0.025856375);
  ExpectClose(DcmAirbrakeInboardFlapsUp(55.0, 0.25, 15000.0), -0.026751);
  ExpectClose(DcmAirbrakeInboardFlapsUp(55.0, 0.35, 5000.0), -0.023277625000000003);
  ExpectClose(DcmAirbrakeInboardFlapsUp(55.0, 0.35, 15000.0), -0.024998124999999996);
  ExpectClose(DcmAirbrakeInboardFlapsUp(-15.0, 0.35, 15000.0), -0.0);
  ExpectClose(DcmAirbrakeInboardFlapsUp(75.0, 0.35, 15000.0), -0.026175999999999998);
  ExpectClose(DcmAirbrakeInboardFlapsUp(35.0, 0.15000000000000002, 15000.0), -0.01942375);
  ExpectClose(DcmAirbrakeInboardFlapsUp(35.0, 0.45, 15000.0), -0.016946500000000003);
  ExpectClose(DcmAirbrakeInboardFlapsUp(35.0, 0.35, -5000.0), -0.01575025);
  ExpectClose(DcmAirbrakeInboardFlapsUp(35.0, 0.35, 25000.0), -0.0181825);
}

TEST(CheckPoints, DcmAirbrakeOutboardFlapsUp) {
  using namespace b720::tables::aero;
  ExpectClose(DcmAirbrakeOutboardFlapsUp(0.0, 0.2, 0.0), 0.0);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(0.0, 0.2, 10000.0), 0.0);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(0.0, 0.2, 20000.0), 0.0);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(0.0, 0.3, 0.0), 0.0);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(0.0, 0.3, 10000.0), 0.0);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(0.0, 0.3, 20000.0), 0.0);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(0.0, 0.4, 0.0), 0.0);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(0.0, 0.4, 10000.0), 0.0);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(0.0, 0.4, 20000.0), 0.0);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(10.0, 0.2, 0.0), 0.001338);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(10.0, 0.2, 10000.0), 0.00137);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(10.0, 0.2, 20000.0), 0.001393);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(10.0, 0.3, 0.0), 0.00121);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(10.0, 0.3, 10000.0), 0.001282);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(10.0, 0.3, 20000.0), 0.001334);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(10.0, 0.4, 0.0), 0.00103);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(10.0, 0.4, 10000.0), 0.001158);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(10.0, 0.4, 20000.0), 0.001252);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(20.0, 0.2, 0.0), 0.003901);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(20.0, 0.2, 10000.0), 0.003995);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(20.0, 0.2, 20000.0), 0.004063);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(20.0, 0.3, 0.0), 0.003528);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(20.0, 0.3, 10000.0), 0.003738);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(20.0, 0.3, 20000.0), 0.003891);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(20.0, 0.4, 0.0), 0.003005);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(20.0, 0.4, 10000.0), 0.003378);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(20.0, 0.4, 20000.0), 0.003651);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(30.0, 0.2, 0.0), 0.006465);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(30.0, 0.2, 10000.0), 0.00662);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(30.0, 0.2, 20000.0), 0.006733);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(30.0, 0.3, 0.0), 0.005847);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(30.0, 0.3, 10000.0), 0.006194);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(30.0, 0.3, 20000.0), 0.006448);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(30.0, 0.4, 0.0), 0.00498);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(30.0, 0.4, 10000.0), 0.005599);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(30.0, 0.4, 20000.0), 0.00605);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(40.0, 0.2, 0.0), 0.008583);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(40.0, 0.2, 10000.0), 0.008788);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(40.0, 0.2, 20000.0), 0.008938);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(40.0, 0.3, 0.0), 0.007762);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(40.0, 0.3, 10000.0), 0.008223);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(40.0, 0.3, 20000.0), 0.008561);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(40.0, 0.4, 0.0), 0.006612);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(40.0, 0.4, 10000.0), 0.007433);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(40.0, 0.4, 20000.0), 0.008032);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(50.0, 0.2, 0.0), 0.010143);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(50.0, 0.2, 10000.0), 0.010386);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(50.0, 0.2, 20000.0), 0.010563);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(50.0, 0.3, 0.0), 0.009173);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(50.0, 0.3, 10000.0), 0.009719);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(50.0, 0.3, 20000.0), 0.010117);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(50.0, 0.4, 0.0), 0.007814);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(50.0, 0.4, 10000.0), 0.008784);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(50.0, 0.4, 20000.0), 0.009493);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(60.0, 0.2, 0.0), 0.011147);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(60.0, 0.2, 10000.0), 0.011413);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(60.0, 0.2, 20000.0), 0.011608);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(60.0, 0.3, 0.0), 0.01008);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(60.0, 0.3, 10000.0), 0.01068);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(60.0, 0.3, 20000.0), 0.011118);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(60.0, 0.4, 0.0), 0.008587);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(60.0, 0.4, 10000.0), 0.009653);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(60.0, 0.4, 20000.0), 0.010432);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(5.0, 0.25, 5000.0), 0.00065);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(5.0, 0.25, 15000.0), 0.000672375);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(5.0, 0.35, 5000.0), 0.000585);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(5.0, 0.35, 15000.0), 0.0006282499999999999);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(15.0, 0.25, 5000.0), 0.0025452499999999998);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(15.0, 0.25, 15000.0), 0.00263325);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(15.0, 0.35, 5000.0), 0.0022911249999999998);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(15.0, 0.35, 15000.0), 0.0024605);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(25.0, 0.25, 5000.0), 0.005036);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(25.0, 0.25, 15000.0), 0.00521025);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(25.0, 0.35, 5000.0), 0.004533625);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(25.0, 0.35, 15000.0), 0.004868625);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(35.0, 0.25, 5000.0), 0.007310249999999999);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(35.0, 0.25, 15000.0), 0.007563125);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(35.0, 0.35, 5000.0), 0.00658125);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(35.0, 0.35, 15000.0), 0.0070675);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(45.0, 0.25, 5000.0), 0.009097125);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(45.0, 0.25, 15000.0), 0.009411875);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(45.0, 0.35, 5000.0), 0.00819);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(45.0, 0.35, 15000.0), 0.008795250000000001);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(55.0, 0.25, 5000.0), 0.010342625);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(55.0, 0.25, 15000.0), 0.0107005);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(55.0, 0.35, 5000.0), 0.00931125);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(55.0, 0.35, 15000.0), 0.0099995);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(-15.0, 0.35, 15000.0), 0.0);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(75.0, 0.35, 15000.0), 0.01047075);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(35.0, 0.15000000000000002, 15000.0), 0.00776975);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(35.0, 0.45, 15000.0), 0.0067785);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(35.0, 0.35, -5000.0), 0.00630025);
  ExpectClose(DcmAirbrakeOutboardFlapsUp(35.0, 0.35, 25000.0), 0.007272749999999999);
}

TEST(CheckPoints, DcmAirbrakeFlapsDown) {
  using namespace b720::tables::aero;
  ExpectClose(DcmAirbrakeFlapsDown(0.0), -0.0);
  ExpectClose(DcmAirbrakeFlapsDown(10.0), -0.0024);
  ExpectClose(DcmAirbrakeFlapsDown(20.0), -0.007);
  ExpectClose(DcmAirbrakeFlapsDown(30.0), -0.0116);
  ExpectClose(DcmAirbrakeFlapsDown(40.0), -0.0154);
  ExpectClose(DcmAirbrakeFlapsDown(50.0), -0.0182);
  ExpectClose(DcmAirbrakeFlapsDown(60.0), -0.02);
  ExpectClose(DcmAirbrakeFlapsDown(5.0), -0.0012);
  ExpectClose(DcmAirbrakeFlapsDown(15.0), -0.0047);
  ExpectClose(DcmAirbrakeFlapsDown(25.0), -0.0093);
  ExpectClose(DcmAirbrakeFlapsDown(35.0), -0.0135);
  ExpectClose(DcmAirbrakeFlapsDown(45.0), -0.016800000000000002);
  ExpectClose(DcmAirbrakeFlapsDown(55.0), -0.0191);
  ExpectClose(DcmAirbrakeFlapsDown(-15.0), -0.0);
  ExpectClose(DcmAirbrakeFlapsDown(75.0), -0.02);
}

TEST(CheckPoints, DcmGear) {
  using namespace b720::tables::aero;
  ExpectClose(DcmGear(0.0), 0.014);
  ExpectClose(DcmGear(50.0), -0.0009999999999999992);
  ExpectClose(DcmGear(25.0), 0.006500000000000001);
  ExpectClose(DcmGear(15.0), 0.009500000000000001);
}

TEST(CheckPoints, CmAlphaDot) {
  using namespace b720::tables::aero;
  ExpectClose(CmAlphaDot(0.0, 0.0), -0.096);
  ExpectClose(CmAlphaDot(0.5, 20000.0), -0.096);
  ExpectClose(CmAlphaDot(0.25, 10000.0), -0.091);
  ExpectClose(CmAlphaDot(0.15, 6000.0), -0.0918);
}

TEST(CheckPoints, CmThetaDot) {
  using namespace b720::tables::aero;
  ExpectClose(CmThetaDot(0.0, 0.0), -0.25);
  ExpectClose(CmThetaDot(0.5, 20000.0), -0.23);
  ExpectClose(CmThetaDot(0.25, 10000.0), -0.23199999999999998);
  ExpectClose(CmThetaDot(0.15, 6000.0), -0.23728);
}

TEST(CheckPoints, DcmThrust) {
  using namespace b720::tables::aero;
  ExpectClose(DcmThrust(0.0, 0.0, 0.0, 0.0, 60.0), 0.0);
  ExpectClose(DcmThrust(20000.0, 20000.0, 20000.0, 20000.0, 400.0), 0.019575);
  ExpectClose(DcmThrust(10000.0, 10000.0, 10000.0, 10000.0, 230.0), 0.029603024574669186);
  ExpectClose(DcmThrust(6000.0, 6000.0, 6000.0, 6000.0, 162.0), 0.03580246913580246);
}

TEST(CheckPoints, ClSideslip) {
  using namespace b720::tables::aero;
  ExpectClose(ClSideslip(-20.0, 0.0, 0.0), 0.017307);
  ExpectClose(ClSideslip(-20.0, 0.0, 30.0), 0.015749);
  ExpectClose(ClSideslip(-20.0, 0.0, 50.0), 0.014711);
  ExpectClose(ClSideslip(-20.0, 0.4, 0.0), 0.028635);
  ExpectClose(ClSideslip(-20.0, 0.4, 30.0), 0.026058);
  ExpectClose(ClSideslip(-20.0, 0.4, 50.0), 0.02434);
  ExpectClose(ClSideslip(-20.0, 0.8, 0.0), 0.039963);
  ExpectClose(ClSideslip(-20.0, 0.8, 30.0), 0.036366);
  ExpectClose(ClSideslip(-20.0, 0.8, 50.0), 0.033968);
  ExpectClose(ClSideslip(-20.0, 1.2, 0.0), 0.051291);
  ExpectClose(ClSideslip(-20.0, 1.2, 30.0), 0.046675);
  ExpectClose(ClSideslip(-20.0, 1.2, 50.0), 0.043597);
  ExpectClose(ClSideslip(-20.0, 1.6, 0.0), 0.062619);
  ExpectClose(ClSideslip(-20.0, 1.6, 30.0), 0.056983);
  ExpectClose(ClSideslip(-20.0, 1.6, 50.0), 0.053226);
  ExpectClose(ClSideslip(-15.0, 0.0, 0.0), 0.01452);
  ExpectClose(ClSideslip(-15.0, 0.0, 30.0), 0.013213);
  ExpectClose(ClSideslip(-15.0, 0.0, 50.0), 0.012342);
  ExpectClose(ClSideslip(-15.0, 0.4, 0.0), 0.024024);
  ExpectClose(ClSideslip(-15.0, 0.4, 30.0), 0.021862);
  ExpectClose(ClSideslip(-15.0, 0.4, 50.0), 0.02042);
  ExpectClose(ClSideslip(-15.0, 0.8, 0.0), 0.033528);
  ExpectClose(ClSideslip(-15.0, 0.8, 30.0), 0.03051);
  ExpectClose(ClSideslip(-15.0, 0.8, 50.0), 0.028499);
  ExpectClose(ClSideslip(-15.0, 1.2, 0.0), 0.043032);
  ExpectClose(ClSideslip(-15.0, 1.2, 30.0), 0.039159);
  ExpectClose(ClSideslip(-15.0, 1.2, 50.0), 0.036577);
  ExpectClose(ClSideslip(-15.0, 1.6, 0.0), 0.052536);
  ExpectClose(ClSideslip(-15.0, 1.6, 30.0), 0.047808);
  ExpectClose(ClSideslip(-15.0, 1.6, 50.0), 0.044656);
  ExpectClose(ClSideslip(-10.0, 0.0, 0.0), 0.010413);
  ExpectClose(ClSideslip(-10.0, 0.0, 30.0), 0.009476);
  ExpectClose(ClSideslip(-10.0, 0.0, 50.0), 0.008851);
  ExpectClose(ClSideslip(-10.0, 0.4, 0.0), 0.017229);
  ExpectClose(ClSideslip(-10.0, 0.4, 30.0), 0.015679);
  ExpectClose(ClSideslip(-10.0, 0.4, 50.0), 0.014645);
  ExpectClose(ClSideslip(-10.0, 0.8, 0.0), 0.024045);
  ExpectClose(ClSideslip(-10.0, 0.8, 30.0), 0.021881);
  ExpectClose(ClSideslip(-10.0, 0.8, 50.0), 0.020438);
  ExpectClose(ClSideslip(-10.0, 1.2, 0.0), 0.030861);
  ExpectClose(ClSideslip(-10.0, 1.2, 30.0), 0.028084);
  ExpectClose(ClSideslip(-10.0, 1.2, 50.0), 0.026232);
  ExpectClose(ClSideslip(-10.0, 1.6, 0.0), 0.037677);
  ExpectClose(ClSideslip(-10.0, 1.6, 30.0), 0.034286);
  ExpectClose(ClSideslip(-10.0, 1.6, 50.0), 0.032026);
  ExpectClose(ClSideslip(-5.0, 0.0, 0.0), 0.005427);
  ExpectClose(ClSideslip(-5.0, 0.0, 30.0), 0.004938);
  ExpectClose(ClSideslip(-5.0, 0.0, 50.0), 0.004613);
  ExpectClose(ClSideslip(-5.0, 0.4, 0.0), 0.008979);
  ExpectClose(ClSideslip(-5.0, 0.4, 30.0), 0.008171);
  ExpectClose(ClSideslip(-5.0, 0.4, 50.0), 0.007632);
  ExpectClose(ClSideslip(-5.0, 0.8, 0.0), 0.012531);
  ExpectClose(ClSideslip(-5.0, 0.8, 30.0), 0.011403);
  ExpectClose(ClSideslip(-5.0, 0.8, 50.0), 0.010651);
  ExpectClose(ClSideslip(-5.0, 1.2, 0.0), 0.016083);
  ExpectClose(ClSideslip(-5.0, 1.2, 30.0), 0.014635);
  ExpectClose(ClSideslip(-5.0, 1.2, 50.0), 0.01367);
  ExpectClose(ClSideslip(-5.0, 1.6, 0.0), 0.019635);
  ExpectClose(ClSideslip(-5.0, 1.6, 30.0), 0.017868);
  ExpectClose(ClSideslip(-5.0, 1.6, 50.0), 0.016689);
  ExpectClose(ClSideslip(0.0, 0.0, 0.0), -0.0);
  ExpectClose(ClSideslip(0.0, 0.0, 30.0), -0.0);
  ExpectClose(ClSideslip(0.0, 0.0, 50.0), -0.0);
  ExpectClose(ClSideslip(0.0, 0.4, 0.0), -0.0);
  ExpectClose(ClSideslip(0.0, 0.4, 30.0), -0.0);
  ExpectClose(ClSideslip(0.0, 0.4, 50.0), -0.0);
  ExpectClose(ClSideslip(0.0, 0.8, 0.0), -0.0);
  ExpectClose(ClSideslip(0.0, 0.8, 30.0), -0.0);
  ExpectClose(ClSideslip(0.0, 0.8, 50.0), -0.0);
  ExpectClose(ClSideslip(0.0, 1.2, 0.0), -0.0);
  ExpectClose(ClSideslip(0.0, 1.2, 30.0), -0.0);
  ExpectClose(ClSideslip(0.0, 1.2, 50.0), -0.0);
  ExpectClose(ClSideslip(0.0, 1.6, 0.0), -0.0);
  ExpectClose(ClSideslip(0.0, 1.6, 30.0), -0.0);
  ExpectClose(ClSideslip(0.0, 1.6, 50.0), -0.0);
  ExpectClose(ClSideslip(5.0, 0.0, 0.0), -0.005427);
  ExpectClose(ClSideslip(5.0, 0.0, 30.0), -0.004938);
  ExpectClose(ClSideslip(5.0, 0.0, 50.0), -0.004613);
  ExpectClose(ClSideslip(5.0, 0.4, 0.0), -0.008979);
  ExpectClose(ClSideslip(5.0, 0.4, 30.0), -0.008171);
  ExpectClose(ClSideslip(5.0, 0.4, 50.0), -0.007632);
  ExpectClose(ClSideslip(5.0, 0.8, 0.0), -0.012531);
  ExpectClose(ClSideslip(5.0, 0.8, 30.0), -0.011403);
  ExpectClose(ClSideslip(5.0, 0.8, 50.0), -0.010651);
  ExpectClose(ClSideslip(5.0, 1.2, 0.0), -0.016083);
  ExpectClose(ClSideslip(5.0, 1.2, 30.0), -0.014635);
  ExpectClose(ClSideslip(5.0, 1.2, 50.0), -0.01367);
  ExpectClose(ClSideslip(5.0, 1.6, 0.0), -0.019635);
  ExpectClose(ClSideslip(5.0, 1.6, 30.0), -0.017868);
  ExpectClose(ClSideslip(5.0, 1.6, 50.0), -0.016689);
  ExpectClose(ClSideslip(10.0, 0.0, 0.0), -0.010413);
  ExpectClose(ClSideslip(10.0, 0.0, 30.0), -0.009476);
  ExpectClose(ClSideslip(10.0, 0.0, 50.0), -0.008851);
  ExpectClose(ClSideslip(10.0, 0.4, 0.0), -0.017229);
  ExpectClose(ClSideslip(10.0, 0.4, 30.0), -0.015679);
  ExpectClose(ClSideslip(10.0, 0.4, 50.0), -0.014645);
  ExpectClose(ClSideslip(10.0, 0.8, 0.0), -0.024045);
  ExpectClose(ClSideslip(10.0, 0.8, 30.0), -0.021881);
  ExpectClose(ClSideslip(10.0, 0.8, 50.0), -0.020438);
  ExpectClose(ClSideslip(10.0, 1.2, 0.0), -0.030861);
  ExpectClose(ClSideslip(10.0, 1.2, 30.0), -0.028084);
  ExpectClose(ClSideslip(10.0, 1.2, 50.0), -0.026232);
  ExpectClose(ClSideslip(10.0, 1.6, 0.0), -0.037677);
  ExpectClose(ClSideslip(10.0, 1.6, 30.0), -0.034286);
  ExpectClose(ClSideslip(10.0, 1.6, 50.0), -0.032026);
  ExpectClose(ClSideslip(15.0, 0.0, 0.0), -0.01452);
  ExpectClose(ClSideslip(15.0, 0.0, 30.0), -0.013213);
  ExpectClose(ClSideslip(15.0, 0.0, 50.0), -0.012342);
  ExpectClose(ClSideslip(15.0, 0.4, 0.0), -0.024024);
  ExpectClose(ClSideslip(15.0, 0.4, 30.0), -0.021862);
  ExpectClose(ClSideslip(15.0, 0.4, 50.0), -0.02042);
  ExpectClose(ClSideslip(15.0, 0.8, 0.0), -0.033528);
  ExpectClose(ClSideslip(15.0, 0.8, 30.0), -0.03051);
  ExpectClose(ClSideslip(15.0, 0.8, 50.0), -0.028499);
  ExpectClose(ClSideslip(15.0, 1.2, 0.0), -0.043032);
  ExpectClose(ClSideslip(15.0, 1.2, 30.0), -0.039159);
  ExpectClose(ClSideslip(15.0, 1.2, 50.0), -0.036577);
  ExpectClose(ClSideslip(15.0, 1.6, 0.0), -0.052536);
  ExpectClose(ClSideslip(15.0, 1.6, 30.0), -0.047808);
  ExpectClose(ClSideslip(15.0, 1.6, 50.0), -0.044656);
  ExpectClose(ClSideslip(20.0, 0.0, 0.0), -0.017307);
  ExpectClose(ClSideslip(20.0, 0.0, 30.0), -0.015749);
  ExpectClose(ClSideslip(20.0, 0.0, 50.0), -0.014711);
  ExpectClose(ClSideslip(20.0, 0.4, 0.0), -0.028635);
  ExpectClose(ClSideslip(20.0, 0.4, 30.0), -0.026058);
  ExpectClose(ClSideslip(20.0, 0.4, 50.0), -0.02434);
  ExpectClose(ClSideslip(20.0, 0.8, 0.0), -0.039963);
  ExpectClose(ClSideslip(20.0, 0.8, 30.0), -0.036366);
  ExpectClose(ClSideslip(20.0, 0.8, 50.0), -0.033968);
  ExpectClose(ClSideslip(20.0, 1.2, 0.0), -0.051291);
  ExpectClose(ClSideslip(20.0, 1.2, 30.0), -0.046675);
  ExpectClose(ClSideslip(20.0, 1.2, 50.0), -0.043597);
  ExpectClose(ClSideslip(20.0, 1.6, 0.0), -0.062619);
  ExpectClose(ClSideslip(20.0, 1.6, 30.0), -0.056983);
  ExpectClose(ClSideslip(20.0, 1.6, 50.0), -0.053226);
  ExpectClose(ClSideslip(-17.5, 0.2, 15.0), 0.020171);
  ExpectClose(ClSideslip(-17.5, 0.2, 40.0), 0.018586875000000003);
  ExpectClose(ClSideslip(-17.5, 0.6000000000000001, 15.0), 0.030118250000000003);
  ExpectClose(ClSideslip(-17.5, 0.6000000000000001, 40.0), 0.027752875000000003);
  ExpectClose(ClSideslip(-17.5, 1.0, 15.0), 0.040065500000000004);
  ExpectClose(ClSideslip(-17.5, 1.0, 40.0), 0.036918875000000004);
  ExpectClose(ClSideslip(-17.5, 1.4, 15.0), 0.050012875);
  ExpectClose(ClSideslip(-17.5, 1.4, 40.0), 0.04608512499999999);
  ExpectClose(ClSideslip(-12.5, 0.2, 15.0), 0.015801999999999997);
  ExpectClose(ClSideslip(-12.5, 0.2, 40.0), 0.014561000000000001);
  ExpectClose(ClSideslip(-12.5, 0.6000000000000001, 15.0), 0.023594749999999998);
  ExpectClose(ClSideslip(-12.5, 0.6000000000000001, 40.0), 0.02174175);
  ExpectClose(ClSideslip(-12.5, 1.0, 15.0), 0.0313875);
  ExpectClose(ClSideslip(-12.5, 1.0, 40.0), 0.0289225);
  ExpectClose(ClSideslip(-12.5, 1.4, 15.0), 0.039180374999999996);
  ExpectClose(ClSideslip(-12.5, 1.4, 40.0), 0.0361035);
  ExpectClose(ClSideslip(-7.5, 0.2, 15.0), 0.010039);
  ExpectClose(ClSideslip(-7.5, 0.2, 40.0), 0.009250625);
  ExpectClose(ClSideslip(-7.5, 0.6000000000000001, 15.0), 0.01498975);
  ExpectClose(ClSideslip(-7.5, 0.6000000000000001, 40.0), 0.0138125);
  ExpectClose(ClSideslip(-7.5, 1.0, 15.0), 0.019940375);
  ExpectClose(ClSideslip(-7.5, 1.0, 40.0), 0.01837425);
  ExpectClose(ClSideslip(-7.5, 1.4, 15.0), 0.024891124999999993);
  ExpectClose(ClSideslip(-7.5, 1.4, 40.0), 0.02293625);
  ExpectClose(ClSideslip(-2.5, 0.2, 15.0), 0.0034393749999999997);
  ExpectClose(ClSideslip(-2.5, 0.2, 40.0), 0.0031692499999999998);
  ExpectClose(ClSideslip(-2.5, 0.6000000000000001, 15.0), 0.0051355);
  ExpectClose(ClSideslip(-2.5, 0.6000000000000001, 40.0), 0.004732125);
  ExpectClose(ClSideslip(-2.5, 1.0, 15.0), 0.006831500000000001);
  ExpectClose(ClSideslip(-2.5, 1.0, 40.0), 0.006294875);
  ExpectClose(ClSideslip(-2.5, 1.4, 15.0), 0.008527624999999999);
  ExpectClose(ClSideslip(-2.5, 1.4, 40.0), 0.007857749999999998);
  ExpectClose(ClSideslip(2.5, 0.2, 15.0), -0.0034393749999999997);
  ExpectClose(ClSideslip(2.5, 0.2, 40.0), -0.0031692499999999998);
  ExpectClose(ClSideslip(2.5, 0.6000000000000001, 15.0), -0.0051355);
  ExpectClose(ClSideslip(2.5, 0.6000000000000001, 40.0), -0.004732125);
  ExpectClose(ClSideslip(2.5, 1.0, 15.0), -0.006831500000000001);
  ExpectClose(ClSideslip(2.5, 1.0, 40.0), -0.006294875);
  ExpectClose(ClSideslip(2.5, 1.4, 15.0), -0.008527624999999999);
  ExpectClose(ClSideslip(2.5, 1.4, 40.0), -0.007857749999999998);
  ExpectClose(ClSideslip(7.5, 0.2, 15.0), -0.010039);
  ExpectClose(ClSideslip(7.5, 0.2, 40.0), -0.009250625);
  ExpectClose(ClSideslip(7.5, 0.6000000000000001, 15.0), -0.01498975);
  ExpectClose(ClSideslip(7.5, 0.6000000000000001, 40.0), -0.0138125);
  ExpectClose(ClSideslip(7.5, 1.0, 15.0), -0.019940375);
  ExpectClose(ClSideslip(7.5, 1.0, 40.0), -0.01837425);
  ExpectClose(ClSideslip(7.5, 1.4, 15.0), -0.024891124999999993);
  ExpectClose(ClSideslip(7.5, 1.4, 40.0), -0.02293625);
  ExpectClose(ClSideslip(12.5, 0.2, 15.0), -0.015801999999999997);
  ExpectClose(ClSideslip(12.5, 0.2, 40.0), -0.014561000000000001);
  ExpectClose(ClSideslip(12.5, 0.6000000000000001, 15.0), -0.023594749999999998);
  ExpectClose(ClSideslip(12.5, 0.6000000000000001, 40.0), -0.02174175);
  ExpectClose(ClSideslip(12.5, 1.0, 15.0), -0.0313875);
  ExpectClose(ClSideslip(12.5, 1.0, 40.0), -0.0289225);
  ExpectClose(ClSideslip(12.5, 1.4, 15.0), -0.039180374999999996);
  ExpectClose(ClSideslip(12.5, 1.4, 40.0), -0.0361035);
  ExpectClose(ClSideslip(17.5, 0.2, 15.0), -0.020171);
  ExpectClose(ClSideslip(17.5, 0.2, 40.0), -0.018586875000000003);
  ExpectClose(ClSideslip(17.5, 0.6000000000000001, 15.0), -0.030118250000000003);
  ExpectClose(ClSideslip(17.5, 0.6000000000000001, 40.0), -0.027752875000000003);
  ExpectClose(ClSideslip(17.5, 1.0, 15.0), -0.040065500000000004);
  ExpectClose(ClSideslip(17.5, 1.0, 40.0), -0.036918875000000004);
  ExpectClose(ClSideslip(17.5, 1.4, 15.0), -0.050012875);
  ExpectClose(ClSideslip(17.5, 1.4, 40.0), -0.04608512499999999);
  ExpectClose(ClSideslip(-30.0, 1.0, 40.0), 0.05308199999999999);
  ExpectClose(ClSideslip(30.0, 1.0, 40.0), -0.05308199999999999);
  ExpectClose(ClSideslip(2.5, -0.4, 40.0), -0.00238775);
  ExpectClose(ClSideslip(2.5, 2.0, 40.0), -0.00863925);
  ExpectClose(ClSideslip(2.5, 1.0, -12.5), -0.0071535);
  ExpectClose(ClSideslip(2.5, 1.0, 62.5), -0.006080250000000001);
}

TEST(CheckPoints, ClRollRate) {
  using namespace b720::tables::aero;
  ExpectClose(ClRollRate(60.0), -0.0072195462478184995);
  ExpectClose(ClRollRate(400.0), -0.0050122164048865625);
  ExpectClose(ClRollRate(230.0), -0.00611588132635253);
  ExpectClose(ClRollRate(162.0), -0.006557347294938919);
}

TEST(CheckPoints, ClYawRate) {
  using namespace b720::tables::aero;
  ExpectClose(ClYawRate(0.0, 0.0), 0.0009424083769633508);
  ExpectClose(ClYawRate(2.0, 50.0), 0.009406631762652707);
  ExpectClose(ClYawRate(1.0, 25.0), 0.005174520069808029);
  ExpectClose(ClYawRate(0.6, 15.0), 0.0034816753926701573);
}

TEST(CheckPoints, DclSpoilerBar) {
  using namespace b720::tables::aero;
  ExpectClose(DclSpoilerBar(0.0, 0.0), 0.0);
  ExpectClose(DclSpoilerBar(0.0, 30.0), 0.0);
  ExpectClose(DclSpoilerBar(0.0, 50.0), 0.0);
  ExpectClose(DclSpoilerBar(5.0, 0.0), 0.00096);
  ExpectClose(DclSpoilerBar(5.0, 30.0), 0.00132);
  ExpectClose(DclSpoilerBar(5.0, 50.0), 0.0015);
  ExpectClose(DclSpoilerBar(10.0, 0.0), 0.0032);
  ExpectClose(DclSpoilerBar(10.0, 30.0), 0.0044);
  ExpectClose(DclSpoilerBar(10.0, 50.0), 0.005);
  ExpectClose(DclSpoilerBar(15.0, 0.0), 0.00608);
  ExpectClose(DclSpoilerBar(15.0, 30.0), 0.00836);
  ExpectClose(DclSpoilerBar(15.0, 50.0), 0.0095);
  ExpectClose(DclSpoilerBar(20.0, 0.0), 0.0088);
  ExpectClose(DclSpoilerBar(20.0, 30.0), 0.0121);
  ExpectClose(DclSpoilerBar(20.0, 50.0), 0.01375);
  ExpectClose(DclSpoilerBar(30.0, 0.0), 0.0128);
  ExpectClose(DclSpoilerBar(30.0, 30.0), 0.0176);
  ExpectClose(DclSpoilerBar(30.0, 50.0), 0.02);
  ExpectClose(DclSpoilerBar(40.0, 0.0), 0.016);
  ExpectClose(DclSpoilerBar(40.0, 30.0), 0.022);
  ExpectClose(DclSpoilerBar(40.0, 50.0), 0.025);
  ExpectClose(DclSpoilerBar(2.5, 15.0), 0.00057);
  ExpectClose(DclSpoilerBar(2.5, 40.0), 0.000705);
  ExpectClose(DclSpoilerBar(7.5, 15.0), 0.00247);
  ExpectClose(DclSpoilerBar(7.5, 40.0), 0.003055);
  ExpectClose(DclSpoilerBar(12.5, 15.0), 0.00551);
  ExpectClose(DclSpoilerBar(12.5, 40.0), 0.006815);
  ExpectClose(DclSpoilerBar(17.5, 15.0), 0.008835);
  ExpectClose(DclSpoilerBar(17.5, 40.0), 0.0109275);
  ExpectClose(DclSpoilerBar(25.0, 15.0), 0.012825000000000001);
  ExpectClose(DclSpoilerBar(25.0, 40.0), 0.0158625);
  ExpectClose(DclSpoilerBar(35.0, 15.0), 0.0171);
  ExpectClose(DclSpoilerBar(35.0, 40.0), 0.021150000000000002);
  ExpectClose(DclSpoilerBar(-10.0, 40.0), 0.0);
  ExpectClose(DclSpoilerBar(50.0, 40.0), 0.0235);
  ExpectClose(DclSpoilerBar(17.5, -12.5), 0.00744);
  ExpectClose(DclSpoilerBar(17.5, 62.5), 0.011625);
}

TEST(CheckPoints, SpoilerAeroelasticRatio) {
  using namespace b720::tables::aero;
  ExpectClose(SpoilerAeroelasticRatio(100.0, 0.0), 1.0);
  ExpectClose(SpoilerAeroelasticRatio(100.0, 10000.0), 1.0);
  ExpectClose(SpoilerAeroelasticRatio(100.0, 20000.0), 1.0);
  ExpectClose(SpoilerAeroelasticRatio(150.0, 0.0), 0.94375);
  ExpectClose(SpoilerAeroelasticRatio(150.0, 10000.0), 0.940937);
  ExpectClose(SpoilerAeroelasticRatio(150.0, 20000.0), 0.938125);
  ExpectClose(SpoilerAeroelasticRatio(200.0, 0.0), 0.865);
  ExpectClose(SpoilerAeroelasticRatio(200.0, 10000.0), 0.85825);
  ExpectClose(SpoilerAeroelasticRatio(200.0, 20000.0), 0.8515);
  ExpectClose(SpoilerAeroelasticRatio(250.0, 0.0), 0.76375);
  ExpectClose(SpoilerAeroelasticRatio(250.0, 10000.0), 0.751937);
  ExpectClose(SpoilerAeroelasticRatio(250.0, 20000.0), 0.740125);
  ExpectClose(SpoilerAeroelasticRatio(300.0, 0.0), 0.64);
  ExpectClose(SpoilerAeroelasticRatio(300.0, 10000.0), 0.622);
  ExpectClose(SpoilerAeroelasticRatio(300.0, 20000.0), 0.604);
  ExpectClose(SpoilerAeroelasticRatio(350.0, 0.0), 0.49375);
  ExpectClose(SpoilerAeroelasticRatio(350.0, 10000.0), 0.468437);
  ExpectClose(SpoilerAeroelasticRatio(350.0, 20000.0), 0.443125);
  ExpectClose(SpoilerAeroelasticRatio(400.0, 0.0), 0.325);
  ExpectClose(SpoilerAeroelasticRatio(400.0, 10000.0), 0.3);
  ExpectClose(SpoilerAeroelasticRatio(400.0, 20000.0), 0.3);
  ExpectClose(SpoilerAeroelasticRatio(125.0, 5000.0), 0.97117175);
  ExpectClose(SpoilerAeroelasticRatio(125.0, 15000.0), 0.9697655000000001);
  ExpectClose(SpoilerAeroelasticRatio(175.0, 5000.0), 0.9019842499999999);
  ExpectClose(SpoilerAeroelasticRatio(175.0, 15000.0), 0.897203);
  ExpectClose(SpoilerAeroelasticRatio(225.0, 5000.0), 0.80973425);
  ExpectClose(SpoilerAeroelasticRatio(225.0, 15000.0), 0.8004530000000001);
  ExpectClose(SpoilerAeroelasticRatio(275.0, 5000.0), 0.6944217500000001);
  ExpectClose(SpoilerAeroelasticRatio(275.0, 15000.0), 0.6795154999999999);
  ExpectClose(SpoilerAeroelasticRatio(325.0, 5000.0), 0.55604675);
  ExpectClose(SpoilerAeroelasticRatio(325.0, 15000.0), 0.5343905);
  ExpectClose(SpoilerAeroelasticRatio(375.0, 5000.0), 0.39679675000000003);
  ExpectClose(SpoilerAeroelasticRatio(375.0, 15000.0), 0.3778905);
  ExpectClose(SpoilerAeroelasticRatio(25.0, 15000.0), 1.0);
  ExpectClose(SpoilerAeroelasticRatio(475.0, 15000.0), 0.3);
  ExpectClose(SpoilerAeroelasticRatio(275.0, -5000.0), 0.701875);
  ExpectClose(SpoilerAeroelasticRatio(275.0, 25000.0), 0.6720625);
}

TEST(CheckPoints, ClAileronInboard) {
  using namespace b720::tables::aero;
  ExpectClose(ClAileronInboard(0.0, 0.0), 0.00058);
  ExpectClose(ClAileronInboard(1.2, 50.0), 0.0002240000000000003);
  ExpectClose(ClAileronInboard(0.6, 25.0), 0.000794563);
  ExpectClose(ClAileronInboard(0.36, 15.0), 0.0007129640560000001);
  ExpectClose(ClAileronInboard(0.0, 25.0), 0.0008500000000000001);
  ExpectClose(ClAileronInboard(0.46, 25.0), 0.0008074983);
  ExpectClose(ClAileronInboard(0.92, 25.0), 0.0007650000000000001);
  ExpectClose(ClAileronInboard(0.92, 25.0), 0.0007650000000000001);
  ExpectClose(ClAileronInboard(1.06, 25.0), 0.0004675000000000001);
  ExpectClose(ClAileronInboard(1.2, 25.0), 0.00017000000000000026);
}

TEST(CheckPoints, AileronAeroelasticInboard) {
  using namespace b720::tables::aero;
  ExpectClose(AileronAeroelasticInboard(60.0), 0.799);
  ExpectClose(AileronAeroelasticInboard(400.0), 0.17000000000000004);
  ExpectClose(AileronAeroelasticInboard(230.0), 0.4845);
  ExpectClose(AileronAeroelasticInboard(162.0), 0.6103000000000001);
}

TEST(CheckPoints, ClAileronOutboard) {
  using namespace b720::tables::aero;
  ExpectClose(ClAileronOutboard(0.0), 0.00145);
  ExpectClose(ClAileronOutboard(1.75), 0.0005588300000000001);
  ExpectClose(ClAileronOutboard(0.875), 0.00145);
  ExpectClose(ClAileronOutboard(0.525), 0.00145);
  ExpectClose(ClAileronOutboard(0.0), 0.00145);
  ExpectClose(ClAileronOutboard(0.525), 0.00145);
  ExpectClose(ClAileronOutboard(1.05), 0.00145);
  ExpectClose(ClAileronOutboard(1.05), 0.00145);
  ExpectClose(ClAileronOutboard(1.4), 0.001004415);
  ExpectClose(ClAileronOutboard(1.75), 0.0005588300000000001);
}

TEST(CheckPoints, AileronAeroelasticOutboard) {
  using namespace b720::tables::aero;
  ExpectClose(AileronAeroelasticOutboard(60.0), 0.6759999999999999);
  ExpectClose(AileronAeroelasticOutboard(400.0), -0.395);
  ExpectClose(AileronAeroelasticOutboard(230.0), 0.14049999999999996);
  ExpectClose(AileronAeroelasticOutboard(162.0), 0.3547);
}

TEST(CheckPoints, AileronOutboardRatio) {
  using namespace b720::tables::aero;
  ExpectClose(AileronOutboardRatio(0.0), 0.0);
  ExpectClose(AileronOutboardRatio(50.0), 1.33);
  ExpectClose(AileronOutboardRatio(25.0), 1.055);
  ExpectClose(AileronOutboardRatio(15.0), 0.75);
  ExpectClose(AileronOutboardRatio(0.0), 0.0);
  ExpectClose(AileronOutboardRatio(10.0), 0.5);
  ExpectClose(AileronOutboardRatio(20.0), 1.0);
  ExpectClose(AileronOutboardRatio(20.0), 1.0);
  ExpectClose(AileronOutboardRatio(35.0), 1.165);
  ExpectClose(AileronOutboardRatio(50.0), 1.33);
}

TEST(CheckPoints, ClRudder) {
  using namespace b720::tables::aero;
  ExpectClose(ClRudder(0.0, 0.0), 0.00065);
  ExpectClose(ClRudder(50.0, 2.0), 0.00014999999999999996);
  ExpectClose(ClRudder(25.0, 1.0), 0.0003999999999999999);
  ExpectClose(ClRudder(15.0, 0.6), 0.0005);
}

TEST(CheckPoints, CySideslip) {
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

TEST(CheckPoints, CyRollRate) {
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

TEST(CheckPoints, CyYawRate) {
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

TEST(CheckPoints, CyWheel) {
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

TEST(CheckPoints, DcyAileron) {
  using namespace b720::tables::aero;
  ExpectClose(kDcyAileronPerDeg, 0.0);
}

TEST(CheckPoints, CyRudder) {
  using namespace b720::tables::aero;
  ExpectClose(kCyRudderPerDeg, 0.00394);
}

TEST(CheckPoints, CnSideslip) {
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

TEST(CheckPoints, CnSideslipRate) {
  using namespace b720::tables::aero;
  ExpectClose(kCnSideslipRatePerDeg, 0.0003);
}

TEST(CheckPoints, CnRollRate) {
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

TEST(CheckPoints, CnYawRate) {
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

TEST(CheckPoints, CnRudder) {
  using namespace b720::tables::aero;
  ExpectClose(kCnRudderPerDeg, -0.001625);
}

TEST(CheckPoints, CnWheel) {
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

TEST(CheckPoints, GrossWeight) {
  using namespace b720::tables::aircraft;
  ExpectClose(kGrossWeightLbf, 185000.0);
}

TEST(CheckPoints, Mass) {
  using namespace b720::tables::aircraft;
  ExpectClose(kMassSlug, 5751.0);
}

TEST(CheckPoints, CgPosition) {
  using namespace b720::tables::aircraft;
  ExpectClose(kCgPosition, 0.25);
}

TEST(CheckPoints, Ixx) {
  using namespace b720::tables::aircraft;
  ExpectClose(kIxxSlugft2, 2540000.0);
}

TEST(CheckPoints, Iyy) {
  using namespace b720::tables::aircraft;
  ExpectClose(kIyySlugft2, 2420000.0);
}

TEST(CheckPoints, Izz) {
  using namespace b720::tables::aircraft;
  ExpectClose(kIzzSlugft2, 4590000.0);
}

TEST(CheckPoints, Ixz) {
  using namespace b720::tables::aircraft;
  ExpectClose(kIxzSlugft2, 23000.0);
}

TEST(CheckPoints, WingArea) {
  using namespace b720::tables::aircraft;
  ExpectClose(kWingAreaFt2, 2433.0);
}

TEST(CheckPoints, WingSpan) {
  using namespace b720::tables::aircraft;
  ExpectClose(kWingSpanFt, 130.83);
}

TEST(CheckPoints, MeanChord) {
  using namespace b720::tables::aircraft;
  ExpectClose(kMeanChordFt, 20.16);
}

TEST(CheckPoints, ElevatorArea) {
  using namespace b720::tables::aircraft;
  ExpectClose(kElevatorAreaFt2, 118.0);
}

TEST(CheckPoints, ElevatorChord) {
  using namespace b720::tables::aircraft;
  ExpectClose(kElevatorChordFt, 2.72);
}

TEST(CheckPoints, RudderArea) {
  using namespace b720::tables::aircraft;
  ExpectClose(kRudderAreaFt2, 102.0);
}

TEST(CheckPoints, RudderChord) {
  using namespace b720::tables::aircraft;
  ExpectClose(kRudderChordFt, 4.6);
}

TEST(CheckPoints, AileronAreaOutboard) {
  using namespace b720::tables::aircraft;
  ExpectClose(kAileronAreaOutboardFt2, 19.4);
}

TEST(CheckPoints, AileronAreaInboard) {
  using namespace b720::tables::aircraft;
  ExpectClose(kAileronAreaInboardFt2, 39.8);
}

TEST(CheckPoints, AileronChordOutboard) {
  using namespace b720::tables::aircraft;
  ExpectClose(kAileronChordOutboardFt, 2.09);
}

TEST(CheckPoints, AileronChordInboard) {
  using namespace b720::tables::aircraft;
  ExpectClose(kAileronChordInboardFt, 2.9);
}

TEST(CheckPoints, ElevatorInertia) {
  using namespace b720::tables::aircraft;
  ExpectClose(kElevatorInertiaSlugft2, 8.0);
}

TEST(CheckPoints, RudderInertia) {
  using namespace b720::tables::aircraft;
  ExpectClose(kRudderInertiaSlugft2, 25.0);
}

TEST(CheckPoints, AileronInertia) {
  using namespace b720::tables::aircraft;
  ExpectClose(kAileronInertiaSlugft2, 3.5);
}

TEST(CheckPoints, ThrustLineBelowCg) {
  using namespace b720::tables::aircraft;
  ExpectClose(kThrustLineBelowCgFt, 2.28);
}

TEST(CheckPoints, ThrustIncidence) {
  using namespace b720::tables::aircraft;
  ExpectClose(kThrustIncidenceDeg, 0.0);
}

TEST(CheckPoints, Gravity) {
  using namespace b720::tables::aircraft;
  ExpectClose(kGravityFps2, 32.2);
}

TEST(CheckPoints, Radian) {
  using namespace b720::tables::aircraft;
  ExpectClose(kRadianDegPerRad, 57.3);
}

TEST(CheckPoints, QbarFromVeDivisor) {
  using namespace b720::tables::aircraft;
  ExpectClose(kQbarFromVeDivisor, 295.0);
}

TEST(CheckPoints, AccelerometerStation) {
  using namespace b720::tables::aircraft;
  ExpectClose(kAccelerometerStationFt, 0.0);
}

TEST(CheckPoints, MainGearBelowCg) {
  using namespace b720::tables::aircraft;
  ExpectClose(kMainGearBelowCgFt, 12.0);
}

TEST(CheckPoints, MainGearAftOfCg) {
  using namespace b720::tables::aircraft;
  ExpectClose(kMainGearAftOfCgFt, 3.0);
}

TEST(CheckPoints, EnvelopeAltitudeMin) {
  using namespace b720::tables::aircraft;
  ExpectClose(kEnvelopeAltitudeMinFt, 0.0);
}

TEST(CheckPoints, EnvelopeAltitudeMax) {
  using namespace b720::tables::aircraft;
  ExpectClose(kEnvelopeAltitudeMaxFt, 20000.0);
}

TEST(CheckPoints, EnvelopeMachMin) {
  using namespace b720::tables::aircraft;
  ExpectClose(kEnvelopeMachMin, 0.1);
}

TEST(CheckPoints, EnvelopeMachMax) {
  using namespace b720::tables::aircraft;
  ExpectClose(kEnvelopeMachMax, 0.4);
}

TEST(CheckPoints, EnvelopeAlphaMin) {
  using namespace b720::tables::aircraft;
  ExpectClose(kEnvelopeAlphaMinDeg, 0.0);
}

TEST(CheckPoints, EnvelopeAlphaMax) {
  using namespace b720::tables::aircraft;
  ExpectClose(kEnvelopeAlphaMaxDeg, 10.0);
}

TEST(CheckPoints, EnvelopeBetaMin) {
  using namespace b720::tables::aircraft;
  ExpectClose(kEnvelopeBetaMinDeg, -15.0);
}

TEST(CheckPoints, EnvelopeBetaMax) {
  using namespace b720::tables::aircraft;
  ExpectClose(kEnvelopeBetaMaxDeg, 15.0);
}

TEST(CheckPoints, EnvelopeAileronMin) {
  using namespace b720::tables::aircraft;
  ExpectClose(kEnvelopeAileronMinDeg, -10.0);
}

TEST(CheckPoints, EnvelopeAileronMax) {
  using namespace b720::tables::aircraft;
  ExpectClose(kEnvelopeAileronMaxDeg, 10.0);
}

TEST(CheckPoints, EnvelopeSpeedBrakeMin) {
  using namespace b720::tables::aircraft;
  ExpectClose(kEnvelopeSpeedBrakeMinDeg, 0.0);
}

TEST(CheckPoints, EnvelopeSpeedBrakeMax) {
  using namespace b720::tables::aircraft;
  ExpectClose(kEnvelopeSpeedBrakeMaxDeg, 60.0);
}

TEST(CheckPoints, EnvelopeRudderMin) {
  using namespace b720::tables::aircraft;
  ExpectClose(kEnvelopeRudderMinDeg, -10.0);
}

TEST(CheckPoints, EnvelopeRudderMax) {
  using namespace b720::tables::aircraft;
  ExpectClose(kEnvelopeRudderMaxDeg, 10.0);
}

TEST(CheckPoints, EnvelopeElevatorMin) {
  using namespace b720::tables::aircraft;
  ExpectClose(kEnvelopeElevatorMinDeg, -10.0);
}

TEST(CheckPoints, EnvelopeElevatorMax) {
  using namespace b720::tables::aircraft;
  ExpectClose(kEnvelopeElevatorMaxDeg, 10.0);
}

TEST(CheckPoints, EnvelopeStabilizerMin) {
  using namespace b720::tables::aircraft;
  ExpectClose(kEnvelopeStabilizerMinDeg, -13.0);
}

TEST(CheckPoints, EnvelopeStabilizerMax) {
  using namespace b720::tables::aircraft;
  ExpectClose(kEnvelopeStabilizerMaxDeg, -1.5);
}

TEST(CheckPoints, EnvelopeRollMin) {
  using namespace b720::tables::aircraft;
  ExpectClose(kEnvelopeRollMinDeg, -90.0);
}

TEST(CheckPoints, EnvelopeRollMax) {
  using namespace b720::tables::aircraft;
  ExpectClose(kEnvelopeRollMaxDeg, 90.0);
}

TEST(CheckPoints, EnvelopePitchMin) {
  using namespace b720::tables::aircraft;
  ExpectClose(kEnvelopePitchMinDeg, -10.0);
}

TEST(CheckPoints, EnvelopePitchMax) {
  using namespace b720::tables::aircraft;
  ExpectClose(kEnvelopePitchMaxDeg, 10.0);
}

TEST(CheckPoints, EnvelopeFlapMin) {
  using namespace b720::tables::aircraft;
  ExpectClose(kEnvelopeFlapMinDeg, 0.0);
}

TEST(CheckPoints, EnvelopeFlapMax) {
  using namespace b720::tables::aircraft;
  ExpectClose(kEnvelopeFlapMaxDeg, 50.0);
}

TEST(CheckPoints, FlapRate) {
  using namespace b720::tables::aircraft;
  ExpectClose(kFlapRateDegps, 1.25);
}

TEST(CheckPoints, GearTransitTime) {
  using namespace b720::tables::aircraft;
  ExpectClose(kGearTransitTimeS, 10.0);
}

TEST(CheckPoints, AirbrakeRate) {
  using namespace b720::tables::aircraft;
  ExpectClose(kAirbrakeRateDegps, 30.0);
}

TEST(CheckPoints, LeFlapTransitTime) {
  using namespace b720::tables::aircraft;
  ExpectClose(kLeFlapTransitTimeS, 4.0);
}

TEST(CheckPoints, ActuatorTimeConstant) {
  using namespace b720::tables::aircraft;
  ExpectClose(kActuatorTimeConstantS, 0.1);
}

TEST(CheckPoints, SurfaceStopStiffness) {
  using namespace b720::tables::aircraft;
  ExpectClose(kSurfaceStopStiffnessPerS2, 2000.0);
}

TEST(CheckPoints, SurfaceStopDamping) {
  using namespace b720::tables::aircraft;
  ExpectClose(kSurfaceStopDampingPerS, 60.0);
}

TEST(CheckPoints, SeaLevelTemperature) {
  using namespace b720::tables::atmosphere;
  ExpectClose(kSeaLevelTemperatureDegR, 518.67);
}

TEST(CheckPoints, SeaLevelPressure) {
  using namespace b720::tables::atmosphere;
  ExpectClose(kSeaLevelPressurePsf, 2116.217);
}

TEST(CheckPoints, SeaLevelDensity) {
  using namespace b720::tables::atmosphere;
  ExpectClose(kSeaLevelDensitySlugpft3, 0.002376891);
}

TEST(CheckPoints, LapseRate) {
  using namespace b720::tables::atmosphere;
  ExpectClose(kLapseRateDegRPerFt, 0.00356616);
}

TEST(CheckPoints, GasConstant) {
  using namespace b720::tables::atmosphere;
  ExpectClose(kGasConstantFt2PerS2DegR, 1716.557);
}

TEST(CheckPoints, StandardGravity) {
  using namespace b720::tables::atmosphere;
  ExpectClose(kStandardGravityFps2, 32.17405);
}

TEST(CheckPoints, HeatCapacityRatio) {
  using namespace b720::tables::atmosphere;
  ExpectClose(kHeatCapacityRatio, 1.4);
}

TEST(CheckPoints, TropopauseAltitude) {
  using namespace b720::tables::atmosphere;
  ExpectClose(kTropopauseAltitudeFt, 36089.24);
}

TEST(CheckPoints, TropopauseTemperature) {
  using namespace b720::tables::atmosphere;
  ExpectClose(kTropopauseTemperatureDegR, 389.97);
}

TEST(CheckPoints, TropopausePressure) {
  using namespace b720::tables::atmosphere;
  ExpectClose(kTropopausePressurePsf, 472.6799);
}

TEST(CheckPoints, AtmosphereTemperature) {
  using namespace b720::tables::atmosphere;
  ExpectClose(AtmosphereTemperature(-2000.0, -90.0), 435.80232);
  ExpectClose(AtmosphereTemperature(65617.0, 90.0), 479.97);
  ExpectClose(AtmosphereTemperature(31808.5, 0.0), 405.23579964);
  ExpectClose(AtmosphereTemperature(18285.1, -36.0), 417.462407784);
  ExpectClose(AtmosphereTemperature(-2000.0, 0.0), 525.80232);
  ExpectClose(AtmosphereTemperature(17044.62, 0.0), 457.8861579408);
  ExpectClose(AtmosphereTemperature(36089.24, 0.0), 389.97);
  ExpectClose(AtmosphereTemperature(36089.24, 0.0), 389.97);
  ExpectClose(AtmosphereTemperature(50853.119999999995, 0.0), 389.97);
  ExpectClose(AtmosphereTemperature(65617.0, 0.0), 389.97);
}

TEST(CheckPoints, AtmospherePressure) {
  using namespace b720::tables::atmosphere;
  ExpectClose(AtmospherePressure(-2000.0), 2273.708845567535);
  ExpectClose(AtmospherePressure(65617.0), 114.34359919238494);
  ExpectClose(AtmospherePressure(31808.5), 578.383513321171);
  ExpectClose(AtmospherePressure(18285.1), 1044.4305612740632);
  ExpectClose(AtmospherePressure(-2000.0), 2273.708845567535);
  ExpectClose(AtmospherePressure(17044.62), 1099.1060739712236);
  ExpectClose(AtmospherePressure(36089.24), 472.6799);
  ExpectClose(AtmospherePressure(36089.24), 472.6799);
  ExpectClose(AtmospherePressure(50853.119999999995), 232.48208755062532);
  ExpectClose(AtmospherePressure(65617.0), 114.34359919238494);
}

TEST(CheckPoints, AtmosphereDensity) {
  using namespace b720::tables::atmosphere;
  ExpectClose(AtmosphereDensity(-2000.0, -90.0), 0.00303939457721306);
  ExpectClose(AtmosphereDensity(65617.0, 90.0), 0.0001387840433325948);
  ExpectClose(AtmosphereDensity(31808.5, 0.0), 0.0008314762920786921);
  ExpectClose(AtmosphereDensity(18285.1, -36.0), 0.0014574845793250352);
  ExpectClose(AtmosphereDensity(-2000.0, 0.0), 0.0025191505586070265);
  ExpectClose(AtmosphereDensity(17044.62, 0.0), 0.001398375685130209);
  ExpectClose(AtmosphereDensity(36089.24, 0.0), 0.0007061186907929059);
  ExpectClose(AtmosphereDensity(36089.24, 0.0), 0.0007061186907929059);
  ExpectClose(AtmosphereDensity(50853.119999999995, 0.0), 0.0003472962300576972);
  ExpectClose(AtmosphereDensity(65617.0, 0.0), 0.00017081359406709624);
}

TEST(CheckPoints, AtmosphereSoundSpeed) {
  using namespace b720::tables::atmosphere;
  ExpectClose(AtmosphereSoundSpeed(-2000.0, -90.0), 1023.3823001289088);
  ExpectClose(AtmosphereSoundSpeed(65617.0, 90.0), 1073.9898549828113);
  ExpectClose(AtmosphereSoundSpeed(31808.5, 0.0), 986.840659849246);
  ExpectClose(AtmosphereSoundSpeed(18285.1, -36.0), 1001.6173049852281);
  ExpectClose(AtmosphereSoundSpeed(-2000.0, 0.0), 1124.098534033888);
  ExpectClose(AtmosphereSoundSpeed(17044.62, 0.0), 1048.9913085735934);
  ExpectClose(AtmosphereSoundSpeed(36089.24, 0.0), 968.0743910495722);
  ExpectClose(AtmosphereSoundSpeed(36089.24, 0.0), 968.0743910495722);
  ExpectClose(AtmosphereSoundSpeed(50853.119999999995, 0.0), 968.0743910495722);
  ExpectClose(AtmosphereSoundSpeed(65617.0, 0.0), 968.0743910495722);
}

TEST(CheckPoints, ApElevatorPerServo) {
  using namespace b720::tables::autopilot;
  ExpectClose(kApElevatorPerServoDegPerDeg, 0.26);
}

TEST(CheckPoints, BankLimitAttitude) {
  using namespace b720::tables::autopilot;
  ExpectClose(kBankLimitAttitudeDeg, 35.0);
}

TEST(CheckPoints, BankLimitLocalizer) {
  using namespace b720::tables::autopilot;
  ExpectClose(kBankLimitLocalizerDeg, 30.0);
}

TEST(CheckPoints, BankLimitGlideslope) {
  using namespace b720::tables::autopilot;
  ExpectClose(kBankLimitGlideslopeDeg, 17.0);
}

TEST(CheckPoints, BankLimitReductionDelay) {
  using namespace b720::tables::autopilot;
  ExpectClose(kBankLimitReductionDelayS, 60.0);
}

TEST(CheckPoints, PitchLimit) {
  using namespace b720::tables::autopilot;
  ExpectClose(kPitchLimitDeg, 17.0);
}

TEST(CheckPoints, LocIntegratorWindow) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocIntegratorWindowDeg, 0.267);
}

TEST(CheckPoints, LocCaptureThreshold) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocCaptureThresholdDeg, 1.0);
}

TEST(CheckPoints, RollCommandRate) {
  using namespace b720::tables::autopilot;
  ExpectClose(kRollCommandRateDegps, 3.0);
}

TEST(CheckPoints, PitchCommandRate) {
  using namespace b720::tables::autopilot;
  ExpectClose(kPitchCommandRateDegps, 1.0);
}

TEST(CheckPoints, RollAttitudeGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kRollAttitudeGainDegPerDeg, 5.0);
}

TEST(CheckPoints, RollRateGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kRollRateGainDegPerDegps, 3.0);
}

TEST(CheckPoints, HeadingGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kHeadingGainDegPerDeg, 1.5);
}

TEST(CheckPoints, HeadingIntegratorGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kHeadingIntegratorGainDegPerDegS, 0.02);
}

TEST(CheckPoints, LocGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocGainDegPerDeg, 10.0);
}

TEST(CheckPoints, LocIntegratorGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocIntegratorGainDegPerDegS, 0.05);
}

TEST(CheckPoints, LocPathDampingGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocPathDampingGainDegPerDeg, 1.5);
}

TEST(CheckPoints, LocCoursePresetGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocCoursePresetGainDegPerDeg, 1.0);
}

TEST(CheckPoints, PitchAttitudeGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kPitchAttitudeGainDegPerDeg, 6.0);
}

TEST(CheckPoints, PitchRateGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kPitchRateGainDegPerDegps, 4.0);
}

TEST(CheckPoints, PitchRateWashout) {
  using namespace b720::tables::autopilot;
  ExpectClose(kPitchRateWashoutS, 2.0);
}

TEST(CheckPoints, AltitudeGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAltitudeGainDegPerFt, 0.03);
}

TEST(CheckPoints, AltitudeIntegratorGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAltitudeIntegratorGainDegPerFtS, 0.0008);
}

TEST(CheckPoints, GlideslopeGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kGlideslopeGainDegPerFt, 0.03);
}

TEST(CheckPoints, GlideslopeCapturePitchStep) {
  using namespace b720::tables::autopilot;
  ExpectClose(kGlideslopeCapturePitchStepDeg, -3.0);
}

TEST(CheckPoints, FlareFinalAltitude) {
  using namespace b720::tables::autopilot;
  ExpectClose(kFlareFinalAltitudeFt, -40.0);
}

TEST(CheckPoints, FlareTimeConstant) {
  using namespace b720::tables::autopilot;
  ExpectClose(kFlareTimeConstantS, 11.5);
}

TEST(CheckPoints, FlareGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kFlareGainDegPerFt, 0.3);
}

TEST(CheckPoints, FlareRateGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kFlareRateGainDegPerFps, 0.25);
}

TEST(CheckPoints, YawDamperGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kYawDamperGainDegPerDegps, 2.0);
}

TEST(CheckPoints, YawRateWashout) {
  using namespace b720::tables::autopilot;
  ExpectClose(kYawRateWashoutS, 3.0);
}

TEST(CheckPoints, RollToYawCrossfeed) {
  using namespace b720::tables::autopilot;
  ExpectClose(kRollToYawCrossfeedDegPerDeg, 0.1);
}

TEST(CheckPoints, ServoLimit) {
  using namespace b720::tables::autopilot;
  ExpectClose(kServoLimitDeg, 40.0);
}

TEST(CheckPoints, ServoRateLimit) {
  using namespace b720::tables::autopilot;
  ExpectClose(kServoRateLimitDegps, 40.0);
}

TEST(CheckPoints, GlideslopeCaptureHysteresis) {
  using namespace b720::tables::autopilot;
  ExpectClose(kGlideslopeCaptureHysteresisDeg, 0.01);
}

TEST(CheckPoints, LocDesensitization) {
  using namespace b720::tables::autopilot;
  ExpectClose(LocDesensitization(0.0), 0.25);
  ExpectClose(LocDesensitization(200.0), 0.25);
  ExpectClose(LocDesensitization(500.0), 0.333333);
  ExpectClose(LocDesensitization(1000.0), 0.666667);
  ExpectClose(LocDesensitization(1500.0), 1.0);
  ExpectClose(LocDesensitization(2500.0), 1.0);
  ExpectClose(LocDesensitization(100.0), 0.25);
  ExpectClose(LocDesensitization(350.0), 0.2916665);
  ExpectClose(LocDesensitization(750.0), 0.5);
  ExpectClose(LocDesensitization(1250.0), 0.8333335);
  ExpectClose(LocDesensitization(2000.0), 1.0);
  ExpectClose(LocDesensitization(-625.0), 0.25);
  ExpectClose(LocDesensitization(3125.0), 1.0);
}

TEST(CheckPoints, ServoTimeConstant) {
  using namespace b720::tables::autopilot;
  ExpectClose(kServoTimeConstantS, 0.05);
}

TEST(CheckPoints, AutotrimBand) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAutotrimBandDeg, 2.0);
}

TEST(CheckPoints, AutotrimRate) {
  using namespace b720::tables::autopilot;
  ExpectClose(kAutotrimRateDegps, 0.15);
}

TEST(CheckPoints, GlideslopeAngle) {
  using namespace b720::tables::autopilot;
  ExpectClose(kGlideslopeAngleDeg, 3.0);
}

TEST(CheckPoints, GlideslopeAntennaPastThreshold) {
  using namespace b720::tables::autopilot;
  ExpectClose(kGlideslopeAntennaPastThresholdFt, 1000.0);
}

TEST(CheckPoints, GlideslopeFullScale) {
  using namespace b720::tables::autopilot;
  ExpectClose(kGlideslopeFullScaleDeg, 0.7);
}

TEST(CheckPoints, LocalizerBeyondFarEnd) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocalizerBeyondFarEndFt, 1000.0);
}

TEST(CheckPoints, LocalizerWidthAtThreshold) {
  using namespace b720::tables::autopilot;
  ExpectClose(kLocalizerWidthAtThresholdFt, 700.0);
}

TEST(CheckPoints, OuterMarkerDistance) {
  using namespace b720::tables::autopilot;
  ExpectClose(kOuterMarkerDistanceFt, 30380.0);
}

TEST(CheckPoints, MiddleMarkerDistance) {
  using namespace b720::tables::autopilot;
  ExpectClose(kMiddleMarkerDistanceFt, 3500.0);
}

TEST(CheckPoints, InnerMarkerDistance) {
  using namespace b720::tables::autopilot;
  ExpectClose(kInnerMarkerDistanceFt, 1000.0);
}

TEST(CheckPoints, SpeedHoldGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kSpeedHoldGainPerKt, 0.02);
}

TEST(CheckPoints, SpeedHoldIntegralGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kSpeedHoldIntegralGainPerKt, 0.001);
}

TEST(CheckPoints, SpeedHoldRateGain) {
  using namespace b720::tables::autopilot;
  ExpectClose(kSpeedHoldRateGainPerKt, 0.05);
}

TEST(CheckPoints, ThrottleRateLimit) {
  using namespace b720::tables::autopilot;
  ExpectClose(kThrottleRateLimitPerS, 0.25);
}

TEST(CheckPoints, AilQuadrantPerWheel) {
  using namespace b720::tables::controls;
  ExpectClose(kAilQuadrantPerWheelDegPerDeg, 0.222);
}

TEST(CheckPoints, AilTabPerQuadrant) {
  using namespace b720::tables::controls;
  ExpectClose(kAilTabPerQuadrantDegPerDeg, 1.65);
}

TEST(CheckPoints, AilTabPerWheel) {
  using namespace b720::tables::controls;
  ExpectClose(kAilTabPerWheelDegPerDeg, 0.366);
}

TEST(CheckPoints, AilQuadrantPerServo) {
  using namespace b720::tables::controls;
  ExpectClose(kAilQuadrantPerServoDegPerDeg, 0.1685);
}

TEST(CheckPoints, AilTabPerServo) {
  using namespace b720::tables::controls;
  ExpectClose(kAilTabPerServoDegPerDeg, 0.278);
}

TEST(CheckPoints, AileronAeroGain) {
  using namespace b720::tables::controls;
  ExpectClose(kAileronAeroGain, 1.27);
}

TEST(CheckPoints, AileronPerTab) {
  using namespace b720::tables::controls;
  ExpectClose(kAileronPerTabDegPerDeg, 0.56);
}

TEST(CheckPoints, AileronPerServo) {
  using namespace b720::tables::controls;
  ExpectClose(kAileronPerServoDegPerDeg, 0.156);
}

TEST(CheckPoints, WheelRadius) {
  using namespace b720::tables::controls;
  ExpectClose(kWheelRadiusIn, 7.0);
}

TEST(CheckPoints, WheelFriction) {
  using namespace b720::tables::controls;
  ExpectClose(kWheelFrictionLbf, 4.5);
}

TEST(CheckPoints, WheelInertia) {
  using namespace b720::tables::controls;
  ExpectClose(kWheelInertiaLbfS2PerDeg, 0.00224);
}

TEST(CheckPoints, WheelAeroGradientFlapsUp) {
  using namespace b720::tables::controls;
  ExpectClose(kWheelAeroGradientFlapsUpLbfPerPsfDeg, 0.00151);
}

TEST(CheckPoints, WheelAeroGradientFlapsDown) {
  using namespace b720::tables::controls;
  ExpectClose(kWheelAeroGradientFlapsDownLbfPerPsfDeg, 0.0023);
}

TEST(CheckPoints, WheelAeroTabGradientFlapsUp) {
  using namespace b720::tables::controls;
  ExpectClose(kWheelAeroTabGradientFlapsUpLbfPerPsfDeg, 0.0032);
}

TEST(CheckPoints, WheelAeroTabGradientFlapsDown) {
  using namespace b720::tables::controls;
  ExpectClose(kWheelAeroTabGradientFlapsDownLbfPerPsfDeg, 0.00708);
}

TEST(CheckPoints, WheelAeroForceFlapsUp) {
  using namespace b720::tables::controls;
  ExpectClose(WheelAeroForceFlapsUp(0.0, 0.0, 60.0, 90.0), 0.0);
  ExpectClose(WheelAeroForceFlapsUp(400.0, 120.0, 90.0, 110.0), 79.96);
  ExpectClose(WheelAeroForceFlapsUp(200.0, 60.0, 75.0, 100.0), 18.12);
  ExpectClose(WheelAeroForceFlapsUp(120.0, 36.0, 69.0, 96.0), 6.523200000000001);
}

TEST(CheckPoints, WheelAeroForceFlapsDown) {
  using namespace b720::tables::controls;
  ExpectClose(WheelAeroForceFlapsDown(0.0, 0.0, 60.0, 90.0), 0.0);
  ExpectClose(WheelAeroForceFlapsDown(400.0, 120.0, 90.0, 110.0), 139.44);
  ExpectClose(WheelAeroForceFlapsDown(200.0, 60.0, 75.0, 100.0), 27.6);
  ExpectClose(WheelAeroForceFlapsDown(120.0, 36.0, 69.0, 96.0), 9.936);
}

TEST(CheckPoints, WheelStopAngle) {
  using namespace b720::tables::controls;
  ExpectClose(WheelStopAngle(0.0), 81.5);
  ExpectClose(WheelStopAngle(30.0), 82.0);
  ExpectClose(WheelStopAngle(40.0), 80.0);
  ExpectClose(WheelStopAngle(50.0), 73.5);
  ExpectClose(WheelStopAngle(15.0), 81.75);
  ExpectClose(WheelStopAngle(35.0), 81.0);
  ExpectClose(WheelStopAngle(45.0), 76.75);
  ExpectClose(WheelStopAngle(-12.5), 81.5);
  ExpectClose(WheelStopAngle(62.5), 73.5);
}

TEST(CheckPoints, WheelTabStopAngle) {
  using namespace b720::tables::controls;
  ExpectClose(WheelTabStopAngle(0.0), 100.0);
  ExpectClose(WheelTabStopAngle(30.0), 97.5);
  ExpectClose(WheelTabStopAngle(40.0), 96.0);
  ExpectClose(WheelTabStopAngle(50.0), 93.0);
  ExpectClose(WheelTabStopAngle(15.0), 98.75);
  ExpectClose(WheelTabStopAngle(35.0), 96.75);
  ExpectClose(WheelTabStopAngle(45.0), 94.5);
  ExpectClose(WheelTabStopAngle(-12.5), 100.0);
  ExpectClose(WheelTabStopAngle(62.5), 93.0);
}

TEST(CheckPoints, CableStretchBase) {
  using namespace b720::tables::controls;
  ExpectClose(kCableStretchBaseLbfPerDeg, 0.025);
}

TEST(CheckPoints, CableStretchGradient) {
  using namespace b720::tables::controls;
  ExpectClose(kCableStretchGradientLbfPerDeg, 7.92);
}

TEST(CheckPoints, CableStretchCorrection) {
  using namespace b720::tables::controls;
  ExpectClose(kCableStretchCorrectionDegPerLbf, 0.187);
}

TEST(CheckPoints, WheelSpringForce) {
  using namespace b720::tables::controls;
  ExpectClose(WheelSpringForce(-100.0), -7.05);
  ExpectClose(WheelSpringForce(-1.0), -2.1);
  ExpectClose(WheelSpringForce(0.0), 0.0);
  ExpectClose(WheelSpringForce(1.0), 2.1);
  ExpectClose(WheelSpringForce(100.0), 7.05);
  ExpectClose(WheelSpringForce(-50.5), -4.575);
  ExpectClose(WheelSpringForce(-0.5), -1.05);
  ExpectClose(WheelSpringForce(0.5), 1.05);
  ExpectClose(WheelSpringForce(50.5), 4.575);
  ExpectClose(WheelSpringForce(-150.0), -9.55);
  ExpectClose(WheelSpringForce(150.0), 9.549999999999999);
}

TEST(CheckPoints, AileronInboardStop) {
  using namespace b720::tables::controls;
  ExpectClose(kAileronInboardStopDeg, 17.0);
}

TEST(CheckPoints, AileronOutboardStop) {
  using namespace b720::tables::controls;
  ExpectClose(kAileronOutboardStopDeg, 20.0);
}

TEST(CheckPoints, AileronTabHinge) {
  using namespace b720::tables::controls;
  ExpectClose(AileronTabHinge(-20.0, 0.0), 0.08);
  ExpectClose(AileronTabHinge(-20.0, 30.0), 0.0848);
  ExpectClose(AileronTabHinge(-20.0, 50.0), 0.088);
  ExpectClose(AileronTabHinge(-10.0, 0.0), 0.04);
  ExpectClose(AileronTabHinge(-10.0, 30.0), 0.0424);
  ExpectClose(AileronTabHinge(-10.0, 50.0), 0.044);
  ExpectClose(AileronTabHinge(0.0, 0.0), -0.0);
  ExpectClose(AileronTabHinge(0.0, 30.0), -0.0);
  ExpectClose(AileronTabHinge(0.0, 50.0), -0.0);
  ExpectClose(AileronTabHinge(10.0, 0.0), -0.04);
  ExpectClose(AileronTabHinge(10.0, 30.0), -0.0424);
  ExpectClose(AileronTabHinge(10.0, 50.0), -0.044);
  ExpectClose(AileronTabHinge(20.0, 0.0), -0.08);
  ExpectClose(AileronTabHinge(20.0, 30.0), -0.0848);
  ExpectClose(AileronTabHinge(20.0, 50.0), -0.088);
  ExpectClose(AileronTabHinge(-15.0, 15.0), 0.0618);
  ExpectClose(AileronTabHinge(-15.0, 40.0), 0.0648);
  ExpectClose(AileronTabHinge(-5.0, 15.0), 0.0206);
  ExpectClose(AileronTabHinge(-5.0, 40.0), 0.0216);
  ExpectClose(AileronTabHinge(5.0, 15.0), -0.0206);
  ExpectClose(AileronTabHinge(5.0, 40.0), -0.0216);
  ExpectClose(AileronTabHinge(15.0, 15.0), -0.0618);
  ExpectClose(AileronTabHinge(15.0, 40.0), -0.0648);
  ExpectClose(AileronTabHinge(-30.0, 40.0), 0.1296);
  ExpectClose(AileronTabHinge(30.0, 40.0), -0.1296);
  ExpectClose(AileronTabHinge(5.0, -12.5), -0.02);
  ExpectClose(AileronTabHinge(5.0, 62.5), -0.022);
}

TEST(CheckPoints, ElevQuadrantPerColumnDeg) {
  using namespace b720::tables::controls;
  ExpectClose(kElevQuadrantPerColumnDegDegPerDeg, 1.66);
}

TEST(CheckPoints, ElevQuadrantPerColumn) {
  using namespace b720::tables::controls;
  ExpectClose(kElevQuadrantPerColumnDegPerIn, 2.76);
}

TEST(CheckPoints, ElevTabPerQuadrant) {
  using namespace b720::tables::controls;
  ExpectClose(kElevTabPerQuadrantDegPerDeg, 2.06);
}

TEST(CheckPoints, ElevTabPerColumn) {
  using namespace b720::tables::controls;
  ExpectClose(kElevTabPerColumnDegPerIn, 5.69);
}

TEST(CheckPoints, ElevQuadrantPerServo) {
  using namespace b720::tables::controls;
  ExpectClose(kElevQuadrantPerServoDegPerDeg, 0.202);
}

TEST(CheckPoints, ElevTabPerServo) {
  using namespace b720::tables::controls;
  ExpectClose(kElevTabPerServoDegPerDeg, 0.416);
}

TEST(CheckPoints, ElevatorAeroGain) {
  using namespace b720::tables::controls;
  ExpectClose(kElevatorAeroGain, 1.67);
}

TEST(CheckPoints, ElevatorPerTab) {
  using namespace b720::tables::controls;
  ExpectClose(kElevatorPerTabDegPerDeg, 0.625);
}

TEST(CheckPoints, ElevatorPerServo) {
  using namespace b720::tables::controls;
  ExpectClose(kElevatorPerServoDegPerDeg, 0.26);
}

TEST(CheckPoints, ElevatorUpLimit) {
  using namespace b720::tables::controls;
  ExpectClose(kElevatorUpLimitDeg, -23.5);
}

TEST(CheckPoints, ElevatorDownLimit) {
  using namespace b720::tables::controls;
  ExpectClose(kElevatorDownLimitDeg, 15.0);
}

TEST(CheckPoints, StabilizerMin) {
  using namespace b720::tables::controls;
  ExpectClose(kStabilizerMinDeg, -13.0);
}

TEST(CheckPoints, StabilizerMax) {
  using namespace b720::tables::controls;
  ExpectClose(kStabilizerMaxDeg, 1.5);
}

TEST(CheckPoints, StabilizerTrimRate) {
  using namespace b720::tables::controls;
  ExpectClose(kStabilizerTrimRateDegps, 0.5);
}

TEST(CheckPoints, ElevatorDamperBand) {
  using namespace b720::tables::controls;
  ExpectClose(kElevatorDamperBandDeg, 5.0);
}

TEST(CheckPoints, StickForceGsc) {
  using namespace b720::tables::controls;
  ExpectClose(kStickForceGscFt2, 11.43);
}

TEST(CheckPoints, StickFriction) {
  using namespace b720::tables::controls;
  ExpectClose(kStickFrictionLbf, 2.0);
}

TEST(CheckPoints, ColumnForwardTravel) {
  using namespace b720::tables::controls;
  ExpectClose(kColumnForwardTravelIn, 4.5);
}

TEST(CheckPoints, ColumnAftTravel) {
  using namespace b720::tables::controls;
  ExpectClose(kColumnAftTravelIn, 7.0);
}

TEST(CheckPoints, ColumnCenteringForce) {
  using namespace b720::tables::controls;
  ExpectClose(ColumnCenteringForce(-8.0), -11.4);
  ExpectClose(ColumnCenteringForce(-1.0), -3.0);
  ExpectClose(ColumnCenteringForce(0.0), 0.0);
  ExpectClose(ColumnCenteringForce(1.0), 3.0);
  ExpectClose(ColumnCenteringForce(8.0), 11.4);
  ExpectClose(ColumnCenteringForce(-4.5), -7.2);
  ExpectClose(ColumnCenteringForce(-0.5), -1.5);
  ExpectClose(ColumnCenteringForce(0.5), 1.5);
  ExpectClose(ColumnCenteringForce(4.5), 7.2);
  ExpectClose(ColumnCenteringForce(-12.0), -16.2);
  ExpectClose(ColumnCenteringForce(12.0), 16.2);
}

TEST(CheckPoints, ElevatorTabHingeFlapsUp) {
  using namespace b720::tables::controls;
  ExpectClose(ElevatorTabHingeFlapsUp(-20.0, -20.0), -0.086);
  ExpectClose(ElevatorTabHingeFlapsUp(-20.0, -10.0), -0.078);
  ExpectClose(ElevatorTabHingeFlapsUp(-20.0, 0.0), -0.07);
  ExpectClose(ElevatorTabHingeFlapsUp(-20.0, 10.0), -0.062);
  ExpectClose(ElevatorTabHingeFlapsUp(-20.0, 15.0), -0.058);
  ExpectClose(ElevatorTabHingeFlapsUp(-10.0, -20.0), -0.051);
  ExpectClose(ElevatorTabHingeFlapsUp(-10.0, -10.0), -0.043);
  ExpectClose(ElevatorTabHingeFlapsUp(-10.0, 0.0), -0.035);
  ExpectClose(ElevatorTabHingeFlapsUp(-10.0, 10.0), -0.027);
  ExpectClose(ElevatorTabHingeFlapsUp(-10.0, 15.0), -0.023);
  ExpectClose(ElevatorTabHingeFlapsUp(0.0, -20.0), -0.016);
  ExpectClose(ElevatorTabHingeFlapsUp(0.0, -10.0), -0.008);
  ExpectClose(ElevatorTabHingeFlapsUp(0.0, 0.0), 0.0);
  ExpectClose(ElevatorTabHingeFlapsUp(0.0, 10.0), 0.008);
  ExpectClose(ElevatorTabHingeFlapsUp(0.0, 15.0), 0.012);
  ExpectClose(ElevatorTabHingeFlapsUp(10.0, -20.0), 0.019);
  ExpectClose(ElevatorTabHingeFlapsUp(10.0, -10.0), 0.027);
  ExpectClose(ElevatorTabHingeFlapsUp(10.0, 0.0), 0.035);
  ExpectClose(ElevatorTabHingeFlapsUp(10.0, 10.0), 0.043);
  ExpectClose(ElevatorTabHingeFlapsUp(10.0, 15.0), 0.047);
  ExpectClose(ElevatorTabHingeFlapsUp(20.0, -20.0), 0.054);
  ExpectClose(ElevatorTabHingeFlapsUp(20.0, -10.0), 0.062);
  ExpectClose(ElevatorTabHingeFlapsUp(20.0, 0.0), 0.07);
  ExpectClose(ElevatorTabHingeFlapsUp(20.0, 10.0), 0.078);
  ExpectClose(ElevatorTabHingeFlapsUp(20.0, 15.0), 0.082);
  ExpectClose(ElevatorTabHingeFlapsUp(-15.0, -15.0), -0.0645);
  ExpectClose(ElevatorTabHingeFlapsUp(-15.0, -5.0), -0.05650000000000001);
  ExpectClose(ElevatorTabHingeFlapsUp(-15.0, 5.0), -0.0485);
  ExpectClose(ElevatorTabHingeFlapsUp(-15.0, 12.5), -0.042499999999999996);
  ExpectClose(ElevatorTabHingeFlapsUp(-5.0, -15.0), -0.0295);
  ExpectClose(ElevatorTabHingeFlapsUp(-5.0, -5.0), -0.0215);
  ExpectClose(ElevatorTabHingeFlapsUp(-5.0, 5.0), -0.0135);
  ExpectClose(ElevatorTabHingeFlapsUp(-5.0, 12.5), -0.007500000000000001);
  ExpectClose(ElevatorTabHingeFlapsUp(5.0, -15.0), 0.0055);
  ExpectClose(ElevatorTabHingeFlapsUp(5.0, -5.0), 0.0135);
  ExpectClose(ElevatorTabHingeFlapsUp(5.0, 5.0), 0.0215);
  ExpectClose(ElevatorTabHingeFlapsUp(5.0, 12.5), 0.0275);
  ExpectClose(ElevatorTabHingeFlapsUp(15.0, -15.0), 0.040499999999999994);
  ExpectClose(ElevatorTabHingeFlapsUp(15.0, -5.0), 0.0485);
  ExpectClose(ElevatorTabHingeFlapsUp(15.0, 5.0), 0.05650000000000001);
  ExpectClose(ElevatorTabHingeFlapsUp(15.0, 12.5), 0.0625);
  ExpectClose(ElevatorTabHingeFlapsUp(-30.0, 5.0), -0.101);
  ExpectClose(ElevatorTabHingeFlapsUp(30.0, 5.0), 0.10900000000000001);
  ExpectClose(ElevatorTabHingeFlapsUp(5.0, -28.75), -0.005500000000000001);
  ExpectClose(ElevatorTabHingeFlapsUp(5.0, 23.75), 0.036500000000000005);
}

TEST(CheckPoints, ElevatorTabHingeFlapsDown) {
  using namespace b720::tables::controls;
  ExpectClose(ElevatorTabHingeFlapsDown(-20.0, -20.0), -0.0946);
  ExpectClose(ElevatorTabHingeFlapsDown(-20.0, -10.0), -0.0858);
  ExpectClose(ElevatorTabHingeFlapsDown(-20.0, 0.0), -0.077);
  ExpectClose(ElevatorTabHingeFlapsDown(-20.0, 10.0), -0.0682);
  ExpectClose(ElevatorTabHingeFlapsDown(-20.0, 15.0), -0.0638);
  ExpectClose(ElevatorTabHingeFlapsDown(-10.0, -20.0), -0.0561);
  ExpectClose(ElevatorTabHingeFlapsDown(-10.0, -10.0), -0.0473);
  ExpectClose(ElevatorTabHingeFlapsDown(-10.0, 0.0), -0.0385);
  ExpectClose(ElevatorTabHingeFlapsDown(-10.0, 10.0), -0.0297);
  ExpectClose(ElevatorTabHingeFlapsDown(-10.0, 15.0), -0.0253);
  ExpectClose(ElevatorTabHingeFlapsDown(0.0, -20.0), -0.0176);
  ExpectClose(ElevatorTabHingeFlapsDown(0.0, -10.0), -0.0088);
  ExpectClose(ElevatorTabHingeFlapsDown(0.0, 0.0), 0.0);
  ExpectClose(ElevatorTabHingeFlapsDown(0.0, 10.0), 0.0088);
  ExpectClose(ElevatorTabHingeFlapsDown(0.0, 15.0), 0.0132);
  ExpectClose(ElevatorTabHingeFlapsDown(10.0, -20.0), 0.0209);
  ExpectClose(ElevatorTabHingeFlapsDown(10.0, -10.0), 0.0297);
  ExpectClose(ElevatorTabHingeFlapsDown(10.0, 0.0), 0.0385);
  ExpectClose(ElevatorTabHingeFlapsDown(10.0, 10.0), 0.0473);
  ExpectClose(ElevatorTabHingeFlapsDown(10.0, 15.0), 0.0517);
  ExpectClose(ElevatorTabHingeFlapsDown(20.0, -20.0), 0.0594);
  ExpectClose(ElevatorTabHingeFlapsDown(20.0, -10.0), 0.0682);
  ExpectClose(ElevatorTabHingeFlapsDown(20.0, 0.0), 0.077);
  ExpectClose(ElevatorTabHingeFlapsDown(20.0, 10.0), 0.0858);
  ExpectClose(ElevatorTabHingeFlapsDown(20.0, 15.0), 0.0902);
  ExpectClose(ElevatorTabHingeFlapsDown(-15.0, -15.0), -0.07095);
  ExpectClose(ElevatorTabHingeFlapsDown(-15.0, -5.0), -0.06215);
  ExpectClose(ElevatorTabHingeFlapsDown(-15.0, 5.0), -0.053349999999999995);
  ExpectClose(ElevatorTabHingeFlapsDown(-15.0, 12.5), -0.04675);
  ExpectClose(ElevatorTabHingeFlapsDown(-5.0, -15.0), -0.03245);
  ExpectClose(ElevatorTabHingeFlapsDown(-5.0, -5.0), -0.02365);
  ExpectClose(ElevatorTabHingeFlapsDown(-5.0, 5.0), -0.014849999999999999);
  ExpectClose(ElevatorTabHingeFlapsDown(-5.0, 12.5), -0.00825);
  ExpectClose(ElevatorTabHingeFlapsDown(5.0, -15.0), 0.00605);
  ExpectClose(ElevatorTabHingeFlapsDown(5.0, -5.0), 0.014849999999999999);
  ExpectClose(ElevatorTabHingeFlapsDown(5.0, 5.0), 0.02365);
  ExpectClose(ElevatorTabHingeFlapsDown(5.0, 12.5), 0.03025);
  ExpectClose(ElevatorTabHingeFlapsDown(15.0, -15.0), 0.04455);
  ExpectClose(ElevatorTabHingeFlapsDown(15.0, -5.0), 0.053349999999999995);
  ExpectClose(ElevatorTabHingeFlapsDown(15.0, 5.0), 0.06215);
  ExpectClose(ElevatorTabHingeFlapsDown(15.0, 12.5), 0.06875);
  ExpectClose(ElevatorTabHingeFlapsDown(-30.0, 5.0), -0.1111);
  ExpectClose(ElevatorTabHingeFlapsDown(30.0, 5.0), 0.1199);
  ExpectClose(ElevatorTabHingeFlapsDown(5.0, -28.75), -0.0060500000000000016);
  ExpectClose(ElevatorTabHingeFlapsDown(5.0, 23.75), 0.04015);
}

TEST(CheckPoints, RudQuadrantPerPedal) {
  using namespace b720::tables::controls;
  ExpectClose(kRudQuadrantPerPedalDegPerIn, 9.925);
}

TEST(CheckPoints, RudderPerQuadrant) {
  using namespace b720::tables::controls;
  ExpectClose(kRudderPerQuadrantDegPerDeg, 0.835);
}

TEST(CheckPoints, RudderPerPedal) {
  using namespace b720::tables::controls;
  ExpectClose(kRudderPerPedalDegPerIn, 8.3);
}

TEST(CheckPoints, RudTabRodPerPedal) {
  using namespace b720::tables::controls;
  ExpectClose(kRudTabRodPerPedalInPerIn, 0.73);
}

TEST(CheckPoints, RudValvePerTabRod) {
  using namespace b720::tables::controls;
  ExpectClose(kRudValvePerTabRodInPerIn, 0.893);
}

TEST(CheckPoints, RudderPerValve) {
  using namespace b720::tables::controls;
  ExpectClose(kRudderPerValveDegPerIn, 12.72);
}

TEST(CheckPoints, RudQuadrantPerServo) {
  using namespace b720::tables::controls;
  ExpectClose(kRudQuadrantPerServoDegPerDeg, 0.263);
}

TEST(CheckPoints, RudderPerServo) {
  using namespace b720::tables::controls;
  ExpectClose(kRudderPerServoDegPerDeg, 0.22);
}

TEST(CheckPoints, PedalPerServo) {
  using namespace b720::tables::controls;
  ExpectClose(kPedalPerServoInPerDeg, 0.0265);
}

TEST(CheckPoints, YtdManualPerPedal) {
  using namespace b720::tables::controls;
  ExpectClose(kYtdManualPerPedalInPerIn, 0.775);
}

TEST(CheckPoints, YtdValvePerManual) {
  using namespace b720::tables::controls;
  ExpectClose(kYtdValvePerManualInPerIn, 1.241);
}

TEST(CheckPoints, YtdValvePerPiston) {
  using namespace b720::tables::controls;
  ExpectClose(kYtdValvePerPistonInPerIn, 0.95);
}

TEST(CheckPoints, YtdRudderPerPedal) {
  using namespace b720::tables::controls;
  ExpectClose(kYtdRudderPerPedalDegPerIn, 12.91);
}

TEST(CheckPoints, YtdValvePerDamper) {
  using namespace b720::tables::controls;
  ExpectClose(kYtdValvePerDamperInPerIn, 1.112);
}

TEST(CheckPoints, YtdRudderPerDamper) {
  using namespace b720::tables::controls;
  ExpectClose(kYtdRudderPerDamperDegPerIn, 14.92);
}

TEST(CheckPoints, RudderTabRatio) {
  using namespace b720::tables::controls;
  ExpectClose(kRudderTabRatioDegPerDeg, -0.4);
}

TEST(CheckPoints, RudderProgrammedBoostLimit) {
  using namespace b720::tables::controls;
  ExpectClose(kRudderProgrammedBoostLimitDeg, 17.0);
}

TEST(CheckPoints, RudderLimit) {
  using namespace b720::tables::controls;
  ExpectClose(kRudderLimitDeg, 25.0);
}

TEST(CheckPoints, RudderTabReversal) {
  using namespace b720::tables::controls;
  ExpectClose(kRudderTabReversalDeg, -6.8);
}

TEST(CheckPoints, RudderTabMaxAntibalance) {
  using namespace b720::tables::controls;
  ExpectClose(kRudderTabMaxAntibalanceDeg, 20.0);
}

TEST(CheckPoints, PedalForcePerTabHinge) {
  using namespace b720::tables::controls;
  ExpectClose(kPedalForcePerTabHingeLbfPerPsf, -20.1);
}

TEST(CheckPoints, PedalInertiaAccel) {
  using namespace b720::tables::controls;
  ExpectClose(kPedalInertiaAccelLbfS2PerDeg, 0.0916);
}

TEST(CheckPoints, PedalInertiaDeflection) {
  using namespace b720::tables::controls;
  ExpectClose(kPedalInertiaDeflectionLbfPerDeg, -0.0635);
}

TEST(CheckPoints, PedalFriction) {
  using namespace b720::tables::controls;
  ExpectClose(kPedalFrictionLbf, 8.0);
}

TEST(CheckPoints, PedalForwardStop) {
  using namespace b720::tables::controls;
  ExpectClose(kPedalForwardStopIn, 4.2);
}

TEST(CheckPoints, PedalForwardStopAngle) {
  using namespace b720::tables::controls;
  ExpectClose(kPedalForwardStopAngleDeg, 12.36);
}

TEST(CheckPoints, PedalCenteringForce) {
  using namespace b720::tables::controls;
  ExpectClose(PedalCenteringForce(-4.2), -84.0);
  ExpectClose(PedalCenteringForce(-0.2), -12.0);
  ExpectClose(PedalCenteringForce(0.0), 0.0);
  ExpectClose(PedalCenteringForce(0.2), 12.0);
  ExpectClose(PedalCenteringForce(4.2), 84.0);
  ExpectClose(PedalCenteringForce(-2.2), -48.0);
  ExpectClose(PedalCenteringForce(-0.1), -6.0);
  ExpectClose(PedalCenteringForce(0.1), 6.0);
  ExpectClose(PedalCenteringForce(2.2), 48.0);
  ExpectClose(PedalCenteringForce(-6.300000000000001), -121.80000000000003);
  ExpectClose(PedalCenteringForce(6.300000000000001), 121.80000000000003);
}

TEST(CheckPoints, QBellowsGradient) {
  using namespace b720::tables::controls;
  ExpectClose(kQBellowsGradientLbfPerPsfDeg, 0.064);
}

TEST(CheckPoints, QSpringGradient) {
  using namespace b720::tables::controls;
  ExpectClose(kQSpringGradientLbfPerIn, 5.0);
}

TEST(CheckPoints, RudderTrimSpringGradient) {
  using namespace b720::tables::controls;
  ExpectClose(kRudderTrimSpringGradientLbfPerIn, 15.0);
}

TEST(CheckPoints, RudderTabHinge) {
  using namespace b720::tables::controls;
  ExpectClose(RudderTabHinge(-25.0, -15.0), 0.0765);
  ExpectClose(RudderTabHinge(-25.0, 0.0), 0.0945);
  ExpectClose(RudderTabHinge(-25.0, 15.0), 0.1125);
  ExpectClose(RudderTabHinge(-17.0, -15.0), 0.0585);
  ExpectClose(RudderTabHinge(-17.0, 0.0), 0.0765);
  ExpectClose(RudderTabHinge(-17.0, 15.0), 0.0945);
  ExpectClose(RudderTabHinge(-10.0, -15.0), 0.027);
  ExpectClose(RudderTabHinge(-10.0, 0.0), 0.045);
  ExpectClose(RudderTabHinge(-10.0, 15.0), 0.063);
  ExpectClose(RudderTabHinge(0.0, -15.0), -0.018);
  ExpectClose(RudderTabHinge(0.0, 0.0), 0.0);
  ExpectClose(RudderTabHinge(0.0, 15.0), 0.018);
  ExpectClose(RudderTabHinge(10.0, -15.0), -0.063);
  ExpectClose(RudderTabHinge(10.0, 0.0), -0.045);
  ExpectClose(RudderTabHinge(10.0, 15.0), -0.027);
  ExpectClose(RudderTabHinge(17.0, -15.0), -0.0945);
  ExpectClose(RudderTabHinge(17.0, 0.0), -0.0765);
  ExpectClose(RudderTabHinge(17.0, 15.0), -0.0585);
  ExpectClose(RudderTabHinge(25.0, -15.0), -0.1125);
  ExpectClose(RudderTabHinge(25.0, 0.0), -0.0945);
  ExpectClose(RudderTabHinge(25.0, 15.0), -0.0765);
  ExpectClose(RudderTabHinge(-21.0, -7.5), 0.0765);
  ExpectClose(RudderTabHinge(-21.0, 7.5), 0.0945);
  ExpectClose(RudderTabHinge(-13.5, -7.5), 0.051750000000000004);
  ExpectClose(RudderTabHinge(-13.5, 7.5), 0.06974999999999999);
  ExpectClose(RudderTabHinge(-5.0, -7.5), 0.013499999999999998);
  ExpectClose(RudderTabHinge(-5.0, 7.5), 0.0315);
  ExpectClose(RudderTabHinge(5.0, -7.5), -0.0315);
  ExpectClose(RudderTabHinge(5.0, 7.5), -0.013499999999999998);
  ExpectClose(RudderTabHinge(13.5, -7.5), -0.06974999999999999);
  ExpectClose(RudderTabHinge(13.5, 7.5), -0.051750000000000004);
  ExpectClose(RudderTabHinge(21.0, -7.5), -0.0945);
  ExpectClose(RudderTabHinge(21.0, 7.5), -0.0765);
  ExpectClose(RudderTabHinge(-37.5, 7.5), 0.10350000000000001);
  ExpectClose(RudderTabHinge(37.5, 7.5), -0.08549999999999999);
  ExpectClose(RudderTabHinge(5.0, -22.5), -0.0405);
  ExpectClose(RudderTabHinge(5.0, 22.5), -0.0045000000000000005);
}

TEST(CheckPoints, RudderBoostLimit) {
  using namespace b720::tables::controls;
  ExpectClose(RudderBoostLimit(0.0), 25.0);
  ExpectClose(RudderBoostLimit(160.0), 25.0);
  ExpectClose(RudderBoostLimit(200.0), 16.0);
  ExpectClose(RudderBoostLimit(250.0), 10.24);
  ExpectClose(RudderBoostLimit(300.0), 7.11111);
  ExpectClose(RudderBoostLimit(350.0), 5.22449);
  ExpectClose(RudderBoostLimit(400.0), 4.0);
  ExpectClose(RudderBoostLimit(80.0), 25.0);
  ExpectClose(RudderBoostLimit(180.0), 20.5);
  ExpectClose(RudderBoostLimit(225.0), 13.120000000000001);
  ExpectClose(RudderBoostLimit(275.0), 8.675555);
  ExpectClose(RudderBoostLimit(325.0), 6.1678);
  ExpectClose(RudderBoostLimit(375.0), 4.612245);
  ExpectClose(RudderBoostLimit(-100.0), 25.0);
  ExpectClose(RudderBoostLimit(500.0), 4.0);
}

TEST(CheckPoints, RudderPcuTimeConstant) {
  using namespace b720::tables::controls;
  ExpectClose(kRudderPcuTimeConstantS, 0.1);
}

TEST(CheckPoints, SpoilerFullDeflectionSpeed) {
  using namespace b720::tables::controls;
  ExpectClose(kSpoilerFullDeflectionSpeedKt, 200.0);
}

TEST(CheckPoints, AirbrakeMaxDeflection) {
  using namespace b720::tables::controls;
  ExpectClose(AirbrakeMaxDeflection(0.0), 60.0);
  ExpectClose(AirbrakeMaxDeflection(200.0), 60.0);
  ExpectClose(AirbrakeMaxDeflection(250.0), 38.4);
  ExpectClose(AirbrakeMaxDeflection(300.0), 26.6667);
  ExpectClose(AirbrakeMaxDeflection(350.0), 19.5918);
  ExpectClose(AirbrakeMaxDeflection(400.0), 15.0);
  ExpectClose(AirbrakeMaxDeflection(100.0), 60.0);
  ExpectClose(AirbrakeMaxDeflection(225.0), 49.2);
  ExpectClose(AirbrakeMaxDeflection(275.0), 32.53335);
  ExpectClose(AirbrakeMaxDeflection(325.0), 23.12925);
  ExpectClose(AirbrakeMaxDeflection(375.0), 17.2959);
  ExpectClose(AirbrakeMaxDeflection(-100.0), 60.0);
  ExpectClose(AirbrakeMaxDeflection(500.0), 15.0);
}

TEST(CheckPoints, SpoilerPerWheel) {
  using namespace b720::tables::controls;
  ExpectClose(SpoilerPerWheel(0.0), 0.0);
  ExpectClose(SpoilerPerWheel(10.0), 0.0);
  ExpectClose(SpoilerPerWheel(50.0), 17.7778);
  ExpectClose(SpoilerPerWheel(100.0), 40.0);
  ExpectClose(SpoilerPerWheel(5.0), 0.0);
  ExpectClose(SpoilerPerWheel(30.0), 8.8889);
  ExpectClose(SpoilerPerWheel(75.0), 28.8889);
  ExpectClose(SpoilerPerWheel(-25.0), 0.0);
  ExpectClose(SpoilerPerWheel(125.0), 40.0);
}

TEST(CheckPoints, SpoilerUpWingWithAirbrake) {
  using namespace b720::tables::controls;
  ExpectClose(SpoilerUpWingWithAirbrake(0.0, 0.0), 0.0);
  ExpectClose(SpoilerUpWingWithAirbrake(0.0, 20.0), 20.0);
  ExpectClose(SpoilerUpWingWithAirbrake(0.0, 40.0), 40.0);
  ExpectClose(SpoilerUpWingWithAirbrake(0.0, 60.0), 60.0);
  ExpectClose(SpoilerUpWingWithAirbrake(10.0, 0.0), 0.0);
  ExpectClose(SpoilerUpWingWithAirbrake(10.0, 20.0), 20.0);
  ExpectClose(SpoilerUpWingWithAirbrake(10.0, 40.0), 40.0);
  ExpectClose(SpoilerUpWingWithAirbrake(10.0, 60.0), 60.0);
  ExpectClose(SpoilerUpWingWithAirbrake(50.0, 0.0), 17.7778);
  ExpectClose(SpoilerUpWingWithAirbrake(50.0, 20.0), 37.7778);
  ExpectClose(SpoilerUpWingWithAirbrake(50.0, 40.0), 57.7778);
  ExpectClose(SpoilerUpWingWithAirbrake(50.0, 60.0), 60.0);
  ExpectClose(SpoilerUpWingWithAirbrake(100.0, 0.0), 40.0);
  ExpectClose(SpoilerUpWingWithAirbrake(100.0, 20.0), 60.0);
  ExpectClose(SpoilerUpWingWithAirbrake(100.0, 40.0), 60.0);
  ExpectClose(SpoilerUpWingWithAirbrake(100.0, 60.0), 60.0);
  ExpectClose(SpoilerUpWingWithAirbrake(5.0, 10.0), 10.0);
  ExpectClose(SpoilerUpWingWithAirbrake(5.0, 30.0), 30.0);
  ExpectClose(SpoilerUpWingWithAirbrake(5.0, 50.0), 50.0);
  ExpectClose(SpoilerUpWingWithAirbrake(30.0, 10.0), 18.8889);
  ExpectClose(SpoilerUpWingWithAirbrake(30.0, 30.0), 38.8889);
  ExpectClose(SpoilerUpWingWithAirbrake(30.0, 50.0), 54.44445);
  ExpectClose(SpoilerUpWingWithAirbrake(75.0, 10.0), 38.8889);
  ExpectClose(SpoilerUpWingWithAirbrake(75.0, 30.0), 53.8889);
  ExpectClose(SpoilerUpWingWithAirbrake(75.0, 50.0), 59.44445);
  ExpectClose(SpoilerUpWingWithAirbrake(-25.0, 30.0), 30.0);
  ExpectClose(SpoilerUpWingWithAirbrake(125.0, 30.0), 60.0);
  ExpectClose(SpoilerUpWingWithAirbrake(30.0, -15.0), 8.8889);
  ExpectClose(SpoilerUpWingWithAirbrake(30.0, 75.0), 60.0);
}

TEST(CheckPoints, SpoilerDownWingWithAirbrake) {
  using namespace b720::tables::controls;
  ExpectClose(SpoilerDownWingWithAirbrake(0.0, 0.0), 0.0);
  ExpectClose(SpoilerDownWingWithAirbrake(0.0, 20.0), 20.0);
  ExpectClose(SpoilerDownWingWithAirbrake(0.0, 40.0), 40.0);
  ExpectClose(SpoilerDownWingWithAirbrake(0.0, 60.0), 60.0);
  ExpectClose(SpoilerDownWingWithAirbrake(10.0, 0.0), 0.0);
  ExpectClose(SpoilerDownWingWithAirbrake(10.0, 20.0), 20.0);
  ExpectClose(SpoilerDownWingWithAirbrake(10.0, 40.0), 40.0);
  ExpectClose(SpoilerDownWingWithAirbrake(10.0, 60.0), 60.0);
  ExpectClose(SpoilerDownWingWithAirbrake(50.0, 0.0), 0.0);
  ExpectClose(SpoilerDownWingWithAirbrake(50.0, 20.0), 2.22222);
  ExpectClose(SpoilerDownWingWithAirbrake(50.0, 40.0), 22.2222);
  ExpectClose(SpoilerDownWingWithAirbrake(50.0, 60.0), 42.2222);
  ExpectClose(SpoilerDownWingWithAirbrake(100.0, 0.0), 0.0);
  ExpectClose(SpoilerDownWingWithAirbrake(100.0, 20.0), 0.0);
  ExpectClose(SpoilerDownWingWithAirbrake(100.0, 40.0), 0.0);
  ExpectClose(SpoilerDownWingWithAirbrake(100.0, 60.0), 20.0);
  ExpectClose(SpoilerDownWingWithAirbrake(5.0, 10.0), 10.0);
  ExpectClose(SpoilerDownWingWithAirbrake(5.0, 30.0), 30.0);
  ExpectClose(SpoilerDownWingWithAirbrake(5.0, 50.0), 50.0);
  ExpectClose(SpoilerDownWingWithAirbrake(30.0, 10.0), 5.555555);
  ExpectClose(SpoilerDownWingWithAirbrake(30.0, 30.0), 21.111105000000002);
  ExpectClose(SpoilerDownWingWithAirbrake(30.0, 50.0), 41.1111);
  ExpectClose(SpoilerDownWingWithAirbrake(75.0, 10.0), 0.555555);
  ExpectClose(SpoilerDownWingWithAirbrake(75.0, 30.0), 6.111105);
  ExpectClose(SpoilerDownWingWithAirbrake(75.0, 50.0), 21.1111);
  ExpectClose(SpoilerDownWingWithAirbrake(-25.0, 30.0), 30.0);
  ExpectClose(SpoilerDownWingWithAirbrake(125.0, 30.0), 0.0);
  ExpectClose(SpoilerDownWingWithAirbrake(30.0, -15.0), 0.0);
  ExpectClose(SpoilerDownWingWithAirbrake(30.0, 75.0), 51.1111);
}

TEST(CheckPoints, OutboardAirbrakeFlapSchedule) {
  using namespace b720::tables::controls;
  ExpectClose(OutboardAirbrakeFlapSchedule(40.0), 0.0);
  ExpectClose(OutboardAirbrakeFlapSchedule(50.0), 7.0);
  ExpectClose(OutboardAirbrakeFlapSchedule(45.0), 3.5);
  ExpectClose(OutboardAirbrakeFlapSchedule(37.5), 0.0);
  ExpectClose(OutboardAirbrakeFlapSchedule(52.5), 7.0);
}

TEST(CheckPoints, AirbrakeMax) {
  using namespace b720::tables::controls;
  ExpectClose(kAirbrakeMaxDeg, 60.0);
}

TEST(CheckPoints, EngineThrust) {
  using namespace b720::tables::engine;
  ExpectClose(EngineThrust(0.0, 0.0, 0.0), 900.0);
  ExpectClose(EngineThrust(0.0, 0.0, 10000.0), 664.65);
  ExpectClose(EngineThrust(0.0, 0.0, 20000.0), 479.52);
  ExpectClose(EngineThrust(0.0, 0.2, 0.0), 630.0);
  ExpectClose(EngineThrust(0.0, 0.2, 10000.0), 465.255);
  ExpectClose(EngineThrust(0.0, 0.2, 20000.0), 335.664);
  ExpectClose(EngineThrust(0.0, 0.4, 0.0), 360.0);
  ExpectClose(EngineThrust(0.0, 0.4, 10000.0), 265.86);
  ExpectClose(EngineThrust(0.0, 0.4, 20000.0), 191.808);
  ExpectClose(EngineThrust(0.2, 0.0, 0.0), 2591.48);
  ExpectClose(EngineThrust(0.2, 0.0, 10000.0), 1916.49);
  ExpectClose(EngineThrust(0.2, 0.0, 20000.0), 1382.89);
  ExpectClose(EngineThrust(0.2, 0.2, 0.0), 2231.97);
  ExpectClose(EngineThrust(0.2, 0.2, 10000.0), 1661.24);
  ExpectClose(EngineThrust(0.2, 0.2, 20000.0), 1204.13);
  ExpectClose(EngineThrust(0.2, 0.4, 0.0), 1967.12);
  ExpectClose(EngineThrust(0.2, 0.4, 10000.0), 1473.87);
  ExpectClose(EngineThrust(0.2, 0.4, 20000.0), 1075.39);
  ExpectClose(EngineThrust(0.4, 0.0, 0.0), 5363.85);
  ExpectClose(EngineThrust(0.4, 0.0, 10000.0), 3968.28);
  ExpectClose(EngineThrust(0.4, 0.0, 20000.0), 2863.52);
  ExpectClose(EngineThrust(0.4, 0.2, 0.0), 4857.63);
  ExpectClose(EngineThrust(0.4, 0.2, 10000.0), 3621.49);
  ExpectClose(EngineThrust(0.4, 0.2, 20000.0), 2627.57);
  ExpectClose(EngineThrust(0.4, 0.4, 0.0), 4601.21);
  ExpectClose(EngineThrust(0.4, 0.4, 10000.0), 3453.81);
  ExpectClose(EngineThrust(0.4, 0.4, 20000.0), 2523.6);
  ExpectClose(EngineThrust(0.6, 0.0, 0.0), 8774.77);
  ExpectClose(EngineThrust(0.6, 0.0, 10000.0), 6492.64);
  ExpectClose(EngineThrust(0.6, 0.0, 20000.0), 4685.17);
  ExpectClose(EngineThrust(0.6, 0.2, 0.0), 8088.04);
  ExpectClose(EngineThrust(0.6, 0.2, 10000.0), 6033.23);
  ExpectClose(EngineThrust(0.6, 0.2, 20000.0), 4378.86);
  ExpectClose(EngineThrust(0.6, 0.4, 0.0), 7842.01);
  ExpectClose(EngineThrust(0.6, 0.4, 10000.0), 5889.78);
  ExpectClose(EngineThrust(0.6, 0.4, 20000.0), 4305.37);
  ExpectClose(EngineThrust(0.8, 0.0, 0.0), 12680.2);
  ExpectClose(EngineThrust(0.8, 0.0, 10000.0), 9382.97);
  ExpectClose(EngineThrust(0.8, 0.0, 20000.0), 6770.93);
  ExpectClose(EngineThrust(0.8, 0.2, 0.0), 11786.8);
  ExpectClose(EngineThrust(0.8, 0.2, 10000.0), 8794.61);
  ExpectClose(EngineThrust(0.8, 0.2, 20000.0), 6384.04);
  ExpectClose(EngineThrust(0.8, 0.4, 0.0), 11552.6);
  ExpectClose(EngineThrust(0.8, 0.4, 10000.0), 8678.91);
  ExpectClose(EngineThrust(0.8, 0.4, 20000.0), 6345.45);
  ExpectClose(EngineThrust(1.0, 0.0, 0.0), 17000.0);
  ExpectClose(EngineThrust(1.0, 0.0, 10000.0), 12580.0);
  ExpectClose(EngineThrust(1.0, 0.0, 20000.0), 9078.0);
  ExpectClose(EngineThrust(1.0, 0.2, 0.0), 15878.0);
  ExpectClose(EngineThrust(1.0, 0.2, 10000.0), 11849.0);
  ExpectClose(EngineThrust(1.0, 0.2, 20000.0), 8602.0);
  ExpectClose(EngineThrust(1.0, 0.4, 0.0), 15657.0);
  ExpectClose(EngineThrust(1.0, 0.4, 10000.0), 11764.0);
  ExpectClose(EngineThrust(1.0, 0.4, 20000.0), 8602.0);
  ExpectClose(EngineThrust(0.1, 0.1, 5000.0), 1382.6356250000001);
  ExpectClose(EngineThrust(0.1, 0.1, 15000.0), 1013.729875);
  ExpectClose(EngineThrust(0.1, 0.30000000000000004, 5000.0), 1131.914375);
  ExpectClose(EngineThrust(0.1, 0.30000000000000004, 15000.0), 834.1521250000001);
  ExpectClose(EngineThrust(0.30000000000000004, 0.1, 5000.0), 3276.55375);
  ExpectClose(EngineThrust(0.30000000000000004, 0.1, 15000.0), 2405.70125);
  ExpectClose(EngineThrust(0.30000000000000004, 0.30000000000000004, 5000.0), 2983.5425);
  ExpectClose(EngineThrust(0.30000000000000004, 0.30000000000000004, 15000.0), 2205.1375);
  ExpectClose(EngineThrust(0.5, 0.1, 5000.0), 5899.99125);
  ExpectClose(EngineThrust(0.5, 0.1, 15000.0), 4333.845);
  ExpectClose(EngineThrust(0.5, 0.30000000000000004, 5000.0), 5548.4);
  ExpectClose(EngineThrust(0.5, 0.30000000000000004, 15000.0), 4104.213749999999);
  ExpectClose(EngineThrust(0.7, 0.1, 5000.0), 9004.1575);
  ExpectClose(EngineThrust(0.7, 0.1, 15000.0), 6615.30625);
  ExpectClose(EngineThrust(0.7, 0.30000000000000004, 5000.0), 8583.247499999998);
  ExpectClose(EngineThrust(0.7, 0.30000000000000004, 15000.0), 6351.281249999999);
  ExpectClose(EngineThrust(0.9, 0.1, 5000.0), 12493.9475);
  ExpectClose(EngineThrust(0.9, 0.1, 15000.0), 9180.19375);
  ExpectClose(EngineThrust(0.9, 0.30000000000000004, 5000.0), 11995.115);
  ExpectClose(EngineThrust(0.9, 0.30000000000000004, 15000.0), 8877.501250000001);
  ExpectClose(EngineThrust(-0.25, 0.30000000000000004, 15000.0), 314.64675);
  ExpectClose(EngineThrust(1.25, 0.30000000000000004, 15000.0), 10204.25);
  ExpectClose(EngineThrust(0.5, -0.1, 15000.0), 4502.4025);
  ExpectClose(EngineThrust(0.5, 0.5, 15000.0), 4043.14);
  ExpectClose(EngineThrust(0.5, 0.30000000000000004, -5000.0), 6347.2225);
  ExpectClose(EngineThrust(0.5, 0.30000000000000004, 25000.0), 3458.85);
}

TEST(CheckPoints, EngineEpr) {
  using namespace b720::tables::engine;
  ExpectClose(EngineEpr(0.0), 1.0);
  ExpectClose(EngineEpr(0.2), 1.24835);
  ExpectClose(EngineEpr(0.4), 1.4324);
  ExpectClose(EngineEpr(0.6), 1.59809);
  ExpectClose(EngineEpr(0.8), 1.75286);
  ExpectClose(EngineEpr(1.0), 1.9);
  ExpectClose(EngineEpr(0.1), 1.1241750000000001);
  ExpectClose(EngineEpr(0.30000000000000004), 1.3403749999999999);
  ExpectClose(EngineEpr(0.5), 1.515245);
  ExpectClose(EngineEpr(0.7), 1.675475);
  ExpectClose(EngineEpr(0.9), 1.82643);
  ExpectClose(EngineEpr(-0.25), 1.0);
  ExpectClose(EngineEpr(1.25), 1.9);
}

TEST(CheckPoints, EngineN2) {
  using namespace b720::tables::engine;
  ExpectClose(EngineN2(0.0), 60.0);
  ExpectClose(EngineN2(0.2), 79.3876);
  ExpectClose(EngineN2(0.4), 86.4842);
  ExpectClose(EngineN2(0.6), 91.7854);
  ExpectClose(EngineN2(0.8), 96.1785);
  ExpectClose(EngineN2(1.0), 100.0);
  ExpectClose(EngineN2(0.1), 69.69380000000001);
  ExpectClose(EngineN2(0.30000000000000004), 82.9359);
  ExpectClose(EngineN2(0.5), 89.1348);
  ExpectClose(EngineN2(0.7), 93.98194999999998);
  ExpectClose(EngineN2(0.9), 98.08924999999999);
  ExpectClose(EngineN2(-0.25), 60.0);
  ExpectClose(EngineN2(1.25), 100.0);
}

TEST(CheckPoints, EngineN1) {
  using namespace b720::tables::engine;
  ExpectClose(EngineN1(0.0), 30.0);
  ExpectClose(EngineN1(0.2), 56.6512);
  ExpectClose(EngineN1(0.4), 70.3956);
  ExpectClose(EngineN1(0.6), 81.5215);
  ExpectClose(EngineN1(0.8), 91.2283);
  ExpectClose(EngineN1(1.0), 100.0);
  ExpectClose(EngineN1(0.1), 43.3256);
  ExpectClose(EngineN1(0.30000000000000004), 63.5234);
  ExpectClose(EngineN1(0.5), 75.95855);
  ExpectClose(EngineN1(0.7), 86.3749);
  ExpectClose(EngineN1(0.9), 95.61415);
  ExpectClose(EngineN1(-0.25), 30.0);
  ExpectClose(EngineN1(1.25), 100.0);
}

TEST(CheckPoints, EngineEgt) {
  using namespace b720::tables::engine;
  ExpectClose(EngineEgt(0.0), 810.0);
  ExpectClose(EngineEgt(0.2), 882.0);
  ExpectClose(EngineEgt(0.4), 954.0);
  ExpectClose(EngineEgt(0.6), 1026.0);
  ExpectClose(EngineEgt(0.8), 1098.0);
  ExpectClose(EngineEgt(1.0), 1170.0);
  ExpectClose(EngineEgt(0.1), 846.0);
  ExpectClose(EngineEgt(0.30000000000000004), 918.0);
  ExpectClose(EngineEgt(0.5), 990.0);
  ExpectClose(EngineEgt(0.7), 1062.0);
  ExpectClose(EngineEgt(0.9), 1134.0);
  ExpectClose(EngineEgt(-0.25), 810.0);
  ExpectClose(EngineEgt(1.25), 1170.0);
}

TEST(CheckPoints, EngineFuelFlow) {
  using namespace b720::tables::engine;
  ExpectClose(EngineFuelFlow(0.0, 0.0), 600.0);
  ExpectClose(EngineFuelFlow(0.0, 0.2), 600.0);
  ExpectClose(EngineFuelFlow(0.0, 0.4), 600.0);
  ExpectClose(EngineFuelFlow(4000.0, 0.0), 2800.0);
  ExpectClose(EngineFuelFlow(4000.0, 0.2), 3080.0);
  ExpectClose(EngineFuelFlow(4000.0, 0.4), 3360.0);
  ExpectClose(EngineFuelFlow(8000.0, 0.0), 5000.0);
  ExpectClose(EngineFuelFlow(8000.0, 0.2), 5560.0);
  ExpectClose(EngineFuelFlow(8000.0, 0.4), 6120.0);
  ExpectClose(EngineFuelFlow(12000.0, 0.0), 7200.0);
  ExpectClose(EngineFuelFlow(12000.0, 0.2), 8040.0);
  ExpectClose(EngineFuelFlow(12000.0, 0.4), 8880.0);
  ExpectClose(EngineFuelFlow(17000.0, 0.0), 9950.0);
  ExpectClose(EngineFuelFlow(17000.0, 0.2), 11140.0);
  ExpectClose(EngineFuelFlow(17000.0, 0.4), 12330.0);
  ExpectClose(EngineFuelFlow(2000.0, 0.1), 1770.0);
  ExpectClose(EngineFuelFlow(2000.0, 0.30000000000000004), 1910.0);
  ExpectClose(EngineFuelFlow(6000.0, 0.1), 4110.0);
  ExpectClose(EngineFuelFlow(6000.0, 0.30000000000000004), 4530.0);
  ExpectClose(EngineFuelFlow(10000.0, 0.1), 6450.0);
  ExpectClose(EngineFuelFlow(10000.0, 0.30000000000000004), 7150.0);
  ExpectClose(EngineFuelFlow(14500.0, 0.1), 9082.5);
  ExpectClose(EngineFuelFlow(14500.0, 0.30000000000000004), 10097.5);
  ExpectClose(EngineFuelFlow(-4250.0, 0.30000000000000004), -2183.75);
  ExpectClose(EngineFuelFlow(21250.0, 0.30000000000000004), 14518.75);
  ExpectClose(EngineFuelFlow(10000.0, -0.1), 6100.0);
  ExpectClose(EngineFuelFlow(10000.0, 0.5), 7500.0);
}

TEST(CheckPoints, EngineSpoolTimeConstant) {
  using namespace b720::tables::engine;
  ExpectClose(EngineSpoolTimeConstant(0.0), 3.0);
  ExpectClose(EngineSpoolTimeConstant(0.3), 1.5);
  ExpectClose(EngineSpoolTimeConstant(0.6), 0.8);
  ExpectClose(EngineSpoolTimeConstant(1.0), 0.8);
  ExpectClose(EngineSpoolTimeConstant(0.15), 2.25);
  ExpectClose(EngineSpoolTimeConstant(0.44999999999999996), 1.1500000000000001);
  ExpectClose(EngineSpoolTimeConstant(0.8), 0.8);
  ExpectClose(EngineSpoolTimeConstant(-0.25), 3.0);
  ExpectClose(EngineSpoolTimeConstant(1.25), 0.8);
}

TEST(CheckPoints, EngineMaxContinuous) {
  using namespace b720::tables::engine;
  ExpectClose(kEngineMaxContinuousLbf, 14500.0);
}

TEST(CheckPoints, EngineTakeoffThrust) {
  using namespace b720::tables::engine;
  ExpectClose(kEngineTakeoffThrustLbf, 17000.0);
}
