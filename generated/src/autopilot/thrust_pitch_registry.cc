// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/thrust_pitch.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/autopilot/thrust_pitch.h"

namespace b720::tables {
namespace {

constexpr RegistryEntry kEntries[] = {
    {"thrust_pitch_compensation_scale", "constant", "b720::tables::autopilot::kThrustPitchCompensationScale", "1", "estimated",
     "Section FLARE MODE", "tables/autopilot/thrust_pitch.yaml", "Fraction of the thrust change's pitching moment (since FLARE engaged) the elevator feed-forward cancels (0 off).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kThrustPitchCompensationScale; }},
    {"thrust_pitch_speed_min", "constant", "b720::tables::autopilot::kThrustPitchSpeedMinKt", "kt", "estimated",
     "Table 6; Section PITCHING MOMENT CHARACTERISTICS", "tables/autopilot/thrust_pitch.yaml", "Least equivalent airspeed the compensation's moment coefficients are figured at.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kThrustPitchSpeedMinKt; }},
    {"thrust_pitch_fade", "constant", "b720::tables::autopilot::kThrustPitchFadeS", "s", "estimated",
     "Section FLARE MODE", "tables/autopilot/thrust_pitch.yaml", "Time over which the compensation, on leaving FLARE with the pitch channel on (a go-around), ramps from its last value to 0.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kThrustPitchFadeS; }},
};

}  // namespace

std::span<const RegistryEntry> AutopilotThrustPitchEntries() noexcept { return kEntries; }

}  // namespace b720::tables
