// SPDX-License-Identifier: MIT
#pragma once

// The scenario loader's parts (scenario.cc reads the file and composes them): the value readers
// every part uses (read_values.cc), the initial state and loading (read_initial.cc), inputs and
// events (read_events.cc), the environment (read_environment.cc). Each throws yamlread::Fail at
// the node it refuses. Not for use outside the scenario floor.

#include <array>
#include <cstdint>
#include <optional>
#include <set>
#include <string>

#include <yaml-cpp/yaml.h>

#include "b720/environment/turbulence.h"
#include "b720/environment/wind_field.h"
#include "b720/scenario/scenario.h"

namespace b720::sim::scenario_read {

/// A finite plain YAML number in [lo, hi]; `def` when the key is absent (else it is required).
double Num(const YAML::Node& parent, const std::string& key, double lo, double hi, std::optional<double> def = std::nullopt);
/// A whole number in [lo, hi] (Num's checks, and no fraction).
int Int(const YAML::Node& parent, const std::string& key, int lo, int hi, std::optional<int> def = std::nullopt);
// A time this close to a step (in steps: 1e-6 of one) is on it; it absorbs only the rounding of
// the decimal text (0.07 s x 100 Hz = 7.000000000000001).
inline constexpr double kOnStepTolerance = 1e-6;
/// Refuses a time between two integration steps.
void OnStep(const YAML::Node& n, const std::string& key, double t_s, const Scenario& sc);
/// Refuses a list longer than its tables/common/run_limits.yaml bound.
void AtMost(const YAML::Node& n, const std::string& what, double max, const char* id);
/// A word from `allowed` (any word when it is empty); `def` when the key is absent.
std::string Str(const YAML::Node& parent, const std::string& key, const std::set<std::string>& allowed, const std::string& def);
bool GearDown(const YAML::Node& parent);
/// A control setting inside its travel (TravelOf).
double NumIn(const YAML::Node& parent, const std::string& key, Channel c);

void ParseLoading(const YAML::Node& n, Scenario* sc);
std::array<bool, 4> ParseFailedEngines(const YAML::Node& parent);
void ParseTrim(const YAML::Node& n, Scenario* sc);
void ParseState(const YAML::Node& n, Scenario* sc);

Channel ParseChannel(const YAML::Node& n);
void ParseInputs(const YAML::Node& n, Scenario* sc);
void ParseEvents(const YAML::Node& n, Scenario* sc);

void ParseShear(const YAML::Node& n, environment::WindShear* s);
void ParseMicroburst(const YAML::Node& n, environment::Microburst* m);
void ParseTurbulence(const YAML::Node& n, environment::TurbulenceSpec* t);
void ParseGusts(const YAML::Node& n, Scenario* sc);
/// environment.turbulence.seed: a whole number 0 .. 2^64 - 1.
std::uint64_t ParseSeed(const YAML::Node& sn);

/// The error models (read_errors.cc): sensors: (radio altimeter, ILS receiver), the ILS
/// installation's beam bends and threshold crossing height (environment.ils), and the
/// MIL-F-8785C wind model (environment.wind_model), which sets the wind at 20 ft, its log shear
/// and the Dryden turbulence from one W20.
void ParseSensors(const YAML::Node& n, Scenario* sc);
void ParseIlsInstallation(const YAML::Node& il, Scenario* sc);
void ParseWindModel(const YAML::Node& env, double from_deg, Scenario* sc);

}  // namespace b720::sim::scenario_read
