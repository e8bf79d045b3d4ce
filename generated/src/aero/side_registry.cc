// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aero/side.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/aero/side.h"

namespace b720::tables {
namespace {
constexpr RegistryInput kCySideslipIn[] = {
    {"c_l", "1", 0.0, 1.6},
    {"flap", "deg", 0.0, 50.0},
};
constexpr RegistryInput kCyRollRateIn[] = {
    {"c_l", "1", 0.0, 1.6},
    {"flap", "deg", 0.0, 50.0},
    {"mach", "1", 0.2, 0.4},
    {"h", "ft", 0.0, 20000.0},
};
constexpr RegistryInput kCyYawRateIn[] = {
    {"c_l", "1", 0.0, 1.6},
};
constexpr RegistryInput kCyWheelIn[] = {
    {"c_l", "1", 0.0, 1.6},
    {"flap", "deg", 0.0, 50.0},
};

constexpr RegistryEntry kEntries[] = {
    {"cy_sideslip", "table", "b720::tables::aero::CySideslip", "1/deg", "estimated",
     "Figure 22", "tables/aero/side.yaml", "Side-force derivative C_Y_beta (multiplies beta in deg) versus CL and flap angle.",
     std::span<const RegistryInput>(kCySideslipIn),
     [](const double* a) { return aero::CySideslip(a[0], a[1]); }},
    {"cy_roll_rate", "table", "b720::tables::aero::CyRollRate", "1/deg", "estimated",
     "Figure 23", "tables/aero/side.yaml", "Side force due to roll rate C_Y_phi-dot, per deg (used as (b/2V) C_Y_phi-dot phi-dot), versus CL, flap angle, Mach and altitude.",
     std::span<const RegistryInput>(kCyRollRateIn),
     [](const double* a) { return aero::CyRollRate(a[0], a[1], a[2], a[3]); }},
    {"cy_yaw_rate", "table", "b720::tables::aero::CyYawRate", "1/deg", "estimated",
     "Figure 24", "tables/aero/side.yaml", "Side force due to yaw rate C_Y_psi-dot, per deg (used as (b/2V) C_Y_psi-dot psi-dot), versus CL.",
     std::span<const RegistryInput>(kCyYawRateIn),
     [](const double* a) { return aero::CyYawRate(a[0]); }},
    {"cy_wheel", "table", "b720::tables::aero::CyWheel", "1/deg", "estimated",
     "Figure 25", "tables/aero/side.yaml", "Side force due to lateral control C_Y_dw, per deg of wheel, versus CL and flap angle.",
     std::span<const RegistryInput>(kCyWheelIn),
     [](const double* a) { return aero::CyWheel(a[0], a[1]); }},
    {"dcy_aileron", "constant", "b720::tables::aero::kDcyAileronPerDeg", "1/deg", "report",
     "Table 8; Section SIDE FORCE CHARACTERISTICS", "tables/aero/side.yaml", "Side force due to aileron, dC_Y_da: negligible over the flight regime.",
     std::span<const RegistryInput>(),
     [](const double*) { return aero::kDcyAileronPerDeg; }},
    {"cy_rudder", "constant", "b720::tables::aero::kCyRudderPerDeg", "1/deg", "report",
     "Table 8; Section SIDE FORCE CHARACTERISTICS; Text C_Ydr = .00394 over the flight regime of interest", "tables/aero/side.yaml", "Side force due to rudder C_Y_dr, per deg (positive rudder gives positive side force).",
     std::span<const RegistryInput>(),
     [](const double*) { return aero::kCyRudderPerDeg; }},
};

}  // namespace

std::span<const RegistryEntry> AeroSideEntries() noexcept { return kEntries; }

}  // namespace b720::tables
