// SPDX-License-Identifier: MIT
#pragma once

// How a landing is judged: the touchdown box, sink, bank, pitch and speed criteria of
// tables/ground/landing.yaml, the landing's load, side load, nose-gear-first contact, outboard
// gear distance from the centreline and the nacelle and wingtip clearances, each with its value,
// limits, pass/fail and the probability it is to be shown at, and the structural limit beyond
// which a contact is a crash.

#include <array>
#include <cmath>

namespace b720::landing {

/// What the criteria read at main-gear touchdown.
struct TouchdownMeasures {
  double distance_past_threshold_ft, lateral_offset_ft, sink_rate_fps, bank_deg, pitch_deg, ve_kt;
  /// The speed limits are for landing.yaml's reference weight and go with sqrt(weight / it), as
  /// the stall and approach speeds do (NaN: the limits as written).
  double weight_lbf;
  /// Over the landing-load window from contact (sim::Touchdown): peak n_z, side-load ratio,
  /// nose gear first (1) or not (0), the outboard main gear's largest distance from the
  /// centreline, the lowest nacelle's and wingtip's least height above the runway.
  double peak_load_factor = NAN, side_load_ratio = NAN, nose_gear_first = NAN, outboard_gear_from_centreline_ft = NAN;
  double nacelle_clearance_ft = NAN, wingtip_clearance_ft = NAN;
  /// The runway's paved width: the outboard gear's limit is half of it less landing.yaml's
  /// outboard_gear_edge_margin (NaN: the scenario's default width).
  double runway_width_ft = NAN;
};

/// What a criterion is to be shown at (landing.yaml `probability:`): a limit criterion, an event
/// to be shown improbable (about 1e-6), or an average-risk one, met at 95 %.
enum class RequirementKind { kLimit, kAverage };
struct Requirement {
  RequirementKind kind;
  double outside_at_most;  ///< the probability outside the criterion to be shown
};
[[nodiscard]] inline const char* RequirementKindName(RequirementKind k) noexcept { return k == RequirementKind::kLimit ? "limit" : "average"; }

struct Criterion {
  const char* name;  ///< the touchdown key it judges (distance_past_threshold_ft, ...)
  const char* unit;
  double value;
  double min, max;   ///< NAN where there is no limit on that side
  bool pass;
  Requirement requirement;
};

inline constexpr int kCriteria = 12;
using Criteria = std::array<Criterion, kCriteria>;

[[nodiscard]] Criteria Judge(const TouchdownMeasures& m) noexcept;
[[nodiscard]] bool AllPass(const Criteria& c) noexcept;
/// The contact breaks the gear (sink beyond the reserve-energy limit).
[[nodiscard]] bool BeyondStructuralSink(double sink_rate_fps) noexcept;

}  // namespace b720::landing
