// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aero/stall.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The stall: lift, drag and pitching-moment increments past the end of the report's lift data (Table 10 ends at alpha 16 deg) out to the model's domain (domain.yaml, 30 deg), and the stall warning's angle. Every increment is zero inside the data (alpha <= 16 deg), so the report's own lift, drag and moment are untouched there; the lift_coefficient, drag_coefficient and pitching_moment_coefficient build-ups add them (issue 22 item 2).

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/aero/stall_constants.h"
#include "b720/tables/common/axes.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::aero {

namespace detail_stall {
inline constexpr double kDclStallAxis0[7] = {16.0, 17.0, 18.0, 20.0, 22.0, 25.0, 30.0};
inline constexpr double kDclStallData[21] = {
    0.0, 0.0, 0.0,
    -0.0025, 0.0, -0.02,
    -0.035, -0.035, -0.07,
    -0.14, -0.145, -0.19,
    -0.245, -0.255, -0.29,
    -0.3625, -0.37, -0.39,
    -0.495, -0.495, -0.5,
};
inline constexpr double kDcdStallAxis0[7] = {16.0, 17.0, 18.0, 20.0, 22.0, 25.0, 30.0};
inline constexpr double kDcdStallData[21] = {
    0.0, 0.0, 0.0,
    0.015, 0.018, 0.018,
    0.05, 0.06, 0.06,
    0.15, 0.18, 0.18,
    0.25, 0.3, 0.3,
    0.35, 0.42, 0.42,
    0.5, 0.6, 0.6,
};
inline constexpr double kDcmStallAxis0[7] = {16.0, 17.0, 18.0, 20.0, 22.0, 25.0, 30.0};
inline constexpr double kDcmStallData[7] = {
    0.0, 0.005, 0.015, 0.03, 0.03, 0.01, -0.04,
};
inline constexpr double kStallWarningAlphaData[3] = {
    11.52, 9.89, 8.94,
};
}  // namespace detail_stall

/// Lift lost past the stall: added to cl_basic (which extrapolates its last segment linearly beyond 16 deg), so that the sum rises to CLmax and then falls.
/// Table 10; Text data end at alpha 16 deg; flaps 50: 1.70, 1.75, 1.75 at 12, 14, 16 deg (estimated)
/// @param alpha_deg [16.0, 30.0] deg, clamped outside
/// @param flap_deg [0.0, 50.0] deg, clamped outside
/// @return dc_l_stall [1]
/// 7 x 3 breakpoints, bilinear, clamp / clamp; alpha: unrolled search, flap: shared prelookup flap_three
[[nodiscard]] inline double DclStallAt(double alpha_deg, b720::tables::common::FlapThreeIndex flap) noexcept {
  const Index p0 = LocateUnrolled<7>(alpha_deg, detail_stall::kDclStallAxis0);
  const double f0 = ClampFrac(p0.f);
  const double f1 = flap.fc;
  const double* d = detail_stall::kDclStallData + p0.i * 3 + flap.i;
  return Lerp(f0, Lerp(f1, d[0], d[1]), Lerp(f1, d[3], d[4]));
}

/// DclStall at raw inputs (locates its shared axes itself).
[[nodiscard]] inline double DclStall(double alpha_deg, double flap_deg) noexcept {
  return DclStallAt(alpha_deg, b720::tables::common::LocateFlapThree(flap_deg));
}

/// Drag added past the stall (alpha > 16 deg): the basic polar is over C_L, which falls past CLmax, so without it the drag would fall as the wing stalls.
/// Figure 10; Text the polar is given over C_L only (estimated)
/// @param alpha_deg [16.0, 30.0] deg, clamped outside
/// @param flap_deg [0.0, 50.0] deg, clamped outside
/// @return dc_d_stall [1]
/// 7 x 3 breakpoints, bilinear, clamp / clamp; alpha: unrolled search, flap: shared prelookup flap_three
[[nodiscard]] inline double DcdStallAt(double alpha_deg, b720::tables::common::FlapThreeIndex flap) noexcept {
  const Index p0 = LocateUnrolled<7>(alpha_deg, detail_stall::kDcdStallAxis0);
  const double f0 = ClampFrac(p0.f);
  const double f1 = flap.fc;
  const double* d = detail_stall::kDcdStallData + p0.i * 3 + flap.i;
  return Lerp(f0, Lerp(f1, d[0], d[1]), Lerp(f1, d[3], d[4]));
}

/// DcdStall at raw inputs (locates its shared axes itself).
[[nodiscard]] inline double DcdStall(double alpha_deg, double flap_deg) noexcept {
  return DcdStallAt(alpha_deg, b720::tables::common::LocateFlapThree(flap_deg));
}

/// Pitching moment added past the stall (alpha > 16 deg): a mild pitch-up at the break, nose down in the deep stall.
/// Figure 13; Text Cm0 is given over alpha to the lift data's end (estimated)
/// @param alpha_deg [16.0, 30.0] deg, clamped outside
/// @return dc_m_stall [1]
/// 7 breakpoints, linear, clamp; alpha: unrolled search
[[nodiscard]] inline double DcmStall(double alpha_deg) noexcept {
  const Index p0 = LocateUnrolled<7>(alpha_deg, detail_stall::kDcmStallAxis0);
  const double f0 = ClampFrac(p0.f);
  const double* d = detail_stall::kDcmStallData + p0.i;
  return Lerp(f0, d[0], d[1]);
}

/// Angle of attack at which the stall warning (the stick shaker) starts, by flap: a run logs an event each time alpha passes it, the CSV's stall_warning column and the panel show it.
/// Table 10 (estimated)
/// @param flap_deg [0.0, 50.0] deg, clamped outside
/// @return alpha_stall_warning_deg [deg]
/// 3 breakpoints, linear, clamp; flap: shared prelookup flap_three
[[nodiscard]] inline double StallWarningAlphaAt(b720::tables::common::FlapThreeIndex flap) noexcept {
  const double f0 = flap.fc;
  const double* d = detail_stall::kStallWarningAlphaData + flap.i;
  return Lerp(f0, d[0], d[1]);
}

/// StallWarningAlpha at raw inputs (locates its shared axes itself).
[[nodiscard]] inline double StallWarningAlpha(double flap_deg) noexcept {
  return StallWarningAlphaAt(b720::tables::common::LocateFlapThree(flap_deg));
}

}  // namespace b720::tables::aero
