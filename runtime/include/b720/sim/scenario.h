// SPDX-License-Identifier: MIT
#pragma once

// Scenario YAML (yaml-cpp): initial condition (the report's Table 3 list, or a trim),
// configuration, environment, integration and output rates, and time-scheduled inputs.
// Unknown keys and out-of-range values are errors that name file:line:column and key.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "b720/eom/state.h"
#include "b720/sim/integrator.h"
#include "b720/sim/trim.h"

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

struct Runway {
  double threshold_north_ft = 0.0;
  double threshold_east_ft = 0.0;
  double heading_deg = 0.0;
  double elevation_ft = 0.0;
};

struct ColumnTolerance {
  double abs = 0.0;
  double rel = 0.0;
};

struct Scenario {
  std::string path;
  std::string name;
  bool trimmed = false;
  TrimRequest trim;
  eom::StateVector x0{};
  eom::Controls u0{};
  eom::Environment env{};
  eom::ModelOptions options{};
  Runway runway{};
  double duration_s = 60.0;
  double rate_hz = 100.0;
  double output_rate_hz = 10.0;
  Method method = Method::kRk4;
  bool envelope_is_error = false;
  std::vector<InputEvent> inputs;
  /// Golden-test tolerances by CSV column ("default" applies to the rest).
  std::map<std::string, ColumnTolerance> tolerances;
};

struct ScenarioError {
  std::string file;
  int line = 0, column = 0;
  std::string key, message;
  std::string Format() const;
};

/// Parses and checks a scenario. On error returns nullopt and fills `err`.
[[nodiscard]] std::optional<Scenario> LoadScenario(const std::string& path, ScenarioError* err);

/// Control positions at time t: initial settings plus every scheduled input.
[[nodiscard]] eom::Controls ControlsAt(const Scenario& sc, double t) noexcept;

}  // namespace b720::sim
