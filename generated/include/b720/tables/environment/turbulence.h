// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/environment/turbulence.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Dryden continuous random turbulence after MIL-F-8785C (5 November 1980), section 3.7: the intensity and scale-length laws for low altitude (below 1000 ft, from the wind speed W20 at 20 ft and the height), the probability-of-exceedance intensities of medium and high altitudes (above 2000 ft, all scale lengths 1750 ft), the boundaries between them and the constants of the rotational (gust-gradient) spectra. None of this is in the 720B report; every entry is estimated from the military specification. The runtime (runtime/environment/src/turbulence.cc) does the filtering; these are its only numbers.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/environment/turbulence_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::environment {

namespace detail_turbulence {
inline constexpr double kTurbulenceSigmaPoeAxis0[7] = {0.69897, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
inline constexpr double kTurbulenceSigmaPoeAxis1[12] = {500.0, 1750.0, 3750.0, 7500.0, 15000.0, 25000.0, 35000.0, 45000.0, 55000.0, 65000.0, 75000.0, 80000.0};
inline constexpr double kTurbulenceSigmaPoeData[84] = {
    3.2, 2.2, 1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    4.2, 3.6, 3.3, 1.6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0,
    8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7, 0.0, 0.0, 0.0,
    11.8, 13.0, 16.0, 15.1, 11.6, 9.7, 8.1, 8.2, 7.9, 4.9, 3.2, 2.1,
    15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1, 7.9, 6.2, 5.1,
    18.7, 21.5, 28.4, 30.2, 30.7, 31.0, 25.2, 23.1, 17.5, 10.7, 8.4, 7.2,
};
}  // namespace detail_turbulence

/// Low-altitude longitudinal and lateral scale length L_u = L_v at height h above ground.
/// Section 3.7.3.1; Text L_u = L_v = h / (0.177 + 0.000823 h)^1.2 (estimated)
/// @param h_ft [ft], valid on [10.0, 1000.0]
/// @return scale_length_ft [ft]
/// scale_length = h * (turbulence_law_offset + turbulence_law_slope * h) ** (-turbulence_scale_exponent)
[[nodiscard]] inline double TurbulenceLowScaleLengthUv(double h_ft) noexcept {
  return (h_ft * std::pow((b720::tables::environment::kTurbulenceLawOffset + (b720::tables::environment::kTurbulenceLawSlopePerFt * h_ft)), (-b720::tables::environment::kTurbulenceScaleExponent)));
}

/// Low-altitude intensity ratio sigma_u / sigma_w = sigma_v / sigma_w at height h above ground.
/// Section 3.7.3.1; Text sigma_u / sigma_w = 1 / (0.177 + 0.000823 h)^0.4 (estimated)
/// @param h_ft [ft], valid on [10.0, 1000.0]
/// @return intensity_ratio [1]
/// intensity_ratio = (turbulence_law_offset + turbulence_law_slope * h) ** (-turbulence_intensity_exponent)
[[nodiscard]] inline double TurbulenceLowIntensityRatioUv(double h_ft) noexcept {
  return std::pow((b720::tables::environment::kTurbulenceLawOffset + (b720::tables::environment::kTurbulenceLawSlopePerFt * h_ft)), (-b720::tables::environment::kTurbulenceIntensityExponent));
}

/// Medium/high-altitude rms turbulence intensity sigma_u = sigma_v = sigma_w versus the probability of exceedance (as -log10 P: 0.699 = 2e-1, 1 = 1e-1, 2, 3, 4, 5, 6 = 1e-6) and altitude. Interpolating between exceedance curves (linear in log10 P) is this table's reading, not the specification's.
/// Figure 7; Section 3.7.2.1 (estimated)
/// @param poe_exponent [0.69897, 6.0] 1, clamped outside
/// @param altitude_ft [500.0, 80000.0] ft, clamped outside
/// @return sigma_fps [fps]
/// 7 x 12 breakpoints, bilinear, clamp / clamp; poe_exponent: unrolled search, altitude: binary search
[[nodiscard]] inline double TurbulenceSigmaPoe(double poe_exponent, double altitude_ft) noexcept {
  const Index p0 = LocateUnrolled<7>(poe_exponent, detail_turbulence::kTurbulenceSigmaPoeAxis0);
  const Index p1 = LocateBinary<12>(altitude_ft, detail_turbulence::kTurbulenceSigmaPoeAxis1);
  const double f0 = ClampFrac(p0.f);
  const double f1 = ClampFrac(p1.f);
  const double* d = detail_turbulence::kTurbulenceSigmaPoeData + p0.i * 12 + p1.i;
  return Lerp(f0, Lerp(f1, d[0], d[1]), Lerp(f1, d[12], d[13]));
}

}  // namespace b720::tables::environment
