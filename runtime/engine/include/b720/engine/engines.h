// SPDX-License-Identifier: MIT
#pragma once

// Four JT3D engines (tables/engine/engine.yaml): commanded thrust from throttle, Mach and
// altitude, and first-order spool dynamics whose time constant depends on thrust level.

#include "b720/tables/common/axes.h"

namespace b720::engine {

/// Steady thrust [lbf] one engine settles to at this throttle (0 idle .. 1 take-off).
[[nodiscard]] double CommandedThrust(double throttle, double mach, double h_ft) noexcept;
/// The same with Mach and altitude already located on the shared axes (mach_table11, altitude_table11).
[[nodiscard]] double CommandedThrust(double throttle, tables::common::MachTable11Index mach, tables::common::AltitudeTable11Index h) noexcept;

/// d(thrust)/dt [lbf/s] toward the commanded thrust; `full_lbf` is CommandedThrust(1, M, h).
[[nodiscard]] double ThrustRate(double thrust_lbf, double commanded_lbf, double full_lbf) noexcept;

}  // namespace b720::engine
