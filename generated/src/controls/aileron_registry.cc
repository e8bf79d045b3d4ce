// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/controls/aileron.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/controls/aileron.h"

namespace b720::tables {
namespace {
constexpr RegistryInput kWheelAeroForceFlapsUpIn[] = {
    {"qbar", "psf", 0.0, 400.0},
    {"wheel", "deg", 0.0, 120.0},
    {"dw1", "deg", 60.0, 90.0},
    {"dw2", "deg", 90.0, 110.0},
};
constexpr RegistryInput kWheelAeroForceFlapsDownIn[] = {
    {"qbar", "psf", 0.0, 400.0},
    {"wheel", "deg", 0.0, 120.0},
    {"dw1", "deg", 60.0, 90.0},
    {"dw2", "deg", 90.0, 110.0},
};
constexpr RegistryInput kWheelStopAngleIn[] = {
    {"flap", "deg", 0.0, 50.0},
};
constexpr RegistryInput kWheelTabStopAngleIn[] = {
    {"flap", "deg", 0.0, 50.0},
};
constexpr RegistryInput kWheelSpringForceIn[] = {
    {"wheel", "deg", -100.0, 100.0},
};
constexpr RegistryInput kAileronTabHingeIn[] = {
    {"tab", "deg", -20.0, 20.0},
    {"flap", "deg", 0.0, 50.0},
};

constexpr RegistryEntry kEntries[] = {
    {"ail_quadrant_per_wheel", "linkage", "b720::tables::controls::kAilQuadrantPerWheelDegPerDeg", "deg/deg", "report",
     "Table 17, 20", "tables/controls/aileron.yaml", "Inboard aileron quadrant motion per wheel motion.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kAilQuadrantPerWheelDegPerDeg; }},
    {"ail_tab_per_quadrant", "linkage", "b720::tables::controls::kAilTabPerQuadrantDegPerDeg", "deg/deg", "report",
     "Table 17, 20", "tables/controls/aileron.yaml", "Commanded aileron tab motion per quadrant motion.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kAilTabPerQuadrantDegPerDeg; }},
    {"ail_tab_per_wheel", "linkage", "b720::tables::controls::kAilTabPerWheelDegPerDeg", "deg/deg", "report",
     "Table 17, 20", "tables/controls/aileron.yaml", "Commanded aileron tab motion per wheel motion.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kAilTabPerWheelDegPerDeg; }},
    {"ail_quadrant_per_servo", "linkage", "b720::tables::controls::kAilQuadrantPerServoDegPerDeg", "deg/deg", "erratum",
     "Table 20", "tables/controls/aileron.yaml", "Aileron quadrant motion per autopilot servo motion.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kAilQuadrantPerServoDegPerDeg; }},
    {"ail_tab_per_servo", "linkage", "b720::tables::controls::kAilTabPerServoDegPerDeg", "deg/deg", "report",
     "Table 20", "tables/controls/aileron.yaml", "Commanded aileron tab motion per servo motion.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kAilTabPerServoDegPerDeg; }},
    {"aileron_aero_gain", "constant", "b720::tables::controls::kAileronAeroGain", "1", "report",
     "Table 17, 20", "tables/controls/aileron.yaml", "Aileron aerodynamic gain K_a (approach, aileron under 15 deg).",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kAileronAeroGain; }},
    {"aileron_per_tab", "linkage", "b720::tables::controls::kAileronPerTabDegPerDeg", "deg/deg", "report",
     "Table 17, 20", "tables/controls/aileron.yaml", "Inboard aileron motion per commanded tab motion, K_a/(1 + K_a), approach.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kAileronPerTabDegPerDeg; }},
    {"aileron_per_servo", "linkage", "b720::tables::controls::kAileronPerServoDegPerDeg", "deg/deg", "report",
     "Table 20", "tables/controls/aileron.yaml", "Inboard aileron motion per servo motion, approach.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kAileronPerServoDegPerDeg; }},
    {"wheel_radius", "constant", "b720::tables::controls::kWheelRadiusIn", "in", "report",
     "Section WHEEL FORCE CHARACTERISTICS; Text 7 in. radius", "tables/controls/aileron.yaml", "Wheel rim radius at which wheel force is measured.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kWheelRadiusIn; }},
    {"wheel_friction", "constant", "b720::tables::controls::kWheelFrictionLbf", "lbf", "report",
     "Section WHEEL FORCE CHARACTERISTICS", "tables/controls/aileron.yaml", "Wheel force due to system friction (sign of wheel rate).",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kWheelFrictionLbf; }},
    {"wheel_inertia", "constant", "b720::tables::controls::kWheelInertiaLbfS2PerDeg", "lbf*s2/deg", "report",
     "Section WHEEL FORCE CHARACTERISTICS; Text I = .00224 (pound wheel force)/(deg/sec^2)", "tables/controls/aileron.yaml", "Control-system inertia as wheel force per wheel acceleration.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kWheelInertiaLbfS2PerDeg; }},
    {"wheel_aero_gradient_flaps_up", "constant", "b720::tables::controls::kWheelAeroGradientFlapsUpLbfPerPsfDeg", "lbf/(psf*deg)", "report",
     "Section WHEEL FORCE CHARACTERISTICS", "tables/controls/aileron.yaml", "Aerodynamic wheel-force gradient inside +/-dw1, flaps up (F = .00151 q dw).",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kWheelAeroGradientFlapsUpLbfPerPsfDeg; }},
    {"wheel_aero_gradient_flaps_down", "constant", "b720::tables::controls::kWheelAeroGradientFlapsDownLbfPerPsfDeg", "lbf/(psf*deg)", "report",
     "Section WHEEL FORCE CHARACTERISTICS", "tables/controls/aileron.yaml", "Aerodynamic wheel-force gradient inside +/-dw1, flaps 30-50 (F = .0023 q dw).",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kWheelAeroGradientFlapsDownLbfPerPsfDeg; }},
    {"wheel_aero_tab_gradient_flaps_up", "constant", "b720::tables::controls::kWheelAeroTabGradientFlapsUpLbfPerPsfDeg", "lbf/(psf*deg)", "erratum",
     "Section WHEEL FORCE CHARACTERISTICS", "tables/controls/aileron.yaml", "Aerodynamic wheel-force gradient between dw1 and dw2 (aileron on its stop, tab still moving), flaps up.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kWheelAeroTabGradientFlapsUpLbfPerPsfDeg; }},
    {"wheel_aero_tab_gradient_flaps_down", "constant", "b720::tables::controls::kWheelAeroTabGradientFlapsDownLbfPerPsfDeg", "lbf/(psf*deg)", "erratum",
     "Section WHEEL FORCE CHARACTERISTICS", "tables/controls/aileron.yaml", "Aerodynamic wheel-force gradient between dw1 and dw2, flaps 30-50.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kWheelAeroTabGradientFlapsDownLbfPerPsfDeg; }},
    {"wheel_aero_force_flaps_up", "formula", "b720::tables::controls::WheelAeroForceFlapsUp", "lbf", "erratum",
     "Section WHEEL FORCE CHARACTERISTICS", "tables/controls/aileron.yaml", "Aerodynamic wheel force for wheel magnitude |dw| (apply the sign of dw), flaps up.",
     std::span<const RegistryInput>(kWheelAeroForceFlapsUpIn),
     [](const double* a) { return controls::WheelAeroForceFlapsUp(a[0], a[1], a[2], a[3]); }},
    {"wheel_aero_force_flaps_down", "formula", "b720::tables::controls::WheelAeroForceFlapsDown", "lbf", "report",
     "Section WHEEL FORCE CHARACTERISTICS", "tables/controls/aileron.yaml", "Aerodynamic wheel force for wheel magnitude |dw| (apply the sign of dw), flaps 30-50.",
     std::span<const RegistryInput>(kWheelAeroForceFlapsDownIn),
     [](const double* a) { return controls::WheelAeroForceFlapsDown(a[0], a[1], a[2], a[3]); }},
    {"wheel_travel", "constant", "b720::tables::controls::kWheelTravelDeg", "deg", "estimated",
     "Section WHEEL FORCE CHARACTERISTICS", "tables/controls/aileron.yaml", "Control-wheel travel either side of neutral (what a scenario's wheel input may ask for).",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kWheelTravelDeg; }},
    {"wheel_stop_angle", "table", "b720::tables::controls::WheelStopAngle", "deg", "report",
     "Section WHEEL FORCE CHARACTERISTICS; Text dw1 = 73.5/80.0/82.0/81.5 deg for flaps 50/40/30/up", "tables/controls/aileron.yaml", "Wheel angle dw1 at which the aileron reaches its stop (flaps down: outboard aileron at 20 deg).",
     std::span<const RegistryInput>(kWheelStopAngleIn),
     [](const double* a) { return controls::WheelStopAngle(a[0]); }},
    {"wheel_tab_stop_angle", "table", "b720::tables::controls::WheelTabStopAngle", "deg", "report",
     "Section WHEEL FORCE CHARACTERISTICS; Text dw2 = 93.0/96.0/97.5/100.0 deg for flaps 50/40/30/up", "tables/controls/aileron.yaml", "Wheel angle dw2 at which the aileron control tab reaches 20 deg.",
     std::span<const RegistryInput>(kWheelTabStopAngleIn),
     [](const double* a) { return controls::WheelTabStopAngle(a[0]); }},
    {"cable_stretch_base", "constant", "b720::tables::controls::kCableStretchBaseLbfPerDeg", "lbf/deg", "report",
     "Section WHEEL FORCE CHARACTERISTICS", "tables/controls/aileron.yaml", "Cable-stretch force law F_RATE = .025 dw2 + 7.92 (dw - dw2): the constant per degree of dw2.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kCableStretchBaseLbfPerDeg; }},
    {"cable_stretch_gradient", "constant", "b720::tables::controls::kCableStretchGradientLbfPerDeg", "lbf/deg", "report",
     "Section WHEEL FORCE CHARACTERISTICS", "tables/controls/aileron.yaml", "Cable-stretch force gradient beyond dw2 (F_RATE = .025 dw2 + 7.92 (dw - dw2)).",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kCableStretchGradientLbfPerDeg; }},
    {"cable_stretch_correction", "constant", "b720::tables::controls::kCableStretchCorrectionDegPerLbf", "deg/lbf", "report",
     "Section WHEEL FORCE CHARACTERISTICS", "tables/controls/aileron.yaml", "Wheel angle correction for cable stretch: dw' = dw + .187 sum(forces).",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kCableStretchCorrectionDegPerLbf; }},
    {"wheel_spring_force", "table", "b720::tables::controls::WheelSpringForce", "lbf", "estimated",
     "Figure 44", "tables/controls/aileron.yaml", "Combined trim and centering spring wheel force versus wheel angle (trim at neutral; positive is right wheel).",
     std::span<const RegistryInput>(kWheelSpringForceIn),
     [](const double* a) { return controls::WheelSpringForce(a[0]); }},
    {"aileron_inboard_stop", "constant", "b720::tables::controls::kAileronInboardStopDeg", "deg", "estimated",
     "Section WHEEL FORCE CHARACTERISTICS; Text dw1 corresponds to wheel angle when aileron reaches stops", "tables/controls/aileron.yaml", "Inboard aileron deflection stop.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kAileronInboardStopDeg; }},
    {"aileron_outboard_stop", "constant", "b720::tables::controls::kAileronOutboardStopDeg", "deg", "report",
     "Section WHEEL FORCE CHARACTERISTICS; Text limit aileron angle is defined by outboard aileron reaching 20 deg", "tables/controls/aileron.yaml", "Outboard aileron deflection limit with flaps down.",
     std::span<const RegistryInput>(),
     [](const double*) { return controls::kAileronOutboardStopDeg; }},
    {"aileron_tab_hinge", "table", "b720::tables::controls::AileronTabHinge", "1", "estimated",
     "Figure 46", "tables/controls/aileron.yaml", "Inboard aileron spring-tab hinge-moment coefficient versus tab deflection relative to the aileron and flap angle.",
     std::span<const RegistryInput>(kAileronTabHingeIn),
     [](const double* a) { return controls::AileronTabHinge(a[0], a[1]); }},
};

}  // namespace

std::span<const RegistryEntry> ControlsAileronEntries() noexcept { return kEntries; }

}  // namespace b720::tables
