// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/engine/engine.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Four Pratt & Whitney JT3D turbofans (report ENGINE THRUST DATA: Figures 30-36 lost). All estimated from the type certificate ratings and a generic lapse model until the Boeing/P&W charts are dropped in.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/common/axes.h"
#include "b720/tables/engine/engine_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::engine {

namespace detail_engine {
inline constexpr double kEngineThrustData[54] = {
    829.6, 612.64, 442.02,
    851.7, 628.96, 453.79,
    79.9, 59.0, 42.57,
    2528.48, 1869.95, 1349.32,
    2430.38, 1807.75, 1309.85,
    1716.45, 1288.74, 941.83,
    5312.97, 3930.69, 2836.41,
    5017.86, 3739.81, 2712.95,
    4398.77, 3304.31, 2415.74,
    8738.8, 6466.07, 4666.01,
    8201.3, 6116.86, 4439.21,
    7698.91, 5784.1, 4229.12,
    12661.29, 9369.02, 6760.86,
    11846.26, 8838.53, 6415.74,
    11477.48, 8623.41, 6305.4,
    17000.0, 12580.0, 9078.0,
    15878.0, 11849.0, 8602.0,
    15657.0, 11764.0, 8602.0,
};
inline constexpr double kEngineEprAxis0[6] = {0.0, 0.2, 0.4, 0.6, 0.8, 1.0};
inline constexpr double kEngineEprData[6] = {
    1.0, 1.24835, 1.4324, 1.59809, 1.75286, 1.9,
};
inline constexpr double kEngineN2Axis0[6] = {0.0, 0.2, 0.4, 0.6, 0.8, 1.0};
inline constexpr double kEngineN2Data[6] = {
    60.0, 79.3876, 86.4842, 91.7854, 96.1785, 100.0,
};
inline constexpr double kEngineN1Axis0[6] = {0.0, 0.2, 0.4, 0.6, 0.8, 1.0};
inline constexpr double kEngineN1Data[6] = {
    30.0, 56.6512, 70.3956, 81.5215, 91.2283, 100.0,
};
inline constexpr double kEngineEgtAxis0[6] = {0.0, 0.2, 0.4, 0.6, 0.8, 1.0};
inline constexpr double kEngineEgtData[6] = {
    810.0, 882.0, 954.0, 1026.0, 1098.0, 1170.0,
};
inline constexpr double kEngineFuelFlowAxis0[6] = {0.0, 1400.0, 4000.0, 8000.0, 12000.0, 17000.0};
inline constexpr double kEngineFuelFlowData[18] = {
    925.9, 925.9, 925.9,
    947.3, 1061.3, 1175.2,
    2706.6, 3032.2, 3357.7,
    5413.3, 6064.3, 6715.3,
    8119.9, 9096.5, 10073.0,
    11503.2, 12886.6, 14270.1,
};
inline constexpr double kEngineSpoolTimeConstantAxis0[4] = {0.0, 0.3, 0.6, 1.0};
inline constexpr double kEngineSpoolTimeConstantData[4] = {
    3.0, 1.5, 0.8, 0.8,
};
}  // namespace detail_engine

/// Net thrust per engine versus throttle (0 idle, 1 take-off), Mach and altitude.
/// Figure 31 (estimated)
/// @param throttle [0.0, 1.0] 1, clamped outside
/// @param mach [0.0, 0.4] 1, clamped outside
/// @param h_ft [0.0, 20000.0] ft, clamped outside
/// @return thrust_lbf [lbf]
/// 6 x 3 x 3 breakpoints, trilinear, clamp / clamp / clamp; throttle: shared prelookup throttle_six, mach: shared prelookup mach_table11, h: shared prelookup altitude_table11
[[nodiscard]] inline double EngineThrustAt(b720::tables::common::ThrottleSixIndex throttle, b720::tables::common::MachTable11Index mach, b720::tables::common::AltitudeTable11Index h) noexcept {
  const double f0 = throttle.fc;
  const double f1 = mach.fc;
  const double f2 = h.fc;
  const double* d = detail_engine::kEngineThrustData + throttle.i * 9 + mach.i * 3 + h.i;
  return Lerp(f0, Lerp(f1, Lerp(f2, d[0], d[1]), Lerp(f2, d[3], d[4])), Lerp(f1, Lerp(f2, d[9], d[10]), Lerp(f2, d[12], d[13])));
}

/// EngineThrust at raw inputs (locates its shared axes itself).
[[nodiscard]] inline double EngineThrust(double throttle, double mach, double h_ft) noexcept {
  return EngineThrustAt(b720::tables::common::LocateThrottleSix(throttle), b720::tables::common::LocateMachTable11(mach), b720::tables::common::LocateAltitudeTable11(h_ft));
}

