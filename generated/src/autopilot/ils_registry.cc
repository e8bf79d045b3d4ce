// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/ils.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/autopilot/ils.h"

namespace b720::tables {
namespace {

constexpr RegistryEntry kEntries[] = {
    {"glideslope_angle", "constant", "b720::tables::autopilot::kGlideslopeAngleDeg", "deg", "estimated",
     "Figure 68; Section APPROACH AND LANDING MODE DESCRIPTION", "tables/autopilot/ils.yaml", "Glide-slope angle.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kGlideslopeAngleDeg; }},
    {"glideslope_antenna_past_threshold", "constant", "b720::tables::autopilot::kGlideslopeAntennaPastThresholdFt", "ft", "estimated",
     "Figure 68", "tables/autopilot/ils.yaml", "Distance of the glide-slope antenna down the runway from the threshold (the touchdown-zone aim point).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kGlideslopeAntennaPastThresholdFt; }},
    {"glideslope_full_scale", "constant", "b720::tables::autopilot::kGlideslopeFullScaleDeg", "deg", "estimated",
     "Figure 68", "tables/autopilot/ils.yaml", "Glide-slope deviation at full-scale (two-dot) receiver output.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kGlideslopeFullScaleDeg; }},
    {"localizer_beyond_far_end", "constant", "b720::tables::autopilot::kLocalizerBeyondFarEndFt", "ft", "estimated",
     "Figure 68", "tables/autopilot/ils.yaml", "Distance of the localizer antenna beyond the far end of the runway.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kLocalizerBeyondFarEndFt; }},
    {"localizer_width_at_threshold", "constant", "b720::tables::autopilot::kLocalizerWidthAtThresholdFt", "ft", "estimated",
     "Figure 68", "tables/autopilot/ils.yaml", "Full-scale fly-left to full-scale fly-right width of the localizer course at the threshold.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kLocalizerWidthAtThresholdFt; }},
    {"outer_marker_distance", "constant", "b720::tables::autopilot::kOuterMarkerDistanceFt", "ft", "estimated",
     "Section APPROACH AND LANDING MODE DESCRIPTION; Text outer marker (altitude approximately 1500 feet)", "tables/autopilot/ils.yaml", "Outer marker distance from the threshold.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kOuterMarkerDistanceFt; }},
    {"middle_marker_distance", "constant", "b720::tables::autopilot::kMiddleMarkerDistanceFt", "ft", "estimated",
     "Figure 68", "tables/autopilot/ils.yaml", "Middle marker distance from the threshold.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kMiddleMarkerDistanceFt; }},
    {"inner_marker_distance", "constant", "b720::tables::autopilot::kInnerMarkerDistanceFt", "ft", "estimated",
     "Section FLARE MODE; Text upon crossing the inner marker", "tables/autopilot/ils.yaml", "Inner marker distance from the threshold (flare initiation, report FLARE MODE).",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kInnerMarkerDistanceFt; }},
    {"receiver_full_scale_dots", "constant", "b720::tables::autopilot::kReceiverFullScaleDots", "1", "estimated",
     "Figure 68", "tables/autopilot/ils.yaml", "Receiver output at full-scale deviation (the indicator's dots); outputs are clipped there.",
     std::span<const RegistryInput>(),
     [](const double*) { return autopilot::kReceiverFullScaleDots; }},
};

}  // namespace

std::span<const RegistryEntry> AutopilotIlsEntries() noexcept { return kEntries; }

}  // namespace b720::tables
