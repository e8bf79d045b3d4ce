// SPDX-License-Identifier: MIT
#pragma once

// atan2 of the disturbed air's angle of attack, which a turbulent RK4 step takes at every
// evaluation (issue 27: about 143 instructions a call in glibc, 4 a step).
//
// For x > 0 and |y| < 0.4375 x (|angle| under about 23.6 deg, where the approach's angles of
// attack are), atan(y / x) by fdlibm's s_atan.c polynomial, which needs no argument reduction
// there. The quotient's rounding adds up to half an ulp of y / x, so the result is within about
// 1.5 ulp of the exact angle where glibc's is within 1 (atan2_test measures both against long
// double). Everywhere else, NaN and the infinities included, std::atan2. Results change from
// std::atan2 by an ulp or two where the fast path serves: not the same bits.

#include <cmath>

namespace b720::eom {

namespace detail_atan2 {
// fdlibm s_atan.c (Sun Microsystems, 1993; the same polynomial serves musl and the BSD libms):
// atan x = x - x (z (T0 + w (T2 + ...)) + w (T1 + w (T3 + ...))), z = x^2, w = z^2, |x| < 7/16.
inline constexpr double kT0 = 3.33333333333329318027e-01, kT1 = -1.99999999998764832476e-01, kT2 = 1.42857142725034663711e-01,
                        kT3 = -1.11111104054623557880e-01, kT4 = 9.09088713343650656196e-02, kT5 = -7.69187620504482999495e-02,
                        kT6 = 6.66107313738753120669e-02, kT7 = -5.83357013379057348645e-02, kT8 = 4.97687799461593236017e-02,
                        kT9 = -3.65315727442169155270e-02, kT10 = 1.62858201153657823623e-02;
inline constexpr double kFastLimit = 0.4375;  // fdlibm's first reduction boundary
}  // namespace detail_atan2

[[nodiscard]] inline double Atan2Of(double y, double x) noexcept {
  using namespace detail_atan2;
  if (!(x > 0.0 && std::fabs(y) < kFastLimit * x)) return std::atan2(y, x);
  const double r = y / x;
  // Below 2^-27 atan r rounds to r (as in fdlibm); this also keeps atan2(-0, x) = -0.
  if (std::fabs(r) < 7.450580596923828125e-9) return r;
  const double z = r * r, w = z * z;
  const double s1 = z * (kT0 + w * (kT2 + w * (kT4 + w * (kT6 + w * (kT8 + w * kT10)))));
  const double s2 = w * (kT1 + w * (kT3 + w * (kT5 + w * (kT7 + w * kT9))));
  return r - r * (s1 + s2);
}

}  // namespace b720::eom
