// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/pilot_aid.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/autopilot/pilot_aid.h"

namespace b720::tables {
namespace {

constexpr RegistryEntry kEntries[] = {
    {"speed_hold_gain", "constant", "b720::tables::autopilot::kSpeedHoldGainPerKt", "1/kt", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION; Text descent and engine throttling back", "tables/autopilot/pilot_aid.yaml", "Throttle per knot of equivalent-airspeed error.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kSpeedHoldGainPerKt; }},
    {"speed_hold_integral_gain", "constant", "b720::tables::autopilot::kSpeedHoldIntegralGainPerKt", "1/kt", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION", "tables/autopilot/pilot_aid.yaml", "Throttle per knot-second of equivalent-airspeed error.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kSpeedHoldIntegralGainPerKt; }},
    {"speed_hold_rate_gain", "constant", "b720::tables::autopilot::kSpeedHoldRateGainPerKt", "1/kt", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION", "tables/autopilot/pilot_aid.yaml", "Throttle per knot/s of equivalent-airspeed rate (anticipation).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kSpeedHoldRateGainPerKt; }},
    {"throttle_rate_limit", "constant", "b720::tables::autopilot::kThrottleRateLimitPerS", "1/s", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION", "tables/autopilot/pilot_aid.yaml", "Fastest the scenario pilot moves the throttles.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kThrottleRateLimitPerS; }},
};

}  // namespace

std::span<const RegistryEntry> AutopilotPilotAidEntries() noexcept { return kEntries; }

}  // namespace b720::tables
