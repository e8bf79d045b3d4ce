// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aero/drag.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/aero/drag.h"

namespace b720::tables {
namespace {
constexpr RegistryInput kCdBasicIn[] = {
    {"c_l", "1", 0.0, 1.8},
    {"flap", "deg", 0.0, 50.0},
    {"le_flap", "1", 0.0, 1.0},
};
constexpr RegistryInput kDcdGroundEffectBarIn[] = {
    {"c_l", "1", 0.0, 1.8},
    {"flap", "deg", 0.0, 50.0},
};
constexpr RegistryInput kDcdAirbrakeFlapsUpIn[] = {
    {"airbrake", "deg", 0.0, 60.0},
    {"c_l", "1", 0.0, 0.8},
};
constexpr RegistryInput kDcdAirbrakeFlapsDownIn[] = {
    {"airbrake", "deg", 0.0, 60.0},
    {"flap", "deg", 30.0, 50.0},
};
constexpr RegistryInput kDcdSideslipIn[] = {
    {"beta", "deg", -20.0, 20.0},
    {"rudder", "deg", 0.0, 25.0},
};

constexpr RegistryEntry kEntries[] = {
    {"cd_basic", "table", "b720::tables::aero::CdBasic", "1", "estimated",
     "Figure 10", "tables/aero/drag.yaml", "Basic drag coefficient C_D0 versus lift coefficient, trailing-edge flap angle and leading-edge flap (0 retracted, 1 extended).",
     std::span<const RegistryInput>(kCdBasicIn),
     [](const double* a) { return aero::CdBasic(a[0], a[1], a[2]); }},
    {"dcd_mach", "constant", "b720::tables::aero::kDcdMach", "1", "report",
     "Table 5; Text This effect is negligible over the flight regime of interest", "tables/aero/drag.yaml", "Drag increment due to Mach number, dC_DM: negligible over the flight regime.",
     std::span<const RegistryInput>(),
     [](const double*) { return aero::kDcdMach; }},
    {"dcd_ground_effect_bar", "table", "b720::tables::aero::DcdGroundEffectBar", "1", "estimated",
     "Figure 11", "tables/aero/drag.yaml", "Drag increment in ground effect at K = 1, dC_DGE-bar (the model multiplies it by K).",
     std::span<const RegistryInput>(kDcdGroundEffectBarIn),
     [](const double* a) { return aero::DcdGroundEffectBar(a[0], a[1]); }},
    {"dcd_airbrake_flaps_up", "table", "b720::tables::aero::DcdAirbrakeFlapsUp", "1", "report",
     "Table 13", "tables/aero/drag.yaml", "Drag increment of either airbrake, flaps up (double for inboard and outboard at the same angle).",
     std::span<const RegistryInput>(kDcdAirbrakeFlapsUpIn),
     [](const double* a) { return aero::DcdAirbrakeFlapsUp(a[0], a[1]); }},
    {"dcd_airbrake_flaps_down", "table", "b720::tables::aero::DcdAirbrakeFlapsDown", "1", "estimated",
     "Figure 12", "tables/aero/drag.yaml", "Drag increment of either airbrake with flaps down (double for both at the same angle).",
     std::span<const RegistryInput>(kDcdAirbrakeFlapsDownIn),
     [](const double* a) { return aero::DcdAirbrakeFlapsDown(a[0], a[1]); }},
    {"dcd_gear", "constant", "b720::tables::aero::kDcdGear", "1", "report",
     "Table 5; Text dC_DG = .0221 for the flight regime of interest", "tables/aero/drag.yaml", "Drag increment of the extended landing gear, dC_DG.",
     std::span<const RegistryInput>(),
     [](const double*) { return aero::kDcdGear; }},
    {"dcd_sideslip", "table", "b720::tables::aero::DcdSideslip", "1", "report",
     "Table 14", "tables/aero/drag.yaml", "Drag increment due to sideslip and rudder, dC_D_beta.",
     std::span<const RegistryInput>(kDcdSideslipIn),
     [](const double* a) { return aero::DcdSideslip(a[0], a[1]); }},
};

}  // namespace

std::span<const RegistryEntry> AeroDragEntries() noexcept { return kEntries; }

}  // namespace b720::tables
