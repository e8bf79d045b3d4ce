// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aero/pitch.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Pitching moment about the quarter-chord in stability axes (report Table 6). The sum is the pitching_moment_coefficient build-up at the end of this file, the cg-shift terms the dcm_cg_transfer build-up.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/aero/condition.h"
#include "b720/tables/aero/lift.h"
#include "b720/tables/aero/stall.h"
#include "b720/tables/common/axes.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::aero {

namespace detail_pitch {
inline constexpr double kCmBasicAxis0[8] = {-4.0, 0.0, 4.0, 8.0, 10.0, 12.0, 14.0, 16.0};
inline constexpr double kCmBasicData[80] = {
    0.164, 0.156,
    0.112, 0.104,
    0.08, 0.072,
    0.052, 0.044,
    0.026, 0.018,
    0.1, 0.092,
    0.048, 0.04,
    0.016, 0.008,
    -0.012, -0.02,
    -0.038, -0.046,
    0.036, 0.028,
    -0.016, -0.024,
    -0.048, -0.056,
    -0.076, -0.084,
    -0.102, -0.11,
    -0.028, -0.036,
    -0.08, -0.088,
    -0.112, -0.12,
    -0.14, -0.148,
    -0.166, -0.174,
    -0.06, -0.068,
    -0.112, -0.12,
    -0.144, -0.152,
    -0.172, -0.18,
    -0.198, -0.206,
    -0.08, -0.088,
    -0.132, -0.14,
    -0.164, -0.172,
    -0.192, -0.2,
    -0.218, -0.226,
    -0.088, -0.096,
    -0.14, -0.148,
    -0.172, -0.18,
    -0.2, -0.208,
    -0.226, -0.234,
    -0.096, -0.104,
    -0.148, -0.156,
    -0.18, -0.188,
    -0.208, -0.216,
    -0.234, -0.242,
};
inline constexpr double kDcmAlphaCgShiftAxis0[4] = {0.15, 0.2, 0.3, 0.4};
inline constexpr double kDcmAlphaCgShiftData[12] = {
    -0.0862, -0.0877, -0.0885,
    -0.085, -0.0866, -0.088,
    -0.0805, -0.0835, -0.086,
    -0.0756, -0.08, -0.084,
};
inline constexpr double kDcmAirbrakeInboardFlapsUpData[63] = {
    -0.0, -0.0, -0.0,
    -0.0, -0.0, -0.0,
    -0.0, -0.0, -0.0,
    -0.003344, -0.003424, -0.003482,
    -0.003024, -0.003204, -0.003335,
    -0.002576, -0.002896, -0.003129,
    -0.009753, -0.009987, -0.010157,
    -0.00882, -0.009345, -0.009728,
    -0.007514, -0.008446, -0.009128,
    -0.016163, -0.016549, -0.016831,
    -0.014616, -0.015486, -0.016121,
    -0.012451, -0.013997, -0.015126,
    -0.021458, -0.02197, -0.022345,
    -0.019404, -0.020559, -0.021402,
    -0.01653, -0.018582, -0.020081,
    -0.025359, -0.025965, -0.026408,
    -0.022932, -0.024296, -0.025293,
    -0.019535, -0.02196, -0.023732,
    -0.027867, -0.028533, -0.02902,
    -0.0252, -0.026699, -0.027794,
    -0.021467, -0.024132, -0.026079,
};
inline constexpr double kDcmAirbrakeOutboardFlapsUpData[63] = {
    0.0, 0.0, 0.0,
    0.0, 0.0, 0.0,
    0.0, 0.0, 0.0,
    0.001338, 0.00137, 0.001393,
    0.00121, 0.001282, 0.001334,
    0.00103, 0.001158, 0.001252,
    0.003901, 0.003995, 0.004063,
    0.003528, 0.003738, 0.003891,
    0.003005, 0.003378, 0.003651,
    0.006465, 0.00662, 0.006733,
    0.005847, 0.006194, 0.006448,
    0.00498, 0.005599, 0.00605,
    0.008583, 0.008788, 0.008938,
    0.007762, 0.008223, 0.008561,
    0.006612, 0.007433, 0.008032,
    0.010143, 0.010386, 0.010563,
    0.009173, 0.009719, 0.010117,
    0.007814, 0.008784, 0.009493,
    0.011147, 0.011413, 0.011608,
    0.01008, 0.01068, 0.011118,
    0.008587, 0.009653, 0.010432,
};
inline constexpr double kDcmAirbrakeFlapsDownData[7] = {
    -0.0, -0.0024, -0.007, -0.0116, -0.0154, -0.0182, -0.02,
};
}  // namespace detail_pitch

