// SPDX-License-Identifier: MIT
// The scoped FTZ/DAZ mode a run integrates under (float_mode.h).

#include "b720/core/float_mode.h"

#include <gtest/gtest.h>

#include "b720/run/runner.h"
#include "b720/scenario/scenario.h"

namespace {

TEST(FlushSubnormalsTest, FlushesInsideAndRestoresAfter) {
  volatile double tiny = 1e-300;
  volatile double scale = 1e-20;
  {
    const b720::sim::FlushSubnormals ftz;
    const double r = tiny * scale;  // 1e-320 is subnormal
#if defined(__SSE2__)
    EXPECT_EQ(r, 0.0);
#endif
  }
  const double r = tiny * scale;
  EXPECT_GT(r, 0.0) << "the caller's mode must come back";
}

TEST(FlushSubnormalsTest, SimulateLeavesTheCallersModeAlone) {
  b720::sim::ScenarioError err;
  const auto sc = b720::sim::LoadScenarioText(
      "name: short\ninitial:\n  trim: {altitude_ft: 20000, mach: 0.4}\nsimulation: {duration_s: 0.1}\n", "short.yaml", &err);
  ASSERT_TRUE(sc.has_value()) << err.Format();
  (void)b720::sim::Simulate(*sc, nullptr);
  volatile double tiny = 1e-300;
  volatile double scale = 1e-20;
  EXPECT_GT(tiny * scale, 0.0);
}

}  // namespace
