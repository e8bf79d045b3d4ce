// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/controls/aileron.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Lateral control system (report LATERAL CONTROL SYSTEM, WHEEL FORCE CHARACTERISTICS, Tables 17 and 20, Figures 44-51). Figure 50 is the outboard ratio formula in aero/roll.yaml; Figure 51 (force with no air load) is Figure 44 plus friction. Positive wheel is right wheel.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/common/axes.h"
#include "b720/tables/controls/aileron_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::controls {

namespace detail_aileron {
inline constexpr double kWheelStopAngleAxis0[4] = {0.0, 30.0, 40.0, 50.0};
inline constexpr double kWheelStopAngleData[4] = {
    81.5, 82.0, 80.0, 73.5,
};
inline constexpr double kWheelTabStopAngleAxis0[4] = {0.0, 30.0, 40.0, 50.0};
inline constexpr double kWheelTabStopAngleData[4] = {
    100.0, 97.5, 96.0, 93.0,
};
inline constexpr double kWheelSpringForceAxis0[5] = {-100.0, -1.0, 0.0, 1.0, 100.0};
inline constexpr double kWheelSpringForceData[5] = {
    -7.05, -2.1, 0.0, 2.1, 7.05,
};
inline constexpr double kAileronTabHingeAxis0[5] = {-20.0, -10.0, 0.0, 10.0, 20.0};
inline constexpr double kAileronTabHingeData[15] = {
    0.08, 0.0848, 0.088,
    0.04, 0.0424, 0.044,
    -0.0, -0.0, -0.0,
    -0.04, -0.0424, -0.044,
    -0.08, -0.0848, -0.088,
};
}  // namespace detail_aileron

/// Aerodynamic wheel force for wheel magnitude |dw| (apply the sign of dw), flaps up.
/// Section WHEEL FORCE CHARACTERISTICS (erratum); erratum, chose q [.00151 min(dw, dw1) + .0032 (min(dw, dw2) - dw1)+]
/// @param qbar_psf [psf], valid on [0.0, 400.0]
/// @param wheel_deg [deg], valid on [0.0, 120.0]
/// @param dw1_deg [deg], valid on [60.0, 90.0]
/// @param dw2_deg [deg], valid on [90.0, 110.0]
/// @return force_lbf [lbf]
/// force = qbar * (wheel_aero_gradient_flaps_up * min(wheel, dw1) + wheel_aero_tab_gradient_flaps_up * max(0.0, min(wheel, dw2) - dw1))
[[nodiscard]] inline double WheelAeroForceFlapsUp(double qbar_psf, double wheel_deg, double dw1_deg, double dw2_deg) noexcept {
  return (qbar_psf * ((b720::tables::controls::kWheelAeroGradientFlapsUpLbfPerPsfDeg * std::fmin(wheel_deg, dw1_deg)) + (b720::tables::controls::kWheelAeroTabGradientFlapsUpLbfPerPsfDeg * std::fmax(0.0, (std::fmin(wheel_deg, dw2_deg) - dw1_deg)))));
}

/// Aerodynamic wheel force for wheel magnitude |dw| (apply the sign of dw), flaps 30-50.
/// Section WHEEL FORCE CHARACTERISTICS (report)
/// @param qbar_psf [psf], valid on [0.0, 400.0]
/// @param wheel_deg [deg], valid on [0.0, 120.0]
/// @param dw1_deg [deg], valid on [60.0, 90.0]
/// @param dw2_deg [deg], valid on [90.0, 110.0]
/// @return force_lbf [lbf]
/// force = qbar * (wheel_aero_gradient_flaps_down * min(wheel, dw1) + wheel_aero_tab_gradient_flaps_down * max(0.0, min(wheel, dw2) - dw1))
[[nodiscard]] inline double WheelAeroForceFlapsDown(double qbar_psf, double wheel_deg, double dw1_deg, double dw2_deg) noexcept {
  return (qbar_psf * ((b720::tables::controls::kWheelAeroGradientFlapsDownLbfPerPsfDeg * std::fmin(wheel_deg, dw1_deg)) + (b720::tables::controls::kWheelAeroTabGradientFlapsDownLbfPerPsfDeg * std::fmax(0.0, (std::fmin(wheel_deg, dw2_deg) - dw1_deg)))));
}

