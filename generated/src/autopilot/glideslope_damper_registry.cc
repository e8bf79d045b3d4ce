// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/glideslope_damper.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/autopilot/glideslope_damper.h"

namespace b720::tables {
namespace {

constexpr RegistryEntry kEntries[] = {
    {"glideslope_damper_gain", "constant", "b720::tables::autopilot::kGlideslopeDamperGainDegPerFps", "deg/fps", "estimated",
     "Section GLIDE SLOPE TRACK MODE; Text no rate term given", "tables/autopilot/glideslope_damper.yaml", "Pitch command per ft/s of the blended rate at which the aircraft goes below the glide path (+ pitch up while sinking through it).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kGlideslopeDamperGainDegPerFps; }},
    {"glideslope_damper_washout", "constant", "b720::tables::autopilot::kGlideslopeDamperWashoutS", "s", "estimated",
     "Section GLIDE SLOPE TRACK MODE; Text no rate term given", "tables/autopilot/glideslope_damper.yaml", "Time constant of the washout on the inertial rate below the path (only its faster part reaches the pitch command).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kGlideslopeDamperWashoutS; }},
};

}  // namespace

std::span<const RegistryEntry> AutopilotGlideslopeDamperEntries() noexcept { return kEntries; }

}  // namespace b720::tables
