// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/environment/turbulence.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/environment/turbulence.h"

namespace b720::tables {
namespace {
constexpr RegistryInput kTurbulenceLowScaleLengthUvIn[] = {
    {"h", "ft", 10.0, 1000.0},
};
constexpr RegistryInput kTurbulenceLowIntensityRatioUvIn[] = {
    {"h", "ft", 10.0, 1000.0},
};
constexpr RegistryInput kTurbulenceSigmaPoeIn[] = {
    {"poe_exponent", "1", 0.69897, 6.0},
    {"altitude", "ft", 500.0, 80000.0},
};

constexpr RegistryEntry kEntries[] = {
    {"turbulence_w20_light", "constant", "b720::tables::environment::kTurbulenceW20LightKt", "kt", "estimated",
     "Figure 10 (W20 for light / moderate / severe); Section 3.7.3.1", "tables/environment/turbulence.yaml", "Wind speed at 20 ft above ground for light low-altitude turbulence.",
     std::span<const RegistryInput>(),
     [](const double*) { return environment::kTurbulenceW20LightKt; }},
    {"turbulence_w20_moderate", "constant", "b720::tables::environment::kTurbulenceW20ModerateKt", "kt", "estimated",
     "Figure 10 (W20 for light / moderate / severe); Section 3.7.3.1", "tables/environment/turbulence.yaml", "Wind speed at 20 ft above ground for moderate low-altitude turbulence.",
     std::span<const RegistryInput>(),
     [](const double*) { return environment::kTurbulenceW20ModerateKt; }},
    {"turbulence_w20_severe", "constant", "b720::tables::environment::kTurbulenceW20SevereKt", "kt", "estimated",
     "Figure 10 (W20 for light / moderate / severe); Section 3.7.3.1", "tables/environment/turbulence.yaml", "Wind speed at 20 ft above ground for severe low-altitude turbulence.",
     std::span<const RegistryInput>(),
     [](const double*) { return environment::kTurbulenceW20SevereKt; }},
    {"turbulence_sigma_w_per_w20", "constant", "b720::tables::environment::kTurbulenceSigmaWPerW20", "1", "estimated",
     "Section 3.7.3.1", "tables/environment/turbulence.yaml", "Low-altitude vertical intensity per unit W20: sigma_w = 0.1 W20.",
     std::span<const RegistryInput>(),
     [](const double*) { return environment::kTurbulenceSigmaWPerW20; }},
    {"turbulence_law_offset", "constant", "b720::tables::environment::kTurbulenceLawOffset", "1", "estimated",
     "Section 3.7.3.1; Text L_u = L_v = h / (0.177 + 0.000823 h)^1.2", "tables/environment/turbulence.yaml", "Constant term of the low-altitude law's base (0.177 + 0.000823 h).",
     std::span<const RegistryInput>(),
     [](const double*) { return environment::kTurbulenceLawOffset; }},
    {"turbulence_law_slope", "constant", "b720::tables::environment::kTurbulenceLawSlopePerFt", "1/ft", "estimated",
     "Section 3.7.3.1; Text L_u = L_v = h / (0.177 + 0.000823 h)^1.2", "tables/environment/turbulence.yaml", "Height coefficient of the low-altitude law's base (0.177 + 0.000823 h), h in ft.",
     std::span<const RegistryInput>(),
     [](const double*) { return environment::kTurbulenceLawSlopePerFt; }},
    {"turbulence_scale_exponent", "constant", "b720::tables::environment::kTurbulenceScaleExponent", "1", "estimated",
     "Section 3.7.3.1; Text L_u = L_v = h / (0.177 + 0.000823 h)^1.2", "tables/environment/turbulence.yaml", "Exponent of the low-altitude horizontal scale-length law.",
     std::span<const RegistryInput>(),
     [](const double*) { return environment::kTurbulenceScaleExponent; }},
    {"turbulence_intensity_exponent", "constant", "b720::tables::environment::kTurbulenceIntensityExponent", "1", "estimated",
     "Section 3.7.3.1; Text sigma_u / sigma_w = sigma_v / sigma_w = 1 / (0.177 + 0.000823 h)^0.4", "tables/environment/turbulence.yaml", "Exponent of the low-altitude horizontal intensity law.",
     std::span<const RegistryInput>(),
     [](const double*) { return environment::kTurbulenceIntensityExponent; }},
    {"turbulence_low_altitude_ceiling", "constant", "b720::tables::environment::kTurbulenceLowAltitudeCeilingFt", "ft", "estimated",
     "Section 3.7.3", "tables/environment/turbulence.yaml", "Upper limit of the low-altitude model; below it the W20 laws hold.",
     std::span<const RegistryInput>(),
     [](const double*) { return environment::kTurbulenceLowAltitudeCeilingFt; }},
    {"turbulence_medium_altitude_floor", "constant", "b720::tables::environment::kTurbulenceMediumAltitudeFloorFt", "ft", "estimated",
     "Section 3.7.2.1", "tables/environment/turbulence.yaml", "Lower limit of the medium/high-altitude model; between the ceiling of the low-altitude model and this height the intensities and scale lengths are interpolated linearly.",
     std::span<const RegistryInput>(),
     [](const double*) { return environment::kTurbulenceMediumAltitudeFloorFt; }},
    {"turbulence_minimum_height", "constant", "b720::tables::environment::kTurbulenceMinimumHeightFt", "ft", "estimated",
     "Section 3.7.3.1; Text L_w = h", "tables/environment/turbulence.yaml", "Height below which the low-altitude laws are evaluated at this height instead (L_w = h vanishes at the ground; the laws are stated for the boundary layer above 20 ft or so).",
     std::span<const RegistryInput>(),
     [](const double*) { return environment::kTurbulenceMinimumHeightFt; }},
    {"turbulence_minimum_airspeed", "constant", "b720::tables::environment::kTurbulenceMinimumAirspeedFps", "fps", "estimated",
     "Section 3.7.1; Text frozen turbulence field", "tables/environment/turbulence.yaml", "Airspeed below which the filters run at this airspeed (the Dryden time constants L/V and 4b/(pi V) grow without bound as V goes to zero; the frozen-field model needs V >> sigma).",
     std::span<const RegistryInput>(),
     [](const double*) { return environment::kTurbulenceMinimumAirspeedFps; }},
    {"turbulence_low_scale_length_uv", "formula", "b720::tables::environment::TurbulenceLowScaleLengthUv", "ft", "estimated",
     "Section 3.7.3.1; Text L_u = L_v = h / (0.177 + 0.000823 h)^1.2", "tables/environment/turbulence.yaml", "Low-altitude longitudinal and lateral scale length L_u = L_v at height h above ground.",
     std::span<const RegistryInput>(kTurbulenceLowScaleLengthUvIn),
     [](const double* a) { return environment::TurbulenceLowScaleLengthUv(a[0]); }},
    {"turbulence_low_intensity_ratio_uv", "formula", "b720::tables::environment::TurbulenceLowIntensityRatioUv", "1", "estimated",
     "Section 3.7.3.1; Text sigma_u / sigma_w = 1 / (0.177 + 0.000823 h)^0.4", "tables/environment/turbulence.yaml", "Low-altitude intensity ratio sigma_u / sigma_w = sigma_v / sigma_w at height h above ground.",
     std::span<const RegistryInput>(kTurbulenceLowIntensityRatioUvIn),
     [](const double* a) { return environment::TurbulenceLowIntensityRatioUv(a[0]); }},
    {"turbulence_high_scale_length", "constant", "b720::tables::environment::kTurbulenceHighScaleLengthFt", "ft", "estimated",
     "Section 3.7.2.1; Text Dryden form, L_u = 2 L_v = 2 L_w = 1750 ft in the spectra as written", "tables/environment/turbulence.yaml", "Dryden scale length of all three components at medium/high altitude (above 2000 ft).",
     std::span<const RegistryInput>(),
     [](const double*) { return environment::kTurbulenceHighScaleLengthFt; }},
    {"turbulence_poe_exponent_light", "constant", "b720::tables::environment::kTurbulencePoeExponentLight", "1", "estimated",
     "Figure 7 (light); Section 3.7.2.1", "tables/environment/turbulence.yaml", "Probability of exceedance of light turbulence at medium/high altitude, as -log10(P): 1e-2.",
     std::span<const RegistryInput>(),
     [](const double*) { return environment::kTurbulencePoeExponentLight; }},
    {"turbulence_poe_exponent_moderate", "constant", "b720::tables::environment::kTurbulencePoeExponentModerate", "1", "estimated",
     "Figure 7 (moderate); Section 3.7.2.1", "tables/environment/turbulence.yaml", "Probability of exceedance of moderate turbulence at medium/high altitude, as -log10(P): 1e-3.",
     std::span<const RegistryInput>(),
     [](const double*) { return environment::kTurbulencePoeExponentModerate; }},
    {"turbulence_poe_exponent_severe", "constant", "b720::tables::environment::kTurbulencePoeExponentSevere", "1", "estimated",
     "Figure 7 (severe); Section 3.7.2.1", "tables/environment/turbulence.yaml", "Probability of exceedance of severe turbulence at medium/high altitude, as -log10(P): 1e-5.",
     std::span<const RegistryInput>(),
     [](const double*) { return environment::kTurbulencePoeExponentSevere; }},
    {"turbulence_sigma_poe", "table", "b720::tables::environment::TurbulenceSigmaPoe", "fps", "estimated",
     "Figure 7; Section 3.7.2.1", "tables/environment/turbulence.yaml", "Medium/high-altitude rms turbulence intensity sigma_u = sigma_v = sigma_w versus the probability of exceedance (as -log10 P: 0.699 = 2e-1, 1 = 1e-1, 2, 3, 4, 5, 6 = 1e-6) and altitude. Interpolating between exceedance curves (linear in log10 P) is this table's reading, not the specification's.",
     std::span<const RegistryInput>(kTurbulenceSigmaPoeIn),
     [](const double* a) { return environment::TurbulenceSigmaPoe(a[0], a[1]); }},
    {"turbulence_roll_spectrum_factor", "constant", "b720::tables::environment::kTurbulenceRollSpectrumFactor", "1", "estimated",
     "Section 3.7.1.1; Text Dryden form, rotational turbulence p_g", "tables/environment/turbulence.yaml", "Factor of the rolling-gust spectrum Phi_p(omega) = sigma_w^2 / (V L_w) * 0.8 (pi L_w / (4 b))^(1/3) / (1 + (4 b omega / (pi V))^2).",
     std::span<const RegistryInput>(),
     [](const double*) { return environment::kTurbulenceRollSpectrumFactor; }},
    {"turbulence_roll_spectrum_exponent", "constant", "b720::tables::environment::kTurbulenceRollSpectrumExponent", "1", "estimated",
     "Section 3.7.1.1; Text (pi L_w / 4 b)^(1/3)", "tables/environment/turbulence.yaml", "Exponent of (pi L_w / (4 b)) in the rolling-gust spectrum.",
     std::span<const RegistryInput>(),
     [](const double*) { return environment::kTurbulenceRollSpectrumExponent; }},
    {"turbulence_pitch_lag_span_factor", "constant", "b720::tables::environment::kTurbulencePitchLagSpanFactor", "1", "estimated",
     "Section 3.7.1.1; Text (4 b omega / (pi V))^2", "tables/environment/turbulence.yaml", "Span factor k of the roll and pitch gust lag 1 / (1 + (k b / (pi V)) s): k = 4, in the spectra of p_g and of q_g = (s / V) / (1 + (4 b / (pi V)) s) w_g.",
     std::span<const RegistryInput>(),
     [](const double*) { return environment::kTurbulencePitchLagSpanFactor; }},
    {"turbulence_yaw_lag_span_factor", "constant", "b720::tables::environment::kTurbulenceYawLagSpanFactor", "1", "estimated",
     "Section 3.7.1.1; Text (3 b omega / (pi V))^2", "tables/environment/turbulence.yaml", "Span factor k of the yawing gust lag: r_g = -(s / V) / (1 + (3 b / (pi V)) s) v_g, k = 3.",
     std::span<const RegistryInput>(),
     [](const double*) { return environment::kTurbulenceYawLagSpanFactor; }},
    {"turbulence_coefficient_tolerance", "constant", "b720::tables::environment::kTurbulenceCoefficientTolerance", "1", "estimated",
     "Section 3.7; Text Dryden form", "tables/environment/turbulence.yaml", "Relative change of the airspeed or of the height above ground within which a step keeps the filters' coefficients and the intensities and scale lengths of the step that worked them out (issue 27: the exponentials, the moment series and the height laws' powers, not redone every step).",
     std::span<const RegistryInput>(),
     [](const double*) { return environment::kTurbulenceCoefficientTolerance; }},
};

}  // namespace

std::span<const RegistryEntry> EnvironmentTurbulenceEntries() noexcept { return kEntries; }

}  // namespace b720::tables
