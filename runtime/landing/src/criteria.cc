// SPDX-License-Identifier: MIT
#include "b720/landing/criteria.h"

#include "b720/tables/ground/landing_constants.h"

namespace b720::landing {
namespace {

namespace t = b720::tables::ground;

Criterion Within(const char* name, const char* unit, double v, double lo, double hi) noexcept {
  // A NaN value (nothing measured) fails: a criterion passes only on evidence.
  const bool pass = (std::isnan(lo) || v >= lo) && (std::isnan(hi) || v <= hi) && !std::isnan(v);
  return Criterion{name, unit, v, lo, hi, pass};
}

}  // namespace

Criteria Judge(const TouchdownMeasures& m) noexcept {
  const double speed_scale = std::isnan(m.weight_lbf) ? 1.0 : std::sqrt(m.weight_lbf / t::kTouchdownSpeedReferenceWeightLbf);
  return Criteria{Within("distance_past_threshold_ft", "ft", m.distance_past_threshold_ft, t::kTouchdownDistanceMinFt, t::kTouchdownDistanceMaxFt),
                  Within("lateral_offset_ft", "ft", m.lateral_offset_ft, -t::kTouchdownLateralMaxFt, t::kTouchdownLateralMaxFt),
                  Within("sink_rate_fps", "ft/s", m.sink_rate_fps, NAN, t::kTouchdownSinkMaxFps),
                  Within("bank_deg", "deg", m.bank_deg, -t::kTouchdownBankMaxDeg, t::kTouchdownBankMaxDeg),
                  Within("pitch_deg", "deg", m.pitch_deg, t::kTouchdownPitchMinDeg, t::kTouchdownPitchMaxDeg),
                  Within("ve_kt", "kt", m.ve_kt, t::kTouchdownSpeedMinKt * speed_scale, t::kTouchdownSpeedMaxKt * speed_scale)};
}

bool AllPass(const Criteria& c) noexcept {
  for (const Criterion& x : c) {
    if (!x.pass) return false;
  }
  return true;
}

bool BeyondStructuralSink(double sink_rate_fps) noexcept { return sink_rate_fps > t::kTouchdownSinkStructuralFps; }

}  // namespace b720::landing
