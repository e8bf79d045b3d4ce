// SPDX-License-Identifier: MIT
#include "b720/autopilot/localizer_blend.h"

#include <cmath>

#include "b720/autopilot/symmetric_clamp.h"
#include "b720/core/units.h"
#include "b720/tables/autopilot/localizer_blend_constants.h"

namespace b720::autopilot {
namespace {
namespace t = b720::tables::autopilot;
}  // namespace

double LocalizerBlendWeight(double h_ft, double bottom_ft, double top_ft) noexcept {
  // The top first: a top height of 0 (or one below the bottom) turns the law's blend off, as
  // docs/autoland.md says; tested the other way round it left the blend whole below the bottom.
  if (h_ft >= top_ft) return 0.0;
  if (h_ft <= bottom_ft) return 1.0;
  return (top_ft - h_ft) / (top_ft - bottom_ft);
}

void LocalizerBlend::Update(double beam_ft, double track_error_deg, double vg_fps, double dt_s) noexcept {
  const double inertial_fps = vg_fps * std::sin(units::DegToRad(track_error_deg));
  if (!have_) {
    have_ = true;
    y_ft_ = beam_ft;
    bias_fps_ = 0.0;
  }
  // Second-order complementary filter, critically damped at the blend's time constant: the
  // inertial speed carries what is faster than it, the beam what is slower (and the bias, the
  // inertial speed's slow error: the beam's course is not quite the runway's).
  const double tau = t::kLocalizerBlendTimeConstantS;
  const double innovation_ft = beam_ft - y_ft_;
  bias_fps_ += innovation_ft / (tau * tau) * dt_s;
  v_fps_ = inertial_fps + bias_fps_;
  y_ft_ += (v_fps_ + 2.0 * innovation_ft / tau) * dt_s;
}

double LocalizerBlend::LawErrorDeg(double beam_error_deg, double range_ft, double h_ft) const noexcept {
  if (!have_ || range_ft <= 0.0) return beam_error_deg;  // no range, no offset in feet: the beam's error
  const double w = LocalizerBlendWeight(h_ft, t::kLocalizerBlendBottomHeightFt, t::kLocalizerBlendTopHeightFt);
  // Above the blend (weight 0) the sum below is 0 * blend + beam: the blend's zero carries the
  // sign of y (atan2 with a positive range keeps it), which only a -0 beam error can see. So
  // 0 * y gives the same bits without the atan2 (a step's 127 instructions); a y that is not
  // finite goes the long way (0 * inf would be NaN where atan2 gives pi/2).
  if (w == 0.0 && std::isfinite(y_ft_)) return 0.0 * y_ft_ + beam_error_deg;
  const double blend_deg = units::RadToDeg(std::atan2(y_ft_, range_ft));
  return w * blend_deg + (1.0 - w) * beam_error_deg;
}

double LocalizerBlend::FlareHeadingOffsetDeg(double vg_fps, double dt_s) noexcept {
  if (!have_ || vg_fps <= 0.0) return heading_offset_deg_;
  // The cross-track speed that brings the offset back over the convergence time, less the one
  // the aircraft has, as a change of track: the heading held moves by it (the track follows the
  // heading through the side force).
  const double want_fps = -y_ft_ / t::kLocalizerBlendConvergenceS - v_fps_;
  const double offset_deg = units::RadToDeg(std::atan2(want_fps, vg_fps)) * t::kLocalizerBlendRudderTrackGain;
  const double target_deg = Clamp(offset_deg, t::kLocalizerBlendHeadingLimitDeg);
  heading_offset_deg_ += Clamp(target_deg - heading_offset_deg_, t::kLocalizerBlendHeadingRateDegps * dt_s);
  return heading_offset_deg_;
}

}  // namespace b720::autopilot