/// Basic pitching-moment coefficient about the quarter-chord, rigid airplane, stabilizer at -4 deg, C_m0, versus alpha, flap angle and leading-edge flap (0 retracted, 1 extended).
/// Figure 13 (estimated)
/// @param alpha_deg [-4.0, 16.0] deg, extrapolated linearly outside
/// @param flap_deg [0.0, 50.0] deg, clamped outside
/// @param le_flap [0.0, 1.0] 1, clamped outside
/// @return c_m0 [1]
/// 8 x 5 x 2 breakpoints, trilinear, linear / clamp / clamp; alpha: unrolled search, flap: shared prelookup flap_five, le_flap: shared prelookup le_flap_position
[[nodiscard]] inline double CmBasicAt(double alpha_deg, b720::tables::common::FlapFiveIndex flap, b720::tables::common::LeFlapPositionIndex le_flap) noexcept {
  const Index p0 = LocateUnrolled<8>(alpha_deg, detail_pitch::kCmBasicAxis0);
  const double f0 = LinearFrac(p0.f);
  const double f1 = flap.fc;
  const double f2 = le_flap.fc;
  const double* d = detail_pitch::kCmBasicData + p0.i * 10 + flap.i * 2 + le_flap.i;
  return Lerp(f0, Lerp(f1, Lerp(f2, d[0], d[1]), Lerp(f2, d[2], d[3])), Lerp(f1, Lerp(f2, d[10], d[11]), Lerp(f2, d[12], d[13])));
}

/// CmBasic at raw inputs (locates its shared axes itself).
[[nodiscard]] inline double CmBasic(double alpha_deg, double flap_deg, double le_flap) noexcept {
  return CmBasicAt(alpha_deg, b720::tables::common::LocateFlapFive(flap_deg), b720::tables::common::LocateLeFlapPosition(le_flap));
}

/// Deviation of the basic moment coefficient due to Mach and altitude, dC_m0 = .015 ((20,000 - h)/20,000) M.
/// Table 6; Section PITCHING MOMENT CHARACTERISTICS (report)
/// @param mach [1], valid on [0.0, 0.5]
/// @param h_ft [ft], valid on [0.0, 20000.0]
/// @return dc_m0 [1]
/// dc_m0 = 0.015 * ((20000.0 - h) / 20000.0) * mach
[[nodiscard]] inline double Dcm0MachAltitude(double mach, double h_ft) noexcept {
  return ((0.015 * ((20000.0 - h_ft) / 20000.0)) * mach);
}

/// Deviation of the moment-curve slope, dC_m_alpha (multiplies alpha in deg) = (.022M - .0018) - (h/20,000)(.01M - .0005).
/// Table 6; Section PITCHING MOMENT CHARACTERISTICS (erratum); erratum, chose text: .0005
/// @param mach [1], valid on [0.0, 0.5]
/// @param h_ft [ft], valid on [0.0, 20000.0]
/// @return dc_m_alpha_per_deg [1/deg]
/// dc_m_alpha = (0.022 * mach - 0.0018) - (h / 20000.0) * (0.01 * mach - 0.0005)
[[nodiscard]] inline double DcmAlpha(double mach, double h_ft) noexcept {
  return (((0.022 * mach) - 0.0018) - ((h_ft / 20000.0) * ((0.01 * mach) - 0.0005)));
}

/// Moment due to stabilizer angle from -4 deg, C_m_SFRL (multiplies S_FRL + 4) = .01M - .03065 per deg.
/// Table 6; Section PITCHING MOMENT CHARACTERISTICS (erratum); erratum, chose .01M - .03065
/// @param mach [1], valid on [0.0, 0.5]
/// @return c_m_stab_per_deg [1/deg]
/// c_m_stab = 0.01 * mach - 0.03065
[[nodiscard]] inline double CmStabilizer(double mach) noexcept {
  return ((0.01 * mach) - 0.03065);
}

