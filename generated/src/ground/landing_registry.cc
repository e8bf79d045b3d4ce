// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/ground/landing.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/ground/landing.h"

namespace b720::tables {
namespace {

constexpr RegistryEntry kEntries[] = {
    {"touchdown_distance_min", "constant", "b720::tables::ground::kTouchdownDistanceMinFt", "ft", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown", "tables/ground/landing.yaml", "Nearest touchdown to the threshold inside the touchdown box (main-gear contact, along the runway).",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kTouchdownDistanceMinFt; }},
    {"touchdown_distance_max", "constant", "b720::tables::ground::kTouchdownDistanceMaxFt", "ft", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown", "tables/ground/landing.yaml", "Farthest touchdown from the threshold inside the touchdown box.",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kTouchdownDistanceMaxFt; }},
    {"touchdown_lateral_max", "constant", "b720::tables::ground::kTouchdownLateralMaxFt", "ft", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown", "tables/ground/landing.yaml", "Largest distance of the main-gear contact from the centreline inside the touchdown box (either side).",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kTouchdownLateralMaxFt; }},
    {"touchdown_sink_max", "constant", "b720::tables::ground::kTouchdownSinkMaxFps", "fps", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown", "tables/ground/landing.yaml", "Largest main-gear sink rate at touchdown that counts as a landing inside the criteria.",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kTouchdownSinkMaxFps; }},
    {"touchdown_sink_structural", "constant", "b720::tables::ground::kTouchdownSinkStructuralFps", "fps", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown", "tables/ground/landing.yaml", "Main-gear sink rate at touchdown beyond which the contact is a crash (outcome crashed), whatever the struts then do.",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kTouchdownSinkStructuralFps; }},
    {"touchdown_bank_max", "constant", "b720::tables::ground::kTouchdownBankMaxDeg", "deg", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown", "tables/ground/landing.yaml", "Largest bank at touchdown inside the criteria (either side).",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kTouchdownBankMaxDeg; }},
    {"touchdown_pitch_min", "constant", "b720::tables::ground::kTouchdownPitchMinDeg", "deg", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown", "tables/ground/landing.yaml", "Least pitch attitude at touchdown inside the criteria (below it the nose gear lands first).",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kTouchdownPitchMinDeg; }},
    {"touchdown_pitch_max", "constant", "b720::tables::ground::kTouchdownPitchMaxDeg", "deg", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown", "tables/ground/landing.yaml", "Largest pitch attitude at touchdown inside the criteria.",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kTouchdownPitchMaxDeg; }},
    {"touchdown_speed_min", "constant", "b720::tables::ground::kTouchdownSpeedMinKt", "kt", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION; Text 190 KIAS with flaps 50", "tables/ground/landing.yaml", "Least equivalent airspeed at touchdown inside the criteria.",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kTouchdownSpeedMinKt; }},
    {"touchdown_speed_reference_weight", "constant", "b720::tables::ground::kTouchdownSpeedReferenceWeightLbf", "lbf", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION; Text 190 KIAS with flaps 50", "tables/ground/landing.yaml", "Weight the touchdown speed limits are written for. At another weight both limits are multiplied by sqrt(weight / this): the stall speed, and with it the approach speed, go with the square root of the weight (same lift coefficient).",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kTouchdownSpeedReferenceWeightLbf; }},
    {"glideslope_monitor_floor_height", "constant", "b720::tables::ground::kGlideslopeMonitorFloorHeightFt", "ft", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION; Text glide slope", "tables/ground/landing.yaml", "Campaign statistics (runs.csv max_glideslope_dots): the glide-slope deviation is watched from its capture down to this main-gear height. Below it the beam's angular deviation grows without meaning as the range to the antenna shrinks (a 3 ft error at 50 ft is most of a dot), and the flare takes over.",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kGlideslopeMonitorFloorHeightFt; }},
    {"approach_monitor_top_height", "constant", "b720::tables::ground::kApproachMonitorTopHeightFt", "ft", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION; Text glide slope", "tables/ground/landing.yaml", "Campaign statistics (runs.csv max_lateral_deviation_ft, max_vertical_deviation_ft): the linear deviations from the beams are watched from this main-gear height down (the lateral to touchdown, the vertical to glideslope_monitor_floor_height). Above it the intercept and the capture are still settling and a deviation in feet far out says little.",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kApproachMonitorTopHeightFt; }},
    {"touchdown_speed_max", "constant", "b720::tables::ground::kTouchdownSpeedMaxKt", "kt", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION; Text 190 KIAS with flaps 50", "tables/ground/landing.yaml", "Largest equivalent airspeed at touchdown inside the criteria.",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kTouchdownSpeedMaxKt; }},
    {"touchdown_load_factor_max", "constant", "b720::tables::ground::kTouchdownLoadFactorMax", "1", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown", "tables/ground/landing.yaml", "Largest peak normal load factor of the landing (touchdown.peak_vertical_load_factor, over rollout.yaml's landing_load_window after contact) inside the criteria.",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kTouchdownLoadFactorMax; }},
    {"touchdown_side_load_ratio_max", "constant", "b720::tables::ground::kTouchdownSideLoadRatioMax", "1", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown", "tables/ground/landing.yaml", "Largest side-load ratio of the landing inside the criteria: the largest |lateral ground force| of the gear (body y, all legs) over the largest total normal load of the legs, both over rollout.yaml's landing_load_window after contact (a crabbed contact's tyre side force).",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kTouchdownSideLoadRatioMax; }},
    {"touchdown_nose_gear_first_max", "constant", "b720::tables::ground::kTouchdownNoseGearFirstMax", "1", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown", "tables/ground/landing.yaml", "Nose gear first: the touchdown's nose_gear_first flag (1 when the nose gear touched before the mains, else 0) must not exceed this; 0, no nose-first contact inside the criteria.",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kTouchdownNoseGearFirstMax; }},
    {"outboard_gear_edge_margin", "constant", "b720::tables::ground::kOutboardGearEdgeMarginFt", "ft", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown", "tables/ground/landing.yaml", "How far inside the runway's edge the outboard main gear must stay: the criterion outboard_gear_from_centreline_ft is judged against the runway's half width minus this, from contact over rollout.yaml's landing_load_window.",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kOutboardGearEdgeMarginFt; }},
    {"nacelle_clearance_min", "constant", "b720::tables::ground::kNacelleClearanceMinFt", "ft", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown", "tables/ground/landing.yaml", "Least height of the lowest engine nacelle (airframe.yaml's four) above the runway, from contact over rollout.yaml's landing_load_window, inside the criteria (below 0 it has struck: a crash).",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kNacelleClearanceMinFt; }},
    {"wingtip_clearance_min", "constant", "b720::tables::ground::kWingtipClearanceMinFt", "ft", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION; Text touchdown", "tables/ground/landing.yaml", "Least height of the lower wingtip above the runway, from contact over rollout.yaml's landing_load_window, inside the criteria.",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kWingtipClearanceMinFt; }},
    {"sink_gate_high_height", "constant", "b720::tables::ground::kSinkGateHighHeightFt", "ft", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION; Text flare", "tables/ground/landing.yaml", "Campaign metric sink_100ft_fps: the main-gear sink rate as the main gear passes this height above the runway, going down (the first time).",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kSinkGateHighHeightFt; }},
    {"sink_gate_middle_height", "constant", "b720::tables::ground::kSinkGateMiddleHeightFt", "ft", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION; Text flare", "tables/ground/landing.yaml", "Campaign metrics sink_50ft_fps, headwind_kt and crosswind_kt: the main-gear sink rate, and the mean wind's components along and across the runway, as the main gear passes this height, going down (the first time).",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kSinkGateMiddleHeightFt; }},
    {"sink_gate_low_height", "constant", "b720::tables::ground::kSinkGateLowHeightFt", "ft", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION; Text flare", "tables/ground/landing.yaml", "Campaign metric sink_20ft_fps: the main-gear sink rate as the main gear passes this height, going down (the first time).",
     std::span<const RegistryInput>(),
     [](const double*) { return ground::kSinkGateLowHeightFt; }},
};

}  // namespace

std::span<const RegistryEntry> GroundLandingEntries() noexcept { return kEntries; }

}  // namespace b720::tables
