// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/controls/spoiler.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/controls/spoiler.h"

namespace b720::tables {
namespace {
constexpr RegistryInput kAirbrakeMaxDeflectionIn[] = {
    {"ve", "kt", 0.0, 400.0},
};
constexpr RegistryInput kSpoilerPerWheelIn[] = {
    {"wheel", "deg", 0.0, 100.0},
};
constexpr RegistryInput kSpoilerUpWingWithAirbrakeIn[] = {
    {"wheel", "deg", 0.0, 100.0},
    {"airbrake", "deg", 0.0, 60.0},
};
constexpr RegistryInput kSpoilerDownWingWithAirbrakeIn[] = {
    {"wheel", "deg", 0.0, 100.0},
    {"airbrake", "deg", 0.0, 60.0},
};
constexpr RegistryInput kOutboardAirbrakeFlapScheduleIn[] = {
    {"flap", "deg", 40.0, 50.0},
};

constexpr RegistryEntry kEntries[] = {
    {"spoiler_full_deflection_speed", "constant", "b720::tables::controls::kSpoilerFullDeflectionSpeedKt", "kt", "report",
     "Section LATERAL CONTROL SYSTEM; Text Maximum spoiler deflection may be obtained up to an equivalent airspeed of 200 knots", "tables/controls/spoiler.yaml", "Equivalent airspeed up to which full spoiler deflection is available.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kSpoilerFullDeflectionSpeedKt; }},
    {"airbrake_max_deflection", "table", "b720::tables::controls::AirbrakeMaxDeflection", "deg", "estimated",
     "Figure 3, 47", "tables/controls/spoiler.yaml", "Maximum spoiler / airbrake deflection versus equivalent airspeed (hydraulic blow-down).",
     std::span<const RegistryInput>(kAirbrakeMaxDeflectionIn),
     [](const double* a) { return controls::AirbrakeMaxDeflection(a[0]); }},
    {"spoiler_per_wheel", "table", "b720::tables::controls::SpoilerPerWheel", "deg", "estimated",
     "Figure 48", "tables/controls/spoiler.yaml", "Lateral spoiler deflection on the up-going wing versus wheel magnitude (speed brakes stowed).",
     std::span<const RegistryInput>(kSpoilerPerWheelIn),
     [](const double* a) { return controls::SpoilerPerWheel(a[0]); }},
    {"spoiler_up_wing_with_airbrake", "table", "b720::tables::controls::SpoilerUpWingWithAirbrake", "deg", "estimated",
     "Figure 49", "tables/controls/spoiler.yaml", "Spoiler deflection on the up-going wing versus wheel magnitude and speed-brake angle.",
     std::span<const RegistryInput>(kSpoilerUpWingWithAirbrakeIn),
     [](const double* a) { return controls::SpoilerUpWingWithAirbrake(a[0], a[1]); }},
    {"spoiler_down_wing_with_airbrake", "table", "b720::tables::controls::SpoilerDownWingWithAirbrake", "deg", "estimated",
     "Figure 49", "tables/controls/spoiler.yaml", "Spoiler deflection on the down-going wing versus wheel magnitude and speed-brake angle.",
     std::span<const RegistryInput>(kSpoilerDownWingWithAirbrakeIn),
     [](const double* a) { return controls::SpoilerDownWingWithAirbrake(a[0], a[1]); }},
    {"outboard_airbrake_flap_schedule", "table", "b720::tables::controls::OutboardAirbrakeFlapSchedule", "deg", "report",
     "Section LATERAL CONTROL SYSTEM; Text outboard airbrakes are deflected 7 deg when the flaps move from 40 to 50 deg", "tables/controls/spoiler.yaml", "Outboard airbrake deflection forced by the flap cam as flaps move from 40 to 50 deg.",
     std::span<const RegistryInput>(kOutboardAirbrakeFlapScheduleIn),
     [](const double* a) { return controls::OutboardAirbrakeFlapSchedule(a[0]); }},
    {"airbrake_max", "constant", "b720::tables::controls::kAirbrakeMaxDeg", "deg", "report",
     "Section DEFINITION OF FLIGHT REGIME; Text Speed brakes 0 to 60 deg", "tables/controls/spoiler.yaml", "Speed-brake deflection limit.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kAirbrakeMaxDeg; }},
};

}  // namespace

std::span<const RegistryEntry> ControlsSpoilerEntries() noexcept { return kEntries; }

}  // namespace b720::tables
