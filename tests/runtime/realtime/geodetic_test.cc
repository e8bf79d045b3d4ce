// SPDX-License-Identifier: MIT
// WGS-84 placement of b720's flat Earth: ECEF round trips, the threshold, and a point 10 nmi out
// on the extended centreline against Vincenty's direct solution coded here (a geodesic on the
// ellipsoid, computed a different way) and against GeographicLib's numbers.
#include "b720/realtime/geodetic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "b720/tables/environment/airport_constants.h"
#include "b720/core/units.h"

namespace b720::realtime {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTenNmiM = 10.0 * 1852.0;  // 60,761 ft

/// Vincenty's direct problem (T. Vincenty, Survey Review 23 (176), 1975, eqs. 1-8 with the
/// iteration on sigma): the point `s_m` along the geodesic leaving (lat1, lon1) at `azimuth1`.
Geodetic VincentyDirect(double lat1, double lon1, double azimuth1, double s_m) {
  const double a = kWgs84SemiMajorM, f = kWgs84Flattening, b = a * (1.0 - f);
  const double u1 = std::atan((1.0 - f) * std::tan(lat1));
  const double su1 = std::sin(u1), cu1 = std::cos(u1), sa1 = std::sin(azimuth1), ca1 = std::cos(azimuth1);
  const double sigma1 = std::atan2(std::tan(u1), ca1);
  const double sin_alpha = cu1 * sa1, cos2_alpha = 1.0 - sin_alpha * sin_alpha;
  const double usq = cos2_alpha * (a * a - b * b) / (b * b);
  const double big_a = 1.0 + usq / 16384.0 * (4096.0 + usq * (-768.0 + usq * (320.0 - 175.0 * usq)));
  const double big_b = usq / 1024.0 * (256.0 + usq * (-128.0 + usq * (74.0 - 47.0 * usq)));
  double sigma = s_m / (b * big_a), c2sm = 0.0, ss = 0.0, cs = 0.0;
  for (int i = 0; i < 100; ++i) {
    c2sm = std::cos(2.0 * sigma1 + sigma);
    ss = std::sin(sigma);
    cs = std::cos(sigma);
    const double ds = big_b * ss *
                      (c2sm + big_b / 4.0 *
                                  (cs * (-1.0 + 2.0 * c2sm * c2sm) -
                                   big_b / 6.0 * c2sm * (-3.0 + 4.0 * ss * ss) * (-3.0 + 4.0 * c2sm * c2sm)));
    const double next = s_m / (b * big_a) + ds;
    const bool done = std::fabs(next - sigma) < 1e-14;
    sigma = next;
    if (done) break;
  }
  c2sm = std::cos(2.0 * sigma1 + sigma);
  ss = std::sin(sigma);
  cs = std::cos(sigma);
  const double lat2 = std::atan2(su1 * cs + cu1 * ss * ca1,
                                 (1.0 - f) * std::hypot(sin_alpha, su1 * ss - cu1 * cs * ca1));
  const double lambda = std::atan2(ss * sa1, cu1 * cs - su1 * ss * ca1);
  const double c = f / 16.0 * cos2_alpha * (4.0 + f * (4.0 - 3.0 * cos2_alpha));
  const double l = lambda - (1.0 - c) * f * sin_alpha * (sigma + c * ss * (c2sm + c * cs * (-1.0 + 2.0 * c2sm * c2sm)));
  return Geodetic{lat2, lon1 + l, 0.0};
}

/// Horizontal distance between two nearby points: their offsets north and east on the
/// ellipsoid's radii of curvature at the first (exact to well under a millimetre at metres apart).
double HorizontalSeparationM(const Geodetic& p, const Geodetic& q) {
  const double s = std::sin(p.latitude_rad);
  const double w = std::sqrt(1.0 - kWgs84E2 * s * s);
  const double meridian = kWgs84SemiMajorM * (1.0 - kWgs84E2) / (w * w * w);
  const double prime = kWgs84SemiMajorM / w;
  return std::hypot((q.latitude_rad - p.latitude_rad) * meridian,
                    (q.longitude_rad - p.longitude_rad) * prime * std::cos(p.latitude_rad));
}

RunwaySite Kacy() { return KacyRunway13(); }

TEST(EcefTest, RoundTripIsExactToATenthOfANanoradian) {
  double worst_rad = 0.0, worst_m = 0.0;
  for (double lat_deg = -90.0; lat_deg <= 90.0; lat_deg += 7.5) {
    for (double lon_deg : {-179.9, -74.59, 0.0, 45.0, 180.0}) {
      for (double h_m : {-1000.0, 0.0, 22.8, 6096.0, 12192.0, 400000.0}) {
        const Geodetic g{units::DegToRad(lat_deg), units::DegToRad(lon_deg), h_m};
        const Geodetic back = GeodeticFromEcef(EcefFromGeodetic(g));
        worst_rad = std::max(worst_rad, std::fabs(back.latitude_rad - g.latitude_rad));
        worst_m = std::max(worst_m, std::fabs(back.height_m - g.height_m));
        if (std::fabs(lat_deg) < 90.0) {
          // Longitudes +-180 are the same meridian.
          const double dlon = std::remainder(back.longitude_rad - g.longitude_rad, 2.0 * kPi);
          EXPECT_LT(std::fabs(dlon), 1e-14) << lat_deg << " " << lon_deg << " " << h_m;
        }
      }
    }
  }
  EXPECT_LT(worst_rad, 1e-12) << "latitude";
  EXPECT_LT(worst_m, 1e-6) << "height";
}

TEST(EcefTest, KnownPoints) {
  // On the equator at the prime meridian: (a, 0, 0). At the pole: (0, 0, b).
  const Ecef e0 = EcefFromGeodetic({0.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(e0.x_m, 6378137.0);
  EXPECT_NEAR(e0.y_m, 0.0, 1e-9);
  EXPECT_NEAR(e0.z_m, 0.0, 1e-9);
  const Ecef np = EcefFromGeodetic({kPi / 2.0, 0.0, 100.0});
  EXPECT_NEAR(np.z_m, 6356752.314245179 + 100.0, 1e-6) << "b = a (1 - f) = 6,356,752.3142 m";
  const Geodetic pole = GeodeticFromEcef({0.0, 0.0, -6356752.314245179 - 5.0});
  EXPECT_DOUBLE_EQ(pole.latitude_rad, -kPi / 2.0);
  EXPECT_NEAR(pole.height_m, 5.0, 1e-9);
}

TEST(TangentPlaneTest, ItsOriginIsTheSurveyedThreshold) {
  namespace te = tables::environment;
  const SitePlacement place(Kacy(), 1234.0, -567.0, 20.0, 300.0);
  for (VerticalReference v : {VerticalReference::kTangentPlane, VerticalReference::kHeightAboveRunway}) {
    const SitePlacement::Placed p = place.Place(1234.0, -567.0, 300.0, v);
    EXPECT_NEAR(units::RadToDeg(p.position.latitude_rad), te::kKacyRwy13LatitudeDeg, 1e-12);
    EXPECT_NEAR(units::RadToDeg(p.position.longitude_rad), te::kKacyRwy13LongitudeDeg, 1e-12);
    EXPECT_NEAR(p.position.height_m, te::kKacyRwy13ElevationFt * 0.3048, 1e-8);
    // At the threshold the frame is only turned by the alignment, 117.99 - 20 deg.
    const Mat3 yaw = YawRotation(units::DegToRad(te::kKacyRwy13TrueHeadingDeg - 20.0));
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(p.local_ned_from_sim_ned[r][c], yaw[r][c], 1e-12);
  }
}

/// The scenario runway of the default approach (heading 0, threshold at the origin, elevation 0),
/// a point on it 10 nmi before the threshold.
struct TenMilesOut {
  SitePlacement place{Kacy(), 0.0, 0.0, 0.0, 0.0};
  double north_ft = -kTenNmiM / 0.3048;
};

TEST(SitePlacementTest, TenMilesOutOnTheCentrelineMatchesVincentyWithinAMetre) {
  const TenMilesOut t;
  const RunwaySite s = Kacy();
  const SitePlacement::Placed p = t.place.Place(t.north_ft, 0.0, 0.0, VerticalReference::kTangentPlane);
  // The approach side of the threshold: the runway's heading plus 180 deg.
  const Geodetic v = VincentyDirect(units::DegToRad(s.latitude_deg), units::DegToRad(s.longitude_deg),
                                    units::DegToRad(s.true_heading_deg + 180.0), kTenNmiM);
  const double sep_m = HorizontalSeparationM(v, p.position);
  // The tangent plane is 22.8 m up at the threshold (its elevation) and its straight line drops
  // onto the ellipsoid a little short of the geodesic: 12 cm at 10 nmi.
  std::printf("10 nmi out: tangent-plane point vs Vincenty: %.4f m horizontally; %.4f m above the threshold\n",
              sep_m, p.position.height_m - s.elevation_ft * 0.3048);
  EXPECT_LT(sep_m, 1.0);
  EXPECT_NEAR(sep_m, 0.118, 0.01) << "d^3 / (3 R^2) short, plus d h / R for the plane's 22.8 m height";
  // The drop of the ellipsoid below the plane: d^2 / (2 R_alpha), R_alpha the radius of
  // curvature of the normal section along the runway (Euler's formula), 26.88 m (88 ft).
  const double lat = units::DegToRad(s.latitude_deg), az = units::DegToRad(s.true_heading_deg + 180.0);
  const double w2 = 1.0 - kWgs84E2 * std::sin(lat) * std::sin(lat);
  const double m = kWgs84SemiMajorM * (1.0 - kWgs84E2) / (w2 * std::sqrt(w2)), n = kWgs84SemiMajorM / std::sqrt(w2);
  const double r_alpha = 1.0 / (std::cos(az) * std::cos(az) / m + std::sin(az) * std::sin(az) / n);
  EXPECT_NEAR(p.position.height_m - s.elevation_ft * 0.3048, kTenNmiM * kTenNmiM / (2.0 * r_alpha), 0.005);
}

TEST(SitePlacementTest, TenMilesOutMatchesGeographicLib) {
  // Python with Debian's python3-geographiclib 2.0: Geodesic.WGS84.Direct(39.46426008,
  // -74.5910113, 297.989389, 18520) = (39.542389422195, -74.781257787879); the tangent-plane
  // point, computed there by a plain fixed-point latitude iteration (not Bowring's), lies at
  // 39.542388923123, -74.781256573706, 49.674117 m.
  const TenMilesOut t;
  const SitePlacement::Placed p = t.place.Place(t.north_ft, 0.0, 0.0, VerticalReference::kTangentPlane);
  EXPECT_NEAR(units::RadToDeg(p.position.latitude_rad), 39.542388923123, 2e-11);
  EXPECT_NEAR(units::RadToDeg(p.position.longitude_rad), -74.781256573706, 2e-11);
  EXPECT_NEAR(p.position.height_m, 49.674117, 1e-5);
  const RunwaySite s = Kacy();
  const Geodetic v = VincentyDirect(units::DegToRad(s.latitude_deg), units::DegToRad(s.longitude_deg),
                                    units::DegToRad(s.true_heading_deg + 180.0), kTenNmiM);
  EXPECT_NEAR(units::RadToDeg(v.latitude_rad), 39.542389422195, 1e-10) << "Vincenty vs Karney";
  EXPECT_NEAR(units::RadToDeg(v.longitude_rad), -74.781257787879, 1e-10);
}

TEST(SitePlacementTest, HeightAboveRunwayKeepsTheHeightAndTheFoot) {
  const TenMilesOut t;
  const RunwaySite s = Kacy();
  const double h_ft = 3183.0;  // on a 3 deg glide path from 1,000 ft past the threshold
  const SitePlacement::Placed tp = t.place.Place(t.north_ft, 0.0, h_ft, VerticalReference::kTangentPlane);
  const SitePlacement::Placed hr = t.place.Place(t.north_ft, 0.0, h_ft, VerticalReference::kHeightAboveRunway);
  EXPECT_DOUBLE_EQ(hr.position.latitude_rad, tp.position.latitude_rad);
  EXPECT_DOUBLE_EQ(hr.position.longitude_rad, tp.position.longitude_rad);
  EXPECT_NEAR(hr.position.height_m, (s.elevation_ft + h_ft) * 0.3048, 1e-9);
  EXPECT_NEAR(tp.position.height_m - hr.position.height_m, 26.9, 0.2) << "the tangent plane's rise at 10 nmi";
  // Verticals stay vertical in the height mode; the tangent plane tilts by d / R (0.17 deg).
  EXPECT_NEAR(hr.local_ned_from_sim_ned[2][2], 1.0, 1e-15);
  EXPECT_NEAR(std::acos(tp.local_ned_from_sim_ned[2][2]), kTenNmiM / 6.38e6, 2e-5);
}

TEST(SitePlacementTest, TheScenarioRunwayHeadingIsTurnedOntoTheSites) {
  // A scenario runway at heading 90 and its threshold elsewhere: a point 1 nmi past its
  // threshold along its heading lands 1 nmi down runway 13, on the 117.99 deg geodesic.
  const RunwaySite s = Kacy();
  const SitePlacement place(s, 500.0, 700.0, 90.0, 1000.0);
  const SitePlacement::Placed p =
      place.Place(500.0, 700.0 + 1852.0 / 0.3048, 1000.0, VerticalReference::kHeightAboveRunway);
  const Geodetic v = VincentyDirect(units::DegToRad(s.latitude_deg), units::DegToRad(s.longitude_deg),
                                    units::DegToRad(s.true_heading_deg), 1852.0);
  EXPECT_LT(HorizontalSeparationM(v, p.position), 0.01);
  EXPECT_NEAR(p.position.height_m, s.elevation_ft * 0.3048, 1e-9);
  // The runway's direction in the scenario frame (east) is the site's heading seen locally,
  // up to the meridians' convergence over 1 nmi (a few thousandths of a degree).
  const eom::Vec3 east = Apply(p.local_ned_from_sim_ned, {0.0, 1.0, 0.0});
  EXPECT_NEAR(units::RadToDeg(std::atan2(east.y, east.x)), s.true_heading_deg, 0.02);
}

}  // namespace
}  // namespace b720::realtime
