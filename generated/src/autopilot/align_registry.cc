// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/align.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/autopilot/align.h"

namespace b720::tables {
namespace {

constexpr RegistryEntry kEntries[] = {
    {"align_height", "constant", "b720::tables::autopilot::kAlignHeightFt", "ft", "estimated",
     "Section FLARE MODE; Text no decrab given", "tables/autopilot/align.yaml", "Main-gear radio height below which the flare's runway align engages (LOCALIZER track, FLARE).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kAlignHeightFt; }},
    {"align_decrab_rate", "constant", "b720::tables::autopilot::kAlignDecrabRateDegps", "degps", "estimated",
     "Section FLARE MODE; Text no decrab given", "tables/autopilot/align.yaml", "Rate at which the align's heading command moves from the crab to the runway heading.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kAlignDecrabRateDegps; }},
    {"align_heading_gain", "constant", "b720::tables::autopilot::kAlignHeadingGainDegPerDeg", "deg/deg", "estimated",
     "Figure 67", "tables/autopilot/align.yaml", "Rudder servo per degree of heading error from the align's heading command (+ servo yaws the nose left; a nose right of the command asks for +).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kAlignHeadingGainDegPerDeg; }},
    {"align_yaw_rate_gain", "constant", "b720::tables::autopilot::kAlignYawRateGainDegPerDegps", "deg/degps", "estimated",
     "Figure 67", "tables/autopilot/align.yaml", "Rudder servo per deg/s of yaw rate during the align (damps the alignment).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kAlignYawRateGainDegPerDegps; }},
    {"align_rudder_servo_limit", "constant", "b720::tables::autopilot::kAlignRudderServoLimitDeg", "deg", "estimated",
     "Figure 67", "tables/autopilot/align.yaml", "Rudder-servo travel in the align (the other modes keep servo_limit).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kAlignRudderServoLimitDeg; }},
    {"align_bank_limit", "constant", "b720::tables::autopilot::kAlignBankLimitDeg", "deg", "estimated",
     "Section FLARE MODE", "tables/autopilot/align.yaml", "Bank limit in the align (command and achieved bank).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kAlignBankLimitDeg; }},
    {"bank_envelope_lead", "constant", "b720::tables::autopilot::kBankEnvelopeLeadS", "s", "estimated",
     "Figure 65", "tables/autopilot/align.yaml", "Time by which the bank envelope leads the bank with the roll rate (the envelope acts on bank + lead x roll rate).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kBankEnvelopeLeadS; }},
    {"bank_envelope_gain", "constant", "b720::tables::autopilot::kBankEnvelopeGainDegPerDeg", "deg/deg", "estimated",
     "Figure 65", "tables/autopilot/align.yaml", "Aileron servo per degree of led bank beyond the bank limit (opposing it).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kBankEnvelopeGainDegPerDeg; }},
    {"align_rudder_bank_limit", "constant", "b720::tables::autopilot::kAlignRudderBankLimitDeg", "deg", "estimated",
     "Section FLARE MODE", "tables/autopilot/align.yaml", "Led bank beyond which the align stops decrabbing and gives crab back (align_bank_relax_gain).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kAlignRudderBankLimitDeg; }},
    {"align_bank_relax_gain", "constant", "b720::tables::autopilot::kAlignBankRelaxGainPerS", "1/s", "estimated",
     "Figure 67", "tables/autopilot/align.yaml", "Rate at which the align's heading command goes back toward the crab per degree of led bank beyond the limit.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kAlignBankRelaxGainPerS; }},
    {"align_aileron_servo_limit", "constant", "b720::tables::autopilot::kAlignAileronServoLimitDeg", "deg", "estimated",
     "Figure 65", "tables/autopilot/align.yaml", "Aileron-servo travel in the align and the flare under LOCALIZER (the other modes keep aileron_servo_limit).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kAlignAileronServoLimitDeg; }},
    {"align_aileron_relax_fraction", "constant", "b720::tables::autopilot::kAlignAileronRelaxFraction", "1", "estimated",
     "Figure 65", "tables/autopilot/align.yaml", "Share of align_aileron_servo_limit beyond which the roll channel's aileron demand stops the decrab and gives crab back, as align_rudder_bank_limit does on the bank (the demand beyond it, over align_roll_gain, counts as led bank beyond that limit).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kAlignAileronRelaxFraction; }},
    {"align_time_to_contact", "constant", "b720::tables::autopilot::kAlignTimeToContactS", "s", "estimated",
     "Section FLARE MODE; Text no decrab given", "tables/autopilot/align.yaml", "The align engages below align_height once the main-gear height is within this many seconds of the present sink from the runway.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kAlignTimeToContactS; }},
    {"align_sink_floor", "constant", "b720::tables::autopilot::kAlignSinkFloorFps", "fps", "estimated",
     "Section FLARE MODE; Text no decrab given", "tables/autopilot/align.yaml", "Least sink taken for align_time_to_contact (a float at no sink still ends in a decrab).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kAlignSinkFloorFps; }},
    {"align_sideslip_aileron_gain", "constant", "b720::tables::autopilot::kAlignSideslipAileronGainDegPerDeg", "deg/deg", "estimated",
     "Figure 65", "tables/autopilot/align.yaml", "Aileron servo per degree of sideslip in the align (+ sideslip, nose left of the air path, asks for right aileron).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kAlignSideslipAileronGainDegPerDeg; }},
    {"align_yaw_rate_aileron_gain", "constant", "b720::tables::autopilot::kAlignYawRateAileronGainDegPerDegps", "deg/degps", "estimated",
     "Figure 65", "tables/autopilot/align.yaml", "Aileron servo per deg/s of yaw rate in the align (+ yaw rate, nose right, asks for left aileron): the roll due to yaw rate of the decrab met as it builds.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kAlignYawRateAileronGainDegPerDegps; }},
    {"align_aileron_servo_rate_limit", "constant", "b720::tables::autopilot::kAlignAileronServoRateLimitDegps", "degps", "estimated",
     "Figure 65", "tables/autopilot/align.yaml", "Aileron-servo rate in the align and the flare under LOCALIZER (the other modes keep aileron_servo_rate_limit).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kAlignAileronServoRateLimitDegps; }},
    {"align_roll_gain", "constant", "b720::tables::autopilot::kAlignRollGainDegPerDeg", "deg/deg", "estimated",
     "Figure 65", "tables/autopilot/align.yaml", "Aileron servo per degree of bank error in the align and the flare under LOCALIZER (roll_attitude_gain elsewhere).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kAlignRollGainDegPerDeg; }},
    {"align_roll_rate_gain", "constant", "b720::tables::autopilot::kAlignRollRateGainDegPerDegps", "deg/degps", "estimated",
     "Figure 65", "tables/autopilot/align.yaml", "Aileron servo per deg/s of roll rate in the align and the flare under LOCALIZER (roll_rate_gain elsewhere).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kAlignRollRateGainDegPerDegps; }},
    {"align_residual_crab", "constant", "b720::tables::autopilot::kAlignResidualCrabDeg", "deg", "estimated",
     "Section FLARE MODE", "tables/autopilot/align.yaml", "Crab the align leaves, toward the wind (its heading command ends this far from the runway heading).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kAlignResidualCrabDeg; }},
    {"align_upwind_bank_per_crab", "constant", "b720::tables::autopilot::kAlignUpwindBankPerCrabDegPerDeg", "deg/deg", "estimated",
     "Section FLARE MODE; Text no decrab given", "tables/autopilot/align.yaml", "Bank command added in the align per degree of crab (+ nose right of the runway, the wind from the right: + right wing down), inside the align's bank limit.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kAlignUpwindBankPerCrabDegPerDeg; }},
};

}  // namespace

std::span<const RegistryEntry> AutopilotAlignEntries() noexcept { return kEntries; }

}  // namespace b720::tables
