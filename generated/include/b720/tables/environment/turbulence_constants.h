// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/environment/turbulence.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/environment/turbulence.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::environment {

/// Wind speed at 20 ft above ground for light low-altitude turbulence. [kt]
/// Figure 10 (W20 for light / moderate / severe); Section 3.7.3.1 (estimated)
inline constexpr double kTurbulenceW20LightKt = 15.0;

/// Wind speed at 20 ft above ground for moderate low-altitude turbulence. [kt]
/// Figure 10 (W20 for light / moderate / severe); Section 3.7.3.1 (estimated)
inline constexpr double kTurbulenceW20ModerateKt = 30.0;

/// Wind speed at 20 ft above ground for severe low-altitude turbulence. [kt]
/// Figure 10 (W20 for light / moderate / severe); Section 3.7.3.1 (estimated)
inline constexpr double kTurbulenceW20SevereKt = 45.0;

/// Low-altitude vertical intensity per unit W20: sigma_w = 0.1 W20. [1]
/// Section 3.7.3.1 (estimated)
inline constexpr double kTurbulenceSigmaWPerW20 = 0.1;

/// Constant term of the low-altitude law's base (0.177 + 0.000823 h). [1]
/// Section 3.7.3.1; Text L_u = L_v = h / (0.177 + 0.000823 h)^1.2 (estimated)
inline constexpr double kTurbulenceLawOffset = 0.177;

/// Height coefficient of the low-altitude law's base (0.177 + 0.000823 h), h in ft. [1/ft]
/// Section 3.7.3.1; Text L_u = L_v = h / (0.177 + 0.000823 h)^1.2 (estimated)
inline constexpr double kTurbulenceLawSlopePerFt = 0.000823;

/// Exponent of the low-altitude horizontal scale-length law. [1]
/// Section 3.7.3.1; Text L_u = L_v = h / (0.177 + 0.000823 h)^1.2 (estimated)
inline constexpr double kTurbulenceScaleExponent = 1.2;

/// Exponent of the low-altitude horizontal intensity law. [1]
/// Section 3.7.3.1; Text sigma_u / sigma_w = sigma_v / sigma_w = 1 / (0.177 + 0.000823 h)^0.4 (estimated)
inline constexpr double kTurbulenceIntensityExponent = 0.4;

/// Upper limit of the low-altitude model; below it the W20 laws hold. [ft]
/// Section 3.7.3 (estimated)
inline constexpr double kTurbulenceLowAltitudeCeilingFt = 1000.0;

/// Lower limit of the medium/high-altitude model; between the ceiling of the low-altitude model and this height the intensities and scale lengths are interpolated linearly. [ft]
/// Section 3.7.2.1 (estimated)
inline constexpr double kTurbulenceMediumAltitudeFloorFt = 2000.0;

/// Height below which the low-altitude laws are evaluated at this height instead (L_w = h vanishes at the ground; the laws are stated for the boundary layer above 20 ft or so). [ft]
/// Section 3.7.3.1; Text L_w = h (estimated)
inline constexpr double kTurbulenceMinimumHeightFt = 10.0;

/// Airspeed below which the filters run at this airspeed (the Dryden time constants L/V and 4b/(pi V) grow without bound as V goes to zero; the frozen-field model needs V >> sigma). [fps]
/// Section 3.7.1; Text frozen turbulence field (estimated)
inline constexpr double kTurbulenceMinimumAirspeedFps = 10.0;

/// Dryden scale length of all three components at medium/high altitude (above 2000 ft). [ft]
/// Section 3.7.2.1; Text Dryden form, L_u = 2 L_v = 2 L_w = 1750 ft in the spectra as written (estimated)
inline constexpr double kTurbulenceHighScaleLengthFt = 1750.0;

/// Probability of exceedance of light turbulence at medium/high altitude, as -log10(P): 1e-2. [1]
/// Figure 7 (light); Section 3.7.2.1 (estimated)
inline constexpr double kTurbulencePoeExponentLight = 2.0;

/// Probability of exceedance of moderate turbulence at medium/high altitude, as -log10(P): 1e-3. [1]
/// Figure 7 (moderate); Section 3.7.2.1 (estimated)
inline constexpr double kTurbulencePoeExponentModerate = 3.0;

/// Probability of exceedance of severe turbulence at medium/high altitude, as -log10(P): 1e-5. [1]
/// Figure 7 (severe); Section 3.7.2.1 (estimated)
inline constexpr double kTurbulencePoeExponentSevere = 5.0;

/// Factor of the rolling-gust spectrum Phi_p(omega) = sigma_w^2 / (V L_w) * 0.8 (pi L_w / (4 b))^(1/3) / (1 + (4 b omega / (pi V))^2). [1]
/// Section 3.7.1.1; Text Dryden form, rotational turbulence p_g (estimated)
inline constexpr double kTurbulenceRollSpectrumFactor = 0.8;

/// Exponent of (pi L_w / (4 b)) in the rolling-gust spectrum. [1]
/// Section 3.7.1.1; Text (pi L_w / 4 b)^(1/3) (estimated)
inline constexpr double kTurbulenceRollSpectrumExponent = 0.3333333333333333;

/// Span factor k of the roll and pitch gust lag 1 / (1 + (k b / (pi V)) s): k = 4, in the spectra of p_g and of q_g = (s / V) / (1 + (4 b / (pi V)) s) w_g. [1]
/// Section 3.7.1.1; Text (4 b omega / (pi V))^2 (estimated)
inline constexpr double kTurbulencePitchLagSpanFactor = 4.0;

/// Span factor k of the yawing gust lag: r_g = -(s / V) / (1 + (3 b / (pi V)) s) v_g, k = 3. [1]
/// Section 3.7.1.1; Text (3 b omega / (pi V))^2 (estimated)
inline constexpr double kTurbulenceYawLagSpanFactor = 3.0;

/// Relative change of the airspeed or of the height above ground within which a step keeps the filters' coefficients and the intensities and scale lengths of the step that worked them out (issue 27: the exponentials, the moment series and the height laws' powers, not redone every step). [1]
/// Section 3.7; Text Dryden form (estimated)
inline constexpr double kTurbulenceCoefficientTolerance = 0.001;

}  // namespace b720::tables::environment
