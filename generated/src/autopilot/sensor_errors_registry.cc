// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/sensor_errors.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/autopilot/sensor_errors.h"

namespace b720::tables {
namespace {

constexpr RegistryEntry kEntries[] = {
    {"radio_altimeter_noise_correlation", "constant", "b720::tables::autopilot::kRadioAltimeterNoiseCorrelationS", "s", "estimated",
     "Text sensors.radio_altimeter.noise_correlation_s default", "tables/autopilot/sensor_errors.yaml", "Correlation time of the radio altimeter's noise (a first-order Gauss-Markov process, the noise's autocorrelation exp(-|dt|/T)), when the scenario gives no noise_correlation_s.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kRadioAltimeterNoiseCorrelationS; }},
    {"ils_receiver_noise_correlation", "constant", "b720::tables::autopilot::kIlsReceiverNoiseCorrelationS", "s", "estimated",
     "Text sensors.ils_receiver.noise_correlation_s default", "tables/autopilot/sensor_errors.yaml", "Correlation time of the ILS receiver's noise on each deviation output (first-order Gauss-Markov), when the scenario gives no noise_correlation_s.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kIlsReceiverNoiseCorrelationS; }},
    {"ils_receiver_full_scale", "constant", "b720::tables::autopilot::kIlsReceiverFullScale", "1", "estimated",
     "Section 3.1.3.7 / 3.1.5.6; Text full-scale deflection 150 microamperes", "tables/autopilot/sensor_errors.yaml", "Receiver current at full-scale deflection (receiver_full_scale_dots, two dots), the unit of the scenario's ILS biases, noises and beam bends: 75 uA a dot.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kIlsReceiverFullScale; }},
    {"beam_bend_correlation_length", "constant", "b720::tables::autopilot::kBeamBendCorrelationLengthFt", "ft", "estimated",
     "Section Attachment C 2.1.4 / 2.1.5; Text bends evaluated over a 40 s averaging window", "tables/autopilot/sensor_errors.yaml", "Correlation length of the beam bends along the approach path (their autocorrelation exp(-|dx|/L) in the along-track distance), when the scenario gives no correlation_length_ft.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kBeamBendCorrelationLengthFt; }},
    {"beam_bend_grid_before_threshold", "constant", "b720::tables::autopilot::kBeamBendGridBeforeThresholdFt", "ft", "estimated",
     "Text beam-bend grid extent", "tables/autopilot/sensor_errors.yaml", "How far before the threshold the beam-bend noise is drawn; beyond it the bend of the grid's end holds.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kBeamBendGridBeforeThresholdFt; }},
    {"beam_bend_grid_past_threshold", "constant", "b720::tables::autopilot::kBeamBendGridPastThresholdFt", "ft", "estimated",
     "Text beam-bend grid extent", "tables/autopilot/sensor_errors.yaml", "How far past the threshold the beam-bend noise is drawn (the rollout); beyond it the last bend holds.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kBeamBendGridPastThresholdFt; }},
    {"beam_bend_nodes_per_length", "constant", "b720::tables::autopilot::kBeamBendNodesPerLength", "1", "estimated",
     "Text beam-bend grid spacing", "tables/autopilot/sensor_errors.yaml", "Grid nodes per correlation length of the beam-bend noise (linear interpolation between them).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kBeamBendNodesPerLength; }},
};

}  // namespace

std::span<const RegistryEntry> AutopilotSensorErrorsEntries() noexcept { return kEntries; }

}  // namespace b720::tables
