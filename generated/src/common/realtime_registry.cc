// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/common/realtime.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/common/realtime.h"

namespace b720::tables {
namespace {

constexpr RegistryEntry kEntries[] = {
    {"max_catchup_steps", "constant", "b720::tables::common::kMaxCatchupSteps", "1", "estimated",
     "Text pacing policy", "tables/common/realtime.yaml", "How far behind its schedule a real-time run may fall and still catch up by flying the late steps back to back; further behind, the schedule slips (restarts from now) and the slip is counted in the summary's realtime figures.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kMaxCatchupSteps; }},
    {"panel_rate", "constant", "b720::tables::common::kPanelRateHz", "Hz", "estimated",
     "Text --panel", "tables/common/realtime.yaml", "Rate the panel's state stream (Server-Sent Events) is published at.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kPanelRateHz; }},
    {"fdm_rate_default", "constant", "b720::tables::common::kFdmRateDefaultHz", "Hz", "estimated",
     "Text --native-fdm=socket,in,60,,PORT,udp", "tables/common/realtime.yaml", "Default rate of FlightGear native FDM packets (b720 fly --fdm-rate-hz).",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kFdmRateDefaultHz; }},
    {"fdm_rate_max", "constant", "b720::tables::common::kFdmRateMaxHz", "Hz", "estimated",
     "Text --fdm-rate-hz", "tables/common/realtime.yaml", "Fastest FDM packet rate b720 fly and b720 replay accept (--fdm-rate-hz).",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kFdmRateMaxHz; }},
    {"time_scale_min", "constant", "b720::tables::common::kTimeScaleMin", "1", "estimated",
     "Text --time-scale; POST /api/time_scale", "tables/common/realtime.yaml", "Slowest time scale (simulated seconds per wall second) b720 fly, b720 replay and the panel's time-scale command accept.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kTimeScaleMin; }},
    {"time_scale_max", "constant", "b720::tables::common::kTimeScaleMax", "1", "estimated",
     "Text --time-scale; POST /api/time_scale", "tables/common/realtime.yaml", "Fastest time scale b720 fly, b720 replay and the panel's time-scale command accept.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kTimeScaleMax; }},
    {"stale_input_timeout", "constant", "b720::tables::common::kStaleInputTimeoutS", "s", "estimated",
     "Text --ctrls-in, --controls-in", "tables/common/realtime.yaml", "An input source (FlightGear controls, JSON controls) silent this long is stale: its last values are held and an alert is raised in the panel and the run's log.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kStaleInputTimeoutS; }},
    {"reposition_final10_range", "constant", "b720::tables::common::kRepositionFinal10RangeFt", "ft", "estimated",
     "Text reposition: 10 nmi final at 3,000 ft", "tables/common/realtime.yaml", "Reposition point final_10nmi (instructor): distance before the threshold on the extended centreline.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kRepositionFinal10RangeFt; }},
    {"reposition_final10_height", "constant", "b720::tables::common::kRepositionFinal10HeightFt", "ft", "estimated",
     "Text reposition: 10 nmi final at 3,000 ft", "tables/common/realtime.yaml", "Reposition point final_10nmi, height above the runway.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kRepositionFinal10HeightFt; }},
    {"reposition_final10_speed", "constant", "b720::tables::common::kRepositionFinal10SpeedKt", "kt", "estimated",
     "Text reposition: trimmed on the localizer", "tables/common/realtime.yaml", "Reposition point final_10nmi, equivalent airspeed (flaps 30, gear down).",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kRepositionFinal10SpeedKt; }},
    {"reposition_final5_range", "constant", "b720::tables::common::kRepositionFinal5RangeFt", "ft", "estimated",
     "Text reposition", "tables/common/realtime.yaml", "Reposition point final_5nmi (instructor): distance before the threshold on the extended centreline.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kRepositionFinal5RangeFt; }},
    {"reposition_final5_height", "constant", "b720::tables::common::kRepositionFinal5HeightFt", "ft", "estimated",
     "Text reposition", "tables/common/realtime.yaml", "Reposition point final_5nmi, height above the runway.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kRepositionFinal5HeightFt; }},
    {"reposition_final5_speed", "constant", "b720::tables::common::kRepositionFinal5SpeedKt", "kt", "estimated",
     "Text reposition", "tables/common/realtime.yaml", "Reposition point final_5nmi, equivalent airspeed (flaps 30, gear down).",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kRepositionFinal5SpeedKt; }},
    {"marker_lit_half_length", "constant", "b720::tables::common::kMarkerLitHalfLengthFt", "ft", "estimated",
     "Text marker lights", "tables/common/realtime.yaml", "The panel's marker lights (outer, middle, inner) are lit while the aircraft is within this distance, along the runway, of the marker beacon.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kMarkerLitHalfLengthFt; }},
    {"reposition_final10_flaps", "constant", "b720::tables::common::kRepositionFinal10FlapsDeg", "deg", "estimated",
     "Text reposition", "tables/common/realtime.yaml", "Reposition point final_10nmi, trailing-edge flaps.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kRepositionFinal10FlapsDeg; }},
    {"reposition_final5_flaps", "constant", "b720::tables::common::kRepositionFinal5FlapsDeg", "deg", "estimated",
     "Text reposition", "tables/common/realtime.yaml", "Reposition point final_5nmi, trailing-edge flaps.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kRepositionFinal5FlapsDeg; }},
    {"panel_thrust_full_scale", "constant", "b720::tables::common::kPanelThrustFullScaleLbf", "lbf", "estimated",
     "Text --panel: engine thrust bars", "tables/common/realtime.yaml", "Full scale of the panel's thrust bars (GET /api/config thrust_full_scale_lbf): a bar is full at this net thrust per engine.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kPanelThrustFullScaleLbf; }},
    {"panel_flap_detent_step", "constant", "b720::tables::common::kPanelFlapDetentStepDeg", "deg", "estimated",
     "Text --panel: flap lever", "tables/common/realtime.yaml", "Spacing of the panel's flap-lever detents (GET /api/config flap_detents_deg): the lever stops every this many degrees from envelope_flap_min to envelope_flap_max (the F keys, the gamepad's buttons and the flap list step through them).",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kPanelFlapDetentStepDeg; }},
    {"stab_trim_hold_timeout", "constant", "b720::tables::common::kStabTrimHoldTimeoutS", "s", "estimated",
     "Text stab_trim", "tables/common/realtime.yaml", "A held stabilizer-trim switch (the panel's Home/End, JSON stab_trim +-1) is let go when no message has renewed it for this long: a page that died with the key held does not trim to the stop.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kStabTrimHoldTimeoutS; }},
    {"panel_threads", "constant", "b720::tables::common::kPanelThreads", "1", "estimated",
     "Text --panel", "tables/common/realtime.yaml", "Threads of the panel server's pool (cpp-httplib holds one per open connection).",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kPanelThreads; }},
    {"panel_streams_max", "constant", "b720::tables::common::kPanelStreamsMax", "1", "estimated",
     "Text --panel", "tables/common/realtime.yaml", "Most state streams (GET /events) open at once; past it, 503.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kPanelStreamsMax; }},
    {"panel_keep_alive", "constant", "b720::tables::common::kPanelKeepAliveS", "s", "estimated",
     "Text --panel", "tables/common/realtime.yaml", "An idle kept-alive panel connection is closed after this long, giving its thread back.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kPanelKeepAliveS; }},
    {"panel_payload_max", "constant", "b720::tables::common::kPanelPayloadMaxBytes", "byte", "estimated",
     "Text --panel", "tables/common/realtime.yaml", "Largest body of a panel command (POST); a larger one is refused by the server.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kPanelPayloadMaxBytes; }},
};

}  // namespace

std::span<const RegistryEntry> CommonRealtimeEntries() noexcept { return kEntries; }

}  // namespace b720::tables
