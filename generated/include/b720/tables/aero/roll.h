// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aero/roll.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Rolling moment in stability axes (report Table 7); the sum is the rolling_moment_coefficient build-up at the end of this file. Sign: positive rolling moment is right wing down; positive aileron, spoiler and wheel roll right (report: + wheel is right wheel motion and Cl_dai > 0).

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/aero/condition.h"
#include "b720/tables/common/axes.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::aero {

namespace detail_roll {
inline constexpr double kClSideslipData[135] = {
    0.041693, 0.037941, 0.035439,
    0.051511, 0.046875, 0.043784,
    0.061329, 0.055809, 0.052129,
    0.071146, 0.064743, 0.060474,
    0.080964, 0.073677, 0.068819,
    0.03498, 0.031832, 0.029733,
    0.043217, 0.039327, 0.036734,
    0.051454, 0.046823, 0.043736,
    0.05969, 0.054318, 0.050737,
    0.067927, 0.061814, 0.057738,
    0.025087, 0.022829, 0.021324,
    0.030994, 0.028204, 0.026345,
    0.036901, 0.03358, 0.031366,
    0.042808, 0.038956, 0.036387,
    0.048715, 0.044331, 0.041408,
    0.013073, 0.011897, 0.011112,
    0.016152, 0.014698, 0.013729,
    0.01923, 0.017499, 0.016346,
    0.022309, 0.020301, 0.018962,
    0.025387, 0.023102, 0.021579,
    -0.0, -0.0, -0.0,
    -0.0, -0.0, -0.0,
    -0.0, -0.0, -0.0,
    -0.0, -0.0, -0.0,
    -0.0, -0.0, -0.0,
    -0.013073, -0.011897, -0.011112,
    -0.016152, -0.014698, -0.013729,
    -0.01923, -0.017499, -0.016346,
    -0.022309, -0.020301, -0.018962,
    -0.025387, -0.023102, -0.021579,
    -0.025087, -0.022829, -0.021324,
    -0.030994, -0.028204, -0.026345,
    -0.036901, -0.03358, -0.031366,
    -0.042808, -0.038956, -0.036387,
    -0.048715, -0.044331, -0.041408,
    -0.03498, -0.031832, -0.029733,
    -0.043217, -0.039327, -0.036734,
    -0.051454, -0.046823, -0.043736,
    -0.05969, -0.054318, -0.050737,
    -0.067927, -0.061814, -0.057738,
    -0.041693, -0.037941, -0.035439,
    -0.051511, -0.046875, -0.043784,
    -0.061329, -0.055809, -0.052129,
    -0.071146, -0.064743, -0.060474,
    -0.080964, -0.073677, -0.068819,
};
inline constexpr double kDclSpoilerBarAxis0[7] = {0.0, 5.0, 10.0, 15.0, 20.0, 30.0, 40.0};
inline constexpr double kDclSpoilerBarData[21] = {
    0.0, 0.0, 0.0,
    0.00096, 0.00132, 0.0015,
    0.0032, 0.0044, 0.005,
    0.00608, 0.00836, 0.0095,
    0.0088, 0.0121, 0.01375,
    0.0128, 0.0176, 0.02,
    0.016, 0.022, 0.025,
};
inline constexpr double kSpoilerAeroelasticRatioAxis0[7] = {100.0, 150.0, 200.0, 250.0, 300.0, 350.0, 400.0};
inline constexpr double kSpoilerAeroelasticRatioData[21] = {
    1.0, 1.0, 1.0,
    0.94375, 0.940937, 0.938125,
    0.865, 0.85825, 0.8515,
    0.76375, 0.751937, 0.740125,
    0.64, 0.622, 0.604,
    0.49375, 0.468437, 0.443125,
    0.325, 0.3, 0.3,
};
}  // namespace detail_roll

