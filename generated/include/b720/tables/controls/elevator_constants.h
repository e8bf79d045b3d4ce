// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/controls/elevator.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/controls/elevator.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::controls {

/// Elevator quadrant motion per column motion (angular). [deg/deg]
/// Table 16, 19 (report)
/// Stated 1.66; the factors multiply to 1.6629044394281414.
inline constexpr double kElevQuadrantPerColumnDegDegPerDeg = 1.66;

/// Elevator quadrant motion per inch of column. [deg/in]
/// Table 16, 19 (report)
/// Stated 2.76; the factors multiply to 2.7570434782608695.
inline constexpr double kElevQuadrantPerColumnDegPerIn = 2.76;

/// Commanded tab motion per quadrant motion. [deg/deg]
/// Table 16, 19 (erratum); erratum, chose Table 19: 3.16
/// Stated 2.06; the factors multiply to 2.0629072092876664.
inline constexpr double kElevTabPerQuadrantDegPerDeg = 2.06;

/// Commanded elevator tab motion per inch of column. [deg/in]
/// Table 16, 19 (report)
/// Stated 5.69; the factors multiply to 5.6856.
inline constexpr double kElevTabPerColumnDegPerIn = 5.69;

/// Elevator quadrant motion per autopilot servo motion. [deg/deg]
/// Table 19 (report)
/// Stated .202; the factors multiply to 0.20154788777813606.
inline constexpr double kElevQuadrantPerServoDegPerDeg = 0.202;

/// Commanded tab motion per autopilot servo motion. [deg/deg]
/// Table 19 (report)
/// Stated .416; the factors multiply to 0.41612000000000005.
inline constexpr double kElevTabPerServoDegPerDeg = 0.416;

/// Elevator aerodynamic gain K_e (approach configuration, elevator under 10 deg). [1]
/// Table 16, 19 (report)
inline constexpr double kElevatorAeroGain = 1.67;

/// Elevator motion per commanded tab motion, K_e/(1 + K_e), approach. [deg/deg]
/// Table 16, 19 (report)
/// Stated .625; the factors multiply to 0.6254681647940075.
inline constexpr double kElevatorPerTabDegPerDeg = 0.625;

/// Elevator motion per autopilot servo motion, approach. [deg/deg]
/// Table 19 (report)
/// Stated .26; the factors multiply to 0.26.
inline constexpr double kElevatorPerServoDegPerDeg = 0.26;

/// Elevator travel, trailing edge up (negative), relative to the stabilizer. [deg]
/// Section LONGITUDINAL CONTROL SYSTEM; Text 23.5 deg up (report)
inline constexpr double kElevatorUpLimitDeg = -23.5;

/// Elevator travel, trailing edge down, relative to the stabilizer. [deg]
/// Section LONGITUDINAL CONTROL SYSTEM; Text 15 deg down (report)
inline constexpr double kElevatorDownLimitDeg = 15.0;

/// Stabilizer incidence travel, lower end. [deg]
/// Section LONGITUDINAL CONTROL SYSTEM; Text -13 deg to +1.5 deg (report)
inline constexpr double kStabilizerMinDeg = -13.0;

/// Stabilizer incidence travel, upper end. [deg]
/// Section LONGITUDINAL CONTROL SYSTEM; Text -13 deg to +1.5 deg (report)
inline constexpr double kStabilizerMaxDeg = 1.5;

/// Electric stabilizer trim rate. [deg/s]
/// Section LONGITUDINAL CONTROL SYSTEM; Text electric motor actuated by control switches (estimated)
inline constexpr double kStabilizerTrimRateDegps = 0.5;

/// Last part of elevator travel where the ground gust dampers engage (no effect in flight). [deg]
/// Section LONGITUDINAL CONTROL SYSTEM (report)
inline constexpr double kElevatorDamperBandDeg = 5.0;

/// Tab hinge-moment gearing G S c of the stick-force equation F = F_spring + C_Ht q G S c + F_friction. [ft2]
/// Section LONGITUDINAL CONTROL SYSTEM; Text GSc = 11.43 ft^2 (report)
inline constexpr double kStickForceGscFt2 = 11.43;

/// Column friction force (acts against column motion). [lbf]
/// Section LONGITUDINAL CONTROL SYSTEM; Text F_friction = +/-2 lb (report)
inline constexpr double kStickFrictionLbf = 2.0;

/// Column travel forward of neutral. [in]
/// Figure 40 (estimated)
inline constexpr double kColumnForwardTravelIn = 4.5;

/// Column travel aft of neutral. [in]
/// Figure 40 (estimated)
inline constexpr double kColumnAftTravelIn = 7.0;

}  // namespace b720::tables::controls
