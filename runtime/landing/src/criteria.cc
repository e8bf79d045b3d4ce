// SPDX-License-Identifier: MIT
#include "b720/landing/criteria.h"

#include "b720/tables/common/scenario_limits_constants.h"
#include "b720/tables/ground/landing_constants.h"

namespace b720::landing {
namespace {

namespace t = b720::tables::ground;

Criterion Within(const char* name, const char* unit, double v, double lo, double hi, Requirement req) noexcept {
  // A NaN value (nothing measured) fails: a criterion passes only on evidence.
  const bool pass = (std::isnan(lo) || v >= lo) && (std::isnan(hi) || v <= hi) && !std::isnan(v);
  return Criterion{name, unit, v, lo, hi, pass, req};
}

constexpr Requirement Req(bool is_limit, double outside_at_most) noexcept {
  return Requirement{is_limit ? RequirementKind::kLimit : RequirementKind::kAverage, outside_at_most};
}

}  // namespace

Criteria Judge(const TouchdownMeasures& m) noexcept {
  const double speed_scale = std::isnan(m.weight_lbf) ? 1.0 : std::sqrt(m.weight_lbf / t::kTouchdownSpeedReferenceWeightLbf);
  const double width_ft = std::isnan(m.runway_width_ft) ? b720::tables::common::kScenarioRunwayWidthDefaultFt : m.runway_width_ft;
  return Criteria{
      Within("distance_past_threshold_ft", "ft", m.distance_past_threshold_ft, t::kTouchdownDistanceMinFt, t::kTouchdownDistanceMaxFt,
             Req(t::kTouchdownDistanceMinIsLimitCriterion, t::kTouchdownDistanceMinOutsideAtMost)),
      Within("lateral_offset_ft", "ft", m.lateral_offset_ft, -t::kTouchdownLateralMaxFt, t::kTouchdownLateralMaxFt,
             Req(t::kTouchdownLateralMaxIsLimitCriterion, t::kTouchdownLateralMaxOutsideAtMost)),
      Within("sink_rate_fps", "ft/s", m.sink_rate_fps, NAN, t::kTouchdownSinkMaxFps, Req(t::kTouchdownSinkMaxIsLimitCriterion, t::kTouchdownSinkMaxOutsideAtMost)),
      Within("bank_deg", "deg", m.bank_deg, -t::kTouchdownBankMaxDeg, t::kTouchdownBankMaxDeg,
             Req(t::kTouchdownBankMaxIsLimitCriterion, t::kTouchdownBankMaxOutsideAtMost)),
      Within("pitch_deg", "deg", m.pitch_deg, t::kTouchdownPitchMinDeg, t::kTouchdownPitchMaxDeg,
             Req(t::kTouchdownPitchMinIsLimitCriterion, t::kTouchdownPitchMinOutsideAtMost)),
      Within("ve_kt", "kt", m.ve_kt, t::kTouchdownSpeedMinKt * speed_scale, t::kTouchdownSpeedMaxKt * speed_scale,
             Req(t::kTouchdownSpeedMinIsLimitCriterion, t::kTouchdownSpeedMinOutsideAtMost)),
      Within("peak_vertical_load_factor", "1", m.peak_load_factor, NAN, t::kTouchdownLoadFactorMax,
             Req(t::kTouchdownLoadFactorMaxIsLimitCriterion, t::kTouchdownLoadFactorMaxOutsideAtMost)),
      Within("side_load_ratio", "1", m.side_load_ratio, NAN, t::kTouchdownSideLoadRatioMax,
             Req(t::kTouchdownSideLoadRatioMaxIsLimitCriterion, t::kTouchdownSideLoadRatioMaxOutsideAtMost)),
      Within("nose_gear_first", "1", m.nose_gear_first, NAN, t::kTouchdownNoseGearFirstMax,
             Req(t::kTouchdownNoseGearFirstMaxIsLimitCriterion, t::kTouchdownNoseGearFirstMaxOutsideAtMost)),
      Within("outboard_gear_from_centreline_ft", "ft", m.outboard_gear_from_centreline_ft, NAN, 0.5 * width_ft - t::kOutboardGearEdgeMarginFt,
             Req(t::kOutboardGearEdgeMarginIsLimitCriterion, t::kOutboardGearEdgeMarginOutsideAtMost)),
      Within("nacelle_clearance_ft", "ft", m.nacelle_clearance_ft, t::kNacelleClearanceMinFt, NAN,
             Req(t::kNacelleClearanceMinIsLimitCriterion, t::kNacelleClearanceMinOutsideAtMost)),
      Within("wingtip_clearance_ft", "ft", m.wingtip_clearance_ft, t::kWingtipClearanceMinFt, NAN,
             Req(t::kWingtipClearanceMinIsLimitCriterion, t::kWingtipClearanceMinOutsideAtMost))};
}

bool AllPass(const Criteria& c) noexcept {
  for (const Criterion& x : c) {
    if (!x.pass) return false;
  }
  return true;
}

bool BeyondStructuralSink(double sink_rate_fps) noexcept { return sink_rate_fps > t::kTouchdownSinkStructuralFps; }

}  // namespace b720::landing
