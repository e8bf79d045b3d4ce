// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/environment/wind.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/environment/wind.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::environment {

/// Height of the measured wind the shear profile is scaled from (W20, the wind at 20 ft). [ft]
/// Section 3.7.3 (estimated)
inline constexpr double kShearReferenceHeightFt = 20.0;

/// Surface roughness length z0 of the log profile for Category C (terminal) flight phases. [ft]
/// Section 3.7.3; Text z0 = 0.15 ft for Category C flight phases (estimated)
inline constexpr double kShearZ0CategoryCFt = 0.15;

/// Surface roughness length z0 of the log profile for all other flight phases. [ft]
/// Section 3.7.3; Text z0 = 2.0 ft for all other flight phases (estimated)
inline constexpr double kShearZ0OtherFt = 2.0;

/// Lowest height at which the shear profile is evaluated. Below it the profile holds its value at this height (and its gradient is zero), so ln(h/z0) never reaches zero or goes negative. [ft]
/// Section 3.7.3 (estimated)
inline constexpr double kShearMinHeightFt = 3.0;

/// Highest height at which the shear profile is evaluated. Above it the profile holds its value at this height (and its gradient is zero). [ft]
/// Section 3.7.3 (estimated)
inline constexpr double kShearMaxHeightFt = 1000.0;

/// Default exponent n of the power-law profile u(h) = W_ref (h/h_ref)^n. [1]
/// Text one-seventh power law (estimated)
inline constexpr double kShearPowerLawExponent = 0.14285714285714285;

/// Oseguera-Bowles characteristic height z* "out of the boundary layer" (outflow depth scale), at the reference shape. The runtime scales z* and epsilon together so that the altitude of maximum outflow equals the scenario's; their ratio (6.67) sets the shape. [ft]
/// Section model equations; Text z* characteristic height out of boundary layer (estimated)
inline constexpr double kMicroburstZstarReferenceFt = 656.1679790026246;

/// Oseguera-Bowles characteristic height epsilon "into the boundary layer" (ground-layer scale), at the reference shape; scaled with microburst_zstar_reference. [ft]
/// Section model equations; Text epsilon characteristic height into boundary layer (estimated)
inline constexpr double kMicroburstEpsilonReferenceFt = 98.42519685039369;

/// Radius of maximum outflow over the downdraft radius R, x = r/R where the radial shaping function (1 - exp(-x^2))/x peaks: x^2 is the positive root of exp(s) = 1 + 2 s. [1]
/// Section model equations; Text u proportional to (R^2/2r)(1 - exp(-(r/R)^2)) (estimated)
inline constexpr double kMicroburstRadialPeak = 1.1209064227785341;

/// Default downdraft radius R of a scenario's microburst (Microburst::radius_ft). [ft]
/// Text radius of the downburst shaft (estimated)
inline constexpr double kMicroburstDefaultRadiusFt = 3000.0;

/// Default maximum radial outflow of a scenario's microburst (Microburst::max_outflow_kt). [kt]
/// Text maximum outflow (estimated)
inline constexpr double kMicroburstDefaultMaxOutflowKt = 30.0;

/// Default altitude of maximum outflow of a scenario's microburst (Microburst::altitude_of_max_ft). [ft]
/// Text altitude of maximum outflow (estimated)
inline constexpr double kMicroburstDefaultAltitudeOfMaxFt = 250.0;

}  // namespace b720::tables::environment
