// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aero/roll.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/aero/roll.h"

namespace b720::tables {
namespace {
constexpr RegistryInput kClSideslipIn[] = {
    {"beta", "deg", -20.0, 20.0},
    {"c_l", "1", 0.0, 1.6},
    {"flap", "deg", 0.0, 50.0},
};
constexpr RegistryInput kClRollRateIn[] = {
    {"ve", "kt", 60.0, 400.0},
};
constexpr RegistryInput kClYawRateIn[] = {
    {"c_l", "1", 0.0, 2.0},
    {"flap", "deg", 0.0, 50.0},
};
constexpr RegistryInput kDclSpoilerBarIn[] = {
    {"spoiler", "deg", 0.0, 40.0},
    {"flap", "deg", 0.0, 50.0},
};
constexpr RegistryInput kSpoilerAeroelasticRatioIn[] = {
    {"ve", "kt", 100.0, 400.0},
    {"h", "ft", 0.0, 20000.0},
};
constexpr RegistryInput kClAileronInboardIn[] = {
    {"c_l", "1", 0.0, 1.2},
    {"flap", "deg", 0.0, 50.0},
};
constexpr RegistryInput kAileronAeroelasticInboardIn[] = {
    {"ve", "kt", 60.0, 400.0},
};
constexpr RegistryInput kClAileronOutboardIn[] = {
    {"c_l", "1", 0.0, 1.75},
};
constexpr RegistryInput kAileronAeroelasticOutboardIn[] = {
    {"ve", "kt", 60.0, 400.0},
};
constexpr RegistryInput kAileronOutboardRatioIn[] = {
    {"flap", "deg", 0.0, 50.0},
};
constexpr RegistryInput kClRudderIn[] = {
    {"flap", "deg", 0.0, 50.0},
    {"c_l", "1", 0.0, 2.0},
};

constexpr RegistryEntry kEntries[] = {
    {"cl_sideslip", "table", "b720::tables::aero::ClSideslip", "1", "estimated",
     "Figure 17", "tables/aero/roll.yaml", "Rolling-moment coefficient due to sideslip (the contribution itself, not a slope) versus beta, CL and flap angle.",
     std::span<const RegistryInput>(kClSideslipIn),
     [](const double* a) { return aero::ClSideslip(a[0], a[1], a[2]); }},
    {"cl_roll_rate", "formula", "b720::tables::aero::ClRollRate", "1/deg", "report",
     "Table 7; Section ROLLING MOMENT CHARACTERISTICS", "tables/aero/roll.yaml", "Roll damping C_l_phi-dot = (.000372 Ve - .436)/57.3 per deg (used as (b/2V) C_l_phi-dot phi-dot).",
     std::span<const RegistryInput>(kClRollRateIn),
     [](const double* a) { return aero::ClRollRate(a[0]); }},
    {"cl_yaw_rate", "formula", "b720::tables::aero::ClYawRate", "1/deg", "report",
     "Table 7; Section ROLLING MOMENT CHARACTERISTICS", "tables/aero/roll.yaml", "Roll due to yaw rate C_l_psi-dot = (.054 + .230 CL + .0005 dF)/57.3 per deg.",
     std::span<const RegistryInput>(kClYawRateIn),
     [](const double* a) { return aero::ClYawRate(a[0], a[1]); }},
    {"dcl_spoiler_bar", "table", "b720::tables::aero::DclSpoilerBar", "1", "estimated",
     "Figure 18, 19, 20", "tables/aero/roll.yaml", "Rigid spoiler rolling-moment increment dC_l_s-bar (spoiler up on the right wing gives positive, right-wing-down roll) versus spoiler angle and flap angle; the model multiplies it by the aeroelastic ratio of Figure 21.",
     std::span<const RegistryInput>(kDclSpoilerBarIn),
     [](const double* a) { return aero::DclSpoilerBar(a[0], a[1]); }},
    {"spoiler_aeroelastic_ratio", "table", "b720::tables::aero::SpoilerAeroelasticRatio", "1", "estimated",
     "Figure 21", "tables/aero/roll.yaml", "Spoiler aeroelastic effect R_e/R_r (elastic to rigid effectiveness) versus equivalent airspeed and altitude.",
     std::span<const RegistryInput>(kSpoilerAeroelasticRatioIn),
     [](const double* a) { return aero::SpoilerAeroelasticRatio(a[0], a[1]); }},
    {"cl_aileron_inboard", "formula", "b720::tables::aero::ClAileronInboard", "1/deg", "report",
     "Table 7; Section ROLLING MOMENT CHARACTERISTICS", "tables/aero/roll.yaml", "Inboard-aileron roll power C_l_dai, per deg: [.00058 + .0000108 dF][1 - .1087 CL] for 0 <= CL <= .92, [.00058 + .0000108 dF][.9 - 2.5 (CL - .92)] for .92 <= CL <= 1.2.",
     std::span<const RegistryInput>(kClAileronInboardIn),
     [](const double* a) { return aero::ClAileronInboard(a[0], a[1]); }},
    {"aileron_aeroelastic_inboard", "formula", "b720::tables::aero::AileronAeroelasticInboard", "1", "report",
     "Table 7; Section ROLLING MOMENT CHARACTERISTICS", "tables/aero/roll.yaml", "Inboard-aileron aeroelastic ratio (R_e/R_r)_i = .91 - .00185 Ve.",
     std::span<const RegistryInput>(kAileronAeroelasticInboardIn),
     [](const double* a) { return aero::AileronAeroelasticInboard(a[0]); }},
    {"cl_aileron_outboard", "formula", "b720::tables::aero::ClAileronOutboard", "1/deg", "report",
     "Table 7; Section ROLLING MOMENT CHARACTERISTICS", "tables/aero/roll.yaml", "Outboard-aileron roll power C_l_dao, per deg: .00145 for 0 <= CL <= 1.05, .00145 [1 - .878 (CL - 1.05)] for 1.05 <= CL <= 1.75.",
     std::span<const RegistryInput>(kClAileronOutboardIn),
     [](const double* a) { return aero::ClAileronOutboard(a[0]); }},
    {"aileron_aeroelastic_outboard", "formula", "b720::tables::aero::AileronAeroelasticOutboard", "1", "report",
     "Table 7; Section ROLLING MOMENT CHARACTERISTICS", "tables/aero/roll.yaml", "Outboard-aileron aeroelastic ratio (R_e/R_r)_o = .865 - .00315 Ve.",
     std::span<const RegistryInput>(kAileronAeroelasticOutboardIn),
     [](const double* a) { return aero::AileronAeroelasticOutboard(a[0]); }},
    {"aileron_outboard_ratio", "formula", "b720::tables::aero::AileronOutboardRatio", "1", "report",
     "Table 7; Figure 50; Section ROLLING MOMENT CHARACTERISTICS", "tables/aero/roll.yaml", "Outboard to inboard aileron deflection ratio da_o/da_i: .05 dF for dF <= 20 deg, 1 + .011 (dF - 20) for 20 <= dF <= 50 deg (locked at flaps up).",
     std::span<const RegistryInput>(kAileronOutboardRatioIn),
     [](const double* a) { return aero::AileronOutboardRatio(a[0]); }},
    {"cl_rudder", "formula", "b720::tables::aero::ClRudder", "1/deg", "erratum",
     "Table 7; Section ROLLING MOMENT CHARACTERISTICS", "tables/aero/roll.yaml", "Roll due to rudder C_l_dr = .00065 + .000006 dF - .0004 CL, per deg (rudder up to 11 deg).",
     std::span<const RegistryInput>(kClRudderIn),
     [](const double* a) { return aero::ClRudder(a[0], a[1]); }},
};

}  // namespace

std::span<const RegistryEntry> AeroRollEntries() noexcept { return kEntries; }

}  // namespace b720::tables
