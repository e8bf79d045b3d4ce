// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/flare.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/autopilot/flare.h"

namespace b720::tables {
namespace {

constexpr RegistryEntry kEntries[] = {
    {"flare_trigger_radio_height", "constant", "b720::tables::autopilot::kFlareTriggerRadioHeight", "1", "estimated",
     "Section FLARE MODE", "tables/autopilot/flare.yaml", "Default flare trigger when a scenario names none (autopilot.flare.trigger): 1 radio height (flare_engage_height of main-gear height), 0 the report's inner marker.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kFlareTriggerRadioHeight; }},
    {"flare_height_schedule", "constant", "b720::tables::autopilot::kFlareHeightSchedule", "1", "estimated",
     "Section FLARE MODE", "tables/autopilot/flare.yaml", "Which schedule the flare's exponential runs on: 1 the height the aircraft has (the sink owed is -(h - h_F)/tau, the exponential's differential equation), 0 the time since engagement (the report's h_F + (h0 - h_F) e^(-t/tau), with its height error).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kFlareHeightSchedule; }},
    {"flare_sink_cap_sensed", "constant", "b720::tables::autopilot::kFlareSinkCapSensed", "1", "estimated",
     "Section FLARE MODE", "tables/autopilot/flare.yaml", "The most sink the height schedule owes: 1 the sink sensed at engagement (at least the curve's touchdown sink -h_F/tau), 0 the curve's own sink at engagement, (h0 - h_F)/tau.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kFlareSinkCapSensed; }},
    {"flare_sink_integrator_gain", "constant", "b720::tables::autopilot::kFlareSinkIntegratorGainDegPerFt", "deg/ft", "estimated",
     "Section FLARE MODE", "tables/autopilot/flare.yaml", "Pitch command per foot of the integrated sink error of the height schedule (the height the aircraft is behind or ahead of its schedule).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kFlareSinkIntegratorGainDegPerFt; }},
    {"flare_sink_integrator_limit", "constant", "b720::tables::autopilot::kFlareSinkIntegratorLimitDeg", "deg", "estimated",
     "Section FLARE MODE", "tables/autopilot/flare.yaml", "Most the integrated sink error moves the height schedule's pitch command, either way.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kFlareSinkIntegratorLimitDeg; }},
    {"flare_pitch_down_fade_height", "constant", "b720::tables::autopilot::kFlarePitchDownFadeHeightFt", "ft", "estimated",
     "Section FLARE MODE", "tables/autopilot/flare.yaml", "Main-gear height below which the height schedule's allowance below the engagement attitude (autopilot.yaml flare_pitch_down_limit) fades linearly to none at the runway.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kFlarePitchDownFadeHeightFt; }},
    {"flare_engage_height", "constant", "b720::tables::autopilot::kFlareEngageHeightFt", "ft", "estimated",
     "Section FLARE MODE", "tables/autopilot/flare.yaml", "Main-gear height (radio altimeter, with its errors) at which FLARE engages under the radio-height trigger.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kFlareEngageHeightFt; }},
    {"flare_touchdown_attitude_min", "constant", "b720::tables::autopilot::kFlareTouchdownAttitudeMinDeg", "deg", "estimated",
     "Section FLARE MODE", "tables/autopilot/flare.yaml", "Floor on the flare's pitch command at the runway, reached at 0 ft and faded in from flare_pitch_down_fade_height: the nose held up for a main-gear touchdown.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kFlareTouchdownAttitudeMinDeg; }},
    {"flare_tau_min", "constant", "b720::tables::autopilot::kFlareTauMinS", "s", "estimated",
     "Section FLARE MODE", "tables/autopilot/flare.yaml", "Shortest time constant the flare takes at engagement (tau = (h0 - h_F) / sink0, bounded).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kFlareTauMinS; }},
    {"flare_tau_max", "constant", "b720::tables::autopilot::kFlareTauMaxS", "s", "estimated",
     "Section FLARE MODE", "tables/autopilot/flare.yaml", "Longest time constant the flare takes at engagement.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kFlareTauMaxS; }},
    {"flare_load_factor_gain", "constant", "b720::tables::autopilot::kFlareLoadFactorGainDeg", "deg", "estimated",
     "Section FLARE MODE", "tables/autopilot/flare.yaml", "Flare pitch command per g of normal load factor below the exponential's own (+ nose up when the aircraft pulls less than the law asks, as a downdraft makes it).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kFlareLoadFactorGainDeg; }},
    {"flare_load_factor_limit", "constant", "b720::tables::autopilot::kFlareLoadFactorLimitDeg", "deg", "estimated",
     "Section FLARE MODE", "tables/autopilot/flare.yaml", "Most the load-factor term moves the flare's pitch command, either way, about the floored path command.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kFlareLoadFactorLimitDeg; }},
    {"flare_ground_effect_feedforward_scale", "constant", "b720::tables::autopilot::kFlareGroundEffectFeedforwardScale", "1", "estimated",
     "Section FLARE MODE", "tables/autopilot/flare.yaml", "Share of autopilot.yaml flare_ground_effect_elevator the flare adds to the elevator servo.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kFlareGroundEffectFeedforwardScale; }},
    {"flare_load_factor_lag", "constant", "b720::tables::autopilot::kFlareLoadFactorLagS", "s", "estimated",
     "Section FLARE MODE", "tables/autopilot/flare.yaml", "First-order lag of the normal load factor the flare feeds back.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kFlareLoadFactorLagS; }},
    {"flare_attitude_lag", "constant", "b720::tables::autopilot::kFlareAttitudeLagS", "s", "estimated",
     "Section FLARE MODE", "tables/autopilot/flare.yaml", "First-order lag of the attitude before the flare; its value at the engagement is the flare's floor.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kFlareAttitudeLagS; }},
    {"flare_attitude_integrator_gain", "constant", "b720::tables::autopilot::kFlareAttitudeIntegratorGainPerS", "1/s", "estimated",
     "Section FLARE MODE", "tables/autopilot/flare.yaml", "Integral gain of the flare's attitude error (command minus attitude), nose up only.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kFlareAttitudeIntegratorGainPerS; }},
    {"flare_attitude_integrator_limit", "constant", "b720::tables::autopilot::kFlareAttitudeIntegratorLimitDeg", "deg", "estimated",
     "Section FLARE MODE", "tables/autopilot/flare.yaml", "Largest nose-up pitch command the flare's attitude integral adds.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kFlareAttitudeIntegratorLimitDeg; }},
    {"alpha_protection_margin", "constant", "b720::tables::autopilot::kAlphaProtectionMarginDeg", "deg", "estimated",
     "Section AUTOMATIC FLIGHT CONTROL SYSTEM", "tables/autopilot/flare.yaml", "How far below the stall warning's angle of attack (aero/stall.yaml stall_warning_alpha) the pitch command's ceiling holds the angle of attack, in every pitch mode.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kAlphaProtectionMarginDeg; }},
    {"alpha_protection_lag", "constant", "b720::tables::autopilot::kAlphaProtectionLagS", "s", "estimated",
     "Section AUTOMATIC FLIGHT CONTROL SYSTEM", "tables/autopilot/flare.yaml", "First-order lag of the angle of attack the protection reads.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kAlphaProtectionLagS; }},
    {"speed_protection_gain", "constant", "b720::tables::autopilot::kSpeedProtectionGainDegPerKt", "deg/kt", "estimated",
     "Section AUTOMATIC FLIGHT CONTROL SYSTEM", "tables/autopilot/flare.yaml", "Pitch ceiling lowered per knot the equivalent airspeed falls below speed_protection_speed (the low-speed floor, every pitch mode).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kSpeedProtectionGainDegPerKt; }},
    {"speed_protection_speed", "constant", "b720::tables::autopilot::kSpeedProtectionSpeedKt", "kt", "estimated",
     "Section AUTOMATIC FLIGHT CONTROL SYSTEM", "tables/autopilot/flare.yaml", "Equivalent airspeed below which the low-speed floor lowers the pitch ceiling.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kSpeedProtectionSpeedKt; }},
};

}  // namespace

std::span<const RegistryEntry> AutopilotFlareEntries() noexcept { return kEntries; }

}  // namespace b720::tables