/// Moment increment due to elevator, with static aeroelastic effects, dC_m_de = [-.01352 de + .000003167 de^3][.98 - .000667 (Ve - 100)].
/// Table 6; Section PITCHING MOMENT CHARACTERISTICS; Text restricted to -23.5 < de < 15 (report)
/// @param elevator_deg [deg], valid on [-23.5, 15.0]
/// @param ve_kt [kt], valid on [60.0, 400.0]
/// @return dc_m_de [1]
/// dc_m_de = (-0.01352 * elevator + 0.000003167 * elevator ** 3) * (0.98 - 0.000667 * (ve - 100.0))
[[nodiscard]] inline double DcmElevator(double elevator_deg, double ve_kt) noexcept {
  return ((((-0.01352) * elevator_deg) + (3.167e-06 * (elevator_deg * elevator_deg * elevator_deg))) * (0.98 - (0.000667 * (ve_kt - 100.0))));
}

/// Moment change per unit cg shift a/c, dC_m(a/c) = [(.068M - .13) - (h/20,000)(.048M - .007)][1 + .156 dF - .00104 dF^2].
/// Table 6; Section PITCHING MOMENT CHARACTERISTICS (report)
/// @param mach [1], valid on [0.0, 0.5]
/// @param h_ft [ft], valid on [0.0, 20000.0]
/// @param flap_deg [deg], valid on [0.0, 50.0]
/// @return dc_m_cg [1]
/// dc_m_cg = ((0.068 * mach - 0.13) - (h / 20000.0) * (0.048 * mach - 0.007)) * (1.0 + 0.156 * flap - 0.00104 * flap ** 2)
[[nodiscard]] inline double DcmCgShift(double mach, double h_ft, double flap_deg) noexcept {
  return ((((0.068 * mach) - 0.13) - ((h_ft / 20000.0) * ((0.048 * mach) - 0.007))) * ((1.0 + (0.156 * flap_deg)) - (0.00104 * (flap_deg * flap_deg))));
}

/// Change of the moment slope with alpha per unit cg shift, dC_m_alpha(a/c) (multiplies (a/c) alpha in deg).
/// Table 15 (report)
/// @param mach [0.15, 0.4] 1, clamped outside
/// @param h_ft [0.0, 20000.0] ft, clamped outside
/// @return dc_m_alpha_cg_per_deg [1/deg]
/// 4 x 3 breakpoints, bilinear, clamp / clamp; mach: unrolled search, h: shared prelookup altitude_table11
[[nodiscard]] inline double DcmAlphaCgShiftAt(double mach, b720::tables::common::AltitudeTable11Index h) noexcept {
  const Index p0 = LocateUnrolled<4>(mach, detail_pitch::kDcmAlphaCgShiftAxis0);
  const double f0 = ClampFrac(p0.f);
  const double f1 = h.fc;
  const double* d = detail_pitch::kDcmAlphaCgShiftData + p0.i * 3 + h.i;
  return Lerp(f0, Lerp(f1, d[0], d[1]), Lerp(f1, d[3], d[4]));
}

/// DcmAlphaCgShift at raw inputs (locates its shared axes itself).
[[nodiscard]] inline double DcmAlphaCgShift(double mach, double h_ft) noexcept {
  return DcmAlphaCgShiftAt(mach, b720::tables::common::LocateAltitudeTable11(h_ft));
}

/// Moment increment in ground effect (flaps down), dC_m_GE = K (.0208 - .14604 CL + .04476 CL^2).
/// Table 6; Section PITCHING MOMENT CHARACTERISTICS (erratum); erratum, chose Table 6: .14604
/// @param k_ge [1], valid on [0.0, 1.0]
/// @param c_l [1], valid on [0.0, 2.0]
/// @return dc_m_ge [1]
/// dc_m_ge = k_ge * (0.0208 - 0.14604 * c_l + 0.04476 * c_l ** 2)
[[nodiscard]] inline double DcmGroundEffect(double k_ge, double c_l) noexcept {
  return (k_ge * ((0.0208 - (0.14604 * c_l)) + (0.04476 * (c_l * c_l))));
}

