// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/controls/rudder.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/controls/rudder.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::controls {

/// Rudder quadrant motion per pedal motion, programmed boost. [deg/in]
/// Table 18, 22 (erratum); erratum, chose stated 9.925
/// Stated 9.925; the factors multiply to 9.925596389426179.
inline constexpr double kRudQuadrantPerPedalDegPerIn = 9.925;

/// Rudder motion per quadrant motion, programmed boost. [deg/deg]
/// Table 18, 22 (erratum); erratum, chose stated .835
/// Stated .835; the factors multiply to 0.8359856630824372.
inline constexpr double kRudderPerQuadrantDegPerDeg = 0.835;

/// Rudder motion per pedal motion, programmed boost. [deg/in]
/// Table 18, 22 (erratum); erratum, chose stated 8.30
/// Stated 8.30; the factors multiply to 8.287375.
inline constexpr double kRudderPerPedalDegPerIn = 8.3;

/// Tab input rod motion per pedal motion. [in/in]
/// Table 18, 22 (report)
/// Stated .730; the factors multiply to 0.7297358624669256.
inline constexpr double kRudTabRodPerPedalInPerIn = 0.73;

/// Valve input rod motion per tab input rod motion. [in/in]
/// Table 18, 22 (report)
/// Stated .893; the factors multiply to 0.8929384965831435.
inline constexpr double kRudValvePerTabRodInPerIn = 0.893;

/// Rudder motion per main-piston (valve) motion. [deg/in]
/// Table 18, 21, 22 (erratum); erratum, chose stated 12.72
/// Stated 12.72; the factors multiply to 12.733333333333333.
inline constexpr double kRudderPerValveDegPerIn = 12.72;

/// Rudder quadrant motion per autopilot servo motion. [deg/deg]
/// Table 22 (report)
/// Stated .263; the factors multiply to 0.26260504201680673.
inline constexpr double kRudQuadrantPerServoDegPerDeg = 0.263;

/// Rudder motion per autopilot servo motion. [deg/deg]
/// Table 22 (report)
/// Stated .220; the factors multiply to 0.219605.
inline constexpr double kRudderPerServoDegPerDeg = 0.22;

/// Pedal motion per autopilot servo motion. [in/deg]
/// Table 22 (report)
/// Stated .0265; the factors multiply to 0.026498740554156172.
inline constexpr double kPedalPerServoInPerDeg = 0.0265;

/// Full-time yaw damper system: manual input motion per pedal motion. [in/in]
/// Table 21 (erratum); erratum, chose stated .775
/// Stated .775; the factors multiply to 0.7725682355469589.
inline constexpr double kYtdManualPerPedalInPerIn = 0.775;

/// Full-time yaw damper system: control valve motion per manual input motion. [in/in]
/// Table 21 (erratum); erratum, chose stated 1.241
/// Stated 1.241; the factors multiply to 1.2429118199536127.
inline constexpr double kYtdValvePerManualInPerIn = 1.241;

/// Full-time yaw damper system: control valve motion per main piston motion. [in/in]
/// Table 21 (report)
/// Stated .95; the factors multiply to 0.9491326625100316.
inline constexpr double kYtdValvePerPistonInPerIn = 0.95;

/// Full-time yaw damper system: rudder motion per pedal motion. [deg/in]
/// Table 21 (erratum); erratum, chose stated 12.91
/// Stated 12.91; the factors multiply to 12.87766105263158.
inline constexpr double kYtdRudderPerPedalDegPerIn = 12.91;

/// Full-time yaw damper system: control valve motion per yaw-damper piston motion. [in/in]
/// Table 21 (erratum); erratum, chose stated 1.112
/// Stated 1.112; the factors multiply to 1.0824742268041239.
inline constexpr double kYtdValvePerDamperInPerIn = 1.112;

/// Full-time yaw damper system: rudder motion per yaw-damper piston motion. [deg/in]
/// Table 21 (erratum); erratum, chose stated 14.92
/// Stated 14.92; the factors multiply to 14.88909473684211.
inline constexpr double kYtdRudderPerDamperDegPerIn = 14.92;

/// Rudder tab to rudder ratio in the programmed-boost range (dt/dr). [deg/deg]
/// Figure 55; Section DIRECTIONAL CONTROL SYSTEM (report)
inline constexpr double kRudderTabRatioDegPerDeg = -0.4;

/// Upper end of the programmed-boost range (tab balancing), rudder deflection. [deg]
/// Section DIRECTIONAL CONTROL SYSTEM (report)
inline constexpr double kRudderProgrammedBoostLimitDeg = 17.0;

/// Rudder deflection limit (end of the full-time boost range). [deg]
/// Section DIRECTIONAL CONTROL SYSTEM; Text full time boost range extends from 17 to 25 deg (report)
inline constexpr double kRudderLimitDeg = 25.0;

/// Rudder deflection at which the tab reverses from balancing to anti-balancing (full boost). [deg]
/// Section DIRECTIONAL CONTROL SYSTEM (report)
inline constexpr double kRudderTabReversalDeg = -6.8;

/// Rudder deflection of maximum anti-balancing tab action (full boost). [deg]
/// Section DIRECTIONAL CONTROL SYSTEM (report)
inline constexpr double kRudderTabMaxAntibalanceDeg = 20.0;

/// Pedal air-load force per unit q and tab hinge coefficient: F_A/q = -20.1 C_ht. [lbf/psf]
/// Figure 53 (report)
inline constexpr double kPedalForcePerTabHingeLbfPerPsf = -20.1;

/// Pedal inertia force per rudder acceleration (F_inertia = .0916 dr'' - .0635 dr). [lbf*s2/deg]
/// Section DIRECTIONAL CONTROL FORCES (report)
inline constexpr double kPedalInertiaAccelLbfS2PerDeg = 0.0916;

/// Pedal force term per rudder deflection in F_inertia = .0916 dr'' - .0635 dr. [lbf/deg]
/// Section DIRECTIONAL CONTROL FORCES (report)
inline constexpr double kPedalInertiaDeflectionLbfPerDeg = -0.0635;

/// Pedal friction force. [lbf]
/// Section DIRECTIONAL CONTROL FORCES; Text F_Frict = +/-8 lbs (report)
inline constexpr double kPedalFrictionLbf = 8.0;

/// Forward pedal stop. [in]
/// Figure 55; Text FORWARD PEDAL STOPS AT 12.36 deg (4.2 in) (report)
inline constexpr double kPedalForwardStopIn = 4.2;

/// Forward pedal stop as pedal angle. [deg]
/// Figure 55; Text FORWARD PEDAL STOPS AT 12.36 deg (4.2 in) (report)
inline constexpr double kPedalForwardStopAngleDeg = 12.36;

/// 'Q' bellows pedal force per psf of dynamic pressure per inch of pedal (full-time boost range). [lbf/(psf*deg)]
/// Figure 52 (estimated)
inline constexpr double kQBellowsGradientLbfPerPsfDeg = 0.064;

/// 'Q' bellows mechanical spring force per inch of pedal. [lbf/in]
/// Figure 52 (estimated)
inline constexpr double kQSpringGradientLbfPerIn = 5.0;

/// Rudder trim spring force per inch of pedal from the trim position (boost off). [lbf/in]
/// Figure 57 (estimated)
inline constexpr double kRudderTrimSpringGradientLbfPerIn = 15.0;

/// First-order lag of the rudder power control unit (programmed boost). [s]
/// Figure 64; Section Programmed Boost (estimated)
inline constexpr double kRudderPcuTimeConstantS = 0.1;

}  // namespace b720::tables::controls
