// SPDX-License-Identifier: MIT
// Generated lookup machinery: the three search strategies agree, out-of-range policies
// behave as declared, and NaN inputs give NaN without touching memory out of bounds.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include "b720/tables/aero/drag_constants.h"
#include "b720/tables/aero/ground_effect.h"
#include "b720/tables/aero/lift.h"
#include "b720/tables/support.h"

namespace {

using namespace b720::tables;

constexpr double kBp[10] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};

TEST(LocateTest, SearchStrategiesAgree) {
  for (double x = -2.0; x <= 11.0; x += 0.37) {
    const Index u = LocateUniform<10>(x, kBp, 0.0, 1.0);
    const Index s = LocateUnrolled<10>(x, kBp);
    const Index b = LocateBinary<10>(x, kBp);
    EXPECT_EQ(u.i, s.i) << x;
    EXPECT_EQ(u.i, b.i) << x;
    EXPECT_DOUBLE_EQ(u.f, b.f) << x;
  }
}

TEST(LocateTest, NanStaysInBounds) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Index ix : {LocateUniform<10>(nan, kBp, 0.0, 1.0), LocateUnrolled<10>(nan, kBp), LocateBinary<10>(nan, kBp)}) {
    EXPECT_GE(ix.i, 0);
    EXPECT_LE(ix.i, 8);
    EXPECT_TRUE(std::isnan(ix.f));
  }
  EXPECT_TRUE(std::isnan(aero::ClBasic(nan, 0.0)));
  EXPECT_TRUE(std::isnan(aero::GroundEffectFactor(nan)));
}

TEST(PolicyTest, ClampLinearError) {
  EXPECT_EQ(ClampFrac(-0.5), 0.0);
  EXPECT_EQ(ClampFrac(1.5), 1.0);
  EXPECT_EQ(LinearFrac(1.5), 1.5);
  EXPECT_TRUE(std::isnan(ErrorFrac(1.5)));
  EXPECT_EQ(ErrorFrac(1.0), 1.0);
  // Ground effect is clamped: far above the runway it stays at its last value.
  EXPECT_DOUBLE_EQ(aero::GroundEffectFactor(5000.0), aero::GroundEffectFactor(200.0));
  EXPECT_DOUBLE_EQ(aero::GroundEffectFactor(0.0), 1.0);
}

TEST(PrelookupTest, SharedAxisGivesSameResult) {
  const auto mach = common::LocateMachTable11(0.33);
  const auto h = common::LocateAltitudeTable11(7500.0);
  EXPECT_DOUBLE_EQ(aero::Dcl0MachAltitudeAt(mach, h), aero::Dcl0MachAltitude(0.33, 7500.0));
  EXPECT_DOUBLE_EQ(aero::DclaMachAltitudeAt(mach, h), aero::DclaMachAltitude(0.33, 7500.0));
}

// A shared position is clamped once, at its prelookup (issue 27): its fc must be ClampFrac of its
// f bit for bit, inside, at and beyond the ends and for NaN, or every clamp table on the axis moves.
TEST(PrelookupTest, SharedPositionCarriesItsClampedFraction) {
  const auto bits = [](double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
  };
  for (double flap_deg : {-10.0, -0.0, 0.0, 12.5, 30.0, 41.0, 50.0, 65.0, std::numeric_limits<double>::quiet_NaN()}) {
    const auto p = common::LocateFlapThree(flap_deg);
    EXPECT_EQ(bits(p.fc), bits(ClampFrac(p.f))) << flap_deg;
    // The table read through the position agrees with the clamped input (flaps clamp at 0 and 50).
    if (!std::isnan(flap_deg)) {
      const double clamped_deg = flap_deg < 0.0 ? 0.0 : (flap_deg > 50.0 ? 50.0 : flap_deg);
      EXPECT_EQ(aero::ClBasicAt(6.0, p), aero::ClBasic(6.0, clamped_deg)) << flap_deg;
    }
  }
  for (double h_ft : {-500.0, 0.0, 7500.0, 20000.0, 30000.0}) {
    const auto h = common::LocateAltitudeTable11(h_ft);
    EXPECT_EQ(bits(h.fc), bits(ClampFrac(h.f))) << h_ft;
    EXPECT_GE(h.fc, 0.0);
    EXPECT_LE(h.fc, 1.0);
  }
}

}  // namespace
