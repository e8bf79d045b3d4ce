// SPDX-License-Identifier: MIT
// The cruise trim (20,000 ft, Mach 0.4) as one JSON line, flown by the aero code compiled
// against the generated code of an edited tables/ (tests/tables/add_lift_term.py). The test
// compares it with b720 trim on the committed tables.
#include <cstdio>

#include "b720/analysis/trim.h"
#include "b720/tables/aero/lift_constants.h"
#include "b720/core/units.h"

int main() {
  const b720::sim::TrimResult r = b720::sim::Trim(b720::sim::TrimRequest{});
  std::printf("{\"converged\":%s,\"alpha_deg\":%.17g,\"c_l\":%.17g,\"increment\":%.17g}\n", r.converged ? "true" : "false",
              r.x[b720::eom::kAlphaRad] * b720::units::kDegPerRad, r.y.c_l, b720::tables::aero::kBuildupEditIncrement);
  return r.converged ? 0 : 1;
}
