// SPDX-License-Identifier: MIT
#pragma once

// The two trim conditions the issues name, shared by the tests and the benchmark:
// cruise at 20,000 ft / Mach 0.4 clean, and the approach at 1,500 ft / 140 KEAS / flaps 50 /
// gear down / -3 deg.

#include "b720/analysis/trim.h"

namespace b720::testing {

inline sim::TrimRequest CruiseTrim() {
  sim::TrimRequest r;
  r.altitude_ft = 20000.0;
  r.mach = 0.4;
  return r;
}

inline sim::TrimRequest ApproachTrim() {
  sim::TrimRequest r;
  r.altitude_ft = 1500.0;
  r.keas = 140.0;
  r.flaps_deg = 50.0;
  r.gear_down = true;
  r.gamma_deg = -3.0;
  return r;
}

}  // namespace b720::testing
