// SPDX-License-Identifier: MIT
#pragma once

// Scenario YAML (yaml-cpp): initial condition (the report's Table 3 list, or a trim),
// configuration, environment, integration and output rates, and time-scheduled inputs.
// Unknown keys and out-of-range values are errors that name file:line:column and key.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "b720/autopilot/mode_logic.h"
#include "b720/environment/gust.h"
#include "b720/environment/turbulence.h"
#include "b720/model/environment.h"
#include "b720/state/state.h"
#include "b720/ils/ils.h"
#include "b720/ils/sensor_errors.h"
#include "b720/model/integrator.h"
#include "b720/analysis/trim.h"
#include "b720/tables/aircraft/envelope_constants.h"
#include "b720/tables/common/scenario_limits_constants.h"
#include "b720/tables/controls/aileron_constants.h"
#include "b720/tables/controls/elevator_constants.h"
#include "b720/tables/controls/rudder_constants.h"
#include "b720/tables/controls/spoiler_constants.h"

namespace YAML {
class Node;
}

namespace b720::sim {

enum class Channel {
  kElevator, kStabilizer, kAileron, kRudder, kSpoiler, kAirbrake, kThrottle, kFlaps, kGear, kColumn, kWheel, kPedal
};
enum class Shape { kStep, kRamp, kDoublet };

/// One scheduled input. The value is added to the initial (trim) setting, or with
/// `to` set, a step or ramp goes to that absolute value.
struct InputEvent {
  Channel channel;
  Shape shape;
  int engine;  ///< 1..4 for one throttle, 0 for all
  double start_s;
  double duration_s;
  double amplitude;
  std::optional<double> to;
};

/// When a scenario event fires: once, on the step its condition becomes true. Times fire when
/// reached (t_s: 0 at the start); the other conditions fire on crossing: a condition already
/// true when the event is armed (t = 0, or when the event it follows fired) waits until it has
/// been false and becomes true again.
/// The autopilot mode a `mode_engaged` condition waits for (its name: event_names.h).
enum class EngagedMode { kLocalizer, kAltitudeHold, kGlideslope, kFlare, kGoAround };

struct EventCondition {
  /// kHeightBelow: the main gear's contact point below `value` ft above the runway (the cg
  /// altitude of kAltitudeBelow is above sea level and the gear hangs under it).
  enum Kind { kTime, kAltitudeBelow, kAltitudeAbove, kRangeBelow, kMarker, kModeEngaged, kHeightBelow } kind;
  double value = 0.0;  ///< s, ft, or ft to the threshold
  ils::Marker marker = ils::Marker::kNone;
  EngagedMode mode = EngagedMode::kFlare;  ///< kModeEngaged: the mode
};

/// An autopilot channel that `engage` and `disengage` name (event_names.h).
enum class ApChannel { kPitch, kRoll, kYaw };

/// One action of an event (or of the panel). Names were resolved when it was read: the run
/// switches on enums and never looks a name up.
struct EventAction {
  enum Kind {
    kEngage, kDisengage, kSelect, kDeselect, kFlaps, kGear, kAirbrake, kThrottle, kSpeed, kSpeedHoldOff, kPitchSwitch,
    kRollSwitch, kColumn, kWheel, kPedal, kStabilizer, kEngineFail, kGoAround, kDescent
  } kind;
  double value = 0.0;
  double value2 = 0.0;  ///< kDescent: the range to the threshold (ft) where the path ends at `value` ft
  ApChannel channel = ApChannel::kPitch;                         ///< kEngage, kDisengage
  autopilot::Selector selector = autopilot::Selector::kManual;  ///< kSelect, kDeselect
};

struct ScenarioEvent {
  std::string name;       ///< optional, for `after`
  int after = -1;         ///< index of the earlier event this one follows, or -1
  double after_delay_s = 0.0;
  bool has_when = true;   ///< false: fires after_delay_s after the event it follows
  EventCondition when;
  std::vector<EventAction> actions;
  int line = 0;  ///< YAML line, for the log
};

/// The scenario pilot's standing orders (pilot:), all labelled as pilot action in the log.
struct PilotOrders {
  /// pilot.speeds_at_weight_lbf: the scenario's speed targets are for this weight; the pilot flies
  /// each at sqrt(W / this) of it (the same lift coefficient, as Vref goes with the weight). 0: as written.
  double speeds_at_weight_lbf = 0.0;
  /// pilot.engine_out_rudder: after an engine failure the pilot centres the slip with the pedals
  /// (cockpit controls only; pilot_aid.h PilotEngineOut). On unless the scenario turns it off.
  bool engine_out_rudder = true;
  /// At the decision height (main-gear height above the runway, crossed going down) the pilot
  /// goes around unless the autopilot tracks both beams within these deviations.
  struct DecisionHeight {
    bool on = false;
    double height_ft = 0.0, localizer_dots = 0.0, glideslope_dots = 0.0;
  } decision_height;
  /// Below height_ft the pilot takes the roll and yaw channels off, aligns the nose with the
  /// runway with the rudder and holds the track with the wing down (tables/autopilot/pilot_aid.yaml).
  struct Decrab {
    bool on = false;
    double height_ft = 0.0;
  } decrab;
  /// pilot.retard: the speed hold keeps the throttles down to height_ft (main gear), then they
  /// close to idle at a rate that reaches idle at the contact (tables/autopilot/retard.yaml).
  struct Retard {
    bool on = false;
    double height_ft = 0.0;
  } retard;
};

/// autopilot: the scenario's choices among the autopilot's laws.
struct AutopilotOptions {
  /// autopilot.flare.trigger: radio_height or inner_marker; absent: flare.yaml's default.
  std::optional<bool> flare_on_radio_height;
};

struct ColumnTolerance {
  double abs = 0.0;
  double rel = 0.0;
};

struct Scenario {
  std::string path;
  std::string name;  ///< the scenario's name:, else the file's canonical path (else `path`, for text with no file)
  bool trimmed = false;
  TrimRequest trim;
  eom::StateVector x0{};
  eom::Controls u0{};
  eom::Environment env{};
  eom::ModelOptions options{};
  ils::Runway runway{};
  bool cockpit = false;  ///< simulation.controls: cockpit (column/wheel/pedal + autopilot) or direct surfaces
  std::optional<double> speed_hold_keas;  ///< scenario pilot holds this speed from the start
  PilotOrders pilot;
  AutopilotOptions autopilot;
  std::vector<ScenarioEvent> events;
  /// Offsets added to the state right after the t = 0 events (so an autopilot engaged at
  /// t = 0 has captured its references): the disturbance of a closed-loop test.
  struct Disturbance {
    double theta_deg = 0.0, psi_deg = 0.0, phi_deg = 0.0, h_ft = 0.0, east_ft = 0.0, north_ft = 0.0;
  } disturbance;
  double duration_s = tables::common::kScenarioDurationDefaultS;
  double rate_hz = tables::common::kScenarioRateDefaultHz;
  double output_rate_hz = tables::common::kScenarioOutputRateDefaultHz;
  /// Where simulation.output_rate_hz is (or simulation:, or 1:1): the output-size refusal names it.
  int output_rate_line = 1, output_rate_column = 1;
  Method method = Method::kRk4;
  /// simulation.stop: end at the first main-gear contact (the report's end), roll out to a
  /// stop, or fly (and roll) for the whole duration.
  enum class StopAt { kTouchdown, kStopped, kDuration } stop = StopAt::kTouchdown;
  bool envelope_is_error = false;
  std::vector<InputEvent> inputs;
  /// environment.gusts: 1-cosine gusts, started by time or height (environment/gust.h).
  std::vector<environment::DiscreteGust> gusts;
  /// environment.turbulence: Dryden continuous turbulence (environment/turbulence.h).
  environment::TurbulenceSpec turbulence;
  /// sensors: and environment.ils.beam_bends: the approach sensors' errors (ils/sensor_errors.h),
  /// seeded with turbulence.seed. All zero unless the scenario names them.
  ils::SensorErrorSpec sensors;
  /// environment.wind_model: mil_f_8785c, the W20 it set (the wind, its shear and the turbulence
  /// follow it); absent otherwise.
  std::optional<double> wind_model_w20_kt;
  /// Golden-test tolerances by CSV column ("default" applies to the rest).
  std::map<std::string, ColumnTolerance> tolerances;
};

struct ScenarioError {
  std::string file;
  int line = 0, column = 0;
  std::string key, message;
  std::string Format() const;
};

/// Largest scenario text a load takes (and a campaign file, which names one).
inline constexpr std::size_t kMaxScenarioBytes = 4u << 20;

/// Parses and checks a scenario file. On error returns nullopt and fills `err`.
[[nodiscard]] std::optional<Scenario> LoadScenario(const std::string& path, ScenarioError* err);

/// The same from text; `name` stands for the file in messages. Refuses text that is not
/// UTF-8 or larger than 4 MiB before parsing.
[[nodiscard]] std::optional<Scenario> LoadScenarioText(const std::string& text, const std::string& name, ScenarioError* err);


/// The same from a parsed document (a campaign's run: the base scenario with its dispersed
/// values set). Errors name `path` and the node's mark (a value set in code has none: line 1).
[[nodiscard]] std::optional<Scenario> LoadScenarioNode(const YAML::Node& root, const std::string& path, ScenarioError* err);

/// The state at t = 0 with initial.disturbance added (what the run flies from, and what the
/// loader checks against the runway).
void ApplyDisturbance(const Scenario::Disturbance& d, eom::StateVector* x) noexcept;

/// A control's travel: surface stops, stabilizer range and speed-brake travel from
/// tables/controls, throttle 0..1, flaps and gear their ranges. Scheduled inputs are clamped to
/// it, and an input's `to` beyond it is refused at load.
struct Travel {
  double lo, hi;
};
[[nodiscard]] constexpr Travel TravelOf(Channel c) noexcept {
  namespace tc = b720::tables::controls;
  namespace te = b720::tables::aircraft;
  switch (c) {
    case Channel::kElevator: return {tc::kElevatorUpLimitDeg, tc::kElevatorDownLimitDeg};
    case Channel::kStabilizer: return {tc::kStabilizerMinDeg, tc::kStabilizerMaxDeg};
    case Channel::kAileron: return {-tc::kAileronInboardStopDeg, tc::kAileronInboardStopDeg};
    case Channel::kRudder: return {-tc::kRudderLimitDeg, tc::kRudderLimitDeg};
    case Channel::kSpoiler: return {-tc::kAirbrakeMaxDeg, tc::kAirbrakeMaxDeg};
    case Channel::kAirbrake: return {0.0, tc::kAirbrakeMaxDeg};
    case Channel::kThrottle: return {0.0, 1.0};
    case Channel::kFlaps: return {te::kEnvelopeFlapMinDeg, te::kEnvelopeFlapMaxDeg};
    case Channel::kGear: return {0.0, 1.0};
    case Channel::kColumn: return {-tc::kColumnAftTravelIn, tc::kColumnForwardTravelIn};  // + forward
    case Channel::kWheel: return {-tc::kWheelTravelDeg, tc::kWheelTravelDeg};
    case Channel::kPedal: return {-tc::kPedalForwardStopIn, tc::kPedalForwardStopIn};
  }
  return {0.0, 0.0};
}

/// "wind 270/15 kt, moderate turbulence (seed 3), ISA +10 degC, 160000 lbf, cg 0.25 MAC, ...": the
/// scenario's conditions as one line, for the summary and plot titles.
[[nodiscard]] std::string ConditionsText(const Scenario& sc);

/// Control positions at time t: `base` (the initial settings as events have changed them)
/// plus every scheduled input.
[[nodiscard]] eom::Controls ControlsAt(const Scenario& sc, const eom::Controls& base, double t) noexcept;
/// The same written into `*u` (not `&base`), without the copy out of a returned value that an
/// assignment to a held object makes (the run's step; issue 27).
void ControlsAt(const Scenario& sc, const eom::Controls& base, double t, eom::Controls* u) noexcept;

}  // namespace b720::sim
