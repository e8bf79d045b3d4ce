// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aircraft/domain.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/aircraft/domain.h"

namespace b720::tables {
namespace {

constexpr RegistryEntry kEntries[] = {
    {"domain_alpha_min", "constant", "b720::tables::aircraft::kDomainAlphaMinDeg", "deg", "estimated",
     "Section DEFINITION OF FLIGHT REGIME; Text item c (alpha 0 to 10 deg)", "tables/aircraft/domain.yaml", "Least angle of attack the model may reach in flight.",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kDomainAlphaMinDeg; }},
    {"domain_alpha_max", "constant", "b720::tables::aircraft::kDomainAlphaMaxDeg", "deg", "estimated",
     "Section DEFINITION OF FLIGHT REGIME; Text item c (alpha 0 to 10 deg)", "tables/aircraft/domain.yaml", "Largest angle of attack the model may reach in flight.",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kDomainAlphaMaxDeg; }},
    {"domain_beta_max", "constant", "b720::tables::aircraft::kDomainBetaMaxDeg", "deg", "estimated",
     "Section DEFINITION OF FLIGHT REGIME; Text item d (beta -15 to +15 deg)", "tables/aircraft/domain.yaml", "Largest sideslip (either side) the model may reach in flight.",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kDomainBetaMaxDeg; }},
    {"domain_airspeed_min", "constant", "b720::tables::aircraft::kDomainAirspeedMinKt", "kt", "estimated",
     "Section DEFINITION OF FLIGHT REGIME; Text item b (Mach .1 to .4)", "tables/aircraft/domain.yaml", "Least true airspeed the model may reach in flight (the ground roll has its own floor, rollout.yaml).",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kDomainAirspeedMinKt; }},
    {"domain_airspeed_max", "constant", "b720::tables::aircraft::kDomainAirspeedMaxKt", "kt", "estimated",
     "Section DEFINITION OF FLIGHT REGIME; Text item b (Mach .1 to .4)", "tables/aircraft/domain.yaml", "Largest true airspeed the model may reach in flight.",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kDomainAirspeedMaxKt; }},
    {"domain_load_factor_min", "constant", "b720::tables::aircraft::kDomainLoadFactorMin", "1", "estimated",
     "Section DEFINITION OF FLIGHT REGIME", "tables/aircraft/domain.yaml", "Least normal load factor the model may reach in flight (no gear in contact).",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kDomainLoadFactorMin; }},
    {"domain_load_factor_max", "constant", "b720::tables::aircraft::kDomainLoadFactorMax", "1", "estimated",
     "Section DEFINITION OF FLIGHT REGIME", "tables/aircraft/domain.yaml", "Largest normal load factor the model may reach in flight (no gear in contact).",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kDomainLoadFactorMax; }},
    {"domain_bank_max", "constant", "b720::tables::aircraft::kDomainBankMaxDeg", "deg", "estimated",
     "Section DEFINITION OF FLIGHT REGIME", "tables/aircraft/domain.yaml", "Largest bank (either side) the model may reach in flight.",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kDomainBankMaxDeg; }},
    {"domain_pitch_max", "constant", "b720::tables::aircraft::kDomainPitchMaxDeg", "deg", "estimated",
     "Section DEFINITION OF FLIGHT REGIME", "tables/aircraft/domain.yaml", "Largest pitch attitude (either sign) the model may reach in flight.",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kDomainPitchMaxDeg; }},
    {"domain_load_check_interval", "constant", "b720::tables::aircraft::kDomainLoadCheckIntervalS", "s", "estimated",
     "Section DEFINITION OF FLIGHT REGIME", "tables/aircraft/domain.yaml", "How often the load factor is checked against its bounds when nothing else has computed it (the check needs a full evaluation of the model).",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kDomainLoadCheckIntervalS; }},
};

}  // namespace

std::span<const RegistryEntry> AircraftDomainEntries() noexcept { return kEntries; }

}  // namespace b720::tables
