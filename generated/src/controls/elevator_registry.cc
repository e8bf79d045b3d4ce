// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/controls/elevator.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/controls/elevator.h"

namespace b720::tables {
namespace {
constexpr RegistryInput kColumnCenteringForceIn[] = {
    {"column", "in", -8.0, 8.0},
};
constexpr RegistryInput kElevatorTabHingeFlapsUpIn[] = {
    {"tab", "deg", -20.0, 20.0},
    {"elevator", "deg", -20.0, 15.0},
};
constexpr RegistryInput kElevatorTabHingeFlapsDownIn[] = {
    {"tab", "deg", -20.0, 20.0},
    {"elevator", "deg", -20.0, 15.0},
};

constexpr RegistryEntry kEntries[] = {
    {"elev_quadrant_per_column_deg", "linkage", "b720::tables::controls::kElevQuadrantPerColumnDegDegPerDeg", "deg/deg", "report",
     "Table 16, 19", "tables/controls/elevator.yaml", "Elevator quadrant motion per column motion (angular).",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kElevQuadrantPerColumnDegDegPerDeg; }},
    {"elev_quadrant_per_column", "linkage", "b720::tables::controls::kElevQuadrantPerColumnDegPerIn", "deg/in", "report",
     "Table 16, 19", "tables/controls/elevator.yaml", "Elevator quadrant motion per inch of column.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kElevQuadrantPerColumnDegPerIn; }},
    {"elev_tab_per_quadrant", "linkage", "b720::tables::controls::kElevTabPerQuadrantDegPerDeg", "deg/deg", "erratum",
     "Table 16, 19", "tables/controls/elevator.yaml", "Commanded tab motion per quadrant motion.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kElevTabPerQuadrantDegPerDeg; }},
    {"elev_tab_per_column", "linkage", "b720::tables::controls::kElevTabPerColumnDegPerIn", "deg/in", "report",
     "Table 16, 19", "tables/controls/elevator.yaml", "Commanded elevator tab motion per inch of column.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kElevTabPerColumnDegPerIn; }},
    {"elev_quadrant_per_servo", "linkage", "b720::tables::controls::kElevQuadrantPerServoDegPerDeg", "deg/deg", "report",
     "Table 19", "tables/controls/elevator.yaml", "Elevator quadrant motion per autopilot servo motion.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kElevQuadrantPerServoDegPerDeg; }},
    {"elev_tab_per_servo", "linkage", "b720::tables::controls::kElevTabPerServoDegPerDeg", "deg/deg", "report",
     "Table 19", "tables/controls/elevator.yaml", "Commanded tab motion per autopilot servo motion.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kElevTabPerServoDegPerDeg; }},
    {"elevator_aero_gain", "constant", "b720::tables::controls::kElevatorAeroGain", "1", "report",
     "Table 16, 19", "tables/controls/elevator.yaml", "Elevator aerodynamic gain K_e (approach configuration, elevator under 10 deg).",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kElevatorAeroGain; }},
    {"elevator_per_tab", "linkage", "b720::tables::controls::kElevatorPerTabDegPerDeg", "deg/deg", "report",
     "Table 16, 19", "tables/controls/elevator.yaml", "Elevator motion per commanded tab motion, K_e/(1 + K_e), approach.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kElevatorPerTabDegPerDeg; }},
    {"elevator_per_servo", "linkage", "b720::tables::controls::kElevatorPerServoDegPerDeg", "deg/deg", "report",
     "Table 19", "tables/controls/elevator.yaml", "Elevator motion per autopilot servo motion, approach.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kElevatorPerServoDegPerDeg; }},
    {"elevator_up_limit", "constant", "b720::tables::controls::kElevatorUpLimitDeg", "deg", "report",
     "Section LONGITUDINAL CONTROL SYSTEM; Text 23.5 deg up", "tables/controls/elevator.yaml", "Elevator travel, trailing edge up (negative), relative to the stabilizer.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kElevatorUpLimitDeg; }},
    {"elevator_down_limit", "constant", "b720::tables::controls::kElevatorDownLimitDeg", "deg", "report",
     "Section LONGITUDINAL CONTROL SYSTEM; Text 15 deg down", "tables/controls/elevator.yaml", "Elevator travel, trailing edge down, relative to the stabilizer.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kElevatorDownLimitDeg; }},
    {"stabilizer_min", "constant", "b720::tables::controls::kStabilizerMinDeg", "deg", "report",
     "Section LONGITUDINAL CONTROL SYSTEM; Text -13 deg to +1.5 deg", "tables/controls/elevator.yaml", "Stabilizer incidence travel, lower end.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kStabilizerMinDeg; }},
    {"stabilizer_max", "constant", "b720::tables::controls::kStabilizerMaxDeg", "deg", "report",
     "Section LONGITUDINAL CONTROL SYSTEM; Text -13 deg to +1.5 deg", "tables/controls/elevator.yaml", "Stabilizer incidence travel, upper end.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kStabilizerMaxDeg; }},
    {"stabilizer_trim_rate", "constant", "b720::tables::controls::kStabilizerTrimRateDegps", "deg/s", "estimated",
     "Section LONGITUDINAL CONTROL SYSTEM; Text electric motor actuated by control switches", "tables/controls/elevator.yaml", "Electric stabilizer trim rate.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kStabilizerTrimRateDegps; }},
    {"elevator_damper_band", "constant", "b720::tables::controls::kElevatorDamperBandDeg", "deg", "report",
     "Section LONGITUDINAL CONTROL SYSTEM", "tables/controls/elevator.yaml", "Last part of elevator travel where the ground gust dampers engage (no effect in flight).",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kElevatorDamperBandDeg; }},
    {"stick_force_gsc", "constant", "b720::tables::controls::kStickForceGscFt2", "ft2", "report",
     "Section LONGITUDINAL CONTROL SYSTEM; Text GSc = 11.43 ft^2", "tables/controls/elevator.yaml", "Tab hinge-moment gearing G S c of the stick-force equation F = F_spring + C_Ht q G S c + F_friction.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kStickForceGscFt2; }},
    {"stick_friction", "constant", "b720::tables::controls::kStickFrictionLbf", "lbf", "report",
     "Section LONGITUDINAL CONTROL SYSTEM; Text F_friction = +/-2 lb", "tables/controls/elevator.yaml", "Column friction force (acts against column motion).",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kStickFrictionLbf; }},
    {"column_forward_travel", "constant", "b720::tables::controls::kColumnForwardTravelIn", "in", "estimated",
     "Figure 40", "tables/controls/elevator.yaml", "Column travel forward of neutral.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kColumnForwardTravelIn; }},
    {"column_aft_travel", "constant", "b720::tables::controls::kColumnAftTravelIn", "in", "estimated",
     "Figure 40", "tables/controls/elevator.yaml", "Column travel aft of neutral.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kColumnAftTravelIn; }},
    {"column_centering_force", "table", "b720::tables::controls::ColumnCenteringForce", "lbf", "estimated",
     "Figure 41", "tables/controls/elevator.yaml", "Elevator control-tab centering spring force versus column position (positive column is forward; force opposes displacement).",
     std::span<const RegistryInput>(kColumnCenteringForceIn),
     [](const double* a) { return controls::ColumnCenteringForce(a[0]); }},
    {"elevator_tab_hinge_flaps_up", "table", "b720::tables::controls::ElevatorTabHingeFlapsUp", "1", "estimated",
     "Figure 38", "tables/controls/elevator.yaml", "Elevator control-tab hinge-moment coefficient C_Ht, flaps up, versus tab deflection relative to the elevator and elevator angle.",
     std::span<const RegistryInput>(kElevatorTabHingeFlapsUpIn),
     [](const double* a) { return controls::ElevatorTabHingeFlapsUp(a[0], a[1]); }},
    {"elevator_tab_hinge_flaps_down", "table", "b720::tables::controls::ElevatorTabHingeFlapsDown", "1", "estimated",
     "Figure 39, 61", "tables/controls/elevator.yaml", "Elevator control-tab hinge-moment coefficient C_Ht, flaps down, versus tab deflection relative to the elevator and elevator angle.",
     std::span<const RegistryInput>(kElevatorTabHingeFlapsDownIn),
     [](const double* a) { return controls::ElevatorTabHingeFlapsDown(a[0], a[1]); }},
};

}  // namespace

std::span<const RegistryEntry> ControlsElevatorEntries() noexcept { return kEntries; }

}  // namespace b720::tables
