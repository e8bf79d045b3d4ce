// SPDX-License-Identifier: MIT
#include "b720/ils/ils.h"

#include <cmath>

#include "b720/tables/autopilot/ils_constants.h"
#include "b720/core/bit_memo.h"
#include "b720/core/units.h"
#include "b720/core/wrap_deg.h"

namespace b720::ils {

double ReceiverDots(double error_deg, double full_scale_deg) noexcept {
  const double full = tables::autopilot::kReceiverFullScaleDots;
  const double d = full * error_deg / full_scale_deg;
  return d > full ? full : (d < -full ? -full : d);
}

namespace {

/// What depends on the runway alone (its heading's sine and cosine, the localizer's distance,
/// offset and full-scale angles): a run asks once a step about one runway, so the last one is
/// kept per thread and reused while its heading, length and offset keep their bits, exactly
/// the values worked out again (two atan2 and a sine/cosine a call otherwise; issue 27).
struct RunwayTerms {
  double cos_hdg, sin_hdg, loc_x_ft, loc_offset_deg, loc_full_scale_deg;
};

RunwayTerms ComputeRunwayTerms(const Runway& rwy) noexcept {
  namespace ti = b720::tables::autopilot;
  using units::DegToRad;
  using units::RadToDeg;
  RunwayTerms t;
  const double hdg = DegToRad(rwy.heading_deg);
  t.cos_hdg = std::cos(hdg);
  t.sin_hdg = std::sin(hdg);
  // Localizer antenna beyond the far end; its course is the runway centreline.
  t.loc_x_ft = rwy.length_ft + ti::kLocalizerBeyondFarEndFt;
  t.loc_offset_deg = RadToDeg(std::atan2(rwy.localizer_offset_ft, t.loc_x_ft));
  t.loc_full_scale_deg = RadToDeg(std::atan2(0.5 * ti::kLocalizerWidthAtThresholdFt, t.loc_x_ft));
  return t;
}

const RunwayTerms& TermsFor(const Runway& rwy) noexcept {
  thread_local core::BitMemo<3, RunwayTerms> memo;
  return memo.Get({rwy.heading_deg, rwy.length_ft, rwy.localizer_offset_ft}, [&] { return ComputeRunwayTerms(rwy); });
}

}  // namespace

IlsSignals Compute(const Runway& rwy, double north_ft, double east_ft, double h_ft, double psi_deg) noexcept {
  namespace ti = b720::tables::autopilot;
  using units::RadToDeg;
  IlsSignals s{};
  const RunwayTerms& t = TermsFor(rwy);
  const double dn = north_ft - rwy.threshold_north_ft, de = east_ft - rwy.threshold_east_ft;
  s.along_ft = dn * t.cos_hdg + de * t.sin_hdg;
  s.cross_ft = -dn * t.sin_hdg + de * t.cos_hdg;
  s.height_ft = h_ft - rwy.elevation_ft;
  s.loc_error_deg = RadToDeg(std::atan2(s.cross_ft, t.loc_x_ft - s.along_ft)) - t.loc_offset_deg;
  s.loc_full_scale_deg = t.loc_full_scale_deg;
  // Glide slope: elevation angle seen from the antenna abeam the aim point.
  s.range_to_gs_ft = std::hypot(rwy.glideslope_antenna_past_threshold_ft - s.along_ft, s.cross_ft);
  s.gs_error_deg = RadToDeg(std::atan2(s.height_ft, s.range_to_gs_ft)) - (ti::kGlideslopeAngleDeg + rwy.glideslope_angle_error_deg);
  s.loc_dots = ReceiverDots(s.loc_error_deg, s.loc_full_scale_deg);
  s.gs_dots = ReceiverDots(s.gs_error_deg, ti::kGlideslopeFullScaleDeg);
  s.course_error_deg = core::WrapDeg180(psi_deg - rwy.heading_deg);
  const double to_go = -s.along_ft;  // distance before the threshold
  s.last_marker_passed = to_go < ti::kInnerMarkerDistanceFt    ? Marker::kInner
                         : to_go < ti::kMiddleMarkerDistanceFt ? Marker::kMiddle
                         : to_go < ti::kOuterMarkerDistanceFt  ? Marker::kOuter
                                                               : Marker::kNone;
  return s;
}

}  // namespace b720::ils