/// Rolling-moment coefficient due to sideslip (the contribution itself, not a slope) versus beta, CL and flap angle.
/// Figure 17 (estimated)
/// @param beta_deg [-20.0, 20.0] deg, extrapolated linearly outside
/// @param c_l [0.0, 1.6] 1, clamped outside
/// @param flap_deg [0.0, 50.0] deg, clamped outside
/// @return c_l_beta [1]
/// 9 x 5 x 3 breakpoints, trilinear, linear / clamp / clamp; beta: shared prelookup beta_nine, c_l: shared prelookup cl_lateral, flap: shared prelookup flap_three
[[nodiscard]] inline double ClSideslipAt(b720::tables::common::BetaNineIndex beta, b720::tables::common::ClLateralIndex c_l, b720::tables::common::FlapThreeIndex flap) noexcept {
  const double f0 = LinearFrac(beta.f);
  const double f1 = c_l.fc;
  const double f2 = flap.fc;
  const double* d = detail_roll::kClSideslipData + beta.i * 15 + c_l.i * 3 + flap.i;
  return Lerp(f0, Lerp(f1, Lerp(f2, d[0], d[1]), Lerp(f2, d[3], d[4])), Lerp(f1, Lerp(f2, d[15], d[16]), Lerp(f2, d[18], d[19])));
}

/// ClSideslip at raw inputs (locates its shared axes itself).
[[nodiscard]] inline double ClSideslip(double beta_deg, double c_l, double flap_deg) noexcept {
  return ClSideslipAt(b720::tables::common::LocateBetaNine(beta_deg), b720::tables::common::LocateClLateral(c_l), b720::tables::common::LocateFlapThree(flap_deg));
}

/// Roll damping C_l_phi-dot = (.000372 Ve - .436)/57.3 per deg (used as (b/2V) C_l_phi-dot phi-dot).
/// Table 7; Section ROLLING MOMENT CHARACTERISTICS (report)
/// @param ve_kt [kt], valid on [60.0, 400.0]
/// @return c_l_p_per_deg [1/deg]
/// c_l_p = (0.000372 * ve - 0.436) / 57.3
[[nodiscard]] inline double ClRollRate(double ve_kt) noexcept {
  return (((0.000372 * ve_kt) - 0.436) / 57.3);
}

/// Roll due to yaw rate C_l_psi-dot = (.054 + .230 CL + .0005 dF)/57.3 per deg.
/// Table 7; Section ROLLING MOMENT CHARACTERISTICS (report)
/// @param c_l [1], valid on [0.0, 2.0]
/// @param flap_deg [deg], valid on [0.0, 50.0]
/// @return c_l_r_per_deg [1/deg]
/// c_l_r = (0.054 + 0.230 * c_l + 0.0005 * flap) / 57.3
[[nodiscard]] inline double ClYawRate(double c_l, double flap_deg) noexcept {
  return (((0.054 + (0.23 * c_l)) + (0.0005 * flap_deg)) / 57.3);
}

/// Rigid spoiler rolling-moment increment dC_l_s-bar (spoiler up on the right wing gives positive, right-wing-down roll) versus spoiler angle and flap angle; the model multiplies it by the aeroelastic ratio of Figure 21.
/// Figure 18, 19, 20 (estimated)
/// @param spoiler_deg [0.0, 40.0] deg, clamped outside
/// @param flap_deg [0.0, 50.0] deg, clamped outside
/// @return dc_l_s_bar [1]
/// 7 x 3 breakpoints, bilinear, clamp / clamp; spoiler: unrolled search, flap: shared prelookup flap_three
[[nodiscard]] inline double DclSpoilerBarAt(double spoiler_deg, b720::tables::common::FlapThreeIndex flap) noexcept {
  const Index p0 = LocateUnrolled<7>(spoiler_deg, detail_roll::kDclSpoilerBarAxis0);
  const double f0 = ClampFrac(p0.f);
  const double f1 = flap.fc;
  const double* d = detail_roll::kDclSpoilerBarData + p0.i * 3 + flap.i;
  return Lerp(f0, Lerp(f1, d[0], d[1]), Lerp(f1, d[3], d[4]));
}

/// DclSpoilerBar at raw inputs (locates its shared axes itself).
[[nodiscard]] inline double DclSpoilerBar(double spoiler_deg, double flap_deg) noexcept {
  return DclSpoilerBarAt(spoiler_deg, b720::tables::common::LocateFlapThree(flap_deg));
}

