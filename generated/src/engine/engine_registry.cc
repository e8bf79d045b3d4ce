// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/engine/engine.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/engine/engine.h"

namespace b720::tables {
namespace {
constexpr RegistryInput kEngineThrustIn[] = {
    {"throttle", "1", 0.0, 1.0},
    {"mach", "1", 0.0, 0.4},
    {"h", "ft", 0.0, 20000.0},
};
constexpr RegistryInput kEngineEprIn[] = {
    {"thrust_fraction", "1", 0.0, 1.0},
};
constexpr RegistryInput kEngineN2In[] = {
    {"thrust_fraction", "1", 0.0, 1.0},
};
constexpr RegistryInput kEngineN1In[] = {
    {"thrust_fraction", "1", 0.0, 1.0},
};
constexpr RegistryInput kEngineEgtIn[] = {
    {"thrust_fraction", "1", 0.0, 1.0},
};
constexpr RegistryInput kEngineFuelFlowIn[] = {
    {"thrust", "lbf", 0.0, 17000.0},
    {"mach", "1", 0.0, 0.4},
};
constexpr RegistryInput kEngineSpoolTimeConstantIn[] = {
    {"thrust_fraction", "1", 0.0, 1.0},
};

constexpr RegistryEntry kEntries[] = {
    {"engine_thrust", "table", "b720::tables::engine::EngineThrust", "lbf", "estimated",
     "Figure 31", "tables/engine/engine.yaml", "Net thrust per engine versus throttle (0 idle, 1 take-off), Mach and altitude.",
     std::span<const RegistryInput>(kEngineThrustIn),
     [](const double* a) { return engine::EngineThrust(a[0], a[1], a[2]); }},
    {"engine_epr", "table", "b720::tables::engine::EngineEpr", "1", "estimated",
     "Figure 32", "tables/engine/engine.yaml", "Engine pressure ratio versus thrust fraction of the take-off thrust available at the flight condition.",
     std::span<const RegistryInput>(kEngineEprIn),
     [](const double* a) { return engine::EngineEpr(a[0]); }},
    {"engine_n2", "table", "b720::tables::engine::EngineN2", "pct", "estimated",
     "Figure 33", "tables/engine/engine.yaml", "High-pressure rotor speed N2 versus thrust fraction.",
     std::span<const RegistryInput>(kEngineN2In),
     [](const double* a) { return engine::EngineN2(a[0]); }},
    {"engine_n1", "table", "b720::tables::engine::EngineN1", "pct", "estimated",
     "Figure 34", "tables/engine/engine.yaml", "Low-pressure rotor speed N1 versus thrust fraction.",
     std::span<const RegistryInput>(kEngineN1In),
     [](const double* a) { return engine::EngineN1(a[0]); }},
    {"engine_egt", "table", "b720::tables::engine::EngineEgt", "degR", "estimated",
     "Figure 35", "tables/engine/engine.yaml", "Exhaust gas temperature versus thrust fraction.",
     std::span<const RegistryInput>(kEngineEgtIn),
     [](const double* a) { return engine::EngineEgt(a[0]); }},
    {"engine_fuel_flow", "table", "b720::tables::engine::EngineFuelFlow", "lbph", "estimated",
     "Figure 36", "tables/engine/engine.yaml", "Fuel flow per engine versus net thrust and Mach.",
     std::span<const RegistryInput>(kEngineFuelFlowIn),
     [](const double* a) { return engine::EngineFuelFlow(a[0], a[1]); }},
    {"engine_spool_time_constant", "table", "b720::tables::engine::EngineSpoolTimeConstant", "s", "estimated",
     "Figure 30", "tables/engine/engine.yaml", "First-order thrust time constant versus thrust fraction (spool-up is slow from idle).",
     std::span<const RegistryInput>(kEngineSpoolTimeConstantIn),
     [](const double* a) { return engine::EngineSpoolTimeConstant(a[0]); }},
    {"engine_max_continuous", "constant", "b720::tables::engine::kEngineMaxContinuousLbf", "lbf", "estimated",
     "Figure 31", "tables/engine/engine.yaml", "Maximum continuous thrust, sea-level static, per engine.",
     std::span<const RegistryInput>(),
     [](const double*) { return engine::kEngineMaxContinuousLbf; }},
    {"engine_takeoff_thrust", "constant", "b720::tables::engine::kEngineTakeoffThrustLbf", "lbf", "estimated",
     "Figure 31", "tables/engine/engine.yaml", "Take-off thrust, sea-level static, per engine (dry).",
     std::span<const RegistryInput>(),
     [](const double*) { return engine::kEngineTakeoffThrustLbf; }},
};

}  // namespace

std::span<const RegistryEntry> EngineEngineEntries() noexcept { return kEntries; }

}  // namespace b720::tables
