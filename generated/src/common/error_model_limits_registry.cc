// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/common/error_model_limits.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/common/error_model_limits.h"

namespace b720::tables {
namespace {

constexpr RegistryEntry kEntries[] = {
    {"scenario_radio_altimeter_bias_max", "constant", "b720::tables::common::kScenarioRadioAltimeterBiasMaxFt", "ft", "estimated",
     "Text sensors radio_altimeter bias_ft", "tables/common/error_model_limits.yaml", "Largest radio altimeter bias (plus or minus).",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kScenarioRadioAltimeterBiasMaxFt; }},
    {"scenario_radio_altimeter_scale_error_max", "constant", "b720::tables::common::kScenarioRadioAltimeterScaleErrorMax", "1", "estimated",
     "Text sensors radio_altimeter scale_error", "tables/common/error_model_limits.yaml", "Largest radio altimeter scale error (plus or minus, a fraction of the height).",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kScenarioRadioAltimeterScaleErrorMax; }},
    {"scenario_radio_altimeter_noise_max", "constant", "b720::tables::common::kScenarioRadioAltimeterNoiseMaxFt", "ft", "estimated",
     "Text sensors radio_altimeter noise_ft", "tables/common/error_model_limits.yaml", "Largest radio altimeter noise rms.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kScenarioRadioAltimeterNoiseMaxFt; }},
    {"scenario_ils_current_max", "constant", "b720::tables::common::kScenarioIlsCurrentMax", "1", "estimated",
     "Text sensors ils_receiver localizer_bias_ua ..., environment ils beam_bends", "tables/common/error_model_limits.yaml", "Largest ILS receiver bias, noise rms or beam-bend rms, in receiver current.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kScenarioIlsCurrentMax; }},
    {"scenario_sensor_correlation_min", "constant", "b720::tables::common::kScenarioSensorCorrelationMinS", "s", "estimated",
     "Text sensors ... noise_correlation_s", "tables/common/error_model_limits.yaml", "Shortest correlation time of a sensor noise.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kScenarioSensorCorrelationMinS; }},
    {"scenario_sensor_correlation_max", "constant", "b720::tables::common::kScenarioSensorCorrelationMaxS", "s", "estimated",
     "Text sensors ... noise_correlation_s", "tables/common/error_model_limits.yaml", "Longest correlation time of a sensor noise.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kScenarioSensorCorrelationMaxS; }},
    {"scenario_beam_bend_length_min", "constant", "b720::tables::common::kScenarioBeamBendLengthMinFt", "ft", "estimated",
     "Text environment ils beam_bends correlation_length_ft", "tables/common/error_model_limits.yaml", "Shortest beam-bend correlation length.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kScenarioBeamBendLengthMinFt; }},
    {"scenario_beam_bend_length_max", "constant", "b720::tables::common::kScenarioBeamBendLengthMaxFt", "ft", "estimated",
     "Text environment ils beam_bends correlation_length_ft", "tables/common/error_model_limits.yaml", "Longest beam-bend correlation length.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kScenarioBeamBendLengthMaxFt; }},
    {"scenario_threshold_crossing_height_min", "constant", "b720::tables::common::kScenarioThresholdCrossingHeightMinFt", "ft", "estimated",
     "Text environment ils threshold_crossing_height_ft", "tables/common/error_model_limits.yaml", "Lowest glide-path threshold crossing height.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kScenarioThresholdCrossingHeightMinFt; }},
    {"scenario_threshold_crossing_height_max", "constant", "b720::tables::common::kScenarioThresholdCrossingHeightMaxFt", "ft", "estimated",
     "Text environment ils threshold_crossing_height_ft", "tables/common/error_model_limits.yaml", "Highest glide-path threshold crossing height.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kScenarioThresholdCrossingHeightMaxFt; }},
    {"scenario_event_height_max", "constant", "b720::tables::common::kScenarioEventHeightMaxFt", "ft", "estimated",
     "Text events when height_below_ft", "tables/common/error_model_limits.yaml", "Highest main-gear height of an event's height_below_ft.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kScenarioEventHeightMaxFt; }},
};

}  // namespace

std::span<const RegistryEntry> CommonErrorModelLimitsEntries() noexcept { return kEntries; }

}  // namespace b720::tables
