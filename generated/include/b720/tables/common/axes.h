// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/common/axes.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Breakpoint sets shared by several tables. The runtime locates each once per derivative evaluation (prelookup) and passes the position (a type per axis) to every table on it.

#include <cmath>

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::common {

namespace detail_axes {
inline constexpr double kLocateMachTable11[3] = {0.0, 0.2, 0.4};
inline constexpr double kLocateAltitudeTable11[3] = {0.0, 10000.0, 20000.0};
inline constexpr double kLocateFlapThree[3] = {0.0, 30.0, 50.0};
inline constexpr double kLocateClLateral[5] = {0.0, 0.4, 0.8, 1.2, 1.6};
inline constexpr double kLocateBetaNine[9] = {-20.0, -15.0, -10.0, -5.0, 0.0, 5.0, 10.0, 15.0, 20.0};
inline constexpr double kLocateClDrag[10] = {0.0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.4, 1.6, 1.8};
inline constexpr double kLocateFlapFive[5] = {0.0, 20.0, 30.0, 40.0, 50.0};
inline constexpr double kLocateLeFlapPosition[2] = {0.0, 1.0};
inline constexpr double kLocateMachTwo[2] = {0.2, 0.4};
inline constexpr double kLocateAltitudeTwo[2] = {0.0, 20000.0};
inline constexpr double kLocateGearPosition[2] = {0.0, 1.0};
inline constexpr double kLocateAirbrakeSeven[7] = {0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0};
inline constexpr double kLocateMachAirbrake[3] = {0.2, 0.3, 0.4};
inline constexpr double kLocateAirbrakeFour[4] = {0.0, 20.0, 40.0, 60.0};
inline constexpr double kLocateSpoilerWheel[4] = {0.0, 10.0, 50.0, 100.0};
inline constexpr double kLocateThrottleSix[6] = {0.0, 0.2, 0.4, 0.6, 0.8, 1.0};
inline constexpr double kLocateFlapDownThree[3] = {30.0, 40.0, 50.0};
}  // namespace detail_axes

/// Position on shared axis 'mach_table11'. Only LocateMachTable11 makes one and only the *At() tables on
/// this axis take one: handing a table the position of another axis does not compile.
struct MachTable11Index {
  int i;     ///< segment, 0 <= i <= 1
  double f;  ///< fraction along it, unclamped (each table applies its own extrapolation)
  double fc;  ///< f clamped to [0, 1]: clamped once here, read by every clamping table on the axis
};

// constexpr: a position at a fixed input (the take-off throttle) is worked out at compile time.
/// Prelookup of shared axis 'mach_table11': Mach number breakpoints of Tables 11 and 12.
/// Table 11, 12 (report); 3 breakpoints, uniform search. Locate once, pass the position to every *At() table on this axis.
[[nodiscard]] constexpr MachTable11Index LocateMachTable11(double mach) noexcept {
  const Index p = LocateUniform<3>(mach, detail_axes::kLocateMachTable11, 0.0, 5.0);
  return {p.i, p.f, ClampFrac(p.f)};
}

/// Position on shared axis 'altitude_table11'. Only LocateAltitudeTable11 makes one and only the *At() tables on
/// this axis take one: handing a table the position of another axis does not compile.
struct AltitudeTable11Index {
  int i;     ///< segment, 0 <= i <= 1
  double f;  ///< fraction along it, unclamped (each table applies its own extrapolation)
  double fc;  ///< f clamped to [0, 1]: clamped once here, read by every clamping table on the axis
};

// constexpr: a position at a fixed input (the take-off throttle) is worked out at compile time.
/// Prelookup of shared axis 'altitude_table11': Altitude breakpoints of Tables 11, 12 and 15 (sea level, 10,000 ft, 20,000 ft).
/// Table 11, 12, 15 (report); 3 breakpoints, uniform search. Locate once, pass the position to every *At() table on this axis.
[[nodiscard]] constexpr AltitudeTable11Index LocateAltitudeTable11(double h_ft) noexcept {
  const Index p = LocateUniform<3>(h_ft, detail_axes::kLocateAltitudeTable11, 0.0, 0.0001);
  return {p.i, p.f, ClampFrac(p.f)};
}

/// Position on shared axis 'flap_three'. Only LocateFlapThree makes one and only the *At() tables on
/// this axis take one: handing a table the position of another axis does not compile.
struct FlapThreeIndex {
  int i;     ///< segment, 0 <= i <= 1
  double f;  ///< fraction along it, unclamped (each table applies its own extrapolation)
  double fc;  ///< f clamped to [0, 1]: clamped once here, read by every clamping table on the axis
};

// constexpr: a position at a fixed input (the take-off throttle) is worked out at compile time.
/// Prelookup of shared axis 'flap_three': Trailing-edge flap angles of Table 10 (flaps up, 30, 50 deg); reused by estimates drawn for the same settings.
/// Table 10 (report); 3 breakpoints, unrolled search. Locate once, pass the position to every *At() table on this axis.
[[nodiscard]] constexpr FlapThreeIndex LocateFlapThree(double flap_deg) noexcept {
  const Index p = LocateUnrolled<3>(flap_deg, detail_axes::kLocateFlapThree);
  return {p.i, p.f, ClampFrac(p.f)};
}

/// Position on shared axis 'cl_lateral'. Only LocateClLateral makes one and only the *At() tables on
/// this axis take one: handing a table the position of another axis does not compile.
struct ClLateralIndex {
  int i;     ///< segment, 0 <= i <= 3
  double f;  ///< fraction along it, unclamped (each table applies its own extrapolation)
  double fc;  ///< f clamped to [0, 1]: clamped once here, read by every clamping table on the axis
};

// constexpr: a position at a fixed input (the take-off throttle) is worked out at compile time.
/// Prelookup of shared axis 'cl_lateral': Lift-coefficient breakpoints chosen for the lateral-directional charts (Figures 17, 22-29), spanning cruise (CL about 0.7) to the flaps-50 approach (CL about 1.2) and beyond.
/// Figure 17, 22-29 (estimated); 5 breakpoints, uniform search. Locate once, pass the position to every *At() table on this axis.
[[nodiscard]] constexpr ClLateralIndex LocateClLateral(double c_l) noexcept {
  const Index p = LocateUniform<5>(c_l, detail_axes::kLocateClLateral, 0.0, 2.5);
  return {p.i, p.f, ClampFrac(p.f)};
}

/// Position on shared axis 'beta_nine'. Only LocateBetaNine makes one and only the *At() tables on
/// this axis take one: handing a table the position of another axis does not compile.
struct BetaNineIndex {
  int i;     ///< segment, 0 <= i <= 7
  double f;  ///< fraction along it, unclamped (each table applies its own extrapolation)
  double fc;  ///< f clamped to [0, 1]: clamped once here, read by every clamping table on the axis
};

// constexpr: a position at a fixed input (the take-off throttle) is worked out at compile time.
/// Prelookup of shared axis 'beta_nine': Sideslip breakpoints of Table 14 (-20 to 20 deg every 5 deg), reused by the Figure 17 estimate.
/// Table 14 (report); 9 breakpoints, uniform search. Locate once, pass the position to every *At() table on this axis.
[[nodiscard]] constexpr BetaNineIndex LocateBetaNine(double beta_deg) noexcept {
  const Index p = LocateUniform<9>(beta_deg, detail_axes::kLocateBetaNine, -20.0, 0.2);
  return {p.i, p.f, ClampFrac(p.f)};
}

/// Position on shared axis 'cl_drag'. Only LocateClDrag makes one and only the *At() tables on
/// this axis take one: handing a table the position of another axis does not compile.
struct ClDragIndex {
  int i;     ///< segment, 0 <= i <= 8
  double f;  ///< fraction along it, unclamped (each table applies its own extrapolation)
  double fc;  ///< f clamped to [0, 1]: clamped once here, read by every clamping table on the axis
};

// constexpr: a position at a fixed input (the take-off throttle) is worked out at compile time.
/// Prelookup of shared axis 'cl_drag': Lift-coefficient breakpoints of the drag polar estimates (Figures 10 and 11).
/// Figure 10, 11 (estimated); 10 breakpoints, uniform search. Locate once, pass the position to every *At() table on this axis.
[[nodiscard]] constexpr ClDragIndex LocateClDrag(double c_l) noexcept {
  const Index p = LocateUniform<10>(c_l, detail_axes::kLocateClDrag, 0.0, 5.0);
  return {p.i, p.f, ClampFrac(p.f)};
}

/// Position on shared axis 'flap_five'. Only LocateFlapFive makes one and only the *At() tables on
/// this axis take one: handing a table the position of another axis does not compile.
struct FlapFiveIndex {
  int i;     ///< segment, 0 <= i <= 3
  double f;  ///< fraction along it, unclamped (each table applies its own extrapolation)
  double fc;  ///< f clamped to [0, 1]: clamped once here, read by every clamping table on the axis
};

// constexpr: a position at a fixed input (the take-off throttle) is worked out at compile time.
/// Prelookup of shared axis 'flap_five': Flap angles of the basic drag and pitching-moment estimates (Figures 10 and 13).
/// Figure 10, 13 (estimated); 5 breakpoints, unrolled search. Locate once, pass the position to every *At() table on this axis.
[[nodiscard]] constexpr FlapFiveIndex LocateFlapFive(double flap_deg) noexcept {
  const Index p = LocateUnrolled<5>(flap_deg, detail_axes::kLocateFlapFive);
  return {p.i, p.f, ClampFrac(p.f)};
}

/// Position on shared axis 'le_flap_position'. Only LocateLeFlapPosition makes one and only the *At() tables on
/// this axis take one: handing a table the position of another axis does not compile.
struct LeFlapPositionIndex {
  int i;     ///< segment, 0 <= i <= 0
  double f;  ///< fraction along it, unclamped (each table applies its own extrapolation)
  double fc;  ///< f clamped to [0, 1]: clamped once here, read by every clamping table on the axis
};

// constexpr: a position at a fixed input (the take-off throttle) is worked out at compile time.
/// Prelookup of shared axis 'le_flap_position': Leading-edge flap position, 0 retracted, 1 extended (report L.E. flap configurations).
/// Section DEFINITION OF FLIGHT REGIME; Text L.E. Flaps: Retracted or fully extended (report); 2 breakpoints, uniform search. Locate once, pass the position to every *At() table on this axis.
[[nodiscard]] constexpr LeFlapPositionIndex LocateLeFlapPosition(double le_flap) noexcept {
  const Index p = LocateUniform<2>(le_flap, detail_axes::kLocateLeFlapPosition, 0.0, 1.0);
  return {p.i, p.f, ClampFrac(p.f)};
}

/// Position on shared axis 'mach_two'. Only LocateMachTwo makes one and only the *At() tables on
/// this axis take one: handing a table the position of another axis does not compile.
struct MachTwoIndex {
  int i;     ///< segment, 0 <= i <= 0
  double f;  ///< fraction along it, unclamped (each table applies its own extrapolation)
  double fc;  ///< f clamped to [0, 1]: clamped once here, read by every clamping table on the axis
};

// constexpr: a position at a fixed input (the take-off throttle) is worked out at compile time.
/// Prelookup of shared axis 'mach_two': Mach breakpoints of the Figure 23 estimate (the ends of the model's range).
/// Figure 23 (estimated); 2 breakpoints, uniform search. Locate once, pass the position to every *At() table on this axis.
[[nodiscard]] constexpr MachTwoIndex LocateMachTwo(double mach) noexcept {
  const Index p = LocateUniform<2>(mach, detail_axes::kLocateMachTwo, 0.2, 5.0);
  return {p.i, p.f, ClampFrac(p.f)};
}

/// Position on shared axis 'altitude_two'. Only LocateAltitudeTwo makes one and only the *At() tables on
/// this axis take one: handing a table the position of another axis does not compile.
struct AltitudeTwoIndex {
  int i;     ///< segment, 0 <= i <= 0
  double f;  ///< fraction along it, unclamped (each table applies its own extrapolation)
  double fc;  ///< f clamped to [0, 1]: clamped once here, read by every clamping table on the axis
};

// constexpr: a position at a fixed input (the take-off throttle) is worked out at compile time.
/// Prelookup of shared axis 'altitude_two': Altitude breakpoints of the Figure 23 estimate (sea level and 20,000 ft).
/// Figure 23 (estimated); 2 breakpoints, uniform search. Locate once, pass the position to every *At() table on this axis.
[[nodiscard]] constexpr AltitudeTwoIndex LocateAltitudeTwo(double h_ft) noexcept {
  const Index p = LocateUniform<2>(h_ft, detail_axes::kLocateAltitudeTwo, 0.0, 5e-05);
  return {p.i, p.f, ClampFrac(p.f)};
}

/// Position on shared axis 'gear_position'. Only LocateGearPosition makes one and only the *At() tables on
/// this axis take one: handing a table the position of another axis does not compile.
struct GearPositionIndex {
  int i;     ///< segment, 0 <= i <= 0
  double f;  ///< fraction along it, unclamped (each table applies its own extrapolation)
  double fc;  ///< f clamped to [0, 1]: clamped once here, read by every clamping table on the axis
};

// constexpr: a position at a fixed input (the take-off throttle) is worked out at compile time.
/// Prelookup of shared axis 'gear_position': Landing-gear position, 0 retracted, 1 extended (Figure 26 variable).
/// Table 9; Text gear position (report); 2 breakpoints, uniform search. Locate once, pass the position to every *At() table on this axis.
[[nodiscard]] constexpr GearPositionIndex LocateGearPosition(double gear) noexcept {
  const Index p = LocateUniform<2>(gear, detail_axes::kLocateGearPosition, 0.0, 1.0);
  return {p.i, p.f, ClampFrac(p.f)};
}

/// Position on shared axis 'airbrake_seven'. Only LocateAirbrakeSeven makes one and only the *At() tables on
/// this axis take one: handing a table the position of another axis does not compile.
struct AirbrakeSevenIndex {
  int i;     ///< segment, 0 <= i <= 5
  double f;  ///< fraction along it, unclamped (each table applies its own extrapolation)
  double fc;  ///< f clamped to [0, 1]: clamped once here, read by every clamping table on the axis
};

// constexpr: a position at a fixed input (the take-off throttle) is worked out at compile time.
/// Prelookup of shared axis 'airbrake_seven': Airbrake angles of the lift and pitching-moment increment estimates (Figures 7-9, 14-16), every 10 deg to the 60 deg stop.
/// Figure 7, 8, 9, 14, 15, 16 (estimated); 7 breakpoints, uniform search. Locate once, pass the position to every *At() table on this axis.
[[nodiscard]] constexpr AirbrakeSevenIndex LocateAirbrakeSeven(double airbrake_deg) noexcept {
  const Index p = LocateUniform<7>(airbrake_deg, detail_axes::kLocateAirbrakeSeven, 0.0, 0.1);
  return {p.i, p.f, ClampFrac(p.f)};
}

/// Position on shared axis 'mach_airbrake'. Only LocateMachAirbrake makes one and only the *At() tables on
/// this axis take one: handing a table the position of another axis does not compile.
struct MachAirbrakeIndex {
  int i;     ///< segment, 0 <= i <= 1
  double f;  ///< fraction along it, unclamped (each table applies its own extrapolation)
  double fc;  ///< f clamped to [0, 1]: clamped once here, read by every clamping table on the axis
};

// constexpr: a position at a fixed input (the take-off throttle) is worked out at compile time.
/// Prelookup of shared axis 'mach_airbrake': Mach breakpoints of the flaps-up airbrake lift and pitching-moment estimates (Figures 7, 8, 14, 15).
/// Figure 7, 8, 14, 15 (estimated); 3 breakpoints, uniform search. Locate once, pass the position to every *At() table on this axis.
[[nodiscard]] constexpr MachAirbrakeIndex LocateMachAirbrake(double mach) noexcept {
  const Index p = LocateUniform<3>(mach, detail_axes::kLocateMachAirbrake, 0.2, 10.000000000000002);
  return {p.i, p.f, ClampFrac(p.f)};
}

/// Position on shared axis 'airbrake_four'. Only LocateAirbrakeFour makes one and only the *At() tables on
/// this axis take one: handing a table the position of another axis does not compile.
struct AirbrakeFourIndex {
  int i;     ///< segment, 0 <= i <= 2
  double f;  ///< fraction along it, unclamped (each table applies its own extrapolation)
  double fc;  ///< f clamped to [0, 1]: clamped once here, read by every clamping table on the axis
};

// constexpr: a position at a fixed input (the take-off throttle) is worked out at compile time.
/// Prelookup of shared axis 'airbrake_four': Airbrake angles of Table 13 (with the stowed row) and of the spoiler-mixing estimates (Figures 12, 49).
/// Table 13; Figure 12, 49 (report); 4 breakpoints, uniform search. Locate once, pass the position to every *At() table on this axis.
[[nodiscard]] constexpr AirbrakeFourIndex LocateAirbrakeFour(double airbrake_deg) noexcept {
  const Index p = LocateUniform<4>(airbrake_deg, detail_axes::kLocateAirbrakeFour, 0.0, 0.05);
  return {p.i, p.f, ClampFrac(p.f)};
}

/// Position on shared axis 'spoiler_wheel'. Only LocateSpoilerWheel makes one and only the *At() tables on
/// this axis take one: handing a table the position of another axis does not compile.
struct SpoilerWheelIndex {
  int i;     ///< segment, 0 <= i <= 2
  double f;  ///< fraction along it, unclamped (each table applies its own extrapolation)
  double fc;  ///< f clamped to [0, 1]: clamped once here, read by every clamping table on the axis
};

// constexpr: a position at a fixed input (the take-off throttle) is worked out at compile time.
/// Prelookup of shared axis 'spoiler_wheel': Wheel-magnitude breakpoints of the spoiler estimates (Figures 48 and 49), the 10 deg dead band and then the ramp to 100 deg.
/// Figure 48, 49 (estimated); 4 breakpoints, unrolled search. Locate once, pass the position to every *At() table on this axis.
[[nodiscard]] constexpr SpoilerWheelIndex LocateSpoilerWheel(double wheel_deg) noexcept {
  const Index p = LocateUnrolled<4>(wheel_deg, detail_axes::kLocateSpoilerWheel);
  return {p.i, p.f, ClampFrac(p.f)};
}

/// Position on shared axis 'throttle_six'. Only LocateThrottleSix makes one and only the *At() tables on
/// this axis take one: handing a table the position of another axis does not compile.
struct ThrottleSixIndex {
  int i;     ///< segment, 0 <= i <= 4
  double f;  ///< fraction along it, unclamped (each table applies its own extrapolation)
  double fc;  ///< f clamped to [0, 1]: clamped once here, read by every clamping table on the axis
};

// constexpr: a position at a fixed input (the take-off throttle) is worked out at compile time.
/// Prelookup of shared axis 'throttle_six': Throttle breakpoints of the net-thrust estimate (Figure 31), 0 idle to 1 take-off every .2.
/// Figure 31 (estimated); 6 breakpoints, uniform search. Locate once, pass the position to every *At() table on this axis.
[[nodiscard]] constexpr ThrottleSixIndex LocateThrottleSix(double throttle) noexcept {
  const Index p = LocateUniform<6>(throttle, detail_axes::kLocateThrottleSix, 0.0, 5.0);
  return {p.i, p.f, ClampFrac(p.f)};
}

/// Position on shared axis 'flap_down_three'. Only LocateFlapDownThree makes one and only the *At() tables on
/// this axis take one: handing a table the position of another axis does not compile.
struct FlapDownThreeIndex {
  int i;     ///< segment, 0 <= i <= 1
  double f;  ///< fraction along it, unclamped (each table applies its own extrapolation)
  double fc;  ///< f clamped to [0, 1]: clamped once here, read by every clamping table on the axis
};

// constexpr: a position at a fixed input (the take-off throttle) is worked out at compile time.
/// Prelookup of shared axis 'flap_down_three': Flap angles of the flaps-down airbrake lift and drag estimates (Figures 9 and 12), 30 to 50 deg.
/// Figure 9, 12 (estimated); 3 breakpoints, uniform search. Locate once, pass the position to every *At() table on this axis.
[[nodiscard]] constexpr FlapDownThreeIndex LocateFlapDownThree(double flap_deg) noexcept {
  const Index p = LocateUniform<3>(flap_deg, detail_axes::kLocateFlapDownThree, 30.0, 0.1);
  return {p.i, p.f, ClampFrac(p.f)};
}

}  // namespace b720::tables::common
