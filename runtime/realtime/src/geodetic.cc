// SPDX-License-Identifier: MIT
// WGS-84 geodesy for placing b720's flat Earth. Geodetic -> ECEF is the closed form (NIMA
// TR8350.2 eq. 4-14); ECEF -> geodetic is Bowring's formula (B. R. Bowring, "Transformation from
// spatial to geographical coordinates", Survey Review 23 (181), 1976), iterated: each pass
// recomputes the reduced latitude from the new geodetic latitude, which converges to the exact
// latitude (one pass is already good to about 1e-10 rad at aircraft heights). The height uses
// h = p cos(lat) + z sin(lat) - a sqrt(1 - e^2 sin^2(lat)), well conditioned at every latitude.
#include "b720/realtime/geodetic.h"

#include <cmath>
#include <numbers>

#include "b720/tables/environment/airport_constants.h"
#include "b720/core/units.h"

namespace b720::realtime {
namespace {

constexpr double kA = kWgs84SemiMajorM;
constexpr double kB = kWgs84SemiMinorM;
/// Second eccentricity squared, e'^2 = e^2 / (1 - e^2).
constexpr double kEp2 = kWgs84E2 / (1.0 - kWgs84E2);
constexpr double kMPerFt = units::kMPerFt;

}  // namespace

Ecef EcefFromGeodetic(const Geodetic& g) noexcept {
  const double sl = std::sin(g.latitude_rad), cl = std::cos(g.latitude_rad);
  const double n = kA / std::sqrt(1.0 - kWgs84E2 * sl * sl);  // prime-vertical radius of curvature
  return Ecef{(n + g.height_m) * cl * std::cos(g.longitude_rad), (n + g.height_m) * cl * std::sin(g.longitude_rad),
              (n * (1.0 - kWgs84E2) + g.height_m) * sl};
}

Geodetic GeodeticFromEcef(const Ecef& e) noexcept {
  const double p = std::hypot(e.x_m, e.y_m);
  Geodetic g;
  g.longitude_rad = std::atan2(e.y_m, e.x_m);
  // On the axis the longitude is arbitrary (atan2 gives 0) and the latitude is a pole.
  if (p < 1e-9) {
    g.latitude_rad = e.z_m >= 0.0 ? std::numbers::pi / 2.0 : -std::numbers::pi / 2.0;
    g.height_m = std::fabs(e.z_m) - kB;
    return g;
  }
  double beta = std::atan2(e.z_m, (1.0 - kWgs84Flattening) * p);  // reduced latitude, first guess
  double lat = 0.0;
  for (int pass = 0; pass < 8; ++pass) {
    const double sb = std::sin(beta), cb = std::cos(beta);
    const double next = std::atan2(e.z_m + kEp2 * kB * sb * sb * sb, p - kWgs84E2 * kA * cb * cb * cb);
    const bool done = pass > 0 && std::fabs(next - lat) < 1e-12;
    lat = next;
    if (done) break;
    beta = std::atan2((1.0 - kWgs84Flattening) * std::sin(lat), std::cos(lat));
  }
  const double sl = std::sin(lat), cl = std::cos(lat);
  g.latitude_rad = lat;
  g.height_m = p * cl + e.z_m * sl - kA * std::sqrt(1.0 - kWgs84E2 * sl * sl);
  return g;
}

Mat3 NedFromEcef(double latitude_rad, double longitude_rad) noexcept {
  const double sl = std::sin(latitude_rad), cl = std::cos(latitude_rad);
  const double so = std::sin(longitude_rad), co = std::cos(longitude_rad);
  return Mat3{{{-sl * co, -sl * so, cl}, {-so, co, 0.0}, {-cl * co, -cl * so, -sl}}};
}

TangentPlane::TangentPlane(const Geodetic& origin) noexcept
    : origin_(origin), origin_ecef_(EcefFromGeodetic(origin)) {
  const Mat3 ned = NedFromEcef(origin.latitude_rad, origin.longitude_rad);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) ecef_from_ned_[r][c] = ned[c][r];
}