/// Wheel angle dw1 at which the aileron reaches its stop (flaps down: outboard aileron at 20 deg).
/// Section WHEEL FORCE CHARACTERISTICS; Text dw1 = 73.5/80.0/82.0/81.5 deg for flaps 50/40/30/up (report)
/// @param flap_deg [0.0, 50.0] deg, clamped outside
/// @return dw1_deg [deg]
/// 4 breakpoints, linear, clamp; flap: unrolled search
[[nodiscard]] inline double WheelStopAngle(double flap_deg) noexcept {
  const Index p0 = LocateUnrolled<4>(flap_deg, detail_aileron::kWheelStopAngleAxis0);
  const double f0 = ClampFrac(p0.f);
  const double* d = detail_aileron::kWheelStopAngleData + p0.i;
  return Lerp(f0, d[0], d[1]);
}

/// Wheel angle dw2 at which the aileron control tab reaches 20 deg.
/// Section WHEEL FORCE CHARACTERISTICS; Text dw2 = 93.0/96.0/97.5/100.0 deg for flaps 50/40/30/up (report)
/// @param flap_deg [0.0, 50.0] deg, clamped outside
/// @return dw2_deg [deg]
/// 4 breakpoints, linear, clamp; flap: unrolled search
[[nodiscard]] inline double WheelTabStopAngle(double flap_deg) noexcept {
  const Index p0 = LocateUnrolled<4>(flap_deg, detail_aileron::kWheelTabStopAngleAxis0);
  const double f0 = ClampFrac(p0.f);
  const double* d = detail_aileron::kWheelTabStopAngleData + p0.i;
  return Lerp(f0, d[0], d[1]);
}

/// Combined trim and centering spring wheel force versus wheel angle (trim at neutral; positive is right wheel).
/// Figure 44 (estimated)
/// @param wheel_deg [-100.0, 100.0] deg, extrapolated linearly outside
/// @return force_lbf [lbf]
/// 5 breakpoints, linear, linear; wheel: unrolled search
[[nodiscard]] inline double WheelSpringForce(double wheel_deg) noexcept {
  const Index p0 = LocateUnrolled<5>(wheel_deg, detail_aileron::kWheelSpringForceAxis0);
  const double f0 = LinearFrac(p0.f);
  const double* d = detail_aileron::kWheelSpringForceData + p0.i;
  return Lerp(f0, d[0], d[1]);
}

/// Inboard aileron spring-tab hinge-moment coefficient versus tab deflection relative to the aileron and flap angle.
/// Figure 46 (estimated)
/// @param tab_deg [-20.0, 20.0] deg, extrapolated linearly outside
/// @param flap_deg [0.0, 50.0] deg, clamped outside
/// @return c_ht [1]
/// 5 x 3 breakpoints, bilinear, linear / clamp; tab: uniform search, flap: shared prelookup flap_three
[[nodiscard]] inline double AileronTabHingeAt(double tab_deg, b720::tables::common::FlapThreeIndex flap) noexcept {
  const Index p0 = LocateUniform<5>(tab_deg, detail_aileron::kAileronTabHingeAxis0, -20.0, 0.1);
  const double f0 = LinearFrac(p0.f);
  const double f1 = flap.fc;
  const double* d = detail_aileron::kAileronTabHingeData + p0.i * 3 + flap.i;
  return Lerp(f0, Lerp(f1, d[0], d[1]), Lerp(f1, d[3], d[4]));
}

/// AileronTabHinge at raw inputs (locates its shared axes itself).
[[nodiscard]] inline double AileronTabHinge(double tab_deg, double flap_deg) noexcept {
  return AileronTabHingeAt(tab_deg, b720::tables::common::LocateFlapThree(flap_deg));
}

}  // namespace b720::tables::controls
