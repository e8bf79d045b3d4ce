// SPDX-License-Identifier: MIT
#pragma once

// Where b720's flat Earth lies on the real one, for a visual system that wants latitude,
// longitude and altitude (FlightGear). b720 flies on the plane tangent to the WGS-84 ellipsoid at
// the runway threshold (north, east, height; report ASSUMPTIONS b). A point of that plane is put
// in space exactly: local east/north/up at the threshold -> Earth-centred Earth-fixed (ECEF) ->
// geodetic, the last step by Bowring's method iterated to 1e-12 rad (geodetic.cc).
// The plane leaves the ellipsoid as it goes: a point at height 0 a distance d from the
// threshold is d^2 / (2 R) above it (R the radius of curvature along that direction), 27 m
// (88 ft) at 10 nmi, 670 m (2,200 ft) at 50 nmi. SitePlacement offers that exact point, or the
// same latitude and longitude with the height above the runway kept (VerticalReference).
// Frames: NED and ENU as usual; angles in radians; lengths in metres here, feet at b720's side.

#include <array>

#include "b720/core/rigid_body.h"

namespace b720::realtime {

/// WGS-84 defining parameters (NIMA TR8350.2, 3rd ed., section 3.2; NGA.STND.0036): a definition
/// like the international foot of b720/units.h, not data, so they live here rather than in tables/.
inline constexpr double kWgs84SemiMajorM = 6378137.0;
inline constexpr double kWgs84InverseFlattening = 298.257223563;
inline constexpr double kWgs84Flattening = 1.0 / kWgs84InverseFlattening;
inline constexpr double kWgs84SemiMinorM = kWgs84SemiMajorM * (1.0 - kWgs84Flattening);
/// First eccentricity squared, e^2 = f (2 - f).
inline constexpr double kWgs84E2 = kWgs84Flattening * (2.0 - kWgs84Flattening);

struct Geodetic {
  double latitude_rad = 0.0;   ///< geodetic latitude, north positive
  double longitude_rad = 0.0;  ///< east positive
  double height_m = 0.0;       ///< above the WGS-84 ellipsoid
};

struct Ecef {
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
};

using Mat3 = std::array<std::array<double, 3>, 3>;  ///< row-major: m[row][col]

[[nodiscard]] Ecef EcefFromGeodetic(const Geodetic& g) noexcept;
/// Inverse of EcefFromGeodetic: Bowring's closed form, iterated until the latitude moves by less
/// than 1e-12 rad (two passes anywhere near the Earth's surface; at most 8). Longitude from atan2.
[[nodiscard]] Geodetic GeodeticFromEcef(const Ecef& e) noexcept;

/// Rotation taking ECEF vector components to the local NED frame at (lat, lon).
[[nodiscard]] Mat3 NedFromEcef(double latitude_rad, double longitude_rad) noexcept;

/// The plane tangent to the ellipsoid at an origin, with local north/east/up axes there.
class TangentPlane {
 public:
  explicit TangentPlane(const Geodetic& origin) noexcept;

  const Geodetic& origin() const { return origin_; }
  /// ECEF position of the point (north, east, up) of the plane's frame.
  [[nodiscard]] Ecef ToEcef(double north_m, double east_m, double up_m) const noexcept;
  [[nodiscard]] Geodetic ToGeodetic(double north_m, double east_m, double up_m) const noexcept;
  /// Rotation taking vectors in the origin's NED frame to the local NED frame at `at` (the
  /// local vertical and north turn as the point moves over the curved Earth).
  [[nodiscard]] Mat3 LocalNedFromOriginNed(const Geodetic& at) const noexcept;

 private:
  Geodetic origin_;
  Ecef origin_ecef_;
  Mat3 ecef_from_ned_;  ///< columns: north, east, down unit vectors at the origin, in ECEF
};

/// The surveyed threshold a run is shown at (tables/environment/airport.yaml).
struct RunwaySite {
  double latitude_deg = 0.0, longitude_deg = 0.0;  ///< WGS-84, of the threshold
  double elevation_ft = 0.0;                        ///< threshold, taken as height above the ellipsoid
  double true_heading_deg = 0.0;                    ///< landing direction
  double length_ft = 0.0, width_ft = 0.0;
};

/// Runway 13 at Atlantic City International (KACY), from the generated constants.
[[nodiscard]] RunwaySite KacyRunway13() noexcept;

/// How b720's heights become FlightGear's.
enum class VerticalReference {
  /// The exact point of b720's tangent plane: the runway geometry is kept in a straight line,
  /// and with distance the aircraft rises above the curved ground (27 m at 10 nmi).
  kTangentPlane,
  /// Latitude and longitude of that point, height above the ellipsoid = the site's threshold
  /// elevation + b720's height above its runway: b720's height above the ground, its flat-Earth
  /// altimeter and the glide path over the ground are kept; attitude turns with the meridians only.
  kHeightAboveRunway,
};

/// b720's scenario frame placed on a site: the scenario runway's threshold on the site's, its
/// heading turned onto the site's true heading (by site heading - scenario runway heading), its
/// elevation onto the site's. Everything that does not depend on the aircraft is computed once.
class SitePlacement {
 public:
  /// `runway_*` are the scenario's runway (ils::Runway): threshold position [ft], heading [deg], elevation [ft].
  SitePlacement(const RunwaySite& site, double runway_threshold_north_ft, double runway_threshold_east_ft,
                double runway_heading_deg, double runway_elevation_ft) noexcept;

  struct Placed {
    Geodetic position;
    /// Rotation taking vectors in b720's NED frame to the local NED frame at `position`
    /// (the runway alignment turn, then the Earth's curvature as VerticalReference says).
    Mat3 local_ned_from_sim_ned;
  };
  /// Where b720's point (north, east, altitude h) is, and how its frame is turned there.
  [[nodiscard]] Placed Place(double north_ft, double east_ft, double h_ft, VerticalReference vref) const noexcept;

  const TangentPlane& plane() const { return plane_; }
  double site_elevation_m() const { return plane_.origin().height_m; }
  double runway_elevation_ft() const { return runway_elevation_ft_; }
  double alignment_rad() const { return alignment_rad_; }  ///< site heading - scenario runway heading

 private:
  TangentPlane plane_;
  double runway_north_ft_, runway_east_ft_, runway_elevation_ft_;
  double alignment_rad_, cos_align_, sin_align_;
};

/// Matrix helpers for the placement (3x3, row-major).
[[nodiscard]] Mat3 Multiply(const Mat3& a, const Mat3& b) noexcept;
[[nodiscard]] eom::Vec3 Apply(const Mat3& m, const eom::Vec3& v) noexcept;
/// Rotation about the down axis by `angle_rad` (a heading increase), taking NED to NED.
[[nodiscard]] Mat3 YawRotation(double angle_rad) noexcept;

}  // namespace b720::realtime
