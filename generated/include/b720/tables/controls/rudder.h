// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/controls/rudder.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Directional control system (report DIRECTIONAL CONTROL SYSTEM and FORCES, Tables 18, 21, 22, Figures 52-59, 63-64). Figure 59 (trim capability) is a result, not an input, and has no entry. Positive rudder is trailing edge left (positive side force, nose-left yaw).

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/controls/rudder_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::controls {

namespace detail_rudder {
inline constexpr double kPedalCenteringForceAxis0[5] = {-4.2, -0.2, 0.0, 0.2, 4.2};
inline constexpr double kPedalCenteringForceData[5] = {
    -84.0, -12.0, 0.0, 12.0, 84.0,
};
inline constexpr double kRudderTabHingeAxis0[7] = {-25.0, -17.0, -10.0, 0.0, 10.0, 17.0, 25.0};
inline constexpr double kRudderTabHingeAxis1[3] = {-15.0, 0.0, 15.0};
inline constexpr double kRudderTabHingeData[21] = {
    0.0765, 0.0945, 0.1125,
    0.0585, 0.0765, 0.0945,
    0.027, 0.045, 0.063,
    -0.018, 0.0, 0.018,
    -0.063, -0.045, -0.027,
    -0.0945, -0.0765, -0.0585,
    -0.1125, -0.0945, -0.0765,
};
inline constexpr double kRudderBoostLimitAxis0[7] = {0.0, 160.0, 200.0, 250.0, 300.0, 350.0, 400.0};
inline constexpr double kRudderBoostLimitData[7] = {
    25.0, 25.0, 16.0, 10.24, 7.11111, 5.22449, 4.0,
};
}  // namespace detail_rudder

/// Rudder centering spring force versus pedal position (positive pedal is right pedal forward).
/// Figure 52, 56 (estimated)
/// @param pedal_in [-4.2, 4.2] in, extrapolated linearly outside
/// @return force_lbf [lbf]
/// 5 breakpoints, linear, linear; pedal: unrolled search
[[nodiscard]] inline double PedalCenteringForce(double pedal_in) noexcept {
  const Index p0 = LocateUnrolled<5>(pedal_in, detail_rudder::kPedalCenteringForceAxis0);
  const double f0 = LinearFrac(p0.f);
  const double* d = detail_rudder::kPedalCenteringForceData + p0.i;
  return Lerp(f0, d[0], d[1]);
}

/// Rudder tab hinge-moment coefficient C_ht versus rudder deflection and sideslip (programmed full-time boost, tab at -0.4 dr below 17 deg).
/// Figure 53 (estimated)
/// @param rudder_deg [-25.0, 25.0] deg, clamped outside
/// @param beta_deg [-15.0, 15.0] deg, clamped outside
/// @return c_ht [1]
/// 7 x 3 breakpoints, bilinear, clamp / clamp; rudder: unrolled search, beta: uniform search
[[nodiscard]] inline double RudderTabHinge(double rudder_deg, double beta_deg) noexcept {
  const Index p0 = LocateUnrolled<7>(rudder_deg, detail_rudder::kRudderTabHingeAxis0);
  const Index p1 = LocateUniform<3>(beta_deg, detail_rudder::kRudderTabHingeAxis1, -15.0, 0.06666666666666667);
  const double f0 = ClampFrac(p0.f);
  const double f1 = ClampFrac(p1.f);
  const double* d = detail_rudder::kRudderTabHingeData + p0.i * 3 + p1.i;
  return Lerp(f0, Lerp(f1, d[0], d[1]), Lerp(f1, d[3], d[4]));
}

/// Maximum rudder deflection the boost can hold versus equivalent airspeed (boost-limit line).
/// Figure 58 (estimated)
/// @param ve_kt [0.0, 400.0] kt, clamped outside
/// @return rudder_max_deg [deg]
/// 7 breakpoints, linear, clamp; ve: unrolled search
[[nodiscard]] inline double RudderBoostLimit(double ve_kt) noexcept {
  const Index p0 = LocateUnrolled<7>(ve_kt, detail_rudder::kRudderBoostLimitAxis0);
  const double f0 = ClampFrac(p0.f);
  const double* d = detail_rudder::kRudderBoostLimitData + p0.i;
  return Lerp(f0, d[0], d[1]);
}

}  // namespace b720::tables::controls
