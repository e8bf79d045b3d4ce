// SPDX-License-Identifier: MIT
// Tables 10-15 as printed in the report, typed here independently of tables/*.yaml:
// every printed number at its breakpoints, and midpoints against hand interpolation.

#include <gtest/gtest.h>

#include "b720/tables/aero/drag.h"
#include "b720/tables/aero/lift.h"
#include "b720/tables/aero/pitch.h"

namespace {

using namespace b720::tables::aero;

constexpr double kTol = 1e-12;

TEST(Table10Test, EveryPrintedValue) {
  const double alpha[] = {0, 4, 8, 10, 12, 14, 16};
  const double flap[] = {0, 30, 50};
  const double cl[7][3] = {{.12, .575, .755},  {.475, .93, 1.115}, {.825, 1.29, 1.465}, {1.0, 1.45, 1.60},
                           {1.155, 1.57, 1.70}, {1.245, 1.635, 1.75}, {1.27, 1.645, 1.75}};
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(ClBasic(alpha[i], flap[j]), cl[i][j], kTol) << i << "," << j;
  }
}

TEST(Table10Test, MidpointsInterpolateLinearly) {
  // alpha 6, flaps 0: (.475 + .825)/2; flaps 40 at alpha 4: (.93 + 1.115)/2.
  EXPECT_NEAR(ClBasic(6.0, 0.0), 0.65, kTol);
  EXPECT_NEAR(ClBasic(4.0, 40.0), 1.0225, kTol);
  // alpha 11, flaps 15: bilinear of 1.0, 1.155, 1.45, 1.57.
  EXPECT_NEAR(ClBasic(11.0, 15.0), 0.5 * (0.5 * (1.0 + 1.155)) + 0.5 * (0.5 * (1.45 + 1.57)), kTol);
}

TEST(Table10Test, FlapsClampAndAlphaExtrapolates) {
  EXPECT_NEAR(ClBasic(4.0, 60.0), 1.115, kTol);
  EXPECT_NEAR(ClBasic(-2.0, 0.0), 0.12 - 0.5 * (0.475 - 0.12), kTol);
}

TEST(Table11Test, EveryPrintedValue) {
  const double mach[] = {0, .2, .4};
  const double h[] = {0, 10000, 20000};
  const double v[3][3] = {{0, 0, 0}, {-.005, 0, 0}, {-.02, -.015, -.005}};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(Dcl0MachAltitude(mach[i], h[j]), v[i][j], kTol);
  }
  EXPECT_NEAR(Dcl0MachAltitude(0.3, 5000.0), 0.25 * (-.005 + 0 - .02 - .015), kTol);
}

TEST(Table12Test, EveryPrintedValue) {
  const double mach[] = {0, .2, .4};
  const double h[] = {0, 10000, 20000};
  const double v[3][3] = {{0, 0, 0}, {-.004, -.00225, -.001}, {-.0135, -.009, -.005}};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(DclaMachAltitude(mach[i], h[j]), v[i][j], kTol);
  }
  EXPECT_NEAR(DclaMachAltitude(0.4, 15000.0), 0.5 * (-.009 - .005), kTol);
}

TEST(Table13Test, EveryPrintedValue) {
  const double ab[] = {20, 40, 60};
  const double cl[] = {0, .2, .4, .6, .8};
  const double v[3][5] = {{.0050, .0055, .0060, .0070, .0082},
                          {.0116, .0131, .0144, .0165, .0300},
                          {.0200, .0220, .0245, .0310, .0415}};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 5; ++j) EXPECT_NEAR(DcdAirbrakeFlapsUp(ab[i], cl[j]), v[i][j], kTol);
  }
  EXPECT_NEAR(DcdAirbrakeFlapsUp(0.0, 0.4), 0.0, kTol);  // closed airbrake row
  EXPECT_NEAR(DcdAirbrakeFlapsUp(50.0, 0.5), 0.25 * (.0144 + .0165 + .0245 + .0310), kTol);
}

TEST(Table14Test, EveryPrintedValue) {
  const double beta[] = {-20, -15, -10, -5, 0, 5, 10, 15, 20};
  const double dr[] = {0, 15, 25};
  const double v[9][3] = {{.076, .09, .099}, {.041, .054, .0625}, {.017, .027, .036},
                          {.004, .011, .02},  {0, .004, .0125},    {.004, .008, .014},
                          {.018, .02, .023},  {.042, .04, .039},   {.076, .068, .062}};
  for (int i = 0; i < 9; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(DcdSideslip(beta[i], dr[j]), v[i][j], kTol);
  }
  EXPECT_NEAR(DcdSideslip(2.5, 20.0), 0.25 * (.004 + .0125 + .008 + .014), kTol);
}

TEST(Table15Test, EveryPrintedValue) {
  const double mach[] = {.15, .2, .3, .4};
  const double h[] = {0, 10000, 20000};
  const double v[4][3] = {{-.0862, -.0877, -.0885}, {-.085, -.0866, -.088}, {-.0805, -.0835, -.086}, {-.0756, -.08, -.084}};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(DcmAlphaCgShift(mach[i], h[j]), v[i][j], kTol);
  }
  EXPECT_NEAR(DcmAlphaCgShift(0.35, 0.0), 0.5 * (-.0805 - .0756), kTol);
}

}  // namespace
