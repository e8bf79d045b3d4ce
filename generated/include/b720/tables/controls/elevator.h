// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/controls/elevator.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Longitudinal control system (report LONGITUDINAL CONTROL SYSTEM, Tables 16 and 19, Figures 37-43, 60-61). Figure 43 (force with no air load) is the Figure 41 spring plus the 2 lb friction and has no entry of its own; Figure 42 (stabilizer hinge moment) only serves manual trim-wheel forces, which the model does not simulate.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/controls/elevator_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::controls {

namespace detail_elevator {
inline constexpr double kColumnCenteringForceAxis0[5] = {-8.0, -1.0, 0.0, 1.0, 8.0};
inline constexpr double kColumnCenteringForceData[5] = {
    -11.4, -3.0, 0.0, 3.0, 11.4,
};
inline constexpr double kElevatorTabHingeFlapsUpAxis0[5] = {-20.0, -10.0, 0.0, 10.0, 20.0};
inline constexpr double kElevatorTabHingeFlapsUpAxis1[5] = {-20.0, -10.0, 0.0, 10.0, 15.0};
inline constexpr double kElevatorTabHingeFlapsUpData[25] = {
    -0.086, -0.078, -0.07, -0.062, -0.058,
    -0.051, -0.043, -0.035, -0.027, -0.023,
    -0.016, -0.008, 0.0, 0.008, 0.012,
    0.019, 0.027, 0.035, 0.043, 0.047,
    0.054, 0.062, 0.07, 0.078, 0.082,
};
inline constexpr double kElevatorTabHingeFlapsDownAxis0[5] = {-20.0, -10.0, 0.0, 10.0, 20.0};
inline constexpr double kElevatorTabHingeFlapsDownAxis1[5] = {-20.0, -10.0, 0.0, 10.0, 15.0};
inline constexpr double kElevatorTabHingeFlapsDownData[25] = {
    -0.0946, -0.0858, -0.077, -0.0682, -0.0638,
    -0.0561, -0.0473, -0.0385, -0.0297, -0.0253,
    -0.0176, -0.0088, 0.0, 0.0088, 0.0132,
    0.0209, 0.0297, 0.0385, 0.0473, 0.0517,
    0.0594, 0.0682, 0.077, 0.0858, 0.0902,
};
}  // namespace detail_elevator

/// Elevator control-tab centering spring force versus column position (positive column is forward; force opposes displacement).
/// Figure 41 (estimated)
/// @param column_in [-8.0, 8.0] in, extrapolated linearly outside
/// @return force_lbf [lbf]
/// 5 breakpoints, linear, linear; column: unrolled search
[[nodiscard]] inline double ColumnCenteringForce(double column_in) noexcept {
  const Index p0 = LocateUnrolled<5>(column_in, detail_elevator::kColumnCenteringForceAxis0);
  const double f0 = LinearFrac(p0.f);
  const double* d = detail_elevator::kColumnCenteringForceData + p0.i;
  return Lerp(f0, d[0], d[1]);
}

/// Elevator control-tab hinge-moment coefficient C_Ht, flaps up, versus tab deflection relative to the elevator and elevator angle.
/// Figure 38 (estimated)
/// @param tab_deg [-20.0, 20.0] deg, extrapolated linearly outside
/// @param elevator_deg [-20.0, 15.0] deg, extrapolated linearly outside
/// @return c_ht [1]
/// 5 x 5 breakpoints, bilinear, linear / linear; tab: uniform search, elevator: unrolled search
[[nodiscard]] inline double ElevatorTabHingeFlapsUp(double tab_deg, double elevator_deg) noexcept {
  const Index p0 = LocateUniform<5>(tab_deg, detail_elevator::kElevatorTabHingeFlapsUpAxis0, -20.0, 0.1);
  const Index p1 = LocateUnrolled<5>(elevator_deg, detail_elevator::kElevatorTabHingeFlapsUpAxis1);
  const double f0 = LinearFrac(p0.f);
  const double f1 = LinearFrac(p1.f);
  const double* d = detail_elevator::kElevatorTabHingeFlapsUpData + p0.i * 5 + p1.i;
  return Lerp(f0, Lerp(f1, d[0], d[1]), Lerp(f1, d[5], d[6]));
}

/// Elevator control-tab hinge-moment coefficient C_Ht, flaps down, versus tab deflection relative to the elevator and elevator angle.
/// Figure 39, 61 (estimated)
/// @param tab_deg [-20.0, 20.0] deg, extrapolated linearly outside
/// @param elevator_deg [-20.0, 15.0] deg, extrapolated linearly outside
/// @return c_ht [1]
/// 5 x 5 breakpoints, bilinear, linear / linear; tab: uniform search, elevator: unrolled search
[[nodiscard]] inline double ElevatorTabHingeFlapsDown(double tab_deg, double elevator_deg) noexcept {
  const Index p0 = LocateUniform<5>(tab_deg, detail_elevator::kElevatorTabHingeFlapsDownAxis0, -20.0, 0.1);
  const Index p1 = LocateUnrolled<5>(elevator_deg, detail_elevator::kElevatorTabHingeFlapsDownAxis1);
  const double f0 = LinearFrac(p0.f);
  const double f1 = LinearFrac(p1.f);
  const double* d = detail_elevator::kElevatorTabHingeFlapsDownData + p0.i * 5 + p1.i;
  return Lerp(f0, Lerp(f1, d[0], d[1]), Lerp(f1, d[5], d[6]));
}

}  // namespace b720::tables::controls
