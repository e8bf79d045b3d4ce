// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aero/yaw.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/aero/yaw.h"

namespace b720::tables {
namespace {
constexpr RegistryInput kCnSideslipIn[] = {
    {"c_l", "1", 0.0, 1.6},
    {"flap", "deg", 0.0, 50.0},
    {"gear", "1", 0.0, 1.0},
};
constexpr RegistryInput kCnRollRateIn[] = {
    {"c_l", "1", 0.0, 1.6},
    {"flap", "deg", 0.0, 50.0},
};
constexpr RegistryInput kCnYawRateIn[] = {
    {"c_l", "1", 0.0, 1.6},
    {"flap", "deg", 0.0, 50.0},
};
constexpr RegistryInput kCnWheelIn[] = {
    {"c_l", "1", 0.0, 1.6},
    {"flap", "deg", 0.0, 50.0},
};

constexpr RegistryEntry kEntries[] = {
    {"cn_sideslip", "table", "b720::tables::aero::CnSideslip", "1/deg", "estimated",
     "Figure 26", "tables/aero/yaw.yaml", "Directional stability derivative C_n_beta (multiplies beta in deg) versus CL, flap angle and gear (0 up, 1 down).",
     std::span<const RegistryInput>(kCnSideslipIn),
     [](const double* a) { return aero::CnSideslip(a[0], a[1], a[2]); }},
    {"cn_sideslip_rate", "constant", "b720::tables::aero::kCnSideslipRatePerDeg", "1/deg", "report",
     "Table 9; Section YAWING MOMENT CHARACTERISTICS", "tables/aero/yaw.yaml", "Yaw due to sideslip rate C_n_beta-dot, per deg (used as (b/2V) C_n_beta-dot beta-dot).",
     std::span<const RegistryInput>(),
     [](const double*) { return aero::kCnSideslipRatePerDeg; }},
    {"cn_roll_rate", "table", "b720::tables::aero::CnRollRate", "1/deg", "estimated",
     "Figure 27", "tables/aero/yaw.yaml", "Yaw due to roll rate C_n_phi-dot, per deg (used as (b/2V) C_n_phi-dot phi-dot), versus CL and flap angle.",
     std::span<const RegistryInput>(kCnRollRateIn),
     [](const double* a) { return aero::CnRollRate(a[0], a[1]); }},
    {"cn_yaw_rate", "table", "b720::tables::aero::CnYawRate", "1/deg", "estimated",
     "Figure 28", "tables/aero/yaw.yaml", "Yaw damping C_n_psi-dot, per deg (used as (b/2V) C_n_psi-dot psi-dot), versus CL and flap angle.",
     std::span<const RegistryInput>(kCnYawRateIn),
     [](const double* a) { return aero::CnYawRate(a[0], a[1]); }},
    {"cn_rudder", "constant", "b720::tables::aero::kCnRudderPerDeg", "1/deg", "report",
     "Table 9; Section YAWING MOMENT CHARACTERISTICS", "tables/aero/yaw.yaml", "Yaw due to rudder C_n_dr, per deg (positive rudder yaws nose left).",
     std::span<const RegistryInput>(),
     [](const double*) { return aero::kCnRudderPerDeg; }},
    {"cn_wheel", "table", "b720::tables::aero::CnWheel", "1/deg", "estimated",
     "Figure 29", "tables/aero/yaw.yaml", "Yaw due to lateral control C_n_dw, per deg of wheel, versus CL and flap angle.",
     std::span<const RegistryInput>(kCnWheelIn),
     [](const double* a) { return aero::CnWheel(a[0], a[1]); }},
};

}  // namespace

std::span<const RegistryEntry> AeroYawEntries() noexcept { return kEntries; }

}  // namespace b720::tables