/// Engine pressure ratio versus thrust fraction of the take-off thrust available at the flight condition.
/// Figure 32 (estimated)
/// @param thrust_fraction [0.0, 1.0] 1, clamped outside
/// @return epr [1]
/// 6 breakpoints, linear, clamp; thrust_fraction: uniform search
[[nodiscard]] inline double EngineEpr(double thrust_fraction) noexcept {
  const Index p0 = LocateUniform<6>(thrust_fraction, detail_engine::kEngineEprAxis0, 0.0, 5.0);
  const double f0 = ClampFrac(p0.f);
  const double* d = detail_engine::kEngineEprData + p0.i;
  return Lerp(f0, d[0], d[1]);
}

/// High-pressure rotor speed N2 versus thrust fraction.
/// Figure 33 (estimated)
/// @param thrust_fraction [0.0, 1.0] 1, clamped outside
/// @return n2_pct [pct]
/// 6 breakpoints, linear, clamp; thrust_fraction: uniform search
[[nodiscard]] inline double EngineN2(double thrust_fraction) noexcept {
  const Index p0 = LocateUniform<6>(thrust_fraction, detail_engine::kEngineN2Axis0, 0.0, 5.0);
  const double f0 = ClampFrac(p0.f);
  const double* d = detail_engine::kEngineN2Data + p0.i;
  return Lerp(f0, d[0], d[1]);
}

/// Low-pressure rotor speed N1 versus thrust fraction.
/// Figure 34 (estimated)
/// @param thrust_fraction [0.0, 1.0] 1, clamped outside
/// @return n1_pct [pct]
/// 6 breakpoints, linear, clamp; thrust_fraction: uniform search
[[nodiscard]] inline double EngineN1(double thrust_fraction) noexcept {
  const Index p0 = LocateUniform<6>(thrust_fraction, detail_engine::kEngineN1Axis0, 0.0, 5.0);
  const double f0 = ClampFrac(p0.f);
  const double* d = detail_engine::kEngineN1Data + p0.i;
  return Lerp(f0, d[0], d[1]);
}

/// Exhaust gas temperature versus thrust fraction.
/// Figure 35 (estimated)
/// @param thrust_fraction [0.0, 1.0] 1, clamped outside
/// @return egt_degR [degR]
/// 6 breakpoints, linear, clamp; thrust_fraction: uniform search
[[nodiscard]] inline double EngineEgt(double thrust_fraction) noexcept {
  const Index p0 = LocateUniform<6>(thrust_fraction, detail_engine::kEngineEgtAxis0, 0.0, 5.0);
  const double f0 = ClampFrac(p0.f);
  const double* d = detail_engine::kEngineEgtData + p0.i;
  return Lerp(f0, d[0], d[1]);
}

/// Fuel flow per engine versus net thrust and Mach.
/// Figure 36 (estimated)
/// @param thrust_lbf [0.0, 17000.0] lbf, extrapolated linearly outside
/// @param mach [0.0, 0.4] 1, clamped outside
/// @return fuel_flow_lbph [lbph]
/// 6 x 3 breakpoints, bilinear, linear / clamp; thrust: unrolled search, mach: shared prelookup mach_table11
[[nodiscard]] inline double EngineFuelFlowAt(double thrust_lbf, b720::tables::common::MachTable11Index mach) noexcept {
  const Index p0 = LocateUnrolled<6>(thrust_lbf, detail_engine::kEngineFuelFlowAxis0);
  const double f0 = LinearFrac(p0.f);
  const double f1 = mach.fc;
  const double* d = detail_engine::kEngineFuelFlowData + p0.i * 3 + mach.i;
  return Lerp(f0, Lerp(f1, d[0], d[1]), Lerp(f1, d[3], d[4]));
}

/// EngineFuelFlow at raw inputs (locates its shared axes itself).
[[nodiscard]] inline double EngineFuelFlow(double thrust_lbf, double mach) noexcept {
  return EngineFuelFlowAt(thrust_lbf, b720::tables::common::LocateMachTable11(mach));
}

/// First-order thrust time constant versus thrust fraction (spool-up is slow from idle).
/// Figure 30 (estimated)
/// @param thrust_fraction [0.0, 1.0] 1, clamped outside
/// @return tau_s [s]
/// 4 breakpoints, linear, clamp; thrust_fraction: unrolled search
[[nodiscard]] inline double EngineSpoolTimeConstant(double thrust_fraction) noexcept {
  const Index p0 = LocateUnrolled<4>(thrust_fraction, detail_engine::kEngineSpoolTimeConstantAxis0);
  const double f0 = ClampFrac(p0.f);
  const double* d = detail_engine::kEngineSpoolTimeConstantData + p0.i;
  return Lerp(f0, d[0], d[1]);
}

}  // namespace b720::tables::engine
