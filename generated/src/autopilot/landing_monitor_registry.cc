// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/landing_monitor.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/autopilot/landing_monitor.h"

namespace b720::tables {
namespace {

constexpr RegistryEntry kEntries[] = {
    {"landing_monitor_ceiling_height", "constant", "b720::tables::autopilot::kLandingMonitorCeilingHeightFt", "ft", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION", "tables/autopilot/landing_monitor.yaml", "Radio height below which the landing monitor judges the approach.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kLandingMonitorCeilingHeightFt; }},
    {"landing_commit_height", "constant", "b720::tables::autopilot::kLandingCommitHeightFt", "ft", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION", "tables/autopilot/landing_monitor.yaml", "Radio height below which the landing is committed (no monitor asks for a go-around).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kLandingCommitHeightFt; }},
    {"landing_monitor_glidepath_floor_height", "constant", "b720::tables::autopilot::kLandingMonitorGlidepathFloorHeightFt", "ft", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION", "tables/autopilot/landing_monitor.yaml", "Radio height below which the glide-path deviation is no longer judged (the flare owns the path).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kLandingMonitorGlidepathFloorHeightFt; }},
    {"landing_monitor_glidepath_deviation", "constant", "b720::tables::autopilot::kLandingMonitorGlidepathDeviationFt", "ft", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION", "tables/autopilot/landing_monitor.yaml", "Glide-path deviation (above or below, feet at the aircraft) beyond which the approach goes around.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kLandingMonitorGlidepathDeviationFt; }},
    {"landing_monitor_sink", "constant", "b720::tables::autopilot::kLandingMonitorSinkFps", "fps", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION", "tables/autopilot/landing_monitor.yaml", "Sink rate beyond which the approach goes around.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kLandingMonitorSinkFps; }},
    {"landing_monitor_bank", "constant", "b720::tables::autopilot::kLandingMonitorBankDeg", "deg", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION", "tables/autopilot/landing_monitor.yaml", "Bank beyond which the approach goes around.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kLandingMonitorBankDeg; }},
    {"landing_monitor_lateral", "constant", "b720::tables::autopilot::kLandingMonitorLateralFt", "ft", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION", "tables/autopilot/landing_monitor.yaml", "Lateral offset from the centreline (from the localizer's error and range) beyond which the approach goes around.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kLandingMonitorLateralFt; }},
    {"landing_monitor_alpha_excess", "constant", "b720::tables::autopilot::kLandingMonitorAlphaExcessDeg", "deg", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION", "tables/autopilot/landing_monitor.yaml", "Angle of attack above the stall warning's beyond which the approach goes around.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kLandingMonitorAlphaExcessDeg; }},
    {"landing_monitor_persistence", "constant", "b720::tables::autopilot::kLandingMonitorPersistenceS", "s", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION", "tables/autopilot/landing_monitor.yaml", "Time a limit must be exceeded before the monitor asks for the go-around.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kLandingMonitorPersistenceS; }},
    {"landing_monitor_glidepath_persistence", "constant", "b720::tables::autopilot::kLandingMonitorGlidepathPersistenceS", "s", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION", "tables/autopilot/landing_monitor.yaml", "Time the glide-path deviation must exceed its limit before the monitor asks for the go-around.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kLandingMonitorGlidepathPersistenceS; }},
    {"landing_monitor_tailwind", "constant", "b720::tables::autopilot::kLandingMonitorTailwindKt", "kt", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION", "tables/autopilot/landing_monitor.yaml", "Tailwind (the ground speed less the true airspeed) beyond which the approach goes around.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kLandingMonitorTailwindKt; }},
    {"landing_monitor_tailwind_filter", "constant", "b720::tables::autopilot::kLandingMonitorTailwindFilterS", "s", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION", "tables/autopilot/landing_monitor.yaml", "Time constant of the first-order low-pass the tailwind (ground speed less true airspeed) passes before the monitor judges it.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kLandingMonitorTailwindFilterS; }},
    {"landing_monitor_tailwind_persistence", "constant", "b720::tables::autopilot::kLandingMonitorTailwindPersistenceS", "s", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION", "tables/autopilot/landing_monitor.yaml", "Time the tailwind must exceed its limit before the monitor asks for the go-around.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kLandingMonitorTailwindPersistenceS; }},
};

}  // namespace

std::span<const RegistryEntry> AutopilotLandingMonitorEntries() noexcept { return kEntries; }

}  // namespace b720::tables
