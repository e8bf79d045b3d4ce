// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/common/axes.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Breakpoint sets shared by several tables. The runtime locates each once per derivative evaluation (prelookup) and passes the Index to every table on it.

#include <cmath>

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::common {

namespace detail_axes {
inline constexpr double kLocateMachTable11[3] = {0.0, 0.2, 0.4};
inline constexpr double kLocateAltitudeTable11[3] = {0.0, 10000.0, 20000.0};
inline constexpr double kLocateFlapThree[3] = {0.0, 30.0, 50.0};
inline constexpr double kLocateClLateral[5] = {0.0, 0.4, 0.8, 1.2, 1.6};
}  // namespace detail_axes

/// Prelookup of shared axis 'mach_table11': Mach number breakpoints of Tables 11 and 12.
/// Table 11, 12 (report); 3 breakpoints, uniform search. Locate once, pass the Index to every *At() table on this axis.
[[nodiscard]] inline Index LocateMachTable11(double mach) noexcept {
  return LocateUniform<3>(mach, detail_axes::kLocateMachTable11, 0.0, 5.0);
}

/// Prelookup of shared axis 'altitude_table11': Altitude breakpoints of Tables 11, 12 and 15 (sea level, 10,000 ft, 20,000 ft).
/// Table 11, 12, 15 (report); 3 breakpoints, uniform search. Locate once, pass the Index to every *At() table on this axis.
[[nodiscard]] inline Index LocateAltitudeTable11(double h_ft) noexcept {
  return LocateUniform<3>(h_ft, detail_axes::kLocateAltitudeTable11, 0.0, 0.0001);
}

/// Prelookup of shared axis 'flap_three': Trailing-edge flap angles of Table 10 (flaps up, 30, 50 deg); reused by estimates drawn for the same settings.
/// Table 10 (report); 3 breakpoints, unrolled search. Locate once, pass the Index to every *At() table on this axis.
[[nodiscard]] inline Index LocateFlapThree(double flap_deg) noexcept {
  return LocateUnrolled<3>(flap_deg, detail_axes::kLocateFlapThree);
}

/// Prelookup of shared axis 'cl_lateral': Lift-coefficient breakpoints chosen for the lateral-directional charts (Figures 17, 22-29), spanning cruise (CL about 0.7) to the flaps-50 approach (CL about 1.2) and beyond.
/// Figure 17, 22-29 (estimated); 5 breakpoints, uniform search. Locate once, pass the Index to every *At() table on this axis.
[[nodiscard]] inline Index LocateClLateral(double c_l) noexcept {
  return LocateUniform<5>(c_l, detail_axes::kLocateClLateral, 0.0, 2.5);
}

}  // namespace b720::tables::common
