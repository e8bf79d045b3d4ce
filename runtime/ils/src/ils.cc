// SPDX-License-Identifier: MIT
#include "b720/ils/ils.h"

#include <cmath>

#include "b720/tables/autopilot/ils_constants.h"
#include "b720/core/units.h"

namespace b720::ils {

double ReceiverDots(double error_deg, double full_scale_deg) noexcept {
  const double full = tables::autopilot::kReceiverFullScaleDots;
  const double d = full * error_deg / full_scale_deg;
  return d > full ? full : (d < -full ? -full : d);
}

IlsSignals Compute(const Runway& rwy, double north_ft, double east_ft, double h_ft, double psi_deg) noexcept {
  namespace ti = b720::tables::autopilot;
  using units::DegToRad;
  using units::RadToDeg;
  IlsSignals s{};
  const double hdg = DegToRad(rwy.heading_deg);
  const double dn = north_ft - rwy.threshold_north_ft, de = east_ft - rwy.threshold_east_ft;
  s.along_ft = dn * std::cos(hdg) + de * std::sin(hdg);
  s.cross_ft = -dn * std::sin(hdg) + de * std::cos(hdg);
  s.height_ft = h_ft - rwy.elevation_ft;
  // Localizer antenna beyond the far end; its course is the runway centreline.
  const double loc_x = rwy.length_ft + ti::kLocalizerBeyondFarEndFt;
  s.loc_error_deg = RadToDeg(std::atan2(s.cross_ft, loc_x - s.along_ft)) - RadToDeg(std::atan2(rwy.localizer_offset_ft, loc_x));
  s.loc_full_scale_deg = RadToDeg(std::atan2(0.5 * ti::kLocalizerWidthAtThresholdFt, loc_x));
  // Glide slope: elevation angle seen from the antenna abeam the aim point.
  s.range_to_gs_ft = std::hypot(rwy.glideslope_antenna_past_threshold_ft - s.along_ft, s.cross_ft);
  s.gs_error_deg = RadToDeg(std::atan2(s.height_ft, s.range_to_gs_ft)) - (ti::kGlideslopeAngleDeg + rwy.glideslope_angle_error_deg);
  s.loc_dots = ReceiverDots(s.loc_error_deg, s.loc_full_scale_deg);
  s.gs_dots = ReceiverDots(s.gs_error_deg, ti::kGlideslopeFullScaleDeg);
  s.course_error_deg = std::remainder(psi_deg - rwy.heading_deg, 360.0);
  const double to_go = -s.along_ft;  // distance before the threshold
  s.last_marker_passed = to_go < ti::kInnerMarkerDistanceFt    ? Marker::kInner
                         : to_go < ti::kMiddleMarkerDistanceFt ? Marker::kMiddle
                         : to_go < ti::kOuterMarkerDistanceFt  ? Marker::kOuter
                                                               : Marker::kNone;
  return s;
}

}  // namespace b720::ils
