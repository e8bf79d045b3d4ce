// SPDX-License-Identifier: MIT
// The runtime skips the airbrake and spoiler increments when nothing is deployed; that is
// exact only while the tables are zero at zero deflection, which this test pins for every
// condition on their other axes.

#include <gtest/gtest.h>

#include "b720/tables/aero/drag.h"
#include "b720/tables/aero/lift.h"
#include "b720/tables/aero/pitch.h"
#include "b720/tables/aero/roll.h"

namespace {

using namespace b720::tables::aero;

TEST(ZeroIncrementTest, AirbrakeAndSpoilerTablesVanishAtZeroDeflection) {
  for (double mach : {0.1, 0.2, 0.3, 0.4, 0.5}) {
    for (double h : {0.0, 5000.0, 20000.0, 25000.0}) {
      EXPECT_EQ(DclAirbrakeInboardFlapsUp(0.0, mach, h), 0.0);
      EXPECT_EQ(DclAirbrakeOutboardFlapsUp(0.0, mach, h), 0.0);
      EXPECT_EQ(DcmAirbrakeInboardFlapsUp(0.0, mach, h), 0.0);
      EXPECT_EQ(DcmAirbrakeOutboardFlapsUp(0.0, mach, h), 0.0);
    }
  }
  for (double flap : {0.0, 30.0, 40.0, 50.0, 60.0}) {
    EXPECT_EQ(DclAirbrakeFlapsDown(0.0, flap), 0.0);
    EXPECT_EQ(DcdAirbrakeFlapsDown(0.0, flap), 0.0);
    EXPECT_EQ(DclSpoilerBar(0.0, flap), 0.0);
  }
  for (double cl : {0.0, 0.4, 0.8, 1.2}) EXPECT_EQ(DcdAirbrakeFlapsUp(0.0, cl), 0.0);
  EXPECT_EQ(DcmAirbrakeFlapsDown(0.0), 0.0);
}

}  // namespace
