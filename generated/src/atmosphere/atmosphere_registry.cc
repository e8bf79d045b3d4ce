// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/atmosphere/atmosphere.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/atmosphere/atmosphere.h"

namespace b720::tables {
namespace {
constexpr RegistryInput kAtmosphereTemperatureIn[] = {
    {"h", "ft", -2000.0, 65617.0},
    {"delta_t", "degR", -90.0, 90.0},
};
constexpr RegistryInput kAtmospherePressureIn[] = {
    {"h", "ft", -2000.0, 65617.0},
};
constexpr RegistryInput kAtmosphereDensityIn[] = {
    {"h", "ft", -2000.0, 65617.0},
    {"delta_t", "degR", -90.0, 90.0},
};
constexpr RegistryInput kAtmosphereSoundSpeedIn[] = {
    {"h", "ft", -2000.0, 65617.0},
    {"delta_t", "degR", -90.0, 90.0},
};

constexpr RegistryEntry kEntries[] = {
    {"sea_level_temperature", "constant", "b720::tables::atmosphere::kSeaLevelTemperatureDegR", "degR", "report",
     "Section GENERAL DISCUSSION; Text available from any standard atmospheric table such as that given in Reference 6", "tables/atmosphere/atmosphere.yaml", "US 1976 sea-level temperature T0.",
     std::span<const RegistryInput>(),
     [](const double*) { return atmosphere::kSeaLevelTemperatureDegR; }},
    {"sea_level_pressure", "constant", "b720::tables::atmosphere::kSeaLevelPressurePsf", "psf", "report",
     "Section GENERAL DISCUSSION; Text standard atmospheric table (Reference 6)", "tables/atmosphere/atmosphere.yaml", "US 1976 sea-level pressure p0.",
     std::span<const RegistryInput>(),
     [](const double*) { return atmosphere::kSeaLevelPressurePsf; }},
    {"sea_level_density", "constant", "b720::tables::atmosphere::kSeaLevelDensitySlugpft3", "slugpft3", "report",
     "Section GENERAL DISCUSSION; Text v_e = sqrt(rho / rho_h=0) v", "tables/atmosphere/atmosphere.yaml", "US 1976 sea-level density rho0 (for equivalent airspeed).",
     std::span<const RegistryInput>(),
     [](const double*) { return atmosphere::kSeaLevelDensitySlugpft3; }},
    {"lapse_rate", "constant", "b720::tables::atmosphere::kLapseRateDegRPerFt", "degR/ft", "report",
     "Section GENERAL DISCUSSION; Text standard atmospheric table (Reference 6)", "tables/atmosphere/atmosphere.yaml", "Tropospheric temperature lapse rate (6.5 K per geopotential km).",
     std::span<const RegistryInput>(),
     [](const double*) { return atmosphere::kLapseRateDegRPerFt; }},
    {"gas_constant", "constant", "b720::tables::atmosphere::kGasConstantFt2PerS2DegR", "ft2/(s2*degR)", "report",
     "Section GENERAL DISCUSSION; Text standard atmospheric table (Reference 6)", "tables/atmosphere/atmosphere.yaml", "Specific gas constant of air R = R*/M0.",
     std::span<const RegistryInput>(),
     [](const double*) { return atmosphere::kGasConstantFt2PerS2DegR; }},
    {"standard_gravity", "constant", "b720::tables::atmosphere::kStandardGravityFps2", "fps2", "report",
     "Section GENERAL DISCUSSION; Text standard atmospheric table (Reference 6)", "tables/atmosphere/atmosphere.yaml", "Standard gravity g0 of the geopotential altitude definition.",
     std::span<const RegistryInput>(),
     [](const double*) { return atmosphere::kStandardGravityFps2; }},
    {"heat_capacity_ratio", "constant", "b720::tables::atmosphere::kHeatCapacityRatio", "1", "report",
     "Section GENERAL DISCUSSION; Text standard atmospheric table (Reference 6)", "tables/atmosphere/atmosphere.yaml", "Ratio of specific heats gamma.",
     std::span<const RegistryInput>(),
     [](const double*) { return atmosphere::kHeatCapacityRatio; }},
    {"tropopause_altitude", "constant", "b720::tables::atmosphere::kTropopauseAltitudeFt", "ft", "report",
     "Section GENERAL DISCUSSION; Text standard atmospheric table (Reference 6)", "tables/atmosphere/atmosphere.yaml", "Geopotential altitude of the tropopause (11 km).",
     std::span<const RegistryInput>(),
     [](const double*) { return atmosphere::kTropopauseAltitudeFt; }},
    {"tropopause_temperature", "constant", "b720::tables::atmosphere::kTropopauseTemperatureDegR", "degR", "report",
     "Section GENERAL DISCUSSION; Text standard atmospheric table (Reference 6)", "tables/atmosphere/atmosphere.yaml", "Standard temperature from the tropopause to 65,617 ft (216.65 K).",
     std::span<const RegistryInput>(),
     [](const double*) { return atmosphere::kTropopauseTemperatureDegR; }},
    {"tropopause_pressure", "constant", "b720::tables::atmosphere::kTropopausePressurePsf", "psf", "report",
     "Section GENERAL DISCUSSION; Text standard atmospheric table (Reference 6)", "tables/atmosphere/atmosphere.yaml", "Standard pressure at the tropopause (22,632.06 Pa).",
     std::span<const RegistryInput>(),
     [](const double*) { return atmosphere::kTropopausePressurePsf; }},
    {"atmosphere_temperature", "formula", "b720::tables::atmosphere::AtmosphereTemperature", "degR", "report",
     "Section GENERAL DISCUSSION; Text programmed as a function of altitude and temperature", "tables/atmosphere/atmosphere.yaml", "Ambient temperature at geopotential altitude h with a temperature offset dT from standard.",
     std::span<const RegistryInput>(kAtmosphereTemperatureIn),
     [](const double* a) { return atmosphere::AtmosphereTemperature(a[0], a[1]); }},
    {"atmosphere_pressure", "formula", "b720::tables::atmosphere::AtmospherePressure", "psf", "report",
     "Section GENERAL DISCUSSION; Text standard atmospheric table (Reference 6)", "tables/atmosphere/atmosphere.yaml", "Ambient pressure at geopotential altitude h (a temperature offset leaves pressure at a given pressure altitude unchanged).",
     std::span<const RegistryInput>(kAtmospherePressureIn),
     [](const double* a) { return atmosphere::AtmospherePressure(a[0]); }},
    {"atmosphere_density", "formula", "b720::tables::atmosphere::AtmosphereDensity", "slugpft3", "report",
     "Section GENERAL DISCUSSION; Text atmospheric density rho ... programmed as a function of altitude and temperature", "tables/atmosphere/atmosphere.yaml", "Air density rho = p / (R T), with the offset temperature.",
     std::span<const RegistryInput>(kAtmosphereDensityIn),
     [](const double* a) { return atmosphere::AtmosphereDensity(a[0], a[1]); }},
    {"atmosphere_sound_speed", "formula", "b720::tables::atmosphere::AtmosphereSoundSpeed", "fps", "report",
     "Section GENERAL DISCUSSION; Text speed of sound a ... programmed as a function of altitude and temperature", "tables/atmosphere/atmosphere.yaml", "Speed of sound sqrt(gamma R T), with the offset temperature.",
     std::span<const RegistryInput>(kAtmosphereSoundSpeedIn),
     [](const double* a) { return atmosphere::AtmosphereSoundSpeed(a[0], a[1]); }},
};

}  // namespace

std::span<const RegistryEntry> AtmosphereAtmosphereEntries() noexcept { return kEntries; }

}  // namespace b720::tables
