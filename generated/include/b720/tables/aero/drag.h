// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aero/drag.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Drag in stability axes (report Table 5). The sum is the drag_coefficient build-up at the end of this file.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/aero/condition.h"
#include "b720/tables/aero/drag_constants.h"
#include "b720/tables/aero/lift.h"
#include "b720/tables/aero/stall.h"
#include "b720/tables/common/axes.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::aero {

namespace detail_drag {
inline constexpr double kCdBasicData[100] = {
    0.0142, 0.0192,
    0.041, 0.044,
    0.066078, 0.069079,
    0.09148, 0.09448,
    0.115365, 0.118365,
    0.016708, 0.021708,
    0.03716, 0.04016,
    0.060098, 0.063099,
    0.08362, 0.08662,
    0.106125, 0.109125,
    0.024232, 0.029232,
    0.03844, 0.04144,
    0.059318, 0.062318,
    0.081, 0.084,
    0.102165, 0.105165,
    0.036772, 0.041772,
    0.04484, 0.04784,
    0.063739, 0.066739,
    0.08362, 0.08662,
    0.103485, 0.106485,
    0.054328, 0.059328,
    0.05636, 0.05936,
    0.073358, 0.076358,
    0.09148, 0.09448,
    0.110085, 0.113085,
    0.0769, 0.0819,
    0.073, 0.076,
    0.088178, 0.091178,
    0.10458, 0.10758,
    0.121965, 0.124965,
    0.112488, 0.109488,
    0.09676, 0.09776,
    0.108199, 0.111199,
    0.12292, 0.12592,
    0.139125, 0.142125,
    0.169092, 0.150092,
    0.13964, 0.12514,
    0.141419, 0.136418,
    0.151, 0.1495,
    0.163565, 0.164565,
    0.246712, 0.211712,
    0.20364, 0.16914,
    0.195839, 0.171339,
    0.19982, 0.18032,
    0.207285, 0.192785,
    0.345348, 0.294348,
    0.28876, 0.23426,
    0.271458, 0.226959,
    0.26988, 0.23038,
    0.272285, 0.237785,
};
inline constexpr double kDcdGroundEffectBarData[30] = {
    -0.0, -0.0, -0.0,
    -0.000277, -0.000287, -0.000292,
    -0.001108, -0.001149, -0.001167,
    -0.002494, -0.002585, -0.002625,
    -0.004433, -0.004596, -0.004667,
    -0.006927, -0.007181, -0.007292,
    -0.009975, -0.010341, -0.0105,
    -0.013577, -0.014075, -0.014292,
    -0.017733, -0.018384, -0.018667,
    -0.022444, -0.023267, -0.023625,
};
inline constexpr double kDcdAirbrakeFlapsUpAxis1[5] = {0.0, 0.2, 0.4, 0.6, 0.8};
inline constexpr double kDcdAirbrakeFlapsUpData[20] = {
    0.0, 0.0, 0.0, 0.0, 0.0,
    0.005, 0.0055, 0.006, 0.007, 0.0082,
    0.0116, 0.0131, 0.0144, 0.0165, 0.03,
    0.02, 0.022, 0.0245, 0.031, 0.0415,
};
inline constexpr double kDcdAirbrakeFlapsDownData[12] = {
    0.0, 0.0, 0.0,
    0.01, 0.0105, 0.011,
    0.024, 0.0252, 0.0264,
    0.04, 0.042, 0.044,
};
inline constexpr double kDcdSideslipAxis1[3] = {0.0, 15.0, 25.0};
inline constexpr double kDcdSideslipData[27] = {
    0.076, 0.09, 0.099,
    0.041, 0.054, 0.0625,
    0.017, 0.027, 0.036,
    0.004, 0.011, 0.02,
    0.0, 0.004, 0.0125,
    0.004, 0.008, 0.014,
    0.018, 0.02, 0.023,
    0.042, 0.04, 0.039,
    0.076, 0.068, 0.062,
};
}  // namespace detail_drag

/// Basic drag coefficient C_D0 versus lift coefficient, trailing-edge flap angle and leading-edge flap (0 retracted, 1 extended).
/// Figure 10 (estimated)
/// @param c_l [0.0, 1.8] 1, extrapolated linearly outside
/// @param flap_deg [0.0, 50.0] deg, clamped outside
/// @param le_flap [0.0, 1.0] 1, clamped outside
/// @return c_d0 [1]
/// 10 x 5 x 2 breakpoints, trilinear, linear / clamp / clamp; c_l: shared prelookup cl_drag, flap: shared prelookup flap_five, le_flap: shared prelookup le_flap_position
[[nodiscard]] inline double CdBasicAt(b720::tables::common::ClDragIndex c_l, b720::tables::common::FlapFiveIndex flap, b720::tables::common::LeFlapPositionIndex le_flap) noexcept {
  const double f0 = LinearFrac(c_l.f);
  const double f1 = flap.fc;
  const double f2 = le_flap.fc;
  const double* d = detail_drag::kCdBasicData + c_l.i * 10 + flap.i * 2 + le_flap.i;
  return Lerp(f0, Lerp(f1, Lerp(f2, d[0], d[1]), Lerp(f2, d[2], d[3])), Lerp(f1, Lerp(f2, d[10], d[11]), Lerp(f2, d[12], d[13])));
}

