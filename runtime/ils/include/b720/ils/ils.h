// SPDX-License-Identifier: MIT
#pragma once

// ILS and runway: localizer at the far end, glide-slope antenna abeam the touchdown zone,
// angular deviations and receiver outputs (dots, clipped at full scale), marker passage.
// Geometry constants in tables/autopilot/ils.yaml; the runway itself comes from the scenario.

#include <cmath>

#include "b720/core/units.h"
#include "b720/tables/autopilot/ils_constants.h"
#include "b720/tables/common/scenario_limits_constants.h"

namespace b720::ils {

struct Runway {
  double threshold_north_ft = 0.0;
  double threshold_east_ft = 0.0;
  double heading_deg = 0.0;  ///< landing direction, true
  double length_ft = tables::common::kScenarioRunwayLengthDefaultFt;
  double width_ft = tables::common::kScenarioRunwayWidthDefaultFt;  ///< paved width, centred on the centreline
  double elevation_ft = 0.0;
  /// Beam errors of the ground installation (scenario environment.ils), as a flight check
  /// measures them: the localizer course crosses the threshold this far right of the centreline
  /// (it pivots on the antenna), and the glide path is this much steeper than its nominal angle.
  double localizer_offset_ft = 0.0;
  double glideslope_angle_error_deg = 0.0;
  /// Where the glide-slope antenna stands past the threshold (the glide path's origin on the
  /// runway): tables/autopilot/ils.yaml by default, or from the scenario's
  /// environment.ils.threshold_crossing_height_ft (TCH / tan of the nominal angle).
  double glideslope_antenna_past_threshold_ft = tables::autopilot::kGlideslopeAntennaPastThresholdFt;
};

/// Whether a point (distance past the threshold, right of the centreline) is on the paved runway.
[[nodiscard]] inline bool OnRunway(const Runway& rwy, double along_ft, double cross_ft) noexcept {
  return along_ft >= 0.0 && along_ft <= rwy.length_ft && 2.0 * (cross_ft < 0.0 ? -cross_ft : cross_ft) <= rwy.width_ft;
}

enum class Marker { kNone = 0, kOuter = 1, kMiddle = 2, kInner = 3 };

struct IlsSignals {
  double along_ft;          ///< distance past the threshold along the runway (negative on approach)
  double cross_ft;          ///< right of the centreline
  double height_ft;         ///< cg height above the runway
  double loc_error_deg;     ///< + aircraft right of course (fly left)
  double gs_error_deg;      ///< + aircraft above the glide path (fly down)
  double loc_dots, gs_dots; ///< receiver outputs, two dots full scale, clipped
  double loc_full_scale_deg;
  double range_to_gs_ft;    ///< horizontal distance to the glide-slope antenna
  double course_error_deg;  ///< heading minus runway heading, wrapped to +-180
  Marker last_marker_passed;
};

/// Height above the glide path [ft] at the glide-slope angle error and the range to its antenna
/// (+ above): what the glide-slope track and the landing monitor judge the beam error in.
[[nodiscard]] inline double AboveGlidepathFt(const IlsSignals& s) noexcept {
  return s.range_to_gs_ft * std::tan(units::DegToRad(s.gs_error_deg));
}

/// A receiver's output in dots for a deviation `error_deg` with full scale `full_scale_deg`,
/// clipped at full scale (receiver_full_scale_dots).
[[nodiscard]] double ReceiverDots(double error_deg, double full_scale_deg) noexcept;

/// Deviations at the aircraft's position. `psi_deg` is the aircraft heading.
[[nodiscard]] IlsSignals Compute(const Runway& rwy, double north_ft, double east_ft, double h_ft, double psi_deg) noexcept;

}  // namespace b720::ils
