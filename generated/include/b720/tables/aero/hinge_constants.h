// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aero/hinge.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/aero/hinge.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::aero {

/// Elevator hinge moment due to angle of attack, C_he_alpha. [1/deg]
/// Section HINGE MOMENT EQUATIONS (estimated)
inline constexpr double kChElevatorAlphaPerDeg = -0.0025;

/// Elevator hinge moment due to elevator deflection, C_he_de. [1/deg]
/// Section HINGE MOMENT EQUATIONS (estimated)
inline constexpr double kChElevatorDeltaPerDeg = -0.006;

/// Elevator hinge moment due to tab deflection (tab measured in the sense that drives the elevator the same way), C_he_dt. [1/deg]
/// Section HINGE MOMENT EQUATIONS (estimated)
inline constexpr double kChElevatorTabPerDeg = 0.01;

/// Elevator hinge moment due to elevator rate, C_he_de-dot. [s/deg]
/// Section HINGE MOMENT EQUATIONS (estimated)
inline constexpr double kChElevatorRateSPerDeg = -0.00012;

/// Aileron hinge moment due to sideslip, C_ha_beta. [1/deg]
/// Section HINGE MOMENT EQUATIONS (estimated)
inline constexpr double kChAileronBetaPerDeg = -0.0002;

/// Aileron hinge moment due to roll rate, C_ha_p, per deg/s. [s/deg]
/// Section HINGE MOMENT EQUATIONS (estimated)
inline constexpr double kChAileronRollRateSPerDeg = -0.0001;

/// Aileron hinge moment due to aileron deflection, C_ha_da. [1/deg]
/// Section HINGE MOMENT EQUATIONS (estimated)
inline constexpr double kChAileronDeltaPerDeg = -0.0055;

/// Aileron hinge moment due to tab deflection, C_ha_dt. [1/deg]
/// Section HINGE MOMENT EQUATIONS (estimated)
inline constexpr double kChAileronTabPerDeg = 0.006985;

/// Aileron hinge moment due to aileron rate, C_ha_da-dot, per deg/s. [s/deg]
/// Section HINGE MOMENT EQUATIONS (estimated)
inline constexpr double kChAileronRateSPerDeg = -0.0001;

/// Rudder hinge moment due to sideslip, C_hr_beta (tab balancing mode only). [1/deg]
/// Section HINGE MOMENT EQUATIONS (estimated)
inline constexpr double kChRudderBetaPerDeg = -0.003;

/// Rudder hinge moment due to yaw rate, C_hr_r, per deg/s. [s/deg]
/// Section HINGE MOMENT EQUATIONS (estimated)
inline constexpr double kChRudderYawRateSPerDeg = -0.0002;

/// Rudder hinge moment due to rudder deflection, C_hr_dr. [1/deg]
/// Section HINGE MOMENT EQUATIONS (estimated)
inline constexpr double kChRudderDeltaPerDeg = -0.005;

/// Rudder hinge moment due to tab deflection, C_hr_dt. [1/deg]
/// Section HINGE MOMENT EQUATIONS (estimated)
inline constexpr double kChRudderTabPerDeg = 0.004;

/// Rudder hinge moment due to rudder rate, C_hr_dr-dot, per deg/s. [s/deg]
/// Section HINGE MOMENT EQUATIONS (estimated)
inline constexpr double kChRudderRateSPerDeg = -0.00015;

}  // namespace b720::tables::aero
