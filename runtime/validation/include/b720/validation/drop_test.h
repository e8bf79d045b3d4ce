// SPDX-License-Identifier: MIT
#pragma once

// The gear drop of b720 validate: the airplane trimmed on a straight descent at the drop's sink
// rate, started just above the runway at its landing attitude and flown, controls held, through
// contact and the landing-load window; the peak load factor from the run's outputs (the gears'
// load over the weight, plus the wing's 1 g, as a drop rig measures it).

#include <string>

#include "b720/tables/support.h"

namespace b720::validation {

struct DropResult {
  bool ok = false;
  std::string why;  ///< when not ok: the scenario's error, no touchdown, a crash
  double peak_n_z = 0.0;          ///< 1 + peak total gear load / weight, over the landing-load window
  double run_peak_n_z = 0.0;      ///< the run's touchdown.peak_vertical_load_factor (aero lift included)
  double contact_sink_fps = 0.0;  ///< sink rate at main-gear contact
  double pitch_deg = 0.0;         ///< attitude at contact
};

/// Drops the airplane as `c` says: keas_kt, flaps_deg, gear, weight_lbf, sink_rate_fps and the
/// main-gear height h_gear_ft it starts from.
[[nodiscard]] DropResult DropTest(const tables::BandCondition& c);

}  // namespace b720::validation
