// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/controls/spoiler.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Spoilers as lateral control and as airbrakes (report LATERAL CONTROL SYSTEM, Figures 3, 47-49).

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/common/axes.h"
#include "b720/tables/controls/spoiler_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::controls {

namespace detail_spoiler {
inline constexpr double kAirbrakeMaxDeflectionAxis0[6] = {0.0, 200.0, 250.0, 300.0, 350.0, 400.0};
inline constexpr double kAirbrakeMaxDeflectionData[6] = {
    60.0, 60.0, 38.4, 26.6667, 19.5918, 15.0,
};
inline constexpr double kSpoilerPerWheelData[4] = {
    0.0, 0.0, 17.7778, 40.0,
};
inline constexpr double kSpoilerUpWingWithAirbrakeData[16] = {
    0.0, 20.0, 40.0, 60.0,
    0.0, 20.0, 40.0, 60.0,
    17.7778, 37.7778, 57.7778, 60.0,
    40.0, 60.0, 60.0, 60.0,
};
inline constexpr double kSpoilerDownWingWithAirbrakeData[16] = {
    0.0, 20.0, 40.0, 60.0,
    0.0, 20.0, 40.0, 60.0,
    0.0, 2.22222, 22.2222, 42.2222,
    0.0, 0.0, 0.0, 20.0,
};
inline constexpr double kOutboardAirbrakeFlapScheduleAxis0[2] = {40.0, 50.0};
inline constexpr double kOutboardAirbrakeFlapScheduleData[2] = {
    0.0, 7.0,
};
}  // namespace detail_spoiler

/// Maximum spoiler / airbrake deflection versus equivalent airspeed (hydraulic blow-down).
/// Figure 3, 47 (estimated)
/// @param ve_kt [0.0, 400.0] kt, clamped outside
/// @return deflection_max_deg [deg]
/// 6 breakpoints, linear, clamp; ve: unrolled search
[[nodiscard]] inline double AirbrakeMaxDeflection(double ve_kt) noexcept {
  const Index p0 = LocateUnrolled<6>(ve_kt, detail_spoiler::kAirbrakeMaxDeflectionAxis0);
  const double f0 = ClampFrac(p0.f);
  const double* d = detail_spoiler::kAirbrakeMaxDeflectionData + p0.i;
  return Lerp(f0, d[0], d[1]);
}

/// Lateral spoiler deflection on the up-going wing versus wheel magnitude (speed brakes stowed).
/// Figure 48 (estimated)
/// @param wheel_deg [0.0, 100.0] deg, clamped outside
/// @return spoiler_deg [deg]
/// 4 breakpoints, linear, clamp; wheel: shared prelookup spoiler_wheel
[[nodiscard]] inline double SpoilerPerWheelAt(b720::tables::common::SpoilerWheelIndex wheel) noexcept {
  const double f0 = wheel.fc;
  const double* d = detail_spoiler::kSpoilerPerWheelData + wheel.i;
  return Lerp(f0, d[0], d[1]);
}

/// SpoilerPerWheel at raw inputs (locates its shared axes itself).
[[nodiscard]] inline double SpoilerPerWheel(double wheel_deg) noexcept {
  return SpoilerPerWheelAt(b720::tables::common::LocateSpoilerWheel(wheel_deg));
}

/// Spoiler deflection on the up-going wing versus wheel magnitude and speed-brake angle.
/// Figure 49 (estimated)
/// @param wheel_deg [0.0, 100.0] deg, clamped outside
/// @param airbrake_deg [0.0, 60.0] deg, clamped outside
/// @return spoiler_deg [deg]
/// 4 x 4 breakpoints, bilinear, clamp / clamp; wheel: shared prelookup spoiler_wheel, airbrake: shared prelookup airbrake_four
[[nodiscard]] inline double SpoilerUpWingWithAirbrakeAt(b720::tables::common::SpoilerWheelIndex wheel, b720::tables::common::AirbrakeFourIndex airbrake) noexcept {
  const double f0 = wheel.fc;
  const double f1 = airbrake.fc;
  const double* d = detail_spoiler::kSpoilerUpWingWithAirbrakeData + wheel.i * 4 + airbrake.i;
  return Lerp(f0, Lerp(f1, d[0], d[1]), Lerp(f1, d[4], d[5]));
}

/// SpoilerUpWingWithAirbrake at raw inputs (locates its shared axes itself).
[[nodiscard]] inline double SpoilerUpWingWithAirbrake(double wheel_deg, double airbrake_deg) noexcept {
  return SpoilerUpWingWithAirbrakeAt(b720::tables::common::LocateSpoilerWheel(wheel_deg), b720::tables::common::LocateAirbrakeFour(airbrake_deg));
}

/// Spoiler deflection on the down-going wing versus wheel magnitude and speed-brake angle.
/// Figure 49 (estimated)
/// @param wheel_deg [0.0, 100.0] deg, clamped outside
/// @param airbrake_deg [0.0, 60.0] deg, clamped outside
/// @return spoiler_deg [deg]
/// 4 x 4 breakpoints, bilinear, clamp / clamp; wheel: shared prelookup spoiler_wheel, airbrake: shared prelookup airbrake_four
[[nodiscard]] inline double SpoilerDownWingWithAirbrakeAt(b720::tables::common::SpoilerWheelIndex wheel, b720::tables::common::AirbrakeFourIndex airbrake) noexcept {
  const double f0 = wheel.fc;
  const double f1 = airbrake.fc;
  const double* d = detail_spoiler::kSpoilerDownWingWithAirbrakeData + wheel.i * 4 + airbrake.i;
  return Lerp(f0, Lerp(f1, d[0], d[1]), Lerp(f1, d[4], d[5]));
}

/// SpoilerDownWingWithAirbrake at raw inputs (locates its shared axes itself).
[[nodiscard]] inline double SpoilerDownWingWithAirbrake(double wheel_deg, double airbrake_deg) noexcept {
  return SpoilerDownWingWithAirbrakeAt(b720::tables::common::LocateSpoilerWheel(wheel_deg), b720::tables::common::LocateAirbrakeFour(airbrake_deg));
}

/// Outboard airbrake deflection forced by the flap cam as flaps move from 40 to 50 deg.
/// Section LATERAL CONTROL SYSTEM; Text outboard airbrakes are deflected 7 deg when the flaps move from 40 to 50 deg (report)
/// @param flap_deg [40.0, 50.0] deg, clamped outside
/// @return airbrake_deg [deg]
/// 2 breakpoints, linear, clamp; flap: uniform search
[[nodiscard]] inline double OutboardAirbrakeFlapSchedule(double flap_deg) noexcept {
  const Index p0 = LocateUniform<2>(flap_deg, detail_spoiler::kOutboardAirbrakeFlapScheduleAxis0, 40.0, 0.1);
  const double f0 = ClampFrac(p0.f);
  const double* d = detail_spoiler::kOutboardAirbrakeFlapScheduleData + p0.i;
  return Lerp(f0, d[0], d[1]);
}

}  // namespace b720::tables::controls
