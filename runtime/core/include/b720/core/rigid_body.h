// SPDX-License-Identifier: MIT
#pragma once

// Rigid-body core, independent of the 720B's data.
// Frames: body axes x forward along the fuselage reference line, y right, z down;
// NED earth axes (flat, non-rotating Earth, report ASSUMPTIONS b). Euler angles
// psi, theta, phi in that order rotate NED into body (report EULER ANGLES).
// Units: ft, slug, lbf, s; angles in rad, rates in rad/s.
// Equations: B. L. Stevens, F. L. Lewis, E. N. Johnson, "Aircraft Control and Simulation",
// 3rd ed. (2016), flat-Earth rigid-body equations of section 1.7 (matrix form eq. 1.7-18) as
// summarised in Table 2.5-1: moment equations with Ixz (their c1..c9 form), kinematic
// (Euler-angle) equations, and the body-to-NED direction-cosine matrix of the navigation
// equations. Eq. 1.7-18 and Table 2.5-1 are numbers from secondary sources citing the 3rd
// edition, not confirmed against the book.

#include <cmath>

#include "b720/core/sincos.h"

namespace b720::eom {

struct Vec3 {
  double x, y, z;
};

/// Inertia coefficients c1..c9 of Stevens & Lewis (moment equations, Table 2.5-1), precomputed
/// once from the inertias [slug ft^2].
struct InertiaCoefficients {
  double c1, c2, c3, c4, c5, c6, c7, c8, c9;
};

[[nodiscard]] constexpr InertiaCoefficients MakeInertiaCoefficients(double ix, double iy, double iz, double ixz) noexcept {
  const double gam = ix * iz - ixz * ixz;
  return InertiaCoefficients{((iy - iz) * iz - ixz * ixz) / gam, ((ix - iy + iz) * ixz) / gam, iz / gam, ixz / gam,
                             (iz - ix) / iy, ixz / iy, 1.0 / iy, (ix * (ix - iy) + ixz * ixz) / gam, ix / gam};
}

/// Moment equations: body angular accelerations [rad/s^2] from body rates [rad/s] and
/// moments about the cg [ft lbf], body axes.
[[nodiscard]] constexpr Vec3 BodyRateDerivatives(const InertiaCoefficients& c, const Vec3& w_b_radps,
                                                 const Vec3& m_b_ftlbf) noexcept {
  const double p = w_b_radps.x, q = w_b_radps.y, r = w_b_radps.z;  // [rad/s]
  const Vec3& m = m_b_ftlbf;                                        // L, M, N
  return Vec3{(c.c1 * r + c.c2 * p) * q + c.c3 * m.x + c.c4 * m.z,
              c.c5 * p * r - c.c6 * (p * p - r * r) + c.c7 * m.y,
              (c.c8 * p - c.c2 * r) * q + c.c4 * m.x + c.c9 * m.z};
}

/// Sines and cosines of the Euler angles, computed once per evaluation.
struct EulerTrig {
  double sf, cf, st, ct, ss, cs;
};

[[nodiscard]] inline EulerTrig MakeEulerTrig(double phi_rad, double theta_rad, double psi_rad) noexcept {
  const SinCos f = SinCosOf(phi_rad), t = SinCosOf(theta_rad), s = SinCosOf(psi_rad);
  return EulerTrig{f.s, f.c, t.s, t.c, s.s, s.c};
}

/// Kinematic equations: Euler-angle rates [rad/s] (phi, theta, psi) from body rates [rad/s].
/// Singular at theta = +-90 deg.
[[nodiscard]] constexpr Vec3 EulerRates(const EulerTrig& e, const Vec3& w_b_radps) noexcept {
  const Vec3& w = w_b_radps;
  const double lift = w.y * e.sf + w.z * e.cf;  // q sin(phi) + r cos(phi)
  return Vec3{w.x + e.st / e.ct * lift, w.y * e.cf - w.z * e.sf, lift / e.ct};
}
[[nodiscard]] inline Vec3 EulerRates(double phi_rad, double theta_rad, const Vec3& w_b_radps) noexcept {
  return EulerRates(MakeEulerTrig(phi_rad, theta_rad, 0.0), w_b_radps);
}

/// Body vector rotated into NED (ned_R_b * v_b): the navigation equations' direction cosines.
[[nodiscard]] constexpr Vec3 BodyToNed(const EulerTrig& e, const Vec3& v) noexcept {
  return Vec3{e.ct * e.cs * v.x + (e.sf * e.st * e.cs - e.cf * e.ss) * v.y + (e.cf * e.st * e.cs + e.sf * e.ss) * v.z,
              e.ct * e.ss * v.x + (e.sf * e.st * e.ss + e.cf * e.cs) * v.y + (e.cf * e.st * e.ss - e.sf * e.cs) * v.z,
              -e.st * v.x + e.sf * e.ct * v.y + e.cf * e.ct * v.z};
}
/// How far a body vector reaches below the origin: the NED down component of ned_R_b * (x, y, z)
/// (psi plays no part). The ground contacts and airframe points use it, in this one order.
[[nodiscard]] constexpr double DownOf(const EulerTrig& e, double x, double y, double z) noexcept {
  return -e.st * x + e.sf * e.ct * y + e.cf * e.ct * z;
}

/// NED vector rotated into body axes (the transpose: b_R_ned * v_ned).
[[nodiscard]] constexpr Vec3 NedToBody(const EulerTrig& e, const Vec3& v) noexcept {
  return Vec3{e.ct * e.cs * v.x + e.ct * e.ss * v.y - e.st * v.z,
              (e.sf * e.st * e.cs - e.cf * e.ss) * v.x + (e.sf * e.st * e.ss + e.cf * e.cs) * v.y + e.sf * e.ct * v.z,
              (e.cf * e.st * e.cs + e.sf * e.ss) * v.x + (e.cf * e.st * e.ss - e.sf * e.cs) * v.y + e.cf * e.ct * v.z};
}
[[nodiscard]] inline Vec3 BodyToNed(double phi_rad, double theta_rad, double psi_rad, const Vec3& v) noexcept {
  return BodyToNed(MakeEulerTrig(phi_rad, theta_rad, psi_rad), v);
}

}  // namespace b720::eom
