// SPDX-License-Identifier: MIT
#pragma once

// The 720B continuous flight-regime model (report AIRCRAFT MODEL): assembles air data,
// aerodynamics, engines and configuration into the state derivative. See
// docs/equations.md for the equations and their sources.

#include "b720/model/environment.h"
#include "b720/state/state.h"

namespace b720::eom {

/// State derivative and outputs at (x, u). No heap allocation.
void Derivatives(const StateVector& x, const Controls& u, const Environment& env, const ModelOptions& opt,
                 StateVector* xdot, Outputs* y) noexcept;

/// Only the outputs that need no aerodynamics and no heading (air data, body velocities,
/// h_dot, gear height and its rate, ground-effect factor, surface positions), bit for bit as Derivatives gives
/// them; the other fields of `y` are left as they were. What a run's sensors, envelope
/// monitor and touchdown detector read every step, at a fraction of a full evaluation.
void SensorOutputs(const StateVector& x, const Controls& u, const Environment& env, const ModelOptions& opt, Outputs* y) noexcept;

/// The body velocity (y's u, v, w) rotated into NED at x's Euler angles, as this thread's last
/// SensorOutputs worked it out, when that was at the bits of x's three angles and gave y's
/// velocities (then it is what BodyToNed gives, bit for bit): true and `*v_ned_fps` set; false
/// otherwise.
[[nodiscard]] bool KeptAirVelocityNed(const StateVector& x, const Outputs& y, Vec3* v_ned_fps) noexcept;

/// Leading-edge flap position the flap lever schedules (extended whenever trailing-edge flaps are out).
[[nodiscard]] double ScheduledLeFlap(double flap_cmd_deg) noexcept;

}  // namespace b720::eom