Ecef TangentPlane::ToEcef(double north_m, double east_m, double up_m) const noexcept {
  const double d = -up_m;
  const Mat3& m = ecef_from_ned_;
  return Ecef{origin_ecef_.x_m + m[0][0] * north_m + m[0][1] * east_m + m[0][2] * d,
              origin_ecef_.y_m + m[1][0] * north_m + m[1][1] * east_m + m[1][2] * d,
              origin_ecef_.z_m + m[2][0] * north_m + m[2][1] * east_m + m[2][2] * d};
}

Geodetic TangentPlane::ToGeodetic(double north_m, double east_m, double up_m) const noexcept {
  return GeodeticFromEcef(ToEcef(north_m, east_m, up_m));
}

Mat3 TangentPlane::LocalNedFromOriginNed(const Geodetic& at) const noexcept {
  return Multiply(NedFromEcef(at.latitude_rad, at.longitude_rad), ecef_from_ned_);
}

RunwaySite KacyRunway13() noexcept {
  namespace te = tables::environment;
  return RunwaySite{te::kKacyRwy13LatitudeDeg, te::kKacyRwy13LongitudeDeg, te::kKacyRwy13ElevationFt,
                    te::kKacyRwy13TrueHeadingDeg, te::kKacyRwy13LengthFt,   te::kKacyRwy13WidthFt};
}

SitePlacement::SitePlacement(const RunwaySite& site, double runway_threshold_north_ft, double runway_threshold_east_ft,
                             double runway_heading_deg, double runway_elevation_ft) noexcept
    : plane_(Geodetic{units::DegToRad(site.latitude_deg), units::DegToRad(site.longitude_deg),
                      site.elevation_ft * kMPerFt}),
      runway_north_ft_(runway_threshold_north_ft),
      runway_east_ft_(runway_threshold_east_ft),
      runway_elevation_ft_(runway_elevation_ft),
      alignment_rad_(units::DegToRad(site.true_heading_deg - runway_heading_deg)),
      cos_align_(std::cos(alignment_rad_)),
      sin_align_(std::sin(alignment_rad_)) {}

SitePlacement::Placed SitePlacement::Place(double north_ft, double east_ft, double h_ft,
                                           VerticalReference vref) const noexcept {
  // Offset from the scenario's threshold, turned so the scenario runway lies along the site's.
  const double dn = north_ft - runway_north_ft_, de = east_ft - runway_east_ft_;
  const double n_m = (dn * cos_align_ - de * sin_align_) * kMPerFt;
  const double e_m = (dn * sin_align_ + de * cos_align_) * kMPerFt;
  const double up_m = (h_ft - runway_elevation_ft_) * kMPerFt;
  Placed out;
  out.position = plane_.ToGeodetic(n_m, e_m, up_m);
  const Mat3 curvature = plane_.LocalNedFromOriginNed(out.position);
  if (vref == VerticalReference::kTangentPlane) {
    out.local_ned_from_sim_ned = Multiply(curvature, YawRotation(alignment_rad_));
  } else {
    out.position.height_m = site_elevation_m() + up_m;
    // Verticals map to verticals; only the turn of the meridians (the heading of the origin's
    // north seen at the aircraft) is kept from the curvature.
    const double convergence_rad = std::atan2(curvature[1][0], curvature[0][0]);
    out.local_ned_from_sim_ned = YawRotation(alignment_rad_ + convergence_rad);
  }
  return out;
}

Mat3 Multiply(const Mat3& a, const Mat3& b) noexcept {
  Mat3 m{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[r][c] = a[r][0] * b[0][c] + a[r][1] * b[1][c] + a[r][2] * b[2][c];
  return m;
}

eom::Vec3 Apply(const Mat3& m, const eom::Vec3& v) noexcept {
  return eom::Vec3{m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z, m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
                   m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}

Mat3 YawRotation(double angle_rad) noexcept {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return Mat3{{{c, -s, 0.0}, {s, c, 0.0}, {0.0, 0.0, 1.0}}};
}

}  // namespace b720::realtime