/// Pitching-moment increment of the inboard airbrake, flaps up (either airbrake; double for both).
/// Figure 14 (estimated)
/// @param airbrake_deg [0.0, 60.0] deg, clamped outside
/// @param mach [0.2, 0.4] 1, clamped outside
/// @param h_ft [0.0, 20000.0] ft, clamped outside
/// @return dc_m_ab [1]
/// 7 x 3 x 3 breakpoints, trilinear, clamp / clamp / clamp; airbrake: shared prelookup airbrake_seven, mach: shared prelookup mach_airbrake, h: shared prelookup altitude_table11
[[nodiscard]] inline double DcmAirbrakeInboardFlapsUpAt(b720::tables::common::AirbrakeSevenIndex airbrake, b720::tables::common::MachAirbrakeIndex mach, b720::tables::common::AltitudeTable11Index h) noexcept {
  const double f0 = airbrake.fc;
  const double f1 = mach.fc;
  const double f2 = h.fc;
  const double* d = detail_pitch::kDcmAirbrakeInboardFlapsUpData + airbrake.i * 9 + mach.i * 3 + h.i;
  return Lerp(f0, Lerp(f1, Lerp(f2, d[0], d[1]), Lerp(f2, d[3], d[4])), Lerp(f1, Lerp(f2, d[9], d[10]), Lerp(f2, d[12], d[13])));
}

/// DcmAirbrakeInboardFlapsUp at raw inputs (locates its shared axes itself).
[[nodiscard]] inline double DcmAirbrakeInboardFlapsUp(double airbrake_deg, double mach, double h_ft) noexcept {
  return DcmAirbrakeInboardFlapsUpAt(b720::tables::common::LocateAirbrakeSeven(airbrake_deg), b720::tables::common::LocateMachAirbrake(mach), b720::tables::common::LocateAltitudeTable11(h_ft));
}

/// Pitching-moment increment of the outboard airbrake, flaps up (either airbrake; double for both).
/// Figure 15 (estimated)
/// @param airbrake_deg [0.0, 60.0] deg, clamped outside
/// @param mach [0.2, 0.4] 1, clamped outside
/// @param h_ft [0.0, 20000.0] ft, clamped outside
/// @return dc_m_ab [1]
/// 7 x 3 x 3 breakpoints, trilinear, clamp / clamp / clamp; airbrake: shared prelookup airbrake_seven, mach: shared prelookup mach_airbrake, h: shared prelookup altitude_table11
[[nodiscard]] inline double DcmAirbrakeOutboardFlapsUpAt(b720::tables::common::AirbrakeSevenIndex airbrake, b720::tables::common::MachAirbrakeIndex mach, b720::tables::common::AltitudeTable11Index h) noexcept {
  const double f0 = airbrake.fc;
  const double f1 = mach.fc;
  const double f2 = h.fc;
  const double* d = detail_pitch::kDcmAirbrakeOutboardFlapsUpData + airbrake.i * 9 + mach.i * 3 + h.i;
  return Lerp(f0, Lerp(f1, Lerp(f2, d[0], d[1]), Lerp(f2, d[3], d[4])), Lerp(f1, Lerp(f2, d[9], d[10]), Lerp(f2, d[12], d[13])));
}

/// DcmAirbrakeOutboardFlapsUp at raw inputs (locates its shared axes itself).
[[nodiscard]] inline double DcmAirbrakeOutboardFlapsUp(double airbrake_deg, double mach, double h_ft) noexcept {
  return DcmAirbrakeOutboardFlapsUpAt(b720::tables::common::LocateAirbrakeSeven(airbrake_deg), b720::tables::common::LocateMachAirbrake(mach), b720::tables::common::LocateAltitudeTable11(h_ft));
}

/// Pitching-moment increment of the airbrakes, flaps down, versus airbrake angle (linear interpolation to the flaps-up data is allowed by the report).
/// Figure 16 (estimated)
/// @param airbrake_deg [0.0, 60.0] deg, clamped outside
/// @return dc_m_ab [1]
/// 7 breakpoints, linear, clamp; airbrake: shared prelookup airbrake_seven
[[nodiscard]] inline double DcmAirbrakeFlapsDownAt(b720::tables::common::AirbrakeSevenIndex airbrake) noexcept {
  const double f0 = airbrake.fc;
  const double* d = detail_pitch::kDcmAirbrakeFlapsDownData + airbrake.i;
  return Lerp(f0, d[0], d[1]);
}

/// DcmAirbrakeFlapsDown at raw inputs (locates its shared axes itself).
[[nodiscard]] inline double DcmAirbrakeFlapsDown(double airbrake_deg) noexcept {
  return DcmAirbrakeFlapsDownAt(b720::tables::common::LocateAirbrakeSeven(airbrake_deg));
}

