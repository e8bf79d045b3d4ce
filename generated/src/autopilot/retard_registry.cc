// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/retard.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/autopilot/retard.h"

namespace b720::tables {
namespace {

constexpr RegistryEntry kEntries[] = {
    {"retard_height", "constant", "b720::tables::autopilot::kRetardHeightFt", "ft", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION", "tables/autopilot/retard.yaml", "Main-gear height (radio altimeter) at which the pilot retards the throttles (default of pilot.retard.height_ft).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kRetardHeightFt; }},
    {"retard_sink_min", "constant", "b720::tables::autopilot::kRetardSinkMinFps", "fps", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION", "tables/autopilot/retard.yaml", "Least sink rate the retard's time to the contact is figured from (time = height / sink).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kRetardSinkMinFps; }},
    {"retard_time_factor", "constant", "b720::tables::autopilot::kRetardTimeFactor", "1", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION", "tables/autopilot/retard.yaml", "The retard's time to idle as a multiple of height / sink at the retard.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kRetardTimeFactor; }},
};

}  // namespace

std::span<const RegistryEntry> AutopilotRetardEntries() noexcept { return kEntries; }

}  // namespace b720::tables
