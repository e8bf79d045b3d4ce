// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aero/roll.yaml   Template: check_points_test.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Check points: every table at its breakpoints, cell midpoints and outside its
// range, every formula across its domain and branches, every constant. Expected
// values come from the independent Python reference evaluator (b720gen/interp.py).

#include <cmath>

#include <gtest/gtest.h>

#include "b720/tables/aero/roll.h"

namespace {

void ExpectClose(double got, double want) { EXPECT_NEAR(got, want, 1e-12 * (1.0 + std::fabs(want))); }

}  // namespace

TEST(RollCheckPoints, ClSideslip) {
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

TEST(RollCheckPoints, ClRollRate) {
  using namespace b720::tables::aero;
  ExpectClose(ClRollRate(60.0), -0.0072195462478184995);
  ExpectClose(ClRollRate(400.0), -0.0050122164048865625);
  ExpectClose(ClRollRate(230.0), -0.00611588132635253);
  ExpectClose(ClRollRate(162.0), -0.006557347294938919);
}

TEST(RollCheckPoints, ClYawRate) {
  using namespace b720::tables::aero;
  ExpectClose(ClYawRate(0.0, 0.0), 0.0009424083769633508);
  ExpectClose(ClYawRate(2.0, 50.0), 0.009406631762652707);
  ExpectClose(ClYawRate(1.0, 25.0), 0.005174520069808029);
  ExpectClose(ClYawRate(0.6, 15.0), 0.0034816753926701573);
}

TEST(RollCheckPoints, DclSpoilerBar) {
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

TEST(RollCheckPoints, SpoilerAeroelasticRatio) {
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

TEST(RollCheckPoints, ClAileronInboard) {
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

TEST(RollCheckPoints, AileronAeroelasticInboard) {
  using namespace b720::tables::aero;
  ExpectClose(AileronAeroelasticInboard(60.0), 0.799);
  ExpectClose(AileronAeroelasticInboard(400.0), 0.17000000000000004);
  ExpectClose(AileronAeroelasticInboard(230.0), 0.4845);
  ExpectClose(AileronAeroelasticInboard(162.0), 0.6103000000000001);
}

TEST(RollCheckPoints, ClAileronOutboard) {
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

TEST(RollCheckPoints, AileronAeroelasticOutboard) {
  using namespace b720::tables::aero;
  ExpectClose(AileronAeroelasticOutboard(60.0), 0.6759999999999999);
  ExpectClose(AileronAeroelasticOutboard(400.0), -0.395);
  ExpectClose(AileronAeroelasticOutboard(230.0), 0.14049999999999996);
  ExpectClose(AileronAeroelasticOutboard(162.0), 0.3547);
}

TEST(RollCheckPoints, AileronOutboardRatio) {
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

TEST(RollCheckPoints, ClRudder) {
  using namespace b720::tables::aero;
  ExpectClose(ClRudder(0.0, 0.0), 0.00065);
  ExpectClose(ClRudder(50.0, 2.0), 0.00014999999999999996);
  ExpectClose(ClRudder(25.0, 1.0), 0.0003999999999999999);
  ExpectClose(ClRudder(15.0, 0.6), 0.0005);
}
