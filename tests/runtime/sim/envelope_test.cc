// SPDX-License-Identifier: MIT
// Model-envelope checks of a single point (the trims of b720 trim, linearize and margins): the
// reference trims lie within the data, the stall trim does not, and the envelope's
// alpha, Mach and altitude ranges lie within the axes of the lift data.

#include "b720/run/envelope.h"

#include <cmath>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "b720/analysis/trim.h"
#include "b720/tables/aircraft/envelope_constants.h"
#include "b720/tables/registry.h"
#include "b720/core/units.h"
#include "../../common/reference_conditions.h"

namespace {

using namespace b720::sim;
namespace te = b720::tables::aircraft;

TEST(EnvelopeViolationsTest, ReferenceTrimsLieWithinTheData) {
  for (const TrimRequest& req : {b720::testing::CruiseTrim(), b720::testing::ApproachTrim()}) {
    const TrimResult t = Trim(req);
    ASSERT_TRUE(t.converged) << t.message;
    EXPECT_TRUE(EnvelopeViolations(t.x, t.y).empty()) << "at " << req.altitude_ft << " ft";
  }
}

TEST(EnvelopeViolationsTest, StallTrimNamesAlphaAndItsRange) {
  // Issue 11: 10,000 ft at 120 KEAS "converged" at about 40 deg alpha on extrapolated lift; with
  // the stall (tables/aero/stall.yaml) it no longer trims, and 140 KEAS (at the 175,000 lb default
  // loading, issue 22) trims past the regime's 10 deg.
  TrimRequest req;
  req.altitude_ft = 10000.0;
  req.keas = 140.0;
  const TrimResult t = Trim(req);
  ASSERT_TRUE(t.converged) << t.message;
  const auto v = EnvelopeViolations(t.x, t.y);
  ASSERT_FALSE(v.empty());
  EXPECT_EQ(v.front().variable, "alpha_deg");
  EXPECT_DOUBLE_EQ(v.front().value, b720::units::RadToDeg(t.x[b720::eom::kAlphaRad]));
  EXPECT_GT(v.front().value, 11.0);
  EXPECT_EQ(v.front().min, te::kEnvelopeAlphaMinDeg);
  EXPECT_EQ(v.front().max, te::kEnvelopeAlphaMaxDeg);
  EXPECT_EQ(v.front().limit, te::kEnvelopeAlphaMaxDeg);
}

TEST(EnvelopeViolationsTest, AgreesWithTheMonitorAndCountsNanAsOutside) {
  TrimResult t = Trim(b720::testing::CruiseTrim());
  t.x[b720::eom::kAltitudeFt] = -100000.0;
  t.y.mach = std::nan("");
  const auto v = EnvelopeViolations(t.x, t.y);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].variable, "h_ft");
  EXPECT_EQ(v[0].limit, te::kEnvelopeAltitudeMinFt);
  EXPECT_EQ(v[1].variable, "mach");
  EnvelopeMonitor m;
  EXPECT_TRUE(m.Check(0.0, t.x, t.y));
  ASSERT_EQ(m.events().size(), 2u);
  EXPECT_EQ(m.events()[0].variable, "h_ft");
  EXPECT_EQ(m.events()[1].variable, "mach");
}

// Samples inside everywhere record nothing (the monitor's quick path), and a variable that
// leaves and comes back records both crossings: the way back in after the quick path's samples
// too.
TEST(EnvelopeViolationsTest, MonitorRecordsTheWayOutAndBackIn) {
  const TrimResult t = Trim(b720::testing::CruiseTrim());
  EnvelopeMonitor m;
  EXPECT_FALSE(m.Check(0.0, t.x, t.y));
  EXPECT_FALSE(m.Check(0.1, t.x, t.y));
  EXPECT_TRUE(m.events().empty());
  b720::eom::StateVector low = t.x;
  low[b720::eom::kAltitudeFt] = -100000.0;
  EXPECT_TRUE(m.Check(0.2, low, t.y));
  EXPECT_TRUE(m.Check(0.3, low, t.y));
  EXPECT_FALSE(m.Check(0.4, t.x, t.y));
  EXPECT_FALSE(m.Check(0.5, t.x, t.y));
  ASSERT_EQ(m.events().size(), 2u);
  EXPECT_EQ(m.events()[0].variable, "h_ft");
  EXPECT_TRUE(m.events()[0].left);
  EXPECT_EQ(m.events()[0].t_s, 0.2);
  EXPECT_EQ(m.events()[1].variable, "h_ft");
  EXPECT_FALSE(m.events()[1].left);
  EXPECT_EQ(m.events()[1].t_s, 0.4);
}

// Within the envelope is within the lift data: the envelope is the tighter of the two, so
// checking it also keeps a trim off the extrapolated or clamped ends of Tables 10-12.
TEST(EnvelopeViolationsTest, EnvelopeLiesWithinTheLiftData) {
  auto range = [](const char* id, const char* input) {
    const auto* e = b720::tables::FindEntry(id);
    EXPECT_NE(e, nullptr) << id;
    for (const auto& in : e->inputs)
      if (std::string(in.name) == input) return std::pair{in.lo, in.hi};
    ADD_FAILURE() << id << " has no input " << input;
    return std::pair{0.0, 0.0};
  };
  const auto alpha = range("cl_basic", "alpha");
  EXPECT_GE(te::kEnvelopeAlphaMinDeg, alpha.first);
  EXPECT_LE(te::kEnvelopeAlphaMaxDeg, alpha.second);
  const auto flap = range("cl_basic", "flap");
  EXPECT_GE(te::kEnvelopeFlapMinDeg, flap.first);
  EXPECT_LE(te::kEnvelopeFlapMaxDeg, flap.second);
  for (const char* id : {"dcl0_mach_altitude", "dcla_mach_altitude"}) {
    const auto mach = range(id, "mach");
    EXPECT_GE(te::kEnvelopeMachMin, mach.first) << id;
    EXPECT_LE(te::kEnvelopeMachMax, mach.second) << id;
    const auto h = range(id, "h");
    EXPECT_GE(te::kEnvelopeAltitudeMinFt, h.first) << id;
    EXPECT_LE(te::kEnvelopeAltitudeMaxFt, h.second) << id;
  }
}

}  // namespace
