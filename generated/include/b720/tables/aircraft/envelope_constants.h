// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aircraft/envelope.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/aircraft/envelope.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::aircraft {

/// Model validity: altitude (lower limit). [ft]
/// Section DEFINITION OF FLIGHT REGIME; Text item a (report)
inline constexpr double kEnvelopeAltitudeMinFt = 0.0;

/// Model validity: altitude (upper limit). [ft]
/// Section DEFINITION OF FLIGHT REGIME; Text item a (report)
inline constexpr double kEnvelopeAltitudeMaxFt = 20000.0;

/// Model validity: Mach number (lower limit). [1]
/// Section DEFINITION OF FLIGHT REGIME; Text item b (report)
inline constexpr double kEnvelopeMachMin = 0.1;

/// Model validity: Mach number (upper limit). [1]
/// Section DEFINITION OF FLIGHT REGIME; Text item b (report)
inline constexpr double kEnvelopeMachMax = 0.4;

/// Model validity: angle of attack (lower limit). [deg]
/// Section DEFINITION OF FLIGHT REGIME; Text item d (report)
inline constexpr double kEnvelopeAlphaMinDeg = 0.0;

/// Model validity: angle of attack (upper limit). [deg]
/// Section DEFINITION OF FLIGHT REGIME; Text item d (report)
inline constexpr double kEnvelopeAlphaMaxDeg = 10.0;

/// Model validity: sideslip (lower limit). [deg]
/// Section DEFINITION OF FLIGHT REGIME; Text item e (report)
inline constexpr double kEnvelopeBetaMinDeg = -15.0;

/// Model validity: sideslip (upper limit). [deg]
/// Section DEFINITION OF FLIGHT REGIME; Text item e (report)
inline constexpr double kEnvelopeBetaMaxDeg = 15.0;

/// Model validity: aileron (lower limit). [deg]
/// Section DEFINITION OF FLIGHT REGIME; Text item f (report)
inline constexpr double kEnvelopeAileronMinDeg = -10.0;

/// Model validity: aileron (upper limit). [deg]
/// Section DEFINITION OF FLIGHT REGIME; Text item f (report)
inline constexpr double kEnvelopeAileronMaxDeg = 10.0;

/// Model validity: speed brakes (also used as spoilers, limited per Figure 3) (lower limit). [deg]
/// Section DEFINITION OF FLIGHT REGIME; Text item g (report)
inline constexpr double kEnvelopeSpeedBrakeMinDeg = 0.0;

/// Model validity: speed brakes (also used as spoilers, limited per Figure 3) (upper limit). [deg]
/// Section DEFINITION OF FLIGHT REGIME; Text item g (report)
inline constexpr double kEnvelopeSpeedBrakeMaxDeg = 60.0;

/// Model validity: rudder (lower limit). [deg]
/// Section DEFINITION OF FLIGHT REGIME; Text item h (report)
inline constexpr double kEnvelopeRudderMinDeg = -10.0;

/// Model validity: rudder (upper limit). [deg]
/// Section DEFINITION OF FLIGHT REGIME; Text item h (report)
inline constexpr double kEnvelopeRudderMaxDeg = 10.0;

/// Model validity: elevator (lower limit). [deg]
/// Section DEFINITION OF FLIGHT REGIME; Text item i (report)
inline constexpr double kEnvelopeElevatorMinDeg = -10.0;

/// Model validity: elevator (upper limit). [deg]
/// Section DEFINITION OF FLIGHT REGIME; Text item i (report)
inline constexpr double kEnvelopeElevatorMaxDeg = 10.0;

/// Model validity: stabilizer (lower limit, most nose-up trim). [deg]
/// Section DEFINITION OF FLIGHT REGIME; Text item j (erratum); erratum, chose envelope -13 to -1.5 deg; travel -13 to +1.5 deg (controls/elevator.yaml)
inline constexpr double kEnvelopeStabilizerMinDeg = -13.0;

/// Model validity: stabilizer (upper limit). [deg]
/// Section DEFINITION OF FLIGHT REGIME; Text item j (report)
inline constexpr double kEnvelopeStabilizerMaxDeg = -1.5;

/// Model validity: roll angle (lower limit). [deg]
/// Section DEFINITION OF FLIGHT REGIME; Text item k (report)
inline constexpr double kEnvelopeRollMinDeg = -90.0;

/// Model validity: roll angle (upper limit). [deg]
/// Section DEFINITION OF FLIGHT REGIME; Text item k (report)
inline constexpr double kEnvelopeRollMaxDeg = 90.0;

/// Model validity: pitch angle (lower limit). [deg]
/// Section DEFINITION OF FLIGHT REGIME; Text item l (report)
inline constexpr double kEnvelopePitchMinDeg = -10.0;

/// Model validity: pitch angle (upper limit). [deg]
/// Section DEFINITION OF FLIGHT REGIME; Text item l (report)
inline constexpr double kEnvelopePitchMaxDeg = 10.0;

/// Configuration: trailing-edge flaps (lower limit). [deg]
/// Section DEFINITION OF FLIGHT REGIME; Text item T.E. flaps (report)
inline constexpr double kEnvelopeFlapMinDeg = 0.0;

/// Configuration: trailing-edge flaps (upper limit). [deg]
/// Section DEFINITION OF FLIGHT REGIME; Text item T.E. flaps (report)
inline constexpr double kEnvelopeFlapMaxDeg = 50.0;

/// Trailing-edge flap extension/retraction rate. [deg/s]
/// Section DEFINITION OF FLIGHT REGIME; Text Information on the rate of change from one configuration to another ... is currently not available (estimated)
inline constexpr double kFlapRateDegps = 1.25;

/// Landing-gear extension/retraction time (drag and moment increments ramp over it). [s]
/// Section DEFINITION OF FLIGHT REGIME; Text rate of change ... not available (estimated)
inline constexpr double kGearTransitTimeS = 10.0;

/// Speed-brake (symmetric spoiler) deflection rate. [deg/s]
/// Section DEFINITION OF FLIGHT REGIME; Text rate of change ... not available (estimated)
inline constexpr double kAirbrakeRateDegps = 30.0;

/// Leading-edge flap extension/retraction time. [s]
/// Section DEFINITION OF FLIGHT REGIME; Text L.E. flaps: retracted or fully extended (estimated)
inline constexpr double kLeFlapTransitTimeS = 4.0;

/// Time constant of the proportional band with which flaps, gear, airbrakes and stabilizer approach their commands (they move at their rate limits otherwise). [s]
/// Section DEFINITION OF FLIGHT REGIME; Text rate of change ... not available (estimated)
inline constexpr double kActuatorTimeConstantS = 0.1;

/// Stiffness of the mechanical stops of the free-floating elevator and aileron (surface acceleration per degree beyond the stop). [1/s2]
/// Section LONGITUDINAL CONTROL SYSTEM; Text elevator deflection limits are 23.5 deg up and 15 deg down (estimated)
inline constexpr double kSurfaceStopStiffnessPerS2 = 2000.0;

/// Damping of the surface stops (per second). [1/s]
/// Section LONGITUDINAL CONTROL SYSTEM (estimated)
inline constexpr double kSurfaceStopDampingPerS = 60.0;

}  // namespace b720::tables::aircraft
