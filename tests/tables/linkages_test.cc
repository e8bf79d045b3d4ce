// SPDX-License-Identifier: MIT
// Linkage chains of Tables 16-22: each generated ratio equals the report's stated value,
// and each chain's stated value matches the product of its stated factors.

#include <gtest/gtest.h>

#include "b720/tables/controls/aileron_constants.h"
#include "b720/tables/controls/elevator_constants.h"
#include "b720/tables/controls/rudder_constants.h"

namespace {

using namespace b720::tables::controls;

TEST(ElevatorLinkageTest, StatedValuesAndProducts) {
  EXPECT_DOUBLE_EQ(kElevTabPerColumnDegPerIn, 5.69);
  EXPECT_NEAR(kElevTabPerQuadrantDegPerDeg * kElevQuadrantPerColumnDegPerIn, kElevTabPerColumnDegPerIn, 0.005);
  EXPECT_NEAR(kElevatorPerTabDegPerDeg * kElevTabPerServoDegPerDeg, kElevatorPerServoDegPerDeg, 0.005);
  EXPECT_DOUBLE_EQ(kElevatorPerServoDegPerDeg, 0.26);
  EXPECT_NEAR(kElevatorAeroGain / (1.0 + kElevatorAeroGain), kElevatorPerTabDegPerDeg, 0.0005);
}

TEST(AileronLinkageTest, StatedValuesAndProducts) {
  EXPECT_NEAR(kAilTabPerQuadrantDegPerDeg * kAilQuadrantPerWheelDegPerDeg, kAilTabPerWheelDegPerDeg, 0.0005);
  EXPECT_NEAR(kAileronPerTabDegPerDeg * kAilTabPerServoDegPerDeg, kAileronPerServoDegPerDeg, 0.0005);
  EXPECT_DOUBLE_EQ(kAileronPerServoDegPerDeg, 0.156);
}

TEST(RudderLinkageTest, StatedValuesAndProducts) {
  EXPECT_DOUBLE_EQ(kRudderPerServoDegPerDeg, 0.220);
  EXPECT_NEAR(kRudderPerQuadrantDegPerDeg * kRudQuadrantPerServoDegPerDeg, kRudderPerServoDegPerDeg, 0.0005);
  EXPECT_NEAR(kRudQuadrantPerServoDegPerDeg / kRudQuadrantPerPedalDegPerIn, kPedalPerServoInPerDeg, 0.00005);
  EXPECT_DOUBLE_EQ(kRudderTabRatioDegPerDeg, -0.4);
}

}  // namespace
