// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aero/hinge.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/aero/hinge.h"

namespace b720::tables {
namespace {

constexpr RegistryEntry kEntries[] = {
    {"ch_elevator_alpha", "constant", "b720::tables::aero::kChElevatorAlphaPerDeg", "1/deg", "estimated",
     "Section HINGE MOMENT EQUATIONS", "tables/aero/hinge.yaml", "Elevator hinge moment due to angle of attack, C_he_alpha.",
     std::span<const RegistryInput>(),
     [](const double*) { return aero::kChElevatorAlphaPerDeg; }},
    {"ch_elevator_delta", "constant", "b720::tables::aero::kChElevatorDeltaPerDeg", "1/deg", "estimated",
     "Section HINGE MOMENT EQUATIONS", "tables/aero/hinge.yaml", "Elevator hinge moment due to elevator deflection, C_he_de.",
     std::span<const RegistryInput>(),
     [](const double*) { return aero::kChElevatorDeltaPerDeg; }},
    {"ch_elevator_tab", "constant", "b720::tables::aero::kChElevatorTabPerDeg", "1/deg", "estimated",
     "Section HINGE MOMENT EQUATIONS", "tables/aero/hinge.yaml", "Elevator hinge moment due to tab deflection (tab measured in the sense that drives the elevator the same way), C_he_dt.",
     std::span<const RegistryInput>(),
     [](const double*) { return aero::kChElevatorTabPerDeg; }},
    {"ch_elevator_rate", "constant", "b720::tables::aero::kChElevatorRateSPerDeg", "s/deg", "estimated",
     "Section HINGE MOMENT EQUATIONS", "tables/aero/hinge.yaml", "Elevator hinge moment due to elevator rate, C_he_de-dot.",
     std::span<const RegistryInput>(),
     [](const double*) { return aero::kChElevatorRateSPerDeg; }},
    {"ch_aileron_beta", "constant", "b720::tables::aero::kChAileronBetaPerDeg", "1/deg", "estimated",
     "Section HINGE MOMENT EQUATIONS", "tables/aero/hinge.yaml", "Aileron hinge moment due to sideslip, C_ha_beta.",
     std::span<const RegistryInput>(),
     [](const double*) { return aero::kChAileronBetaPerDeg; }},
    {"ch_aileron_roll_rate", "constant", "b720::tables::aero::kChAileronRollRateSPerDeg", "s/deg", "estimated",
     "Section HINGE MOMENT EQUATIONS", "tables/aero/hinge.yaml", "Aileron hinge moment due to roll rate, C_ha_p, per deg/s.",
     std::span<const RegistryInput>(),
     [](const double*) { return aero::kChAileronRollRateSPerDeg; }},
    {"ch_aileron_delta", "constant", "b720::tables::aero::kChAileronDeltaPerDeg", "1/deg", "estimated",
     "Section HINGE MOMENT EQUATIONS", "tables/aero/hinge.yaml", "Aileron hinge moment due to aileron deflection, C_ha_da.",
     std::span<const RegistryInput>(),
     [](const double*) { return aero::kChAileronDeltaPerDeg; }},
    {"ch_aileron_tab", "constant", "b720::tables::aero::kChAileronTabPerDeg", "1/deg", "estimated",
     "Section HINGE MOMENT EQUATIONS", "tables/aero/hinge.yaml", "Aileron hinge moment due to tab deflection, C_ha_dt.",
     std::span<const RegistryInput>(),
     [](const double*) { return aero::kChAileronTabPerDeg; }},
    {"ch_aileron_rate", "constant", "b720::tables::aero::kChAileronRateSPerDeg", "s/deg", "estimated",
     "Section HINGE MOMENT EQUATIONS", "tables/aero/hinge.yaml", "Aileron hinge moment due to aileron rate, C_ha_da-dot, per deg/s.",
     std::span<const RegistryInput>(),
     [](const double*) { return aero::kChAileronRateSPerDeg; }},
    {"ch_rudder_beta", "constant", "b720::tables::aero::kChRudderBetaPerDeg", "1/deg", "estimated",
     "Section HINGE MOMENT EQUATIONS", "tables/aero/hinge.yaml", "Rudder hinge moment due to sideslip, C_hr_beta (tab balancing mode only).",
     std::span<const RegistryInput>(),
     [](const double*) { return aero::kChRudderBetaPerDeg; }},
    {"ch_rudder_yaw_rate", "constant", "b720::tables::aero::kChRudderYawRateSPerDeg", "s/deg", "estimated",
     "Section HINGE MOMENT EQUATIONS", "tables/aero/hinge.yaml", "Rudder hinge moment due to yaw rate, C_hr_r, per deg/s.",
     std::span<const RegistryInput>(),
     [](const double*) { return aero::kChRudderYawRateSPerDeg; }},
    {"ch_rudder_delta", "constant", "b720::tables::aero::kChRudderDeltaPerDeg", "1/deg", "estimated",
     "Section HINGE MOMENT EQUATIONS", "tables/aero/hinge.yaml", "Rudder hinge moment due to rudder deflection, C_hr_dr.",
     std::span<const RegistryInput>(),
     [](const double*) { return aero::kChRudderDeltaPerDeg; }},
    {"ch_rudder_tab", "constant", "b720::tables::aero::kChRudderTabPerDeg", "1/deg", "estimated",
     "Section HINGE MOMENT EQUATIONS", "tables/aero/hinge.yaml", "Rudder hinge moment due to tab deflection, C_hr_dt.",
     std::span<const RegistryInput>(),
     [](const double*) { return aero::kChRudderTabPerDeg; }},
    {"ch_rudder_rate", "constant", "b720::tables::aero::kChRudderRateSPerDeg", "s/deg", "estimated",
     "Section HINGE MOMENT EQUATIONS", "tables/aero/hinge.yaml", "Rudder hinge moment due to rudder rate, C_hr_dr-dot, per deg/s.",
     std::span<const RegistryInput>(),
     [](const double*) { return aero::kChRudderRateSPerDeg; }},
};

}  // namespace

std::span<const RegistryEntry> AeroHingeEntries() noexcept { return kEntries; }

}  // namespace b720::tables