/// Spoiler aeroelastic effect R_e/R_r (elastic to rigid effectiveness) versus equivalent airspeed and altitude.
/// Figure 21 (estimated)
/// @param ve_kt [100.0, 400.0] kt, clamped outside
/// @param h_ft [0.0, 20000.0] ft, clamped outside
/// @return re_rr_spoiler [1]
/// 7 x 3 breakpoints, bilinear, clamp / clamp; ve: uniform search, h: shared prelookup altitude_table11
[[nodiscard]] inline double SpoilerAeroelasticRatioAt(double ve_kt, b720::tables::common::AltitudeTable11Index h) noexcept {
  const Index p0 = LocateUniform<7>(ve_kt, detail_roll::kSpoilerAeroelasticRatioAxis0, 100.0, 0.02);
  const double f0 = ClampFrac(p0.f);
  const double f1 = h.fc;
  const double* d = detail_roll::kSpoilerAeroelasticRatioData + p0.i * 3 + h.i;
  return Lerp(f0, Lerp(f1, d[0], d[1]), Lerp(f1, d[3], d[4]));
}

/// SpoilerAeroelasticRatio at raw inputs (locates its shared axes itself).
[[nodiscard]] inline double SpoilerAeroelasticRatio(double ve_kt, double h_ft) noexcept {
  return SpoilerAeroelasticRatioAt(ve_kt, b720::tables::common::LocateAltitudeTable11(h_ft));
}

/// Inboard-aileron roll power C_l_dai, per deg: [.00058 + .0000108 dF][1 - .1087 CL] for 0 <= CL <= .92, [.00058 + .0000108 dF][.9 - 2.5 (CL - .92)] for .92 <= CL <= 1.2.
/// Table 7; Section ROLLING MOMENT CHARACTERISTICS (report)
/// @param c_l [1], valid on [0.0, 1.2]
/// @param flap_deg [deg], valid on [0.0, 50.0]
/// @return c_l_dai_per_deg [1/deg]
/// Piecewise in c_l on [0.0, 1.2], clamp outside.
[[nodiscard]] inline double ClAileronInboard(double c_l, double flap_deg) noexcept {
  c_l = ClampTo(c_l, 0.0, 1.2);
  if (c_l < 0.92) return ((0.00058 + (1.08e-05 * flap_deg)) * (1.0 - (0.1087 * c_l)));  // (0.00058 + 0.0000108 * flap) * (1.0 - 0.1087 * c_l)
  return ((0.00058 + (1.08e-05 * flap_deg)) * (0.9 - (2.5 * (c_l - 0.92))));  // (0.00058 + 0.0000108 * flap) * (0.9 - 2.5 * (c_l - 0.92))
}

/// Inboard-aileron aeroelastic ratio (R_e/R_r)_i = .91 - .00185 Ve.
/// Table 7; Section ROLLING MOMENT CHARACTERISTICS (report)
/// @param ve_kt [kt], valid on [60.0, 400.0]
/// @return re_rr_i [1]
/// re_rr_i = 0.91 - 0.00185 * ve
[[nodiscard]] inline double AileronAeroelasticInboard(double ve_kt) noexcept {
  return (0.91 - (0.00185 * ve_kt));
}

/// Outboard-aileron roll power C_l_dao, per deg: .00145 for 0 <= CL <= 1.05, .00145 [1 - .878 (CL - 1.05)] for 1.05 <= CL <= 1.75.
/// Table 7; Section ROLLING MOMENT CHARACTERISTICS (report)
/// @param c_l [1], valid on [0.0, 1.75]
/// @return c_l_dao_per_deg [1/deg]
/// Piecewise in c_l on [0.0, 1.75], clamp outside.
[[nodiscard]] inline double ClAileronOutboard(double c_l) noexcept {
  c_l = ClampTo(c_l, 0.0, 1.75);
  if (c_l < 1.05) return 0.00145;  // 0.00145
  return (0.00145 * (1.0 - (0.878 * (c_l - 1.05))));  // 0.00145 * (1.0 - 0.878 * (c_l - 1.05))
}