/// CdBasic at raw inputs (locates its shared axes itself).
[[nodiscard]] inline double CdBasic(double c_l, double flap_deg, double le_flap) noexcept {
  return CdBasicAt(b720::tables::common::LocateClDrag(c_l), b720::tables::common::LocateFlapFive(flap_deg), b720::tables::common::LocateLeFlapPosition(le_flap));
}

/// Drag increment in ground effect at K = 1, dC_DGE-bar (the model multiplies it by K).
/// Figure 11 (estimated)
/// @param c_l [0.0, 1.8] 1, extrapolated linearly outside
/// @param flap_deg [0.0, 50.0] deg, clamped outside
/// @return dc_d_ge_bar [1]
/// 10 x 3 breakpoints, bilinear, linear / clamp; c_l: shared prelookup cl_drag, flap: shared prelookup flap_three
[[nodiscard]] inline double DcdGroundEffectBarAt(b720::tables::common::ClDragIndex c_l, b720::tables::common::FlapThreeIndex flap) noexcept {
  const double f0 = LinearFrac(c_l.f);
  const double f1 = flap.fc;
  const double* d = detail_drag::kDcdGroundEffectBarData + c_l.i * 3 + flap.i;
  return Lerp(f0, Lerp(f1, d[0], d[1]), Lerp(f1, d[3], d[4]));
}

/// DcdGroundEffectBar at raw inputs (locates its shared axes itself).
[[nodiscard]] inline double DcdGroundEffectBar(double c_l, double flap_deg) noexcept {
  return DcdGroundEffectBarAt(b720::tables::common::LocateClDrag(c_l), b720::tables::common::LocateFlapThree(flap_deg));
}

/// Drag increment of either airbrake, flaps up (double for inboard and outboard at the same angle).
/// Table 13 (report)
/// @param airbrake_deg [0.0, 60.0] deg, clamped outside
/// @param c_l [0.0, 0.8] 1, clamped outside
/// @return dc_d_ab [1]
/// 4 x 5 breakpoints, bilinear, clamp / clamp; airbrake: shared prelookup airbrake_four, c_l: uniform search
[[nodiscard]] inline double DcdAirbrakeFlapsUpAt(b720::tables::common::AirbrakeFourIndex airbrake, double c_l) noexcept {
  const Index p1 = LocateUniform<5>(c_l, detail_drag::kDcdAirbrakeFlapsUpAxis1, 0.0, 5.0);
  const double f0 = airbrake.fc;
  const double f1 = ClampFrac(p1.f);
  const double* d = detail_drag::kDcdAirbrakeFlapsUpData + airbrake.i * 5 + p1.i;
  return Lerp(f0, Lerp(f1, d[0], d[1]), Lerp(f1, d[5], d[6]));
}

/// DcdAirbrakeFlapsUp at raw inputs (locates its shared axes itself).
[[nodiscard]] inline double DcdAirbrakeFlapsUp(double airbrake_deg, double c_l) noexcept {
  return DcdAirbrakeFlapsUpAt(b720::tables::common::LocateAirbrakeFour(airbrake_deg), c_l);
}

/// Drag increment of either airbrake with flaps down (double for both at the same angle).
/// Figure 12 (estimated)
/// @param airbrake_deg [0.0, 60.0] deg, clamped outside
/// @param flap_deg [30.0, 50.0] deg, clamped outside
/// @return dc_d_ab [1]
/// 4 x 3 breakpoints, bilinear, clamp / clamp; airbrake: shared prelookup airbrake_four, flap: shared prelookup flap_down_three
[[nodiscard]] inline double DcdAirbrakeFlapsDownAt(b720::tables::common::AirbrakeFourIndex airbrake, b720::tables::common::FlapDownThreeIndex flap) noexcept {
  const double f0 = airbrake.fc;
  const double f1 = flap.fc;
  const double* d = detail_drag::kDcdAirbrakeFlapsDownData + airbrake.i * 3 + flap.i;
  return Lerp(f0, Lerp(f1, d[0], d[1]), Lerp(f1, d[3], d[4]));
}

/// DcdAirbrakeFlapsDown at raw inputs (locates its shared axes itself).
[[nodiscard]] inline double DcdAirbrakeFlapsDown(double airbrake_deg, double flap_deg) noexcept {
  return DcdAirbrakeFlapsDownAt(b720::tables::common::LocateAirbrakeFour(airbrake_deg), b720::tables::common::LocateFlapDownThree(flap_deg));
}

