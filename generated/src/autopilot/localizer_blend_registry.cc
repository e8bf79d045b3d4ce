// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/localizer_blend.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/autopilot/localizer_blend.h"

namespace b720::tables {
namespace {

constexpr RegistryEntry kEntries[] = {
    {"localizer_blend_time_constant", "constant", "b720::tables::autopilot::kLocalizerBlendTimeConstantS", "s", "estimated",
     "Section LOCALIZER; Text no rate or inertial term given", "tables/autopilot/localizer_blend.yaml", "Time constant of the complementary filter (critically damped, second order) between the beam's offset and the inertial cross-track speed.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kLocalizerBlendTimeConstantS; }},
    {"localizer_blend_top_height", "constant", "b720::tables::autopilot::kLocalizerBlendTopHeightFt", "ft", "estimated",
     "Section LOCALIZER; Text no rate or inertial term given", "tables/autopilot/localizer_blend.yaml", "Main-gear height above which the localizer law takes the beam's error alone (the blend fades in below it).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kLocalizerBlendTopHeightFt; }},
    {"localizer_blend_bottom_height", "constant", "b720::tables::autopilot::kLocalizerBlendBottomHeightFt", "ft", "estimated",
     "Section LOCALIZER; Text no rate or inertial term given", "tables/autopilot/localizer_blend.yaml", "Main-gear height below which the localizer law takes the blend alone.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kLocalizerBlendBottomHeightFt; }},
    {"localizer_blend_convergence", "constant", "b720::tables::autopilot::kLocalizerBlendConvergenceS", "s", "estimated",
     "Section LOCALIZER; Text no rate or inertial term given", "tables/autopilot/localizer_blend.yaml", "Time over which the flare's rudder path asks the offset from the centreline to be flown off (the cross-track speed wanted is the offset over it).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kLocalizerBlendConvergenceS; }},
    {"localizer_blend_rudder_track_gain", "constant", "b720::tables::autopilot::kLocalizerBlendRudderTrackGain", "1", "estimated",
     "Section LOCALIZER; Text no rate or inertial term given", "tables/autopilot/localizer_blend.yaml", "Heading held per degree of track wanted (the flare's rudder path; the track follows the heading through the side force).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kLocalizerBlendRudderTrackGain; }},
    {"localizer_blend_heading_limit", "constant", "b720::tables::autopilot::kLocalizerBlendHeadingLimitDeg", "deg", "estimated",
     "Section LOCALIZER; Text no rate or inertial term given", "tables/autopilot/localizer_blend.yaml", "Largest move of the flare's heading hold from the flare-entry heading by the rudder path.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kLocalizerBlendHeadingLimitDeg; }},
    {"localizer_blend_heading_rate", "constant", "b720::tables::autopilot::kLocalizerBlendHeadingRateDegps", "degps", "estimated",
     "Section LOCALIZER; Text no rate or inertial term given", "tables/autopilot/localizer_blend.yaml", "Rate at which the flare's heading-hold offset moves toward the rudder path's.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kLocalizerBlendHeadingRateDegps; }},
};

}  // namespace

std::span<const RegistryEntry> AutopilotLocalizerBlendEntries() noexcept { return kEntries; }

}  // namespace b720::tables