/// Moment increment due to landing gear, dC_mG = .014 - .0003 dF.
/// Table 6; Section PITCHING MOMENT CHARACTERISTICS (report)
/// @param flap_deg [deg], valid on [0.0, 50.0]
/// @return dc_m_g [1]
/// dc_m_g = 0.014 - 0.0003 * flap
[[nodiscard]] inline double DcmGear(double flap_deg) noexcept {
  return (0.014 - (0.0003 * flap_deg));
}

/// Moment due to alpha-dot, C_m_alpha-dot = -.096 + .04 ((20,000 - h)/20,000) M, per deg (used as (c/2V) C_m_alpha-dot alpha-dot).
/// Table 6; Section PITCHING MOMENT CHARACTERISTICS (report)
/// @param mach [1], valid on [0.0, 0.5]
/// @param h_ft [ft], valid on [0.0, 20000.0]
/// @return c_m_alpha_dot_per_deg [1/deg]
/// c_m_alpha_dot = -0.096 + 0.04 * ((20000.0 - h) / 20000.0) * mach
[[nodiscard]] inline double CmAlphaDot(double mach, double h_ft) noexcept {
  return ((-0.096) + ((0.04 * ((20000.0 - h_ft) / 20000.0)) * mach));
}

/// Moment due to theta-dot (pitch damping), C_m_theta-dot = -.25 + [.04 + ((20,000 - h)/20,000)(.064)] M, per deg.
/// Table 6; Section PITCHING MOMENT CHARACTERISTICS (report)
/// @param mach [1], valid on [0.0, 0.5]
/// @param h_ft [ft], valid on [0.0, 20000.0]
/// @return c_m_theta_dot_per_deg [1/deg]
/// c_m_theta_dot = -0.25 + (0.04 + ((20000.0 - h) / 20000.0) * 0.064) * mach
[[nodiscard]] inline double CmThetaDot(double mach, double h_ft) noexcept {
  return ((-0.25) + ((0.04 + (((20000.0 - h_ft) / 20000.0) * 0.064)) * mach));
}

/// Moment increment due to engine thrust, dC_mT = .0321 (T1 + T4)/Ve^2 + .0462 (T2 + T3)/Ve^2 (it already holds the thrust-line moment: do not add T l_E again).
/// Table 6; Section PITCHING MOMENT CHARACTERISTICS (report)
/// @param t1_lbf [lbf], valid on [0.0, 20000.0]
/// @param t2_lbf [lbf], valid on [0.0, 20000.0]
/// @param t3_lbf [lbf], valid on [0.0, 20000.0]
/// @param t4_lbf [lbf], valid on [0.0, 20000.0]
/// @param ve_kt [kt], valid on [60.0, 400.0]
/// @return dc_m_t [1]
/// dc_m_t = 0.0321 * (t1 + t4) / ve ** 2 + 0.0462 * (t2 + t3) / ve ** 2
[[nodiscard]] inline double DcmThrust(double t1_lbf, double t2_lbf, double t3_lbf, double t4_lbf, double ve_kt) noexcept {
  return (((0.0321 * (t1_lbf + t4_lbf)) / (ve_kt * ve_kt)) + ((0.0462 * (t2_lbf + t3_lbf)) / (ve_kt * ve_kt)));
}

/// Pitching-moment increment of the airbrakes on the flaps-up data, each brake looked up only when it is out.
/// Table 6; Figure 14, 15 (report)
/// @return dc_m_ab_up [1], the sum of 2 terms in this order:
///   dcm_airbrake_inboard_flaps_up [when airbrake_inboard > 0.0]
///   dcm_airbrake_outboard_flaps_up [when airbrake_outboard > 0.0]
[[nodiscard]] inline double DcmAirbrakeFlapsUpBoth(const AeroCondition& c) noexcept {
  return (c.airbrake_inboard_deg > 0.0 ? DcmAirbrakeInboardFlapsUpAt(c.airbrake_in7, c.mach_ab, c.h_t11) : 0.0)
         + (c.airbrake_outboard_deg > 0.0 ? DcmAirbrakeOutboardFlapsUpAt(c.airbrake_out7, c.mach_ab, c.h_t11) : 0.0);
}

