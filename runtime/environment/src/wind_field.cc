// SPDX-License-Identifier: MIT
#include "b720/environment/wind_field.h"

#include <algorithm>
#include <cmath>

#include "b720/tables/environment/wind_constants.h"
#include "b720/core/units.h"

// Frames: NED (north, east, down), positions in ft, winds in ft/s, height h = -x_down (up).
// gradient_ps[i][j] = d W_i / d x_j; a derivative with respect to height enters column 2 with its
// sign flipped (d/dx_down = -d/dh).

namespace b720::environment {

SteadyWind SteadyWindFrom(double from_deg, double speed_kt) noexcept {
  const double from = units::DegToRad(from_deg), spd = units::KtToFps(speed_kt);
  // "+ 0.0" turns a calm wind's -0 into +0: a zero wind prints as 0 whatever the direction.
  return {-spd * std::cos(from) + 0.0, -spd * std::sin(from) + 0.0};
}

double WindSpeedKt(const SteadyWind& w) noexcept { return units::FpsToKt(std::hypot(w.north_fps, w.east_fps)); }

double WindFromDeg(const SteadyWind& w) noexcept {
  // The wind blows from the direction opposite its velocity.
  return WindSpeedKt(w) > 0.0 ? std::fmod(units::RadToDeg(std::atan2(-w.east_fps, -w.north_fps)) + 360.0, 360.0) : 0.0;
}

namespace detail_wind_field {

constexpr int kDown = 2;

// Shear profile factor f(h) = u(h) / W_ref and its derivative df/dh (1/ft). Held (zero slope)
// outside [kShearMinHeightFt, kShearMaxHeightFt] (tables/environment/wind.yaml).
struct Profile {
  double factor;
  double slope_per_ft;
};

Profile ShearProfile(const WindShear& s, double height_ft) noexcept {
  namespace t = b720::tables::environment;
  const double h = std::clamp(height_ft, t::kShearMinHeightFt, t::kShearMaxHeightFt);
  const bool held = h != height_ft;
  Profile p{};
  if (s.model == WindShear::Model::kLog) {
    // MIL-F-8785C 3.7.3: u(h) = W20 ln(h/z0) / ln(20/z0), the reference height generalised.
    // ln(h_ref/z0) is the profile's constant: worked out when h_ref or z0 changes (per thread:
    // campaign runs fly side by side), so an evaluation takes one log, not two.
    thread_local double cached_ref_ft = -1.0, cached_z0_ft = -1.0, cached_denominator = 0.0;
    if (!(s.reference_height_ft == cached_ref_ft && s.z0_ft == cached_z0_ft)) {
      cached_denominator = std::log(s.reference_height_ft / s.z0_ft);
      cached_ref_ft = s.reference_height_ft;
      cached_z0_ft = s.z0_ft;
    }
    const double denominator = cached_denominator;
    p.factor = std::log(h / s.z0_ft) / denominator;
    p.slope_per_ft = held ? 0.0 : 1.0 / (h * denominator);
  } else {
    // Power law u(h) = W_ref (h/h_ref)^n.
    p.factor = std::pow(h / s.reference_height_ft, s.exponent);
    p.slope_per_ft = held ? 0.0 : s.exponent * p.factor / h;
  }
  return p;
}

// q(s) = (1 - e^-s)/s and dq/ds, s = (r/R)^2. The radial outflow over r is (lambda/2) q(s) H(z),
// smooth through the axis; the series keeps it exact where the closed form cancels.
struct RadialShape {
  double q;
  double dq_ds;
};

RadialShape Radial(double s) noexcept {
  // Below 1e-4 the next series terms (s^4/120, s^3/30) are under 1e-13 of the leading ones.
  if (s < 1e-4) {
    return {1.0 - s / 2.0 + s * s / 6.0 - s * s * s / 24.0, -0.5 + s / 3.0 - s * s / 8.0 + s * s * s / 30.0};
  }
  const double em1 = std::expm1(-s);  // e^-s - 1
  return {-em1 / s, (s * std::exp(-s) + em1) / (s * s)};
}

void AddMicroburst(const Microburst& m, double north_ft, double east_ft, double height_ft,
                   WindSample& w) noexcept {
  // Oseguera & Bowles (NASA TM-100632), z up, w positive up:
  //   u(r, z) = lambda R^2 / (2 r) [1 - e^-(r/R)^2] [e^-z/z* - e^-z/eps]
  //   w(r, z) = -lambda e^-(r/R)^2 [eps (e^-z/eps - 1) - z* (e^-z/z* - 1)]
  // In NED, with dn, de from the centre and s = (r/R)^2:
  //   W_n = (lambda/2) q(s) H(z) dn,  W_e = (lambda/2) q(s) H(z) de,  W_d = lambda e^-s G(z)
  //   H = e^-z/z* - e^-z/eps,  G = z* (1 - e^-z/z*) - eps (1 - e^-z/eps),  dG/dz = H.
  const MicroburstShape sh = MicroburstShapeOf(m);
  const double z = std::max(height_ft, 0.0);
  const double dn = north_ft - m.center_north_ft;
  const double de = east_ft - m.center_east_ft;
  const double r2_ft2 = m.radius_ft * m.radius_ft;
  const double s = (dn * dn + de * de) / r2_ft2;
  const RadialShape rs = Radial(s);
  const double e_star = std::exp(-z / sh.zstar_ft);
  const double e_eps = std::exp(-z / sh.epsilon_ft);
  const double h_z = e_star - e_eps;
  const double dh_dz = -e_star / sh.zstar_ft + e_eps / sh.epsilon_ft;
  const double g_z = -sh.zstar_ft * std::expm1(-z / sh.zstar_ft) + sh.epsilon_ft * std::expm1(-z / sh.epsilon_ft);
  const double e_s = std::exp(-s);
  const double half_lambda = 0.5 * sh.lambda_ps;

  const double radial_per_ft = half_lambda * rs.q * h_z;  // W_n / dn, 1/s
  w.north_fps += radial_per_ft * dn;
  w.east_fps += radial_per_ft * de;
  w.down_fps += sh.lambda_ps * e_s * g_z;

  // d q / d dn = q'(s) 2 dn / R^2.
  const double k = half_lambda * h_z * rs.dq_ds * 2.0 / r2_ft2;
  w.gradient_ps[0][0] += radial_per_ft + k * dn * dn;
  w.gradient_ps[0][1] += k * dn * de;
  w.gradient_ps[1][0] += k * de * dn;
  w.gradient_ps[1][1] += radial_per_ft + k * de * de;
  // Height derivatives, sign flipped for x_down. Below the ground z is held at 0, slope 0.
  const double dz_dh = height_ft > 0.0 ? 1.0 : 0.0;
  w.gradient_ps[0][kDown] -= half_lambda * rs.q * dh_dz * dn * dz_dh;
  w.gradient_ps[1][kDown] -= half_lambda * rs.q * dh_dz * de * dz_dh;
  const double dwd_ds = -sh.lambda_ps * e_s * g_z;
  w.gradient_ps[2][0] += dwd_ds * 2.0 * dn / r2_ft2;
  w.gradient_ps[2][1] += dwd_ds * 2.0 * de / r2_ft2;
  w.gradient_ps[2][kDown] -= sh.lambda_ps * e_s * h_z * dz_dh;
}

}  // namespace detail_wind_field

MicroburstShape MicroburstShapeOf(const Microburst& m) noexcept {
  namespace t = b720::tables::environment;
  // Altitude of maximum outflow, from dH/dz = 0: z_m = eps z* ln(z*/eps) / (z* - eps). Scaling
  // both heights by one factor keeps the shape and moves z_m to the requested altitude.
  const double zs0 = t::kMicroburstZstarReferenceFt;
  const double ep0 = t::kMicroburstEpsilonReferenceFt;
  const double zm0 = ep0 * zs0 * std::log(zs0 / ep0) / (zs0 - ep0);
  const double scale = m.altitude_of_max_ft / zm0;
  MicroburstShape sh{};
  sh.zstar_ft = scale * zs0;
  sh.epsilon_ft = scale * ep0;
  // u_max = (lambda R / 2) g(x_p) H(z_m), g(x) = (1 - e^-x^2)/x at its peak x_p = 1.121.
  const double xp = t::kMicroburstRadialPeak;
  const double g_peak = -std::expm1(-xp * xp) / xp;
  const double h_peak = std::exp(-m.altitude_of_max_ft / sh.zstar_ft) - std::exp(-m.altitude_of_max_ft / sh.epsilon_ft);
  sh.lambda_ps = 2.0 * units::KtToFps(m.max_outflow_kt) / (m.radius_ft * g_peak * h_peak);
  return sh;
}

WindSample MeanWindAt(const WindField& f, double north_ft, double east_ft, double height_agl_ft) noexcept {
  WindSample w{f.steady_north_fps, f.steady_east_fps, f.steady_down_fps, {}};
  if (f.shear.model != WindShear::Model::kNone) {
    const detail_wind_field::Profile p = detail_wind_field::ShearProfile(f.shear, height_agl_ft);
    w.north_fps = f.steady_north_fps * p.factor;
    w.east_fps = f.steady_east_fps * p.factor;
    w.gradient_ps[0][detail_wind_field::kDown] = -f.steady_north_fps * p.slope_per_ft;
    w.gradient_ps[1][detail_wind_field::kDown] = -f.steady_east_fps * p.slope_per_ft;
  }
  if (f.microburst.on) detail_wind_field::AddMicroburst(f.microburst, north_ft, east_ft, height_agl_ft, w);
  return w;
}

}  // namespace b720::environment
