// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aircraft/aircraft.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/aircraft/aircraft.h"

namespace b720::tables {
namespace {

constexpr RegistryEntry kEntries[] = {
    {"wing_area", "constant", "b720::tables::aircraft::kWingAreaFt2", "ft2", "report",
     "Table 2", "tables/aircraft/aircraft.yaml", "Wing reference area S.",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kWingAreaFt2; }},
    {"wing_span", "constant", "b720::tables::aircraft::kWingSpanFt", "ft", "report",
     "Table 2", "tables/aircraft/aircraft.yaml", "Wing span b.",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kWingSpanFt; }},
    {"mean_chord", "constant", "b720::tables::aircraft::kMeanChordFt", "ft", "report",
     "Table 2", "tables/aircraft/aircraft.yaml", "Wing mean aerodynamic chord c.",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kMeanChordFt; }},
    {"elevator_area", "constant", "b720::tables::aircraft::kElevatorAreaFt2", "ft2", "report",
     "Table 2", "tables/aircraft/aircraft.yaml", "Elevator area S_e (both sides).",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kElevatorAreaFt2; }},
    {"elevator_chord", "constant", "b720::tables::aircraft::kElevatorChordFt", "ft", "report",
     "Table 2", "tables/aircraft/aircraft.yaml", "Elevator chord c_e.",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kElevatorChordFt; }},
    {"rudder_area", "constant", "b720::tables::aircraft::kRudderAreaFt2", "ft2", "report",
     "Table 2", "tables/aircraft/aircraft.yaml", "Rudder area S_r.",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kRudderAreaFt2; }},
    {"rudder_chord", "constant", "b720::tables::aircraft::kRudderChordFt", "ft", "estimated",
     "Table 2; Text Data not available", "tables/aircraft/aircraft.yaml", "Rudder chord c_r.",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kRudderChordFt; }},
    {"aileron_area_outboard", "constant", "b720::tables::aircraft::kAileronAreaOutboardFt2", "ft2", "report",
     "Table 2", "tables/aircraft/aircraft.yaml", "Outboard aileron area, one side (Table 2: 2 x 19.4).",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kAileronAreaOutboardFt2; }},
    {"aileron_area_inboard", "constant", "b720::tables::aircraft::kAileronAreaInboardFt2", "ft2", "report",
     "Table 2", "tables/aircraft/aircraft.yaml", "Inboard aileron area, one side (Table 2: 2 x 39.8).",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kAileronAreaInboardFt2; }},
    {"aileron_chord_outboard", "constant", "b720::tables::aircraft::kAileronChordOutboardFt", "ft", "report",
     "Table 2", "tables/aircraft/aircraft.yaml", "Outboard aileron chord.",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kAileronChordOutboardFt; }},
    {"aileron_chord_inboard", "constant", "b720::tables::aircraft::kAileronChordInboardFt", "ft", "report",
     "Table 2", "tables/aircraft/aircraft.yaml", "Inboard aileron chord.",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kAileronChordInboardFt; }},
    {"elevator_inertia", "constant", "b720::tables::aircraft::kElevatorInertiaSlugft2", "slugft2", "estimated",
     "Table 2; Text Data not available", "tables/aircraft/aircraft.yaml", "Elevator moment of inertia about its hinge, I_e (both sides).",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kElevatorInertiaSlugft2; }},
    {"rudder_inertia", "constant", "b720::tables::aircraft::kRudderInertiaSlugft2", "slugft2", "estimated",
     "Table 2; Text Data not available", "tables/aircraft/aircraft.yaml", "Rudder moment of inertia about its hinge, I_r.",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kRudderInertiaSlugft2; }},
    {"aileron_inertia", "constant", "b720::tables::aircraft::kAileronInertiaSlugft2", "slugft2", "estimated",
     "Table 2; Text Data not available", "tables/aircraft/aircraft.yaml", "Inboard aileron moment of inertia about its hinge, I_a (one side).",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kAileronInertiaSlugft2; }},
    {"thrust_line_below_cg", "constant", "b720::tables::aircraft::kThrustLineBelowCgFt", "ft", "report",
     "Table 2", "tables/aircraft/aircraft.yaml", "Mean distance of the engine thrust axis below the cg, l_E (already inside dC_mT: do not apply twice).",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kThrustLineBelowCgFt; }},
    {"thrust_incidence", "constant", "b720::tables::aircraft::kThrustIncidenceDeg", "deg", "report",
     "Table 2", "tables/aircraft/aircraft.yaml", "Incidence of the engine thrust axis to the fuselage reference line, i_pr.",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kThrustIncidenceDeg; }},
    {"gravity", "constant", "b720::tables::aircraft::kGravityFps2", "fps2", "report",
     "Section LIST OF ABBREVIATIONS AND SYMBOLS; Text g Acceleration of gravity (32.2)", "tables/aircraft/aircraft.yaml", "Acceleration of gravity as the report uses it.",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kGravityFps2; }},
    {"radian", "constant", "b720::tables::aircraft::kRadianDegPerRad", "deg/rad", "report",
     "Section ACCELERATION EQUATIONS; Text /57.3", "tables/aircraft/aircraft.yaml", "One radian in degrees as the report's formulas write it (57.3). The runtime's conversions use the exact value (runtime/core/include/b720/core/units.h); this one serves only trim's Newton scaling (runtime/analysis/src/trim.cc), where the unknowns in degrees are scaled by 1/57.3 so that their finite-difference steps match those of the unknowns in radians.",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kRadianDegPerRad; }},
    {"qbar_from_ve_divisor", "constant", "b720::tables::aircraft::kQbarFromVeDivisor", "1", "report",
     "Section LONGITUDINAL CONTROL SYSTEM; Text q = Ve^2/295 (PSF)", "tables/aircraft/aircraft.yaml", "Dynamic pressure from equivalent airspeed: q = Ve^2 / 295 psf with Ve in knots.",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kQbarFromVeDivisor; }},
    {"accelerometer_station", "constant", "b720::tables::aircraft::kAccelerometerStationFt", "ft", "estimated",
     "Section ACCELERATION EQUATIONS; Text x_accel distance from center of gravity to accelerometer station", "tables/aircraft/aircraft.yaml", "Distance of the normal accelerometer ahead of the cg, x_accel.",
     std::span<const RegistryInput>(),
     [](const double*) { return aircraft::kAccelerometerStationFt; }},
};

}  // namespace

std::span<const RegistryEntry> AircraftAircraftEntries() noexcept { return kEntries; }

}  // namespace b720::tables