/// Pitching-moment increment of the airbrakes on the flaps-down data (Figure 16 serves either brake).
/// Table 6; Figure 16 (report)
/// @return dc_m_ab_down [1], the sum of 2 terms in this order:
///   dcm_airbrake_flaps_down [when airbrake_inboard > 0.0]
///   dcm_airbrake_flaps_down [when airbrake_outboard > 0.0]
[[nodiscard]] inline double DcmAirbrakeFlapsDownBoth(const AeroCondition& c) noexcept {
  return (c.airbrake_inboard_deg > 0.0 ? DcmAirbrakeFlapsDownAt(c.airbrake_in7) : 0.0)
         + (c.airbrake_outboard_deg > 0.0 ? DcmAirbrakeFlapsDownAt(c.airbrake_out7) : 0.0);
}

/// Pitching-moment coefficient about .25 MAC, report Table 6, without the cg-shift terms (dcm_cg_transfer: a run at the reference cg pays nothing for them). dCm_GE is given for the flaps-down condition only, so it carries the flaps-down weight; dCm_T holds the thrust-line moment (the force equations add no T l_E moment).
/// Table 6 (report)
/// @return c_m [1], the sum of 13 terms in this order:
///   cm_basic
///   dcm0_mach_altitude
///   dcm_alpha * alpha
///   cm_stabilizer * stabilizer_from_reference
///   dcm_elevator
///   w_down * dcm_ground_effect
///   airbrake_flaps_up_weight * dcm_airbrake_flaps_up_both [when w_down < 1.0 and (airbrake_inboard > 0.0 or airbrake_outboard > 0.0)]
///   w_down * dcm_airbrake_flaps_down_both [when w_down > 0.0 and (airbrake_inboard > 0.0 or airbrake_outboard > 0.0)]
///   gear * dcm_gear
///   c_over_2v * cm_alpha_dot * alpha_dot
///   c_over_2v * cm_theta_dot * q
///   dcm_thrust
///   dcm_stall [when alpha > 16.0]
[[nodiscard]] inline double PitchingMomentCoefficient(const AeroCondition& c) noexcept {
  return CmBasicAt(c.alpha_deg, c.flap5, c.le_flap_pos)
         + Dcm0MachAltitude(c.mach, c.h_ft)
         + DcmAlpha(c.mach, c.h_ft) * c.alpha_deg
         + CmStabilizer(c.mach) * StabilizerFromReference(c.stabilizer_deg)
         + DcmElevator(c.elevator_deg, c.ve_kt)
         + c.w_down * DcmGroundEffect(c.k_ge, c.c_l)
         + (c.w_down < 1.0 && (c.airbrake_inboard_deg > 0.0 || c.airbrake_outboard_deg > 0.0) ? AirbrakeFlapsUpWeight(c.w_down) * DcmAirbrakeFlapsUpBoth(c) : 0.0)
         + (c.w_down > 0.0 && (c.airbrake_inboard_deg > 0.0 || c.airbrake_outboard_deg > 0.0) ? c.w_down * DcmAirbrakeFlapsDownBoth(c) : 0.0)
         + c.gear * DcmGear(c.flap_deg)
         + c.c_over_2v_s * CmAlphaDot(c.mach, c.h_ft) * c.alpha_dot_degps
         + c.c_over_2v_s * CmThetaDot(c.mach, c.h_ft) * c.q_degps
         + DcmThrust(c.t1_lbf, c.t2_lbf, c.t3_lbf, c.t4_lbf, c.ve_kt)
         + (c.alpha_deg > 16.0 ? DcmStall(c.alpha_deg) : 0.0);
}

/// The cg-shift terms of Table 6 (Table 15 and the dCm(a/c) formula): zero at the data's .25 MAC reference, added by the runtime only when the cg is elsewhere.
/// Table 6, 15 (report)
/// @return dc_m_cg [1], the sum of 2 terms in this order:
///   dcm_cg_shift * a_over_c
///   dcm_alpha_cg_shift * a_over_c * alpha
[[nodiscard]] inline double DcmCgTransfer(const AeroCondition& c) noexcept {
  return DcmCgShift(c.mach, c.h_ft, c.flap_deg) * c.a_over_c
         + DcmAlphaCgShiftAt(c.mach, c.h_t11) * c.a_over_c * c.alpha_deg;
}

}  // namespace b720::tables::aero
