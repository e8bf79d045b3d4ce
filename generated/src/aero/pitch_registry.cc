// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aero/pitch.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/aero/pitch.h"

namespace b720::tables {
namespace {
constexpr RegistryInput kCmBasicIn[] = {
    {"alpha", "deg", -4.0, 16.0},
    {"flap", "deg", 0.0, 50.0},
    {"le_flap", "1", 0.0, 1.0},
};
constexpr RegistryInput kDcm0MachAltitudeIn[] = {
    {"mach", "1", 0.0, 0.5},
    {"h", "ft", 0.0, 20000.0},
};
constexpr RegistryInput kDcmAlphaIn[] = {
    {"mach", "1", 0.0, 0.5},
    {"h", "ft", 0.0, 20000.0},
};
constexpr RegistryInput kCmStabilizerIn[] = {
    {"mach", "1", 0.0, 0.5},
};
constexpr RegistryInput kDcmElevatorIn[] = {
    {"elevator", "deg", -23.5, 15.0},
    {"ve", "kt", 60.0, 400.0},
};
constexpr RegistryInput kDcmCgShiftIn[] = {
    {"mach", "1", 0.0, 0.5},
    {"h", "ft", 0.0, 20000.0},
    {"flap", "deg", 0.0, 50.0},
};
constexpr RegistryInput kDcmAlphaCgShiftIn[] = {
    {"mach", "1", 0.15, 0.4},
    {"h", "ft", 0.0, 20000.0},
};
constexpr RegistryInput kDcmGroundEffectIn[] = {
    {"k_ge", "1", 0.0, 1.0},
    {"c_l", "1", 0.0, 2.0},
};
constexpr RegistryInput kDcmAirbrakeInboardFlapsUpIn[] = {
    {"airbrake", "deg", 0.0, 60.0},
    {"mach", "1", 0.2, 0.4},
    {"h", "ft", 0.0, 20000.0},
};
constexpr RegistryInput kDcmAirbrakeOutboardFlapsUpIn[] = {
    {"airbrake", "deg", 0.0, 60.0},
    {"mach", "1", 0.2, 0.4},
    {"h", "ft", 0.0, 20000.0},
};
constexpr RegistryInput kDcmAirbrakeFlapsDownIn[] = {
    {"airbrake", "deg", 0.0, 60.0},
};
constexpr RegistryInput kDcmGearIn[] = {
    {"flap", "deg", 0.0, 50.0},
};
constexpr RegistryInput kCmAlphaDotIn[] = {
    {"mach", "1", 0.0, 0.5},
    {"h", "ft", 0.0, 20000.0},
};
constexpr RegistryInput kCmThetaDotIn[] = {
    {"mach", "1", 0.0, 0.5},
    {"h", "ft", 0.0, 20000.0},
};
constexpr RegistryInput kDcmThrustIn[] = {
    {"t1", "lbf", 0.0, 20000.0},
    {"t2", "lbf", 0.0, 20000.0},
    {"t3", "lbf", 0.0, 20000.0},
    {"t4", "lbf", 0.0, 20000.0},
    {"ve", "kt", 60.0, 400.0},
};

constexpr RegistryEntry kEntries[] = {
    {"cm_basic", "table", "b720::tables::aero::CmBasic", "1", "estimated",
     "Figure 13", "tables/aero/pitch.yaml", "Basic pitching-moment coefficient about the quarter-chord, rigid airplane, stabilizer at -4 deg, C_m0, versus alpha, flap angle and leading-edge flap (0 retracted, 1 extended).",
     std::span<const RegistryInput>(kCmBasicIn),
     [](const double* a) { return aero::CmBasic(a[0], a[1], a[2]); }},
    {"dcm0_mach_altitude", "formula", "b720::tables::aero::Dcm0MachAltitude", "1", "report",
     "Table 6; Section PITCHING MOMENT CHARACTERISTICS", "tables/aero/pitch.yaml", "Deviation of the basic moment coefficient due to Mach and altitude, dC_m0 = .015 ((20,000 - h)/20,000) M.",
     std::span<const RegistryInput>(kDcm0MachAltitudeIn),
     [](const double* a) { return aero::Dcm0MachAltitude(a[0], a[1]); }},
    {"dcm_alpha", "formula", "b720::tables::aero::DcmAlpha", "1/deg", "erratum",
     "Table 6; Section PITCHING MOMENT CHARACTERISTICS", "tables/aero/pitch.yaml", "Deviation of the moment-curve slope, dC_m_alpha (multiplies alpha in deg) = (.022M - .0018) - (h/20,000)(.01M - .0005).",
     std::span<const RegistryInput>(kDcmAlphaIn),
     [](const double* a) { return aero::DcmAlpha(a[0], a[1]); }},
    {"cm_stabilizer", "formula", "b720::tables::aero::CmStabilizer", "1/deg", "erratum",
     "Table 6; Section PITCHING MOMENT CHARACTERISTICS", "tables/aero/pitch.yaml", "Moment due to stabilizer angle from -4 deg, C_m_SFRL (multiplies S_FRL + 4) = .01M - .03065 per deg.",
     std::span<const RegistryInput>(kCmStabilizerIn),
     [](const double* a) { return aero::CmStabilizer(a[0]); }},
    {"dcm_elevator", "formula", "b720::tables::aero::DcmElevator", "1", "report",
     "Table 6; Section PITCHING MOMENT CHARACTERISTICS; Text restricted to -23.5 < de < 15", "tables/aero/pitch.yaml", "Moment increment due to elevator, with static aeroelastic effects, dC_m_de = [-.01352 de + .000003167 de^3][.98 - .000667 (Ve - 100)].",
     std::span<const RegistryInput>(kDcmElevatorIn),
     [](const double* a) { return aero::DcmElevator(a[0], a[1]); }},
    {"dcm_cg_shift", "formula", "b720::tables::aero::DcmCgShift", "1", "report",
     "Table 6; Section PITCHING MOMENT CHARACTERISTICS", "tables/aero/pitch.yaml", "Moment change per unit cg shift a/c, dC_m(a/c) = [(.068M - .13) - (h/20,000)(.048M - .007)][1 + .156 dF - .00104 dF^2].",
     std::span<const RegistryInput>(kDcmCgShiftIn),
     [](const double* a) { return aero::DcmCgShift(a[0], a[1], a[2]); }},
    {"dcm_alpha_cg_shift", "table", "b720::tables::aero::DcmAlphaCgShift", "1/deg", "report",
     "Table 15", "tables/aero/pitch.yaml", "Change of the moment slope with alpha per unit cg shift, dC_m_alpha(a/c) (multiplies (a/c) alpha in deg).",
     std::span<const RegistryInput>(kDcmAlphaCgShiftIn),
     [](const double* a) { return aero::DcmAlphaCgShift(a[0], a[1]); }},
    {"dcm_ground_effect", "formula", "b720::tables::aero::DcmGroundEffect", "1", "erratum",
     "Table 6; Section PITCHING MOMENT CHARACTERISTICS", "tables/aero/pitch.yaml", "Moment increment in ground effect (flaps down), dC_m_GE = K (.0208 - .14604 CL + .04476 CL^2).",
     std::span<const RegistryInput>(kDcmGroundEffectIn),
     [](const double* a) { return aero::DcmGroundEffect(a[0], a[1]); }},
    {"dcm_airbrake_inboard_flaps_up", "table", "b720::tables::aero::DcmAirbrakeInboardFlapsUp", "1", "estimated",
     "Figure 14", "tables/aero/pitch.yaml", "Pitching-moment increment of the inboard airbrake, flaps up (either airbrake; double for both).",
     std::span<const RegistryInput>(kDcmAirbrakeInboardFlapsUpIn),
     [](const double* a) { return aero::DcmAirbrakeInboardFlapsUp(a[0], a[1], a[2]); }},
    {"dcm_airbrake_outboard_flaps_up", "table", "b720::tables::aero::DcmAirbrakeOutboardFlapsUp", "1", "estimated",
     "Figure 15", "tables/aero/pitch.yaml", "Pitching-moment increment of the outboard airbrake, flaps up (either airbrake; double for both).",
     std::span<const RegistryInput>(kDcmAirbrakeOutboardFlapsUpIn),
     [](const double* a) { return aero::DcmAirbrakeOutboardFlapsUp(a[0], a[1], a[2]); }},
    {"dcm_airbrake_flaps_down", "table", "b720::tables::aero::DcmAirbrakeFlapsDown", "1", "estimated",
     "Figure 16", "tables/aero/pitch.yaml", "Pitching-moment increment of the airbrakes, flaps down, versus airbrake angle (linear interpolation to the flaps-up data is allowed by the report).",
     std::span<const RegistryInput>(kDcmAirbrakeFlapsDownIn),
     [](const double* a) { return aero::DcmAirbrakeFlapsDown(a[0]); }},
    {"dcm_gear", "formula", "b720::tables::aero::DcmGear", "1", "report",
     "Table 6; Section PITCHING MOMENT CHARACTERISTICS", "tables/aero/pitch.yaml", "Moment increment due to landing gear, dC_mG = .014 - .0003 dF.",
     std::span<const RegistryInput>(kDcmGearIn),
     [](const double* a) { return aero::DcmGear(a[0]); }},
    {"cm_alpha_dot", "formula", "b720::tables::aero::CmAlphaDot", "1/deg", "report",
     "Table 6; Section PITCHING MOMENT CHARACTERISTICS", "tables/aero/pitch.yaml", "Moment due to alpha-dot, C_m_alpha-dot = -.096 + .04 ((20,000 - h)/20,000) M, per deg (used as (c/2V) C_m_alpha-dot alpha-dot).",
     std::span<const RegistryInput>(kCmAlphaDotIn),
     [](const double* a) { return aero::CmAlphaDot(a[0], a[1]); }},
    {"cm_theta_dot", "formula", "b720::tables::aero::CmThetaDot", "1/deg", "report",
     "Table 6; Section PITCHING MOMENT CHARACTERISTICS", "tables/aero/pitch.yaml", "Moment due to theta-dot (pitch damping), C_m_theta-dot = -.25 + [.04 + ((20,000 - h)/20,000)(.064)] M, per deg.",
     std::span<const RegistryInput>(kCmThetaDotIn),
     [](const double* a) { return aero::CmThetaDot(a[0], a[1]); }},
    {"dcm_thrust", "formula", "b720::tables::aero::DcmThrust", "1", "report",
     "Table 6; Section PITCHING MOMENT CHARACTERISTICS", "tables/aero/pitch.yaml", "Moment increment due to engine thrust, dC_mT = .0321 (T1 + T4)/Ve^2 + .0462 (T2 + T3)/Ve^2 (it already holds the thrust-line moment: do not add T l_E again).",
     std::span<const RegistryInput>(kDcmThrustIn),
     [](const double* a) { return aero::DcmThrust(a[0], a[1], a[2], a[3], a[4]); }},
};

}  // namespace

std::span<const RegistryEntry> AeroPitchEntries() noexcept { return kEntries; }

}  // namespace b720::tables