/// Outboard-aileron aeroelastic ratio (R_e/R_r)_o = .865 - .00315 Ve.
/// Table 7; Section ROLLING MOMENT CHARACTERISTICS (report)
/// @param ve_kt [kt], valid on [60.0, 400.0]
/// @return re_rr_o [1]
/// re_rr_o = 0.865 - 0.00315 * ve
[[nodiscard]] inline double AileronAeroelasticOutboard(double ve_kt) noexcept {
  return (0.865 - (0.00315 * ve_kt));
}

/// Outboard to inboard aileron deflection ratio da_o/da_i: .05 dF for dF <= 20 deg, 1 + .011 (dF - 20) for 20 <= dF <= 50 deg (locked at flaps up).
/// Table 7; Figure 50; Section ROLLING MOMENT CHARACTERISTICS (report)
/// @param flap_deg [deg], valid on [0.0, 50.0]
/// @return dao_per_dai [1]
/// Piecewise in flap_deg on [0.0, 50.0], clamp outside.
[[nodiscard]] inline double AileronOutboardRatio(double flap_deg) noexcept {
  flap_deg = ClampTo(flap_deg, 0.0, 50.0);
  if (flap_deg < 20.0) return (0.05 * flap_deg);  // 0.05 * flap
  return (1.0 + (0.011 * (flap_deg - 20.0)));  // 1.0 + 0.011 * (flap - 20.0)
}

/// Roll due to rudder C_l_dr = .00065 + .000006 dF - .0004 CL, per deg (rudder up to 11 deg).
/// Table 7; Section ROLLING MOMENT CHARACTERISTICS (erratum); erratum, chose text: - .0004 CL
/// @param flap_deg [deg], valid on [0.0, 50.0]
/// @param c_l [1], valid on [0.0, 2.0]
/// @return c_l_dr_per_deg [1/deg]
/// c_l_dr = 0.00065 + 0.000006 * flap - 0.0004 * c_l
[[nodiscard]] inline double ClRudder(double flap_deg, double c_l) noexcept {
  return ((0.00065 + (6e-06 * flap_deg)) - (0.0004 * c_l));
}

/// Rolling-moment coefficient in stability axes, report Table 7: Cl = Cl_beta + (b/2V) Cl_p p + (b/2V) Cl_r r + dCl_spoiler + ailerons (each with its aeroelastic factor) + Cl_dr dr. The spoiler term is signed by the side whose spoilers are up and looked up only when one is.
/// Table 7 (report)
/// @return c_roll [1], the sum of 7 terms in this order:
///   cl_sideslip
///   b_over_2v * cl_roll_rate * p
///   b_over_2v * cl_yaw_rate * r
///   spoiler_sign * spoiler_aeroelastic_ratio * dcl_spoiler_bar [when spoiler_magnitude > 0.0]
///   aileron_aeroelastic_inboard * cl_aileron_inboard * aileron_inboard
///   aileron_aeroelastic_outboard * cl_aileron_outboard * aileron_outboard
///   cl_rudder * rudder
[[nodiscard]] inline double RollingMomentCoefficient(const AeroCondition& c) noexcept {
  return ClSideslipAt(c.beta9, c.cl_lat, c.flap3)
         + c.b_over_2v_s * ClRollRate(c.ve_kt) * c.p_degps
         + c.b_over_2v_s * ClYawRate(c.c_l, c.flap_deg) * c.r_degps
         + (c.spoiler_magnitude_deg > 0.0 ? c.spoiler_sign * SpoilerAeroelasticRatioAt(c.ve_kt, c.h_t11) * DclSpoilerBarAt(c.spoiler_magnitude_deg, c.flap3) : 0.0)
         + AileronAeroelasticInboard(c.ve_kt) * ClAileronInboard(c.c_l, c.flap_deg) * c.aileron_inboard_deg
         + AileronAeroelasticOutboard(c.ve_kt) * ClAileronOutboard(c.c_l) * c.aileron_outboard_deg
         + ClRudder(c.flap_deg, c.c_l) * c.rudder_deg;
}

}  // namespace b720::tables::aero
