// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/pilot_aid.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The scenario pilot's speed aid: the report's autopilot has no autothrottle and its pilot flies the throttles. This proportional-integral speed hold stands in for that pilot so scripted approaches hold their speeds. It is labelled as the pilot in every output and is not part of the 720B autopilot.

#include <cmath>

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::autopilot {

namespace detail_pilot_aid {
}  // namespace detail_pilot_aid

/// Throttle per knot of equivalent-airspeed error. [1/kt]
/// Section APPROACH AND LANDING MODE DESCRIPTION; Text descent and engine throttling back (estimated)
inline constexpr double kSpeedHoldGainPerKt = 0.02;

/// Throttle per knot-second of equivalent-airspeed error. [1/kt]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kSpeedHoldIntegralGainPerKt = 0.001;

/// Throttle per knot/s of equivalent-airspeed rate (anticipation). [1/kt]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kSpeedHoldRateGainPerKt = 0.05;

/// Fastest the scenario pilot moves the throttles. [1/s]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kThrottleRateLimitPerS = 0.25;

}  // namespace b720::tables::autopilot
