// SPDX-License-Identifier: MIT
#pragma once

// How a landing is judged: the touchdown box, sink, bank, pitch and speed criteria of
// tables/ground/landing.yaml, each with its value, limits and pass/fail, and the structural
// limit beyond which a contact is a crash.

#include <array>
#include <cmath>

namespace b720::landing {

/// What the criteria read at main-gear touchdown.
struct TouchdownMeasures {
  double distance_past_threshold_ft, lateral_offset_ft, sink_rate_fps, bank_deg, pitch_deg, ve_kt;
  /// The speed limits are for landing.yaml's reference weight and go with sqrt(weight / it), as
  /// the stall and approach speeds do (NaN: the limits as written).
  double weight_lbf;
};

struct Criterion {
  const char* name;  ///< the touchdown key it judges (distance_past_threshold_ft, ...)
  const char* unit;
  double value;
  double min, max;   ///< NAN where there is no limit on that side
  bool pass;
};

inline constexpr int kCriteria = 6;
using Criteria = std::array<Criterion, kCriteria>;

[[nodiscard]] Criteria Judge(const TouchdownMeasures& m) noexcept;
[[nodiscard]] bool AllPass(const Criteria& c) noexcept;
/// The contact breaks the gear (sink beyond the reserve-energy limit).
[[nodiscard]] bool BeyondStructuralSink(double sink_rate_fps) noexcept;

}  // namespace b720::landing
