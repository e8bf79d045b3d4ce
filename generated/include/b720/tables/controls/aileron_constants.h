// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/controls/aileron.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/controls/aileron.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::controls {

/// Inboard aileron quadrant motion per wheel motion. [deg/deg]
/// Table 17, 20 (report)
/// Stated .222; the factors multiply to 0.22212230215827342.
inline constexpr double kAilQuadrantPerWheelDegPerDeg = 0.222;

/// Commanded aileron tab motion per quadrant motion. [deg/deg]
/// Table 17, 20 (report)
/// Stated 1.65; the factors multiply to 1.6470588235294117.
inline constexpr double kAilTabPerQuadrantDegPerDeg = 1.65;

/// Commanded aileron tab motion per wheel motion. [deg/deg]
/// Table 17, 20 (report)
/// Stated .366; the factors multiply to 0.36629999999999996.
inline constexpr double kAilTabPerWheelDegPerDeg = 0.366;

/// Aileron quadrant motion per autopilot servo motion. [deg/deg]
/// Table 20 (erratum); erratum, chose stated .1685
/// Stated .1685; the factors multiply to 0.16861510791366907.
inline constexpr double kAilQuadrantPerServoDegPerDeg = 0.1685;

/// Commanded aileron tab motion per servo motion. [deg/deg]
/// Table 20 (report)
/// Stated .278; the factors multiply to 0.278025.
inline constexpr double kAilTabPerServoDegPerDeg = 0.278;

/// Aileron aerodynamic gain K_a (approach, aileron under 15 deg). [1]
/// Table 17, 20 (report)
inline constexpr double kAileronAeroGain = 1.27;

/// Inboard aileron motion per commanded tab motion, K_a/(1 + K_a), approach. [deg/deg]
/// Table 17, 20 (report)
/// Stated .56; the factors multiply to 0.5594713656387665.
inline constexpr double kAileronPerTabDegPerDeg = 0.56;

/// Inboard aileron motion per servo motion, approach. [deg/deg]
/// Table 20 (report)
/// Stated .156; the factors multiply to 0.15568000000000004.
inline constexpr double kAileronPerServoDegPerDeg = 0.156;

/// Wheel rim radius at which wheel force is measured. [in]
/// Section WHEEL FORCE CHARACTERISTICS; Text 7 in. radius (report)
inline constexpr double kWheelRadiusIn = 7.0;

/// Wheel force due to system friction (sign of wheel rate). [lbf]
/// Section WHEEL FORCE CHARACTERISTICS (report)
inline constexpr double kWheelFrictionLbf = 4.5;

/// Control-system inertia as wheel force per wheel acceleration. [lbf*s2/deg]
/// Section WHEEL FORCE CHARACTERISTICS; Text I = .00224 (pound wheel force)/(deg/sec^2) (report)
inline constexpr double kWheelInertiaLbfS2PerDeg = 0.00224;

/// Aerodynamic wheel-force gradient inside +/-dw1, flaps up (F = .00151 q dw). [lbf/(psf*deg)]
/// Section WHEEL FORCE CHARACTERISTICS (report)
inline constexpr double kWheelAeroGradientFlapsUpLbfPerPsfDeg = 0.00151;

/// Aerodynamic wheel-force gradient inside +/-dw1, flaps 30-50 (F = .0023 q dw). [lbf/(psf*deg)]
/// Section WHEEL FORCE CHARACTERISTICS (report)
inline constexpr double kWheelAeroGradientFlapsDownLbfPerPsfDeg = 0.0023;

/// Aerodynamic wheel-force gradient between dw1 and dw2 (aileron on its stop, tab still moving), flaps up. [lbf/(psf*deg)]
/// Section WHEEL FORCE CHARACTERISTICS (erratum); erratum, chose .0032
inline constexpr double kWheelAeroTabGradientFlapsUpLbfPerPsfDeg = 0.0032;

/// Aerodynamic wheel-force gradient between dw1 and dw2, flaps 30-50. [lbf/(psf*deg)]
/// Section WHEEL FORCE CHARACTERISTICS (erratum); erratum, chose .00708
inline constexpr double kWheelAeroTabGradientFlapsDownLbfPerPsfDeg = 0.00708;

/// Control-wheel travel either side of neutral (what a scenario's wheel input may ask for). [deg]
/// Section WHEEL FORCE CHARACTERISTICS (estimated)
inline constexpr double kWheelTravelDeg = 120.0;

/// Cable-stretch force law F_RATE = .025 dw2 + 7.92 (dw - dw2): the constant per degree of dw2. [lbf/deg]
/// Section WHEEL FORCE CHARACTERISTICS (report)
inline constexpr double kCableStretchBaseLbfPerDeg = 0.025;

/// Cable-stretch force gradient beyond dw2 (F_RATE = .025 dw2 + 7.92 (dw - dw2)). [lbf/deg]
/// Section WHEEL FORCE CHARACTERISTICS (report)
inline constexpr double kCableStretchGradientLbfPerDeg = 7.92;

/// Wheel angle correction for cable stretch: dw' = dw + .187 sum(forces). [deg/lbf]
/// Section WHEEL FORCE CHARACTERISTICS (report)
inline constexpr double kCableStretchCorrectionDegPerLbf = 0.187;

/// Inboard aileron deflection stop. [deg]
/// Section WHEEL FORCE CHARACTERISTICS; Text dw1 corresponds to wheel angle when aileron reaches stops (estimated)
inline constexpr double kAileronInboardStopDeg = 17.0;

/// Outboard aileron deflection limit with flaps down. [deg]
/// Section WHEEL FORCE CHARACTERISTICS; Text limit aileron angle is defined by outboard aileron reaching 20 deg (report)
inline constexpr double kAileronOutboardStopDeg = 20.0;

}  // namespace b720::tables::controls