/// Drag increment due to sideslip and rudder, dC_D_beta.
/// Table 14 (report)
/// @param beta_deg [-20.0, 20.0] deg, clamped outside
/// @param rudder_deg [0.0, 25.0] deg, clamped outside
/// @return dc_d_beta [1]
/// 9 x 3 breakpoints, bilinear, clamp / clamp; beta: shared prelookup beta_nine, rudder: unrolled search
[[nodiscard]] inline double DcdSideslipAt(b720::tables::common::BetaNineIndex beta, double rudder_deg) noexcept {
  const Index p1 = LocateUnrolled<3>(rudder_deg, detail_drag::kDcdSideslipAxis1);
  const double f0 = beta.fc;
  const double f1 = ClampFrac(p1.f);
  const double* d = detail_drag::kDcdSideslipData + beta.i * 3 + p1.i;
  return Lerp(f0, Lerp(f1, d[0], d[1]), Lerp(f1, d[3], d[4]));
}

/// DcdSideslip at raw inputs (locates its shared axes itself).
[[nodiscard]] inline double DcdSideslip(double beta_deg, double rudder_deg) noexcept {
  return DcdSideslipAt(b720::tables::common::LocateBetaNine(beta_deg), rudder_deg);
}

/// Drag increment of the airbrakes on the flaps-up data (Table 13), each brake looked up only when it is out.
/// Table 5, 13 (report)
/// @return dc_d_ab_up [1], the sum of 2 terms in this order:
///   dcd_airbrake_flaps_up [when airbrake_inboard > 0.0]
///   dcd_airbrake_flaps_up [when airbrake_outboard > 0.0]
[[nodiscard]] inline double DcdAirbrakeFlapsUpBoth(const AeroCondition& c) noexcept {
  return (c.airbrake_inboard_deg > 0.0 ? DcdAirbrakeFlapsUpAt(c.airbrake_in4, c.c_l) : 0.0)
         + (c.airbrake_outboard_deg > 0.0 ? DcdAirbrakeFlapsUpAt(c.airbrake_out4, c.c_l) : 0.0);
}

/// Drag increment of the airbrakes on the flaps-down data, each brake looked up only when it is out.
/// Table 5; Figure 12 (report)
/// @return dc_d_ab_down [1], the sum of 2 terms in this order:
///   dcd_airbrake_flaps_down [when airbrake_inboard > 0.0]
///   dcd_airbrake_flaps_down [when airbrake_outboard > 0.0]
[[nodiscard]] inline double DcdAirbrakeFlapsDownBoth(const AeroCondition& c) noexcept {
  return (c.airbrake_inboard_deg > 0.0 ? DcdAirbrakeFlapsDownAt(c.airbrake_in4, c.flap_down3) : 0.0)
         + (c.airbrake_outboard_deg > 0.0 ? DcdAirbrakeFlapsDownAt(c.airbrake_out4, c.flap_down3) : 0.0);
}

/// Drag coefficient in stability axes, report Table 5: CD = CD_basic + dCD_M + K dCD_GE + dCD_AB + dCD_G G + dCD_beta, the airbrake data blended between flaps up and flaps down.
/// Table 5 (report)
/// @return c_d [1], the sum of 8 terms in this order:
///   cd_basic
///   dcd_mach
///   k_ge * dcd_ground_effect_bar
///   airbrake_flaps_up_weight * dcd_airbrake_flaps_up_both [when w_down < 1.0 and (airbrake_inboard > 0.0 or airbrake_outboard > 0.0)]
///   w_down * dcd_airbrake_flaps_down_both [when w_down > 0.0 and (airbrake_inboard > 0.0 or airbrake_outboard > 0.0)]
///   gear * dcd_gear
///   dcd_sideslip
///   dcd_stall [when alpha > 16.0]
[[nodiscard]] inline double DragCoefficient(const AeroCondition& c) noexcept {
  return CdBasicAt(c.cl_drag, c.flap5, c.le_flap_pos)
         + kDcdMach
         + c.k_ge * DcdGroundEffectBarAt(c.cl_drag, c.flap3)
         + (c.w_down < 1.0 && (c.airbrake_inboard_deg > 0.0 || c.airbrake_outboard_deg > 0.0) ? AirbrakeFlapsUpWeight(c.w_down) * DcdAirbrakeFlapsUpBoth(c) : 0.0)
         + (c.w_down > 0.0 && (c.airbrake_inboard_deg > 0.0 || c.airbrake_outboard_deg > 0.0) ? c.w_down * DcdAirbrakeFlapsDownBoth(c) : 0.0)
         + c.gear * kDcdGear
         + DcdSideslipAt(c.beta_drag9, c.rudder_magnitude_deg)
         + (c.alpha_deg > 16.0 ? DcdStallAt(c.alpha_deg, c.flap3) : 0.0);
}

}  // namespace b720::tables::aero
