// SPDX-License-Identifier: MIT
#pragma once

// An angle in degrees wrapped into [-180, 180]: std::remainder(x, 360) with the same bits, inline.
// The libm call costs about 40 instructions; the run takes it several times a step (the ILS course
// error, the crew's track error, the contact's crab), always on angles within +-540 deg.
//
// For |x| <= 180 the remainder is x itself (at +-180, x/360 = +-0.5 rounds to the even 0). For
// 180 < |x| < 540 it is |x| - 360 with x's sign, and that difference is exact (Sterbenz: 360 lies
// within [|x|/2, 2|x|]); the sign applied after the subtraction gives -0 at x = -360, as
// std::remainder does (a zero remainder takes x's sign), where x + 360 would give +0. From 540 on
// (x/360 = 1.5 rounds to the even 2, so 540 -> -180), NaN and the infinities: std::remainder.
// wrap_deg_test compares the bits against std::remainder over a dense grid.

#include <cmath>

namespace b720::core {

[[nodiscard]] inline double WrapDeg180(double x_deg) noexcept {
  const double a = std::fabs(x_deg);
  if (a <= 180.0) return x_deg;
  if (a < 540.0) {
    const double r = a - 360.0;
    return x_deg < 0.0 ? -r : r;
  }
  return std::remainder(x_deg, 360.0);
}

}  // namespace b720::core
