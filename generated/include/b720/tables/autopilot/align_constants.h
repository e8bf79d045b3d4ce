// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/align.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/autopilot/align.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::autopilot {

/// Main-gear radio height below which the flare's runway align engages (LOCALIZER track, FLARE). [ft]
/// Section FLARE MODE; Text no decrab given (estimated)
inline constexpr double kAlignHeightFt = 20.0;

/// Rate at which the align's heading command moves from the crab to the runway heading. [degps]
/// Section FLARE MODE; Text no decrab given (estimated)
inline constexpr double kAlignDecrabRateDegps = 4.0;

/// Rudder servo per degree of heading error from the align's heading command (+ servo yaws the nose left; a nose right of the command asks for +). [deg/deg]
/// Figure 67 (estimated)
inline constexpr double kAlignHeadingGainDegPerDeg = 6.0;

/// Rudder servo per deg/s of yaw rate during the align (damps the alignment). [deg/degps]
/// Figure 67 (estimated)
inline constexpr double kAlignYawRateGainDegPerDegps = 15.0;

/// Rudder-servo travel in the align (the other modes keep servo_limit). [deg]
/// Figure 67 (estimated)
inline constexpr double kAlignRudderServoLimitDeg = 100.0;

/// Bank limit in the align (command and achieved bank). [deg]
/// Section FLARE MODE (estimated)
inline constexpr double kAlignBankLimitDeg = 2.5;

/// Time by which the bank envelope leads the bank with the roll rate (the envelope acts on bank + lead x roll rate). [s]
/// Figure 65 (estimated)
inline constexpr double kBankEnvelopeLeadS = 0.3;

/// Aileron servo per degree of led bank beyond the bank limit (opposing it). [deg/deg]
/// Figure 65 (estimated)
inline constexpr double kBankEnvelopeGainDegPerDeg = 5.0;

/// Led bank beyond which the align stops decrabbing and gives crab back (align_bank_relax_gain). [deg]
/// Section FLARE MODE (estimated)
inline constexpr double kAlignRudderBankLimitDeg = 3.0;

/// Rate at which the align's heading command goes back toward the crab per degree of led bank beyond the limit. [1/s]
/// Figure 67 (estimated)
inline constexpr double kAlignBankRelaxGainPerS = 2.0;

/// Aileron-servo travel in the align and the flare under LOCALIZER (the other modes keep aileron_servo_limit). [deg]
/// Figure 65 (estimated)
inline constexpr double kAlignAileronServoLimitDeg = 158.0;

/// Share of align_aileron_servo_limit beyond which the roll channel's aileron demand stops the decrab and gives crab back, as align_rudder_bank_limit does on the bank (the demand beyond it, over align_roll_gain, counts as led bank beyond that limit). [1]
/// Figure 65 (estimated)
inline constexpr double kAlignAileronRelaxFraction = 0.6;

/// The align engages below align_height once the main-gear height is within this many seconds of the present sink from the runway. [s]
/// Section FLARE MODE; Text no decrab given (estimated)
inline constexpr double kAlignTimeToContactS = 4.0;

/// Least sink taken for align_time_to_contact (a float at no sink still ends in a decrab). [fps]
/// Section FLARE MODE; Text no decrab given (estimated)
inline constexpr double kAlignSinkFloorFps = 1.0;

/// Aileron servo per degree of sideslip in the align (+ sideslip, nose left of the air path, asks for right aileron). [deg/deg]
/// Figure 65 (estimated)
inline constexpr double kAlignSideslipAileronGainDegPerDeg = 12.0;

/// Aileron servo per deg/s of yaw rate in the align (+ yaw rate, nose right, asks for left aileron): the roll due to yaw rate of the decrab met as it builds. [deg/degps]
/// Figure 65 (estimated)
inline constexpr double kAlignYawRateAileronGainDegPerDegps = 6.0;

/// Aileron-servo rate in the align and the flare under LOCALIZER (the other modes keep aileron_servo_rate_limit). [degps]
/// Figure 65 (estimated)
inline constexpr double kAlignAileronServoRateLimitDegps = 200.0;

/// Aileron servo per degree of bank error in the align and the flare under LOCALIZER (roll_attitude_gain elsewhere). [deg/deg]
/// Figure 65 (estimated)
inline constexpr double kAlignRollGainDegPerDeg = 20.0;

/// Aileron servo per deg/s of roll rate in the align and the flare under LOCALIZER (roll_rate_gain elsewhere). [deg/degps]
/// Figure 65 (estimated)
inline constexpr double kAlignRollRateGainDegPerDegps = 30.0;

/// Crab the align leaves, toward the wind (its heading command ends this far from the runway heading). [deg]
/// Section FLARE MODE (estimated)
inline constexpr double kAlignResidualCrabDeg = 3.0;

/// Bank command added in the align per degree of crab (+ nose right of the runway, the wind from the right: + right wing down), inside the align's bank limit. [deg/deg]
/// Section FLARE MODE; Text no decrab given (estimated)
inline constexpr double kAlignUpwindBankPerCrabDegPerDeg = 0.5;

}  // namespace b720::tables::autopilot
