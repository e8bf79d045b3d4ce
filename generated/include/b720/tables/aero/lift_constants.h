// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aero/lift.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/aero/lift.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::aero {

/// Lift due to stabilizer angle from its -4 deg reference, C_L_SFRL (multiplies S_FRL + 4). [1/deg]
/// Table 4; Text C_LSFRL is constant over the flight range of interest and is equal to .01/degree (report)
inline constexpr double kClStabilizerPerDeg = 0.01;

/// Stabilizer angle at which the basic lift and moment data hold (the 4 in S_FRL + 4). [deg]
/// Table 4; Text change of stabilizer angle from S_FRL = -4 (report)
inline constexpr double kStabilizerReferenceDeg = -4.0;

/// Lift due to elevator angle, C_L_de. [1/deg]
/// Table 4; Text C_Lde = .0042/degree over the flight range of interest (report)
inline constexpr double kClElevatorPerDeg = 0.0042;

/// Flap angle at which the flaps-down airbrake data (Figures 9, 12, 16) begin. Between flaps up and this angle the airbrake increments blend linearly from the flaps-up data. [deg]
/// Figure 9, 12, 16; Text Linear interpolation may be assumed between the flaps up and the flaps down conditions (estimated)
inline constexpr double kAirbrakeFlapsDownStartDeg = 30.0;

}  // namespace b720::tables::aero
