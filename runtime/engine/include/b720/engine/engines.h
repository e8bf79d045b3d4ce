// SPDX-License-Identifier: MIT
#pragma once

// Four JT3D engines (tables/engine/engine.yaml): commanded thrust from throttle, Mach and
// altitude, and first-order spool dynamics whose time constant depends on thrust level.

#include "b720/tables/common/axes.h"
#include "b720/tables/engine/engine.h"

namespace b720::engine {

/// Steady thrust [lbf] one engine settles to at this throttle (0 idle .. 1 take-off).
[[nodiscard]] double CommandedThrust(double throttle, double mach, double h_ft) noexcept;
/// The same with Mach and altitude already located on the shared axes (mach_table11, altitude_table11).
[[nodiscard]] double CommandedThrust(double throttle, tables::common::MachTable11Index mach, tables::common::AltitudeTable11Index h) noexcept;

/// CommandedThrust(1, M, h), with the take-off throttle's position on its axis worked out at
/// compile time (the same position, so the same bits).
/// Inline (the model's every evaluation): out of line its two 24-byte positions go through memory.
[[nodiscard]] inline double FullThrust(tables::common::MachTable11Index mach, tables::common::AltitudeTable11Index h) noexcept {
  constexpr tables::common::ThrottleSixIndex kFull = tables::common::LocateThrottleSix(1.0);
  return tables::engine::EngineThrustAt(kFull, mach, h);
}

/// d(thrust)/dt [lbf/s] toward the commanded thrust; `full_lbf` is CommandedThrust(1, M, h).
[[nodiscard]] double ThrustRate(double thrust_lbf, double commanded_lbf, double full_lbf) noexcept;

}  // namespace b720::engine
