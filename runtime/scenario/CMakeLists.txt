# SPDX-License-Identifier: MIT
# A scenario read from YAML and prepared: initial state, events, environment.
b720_floor(scenario
  SOURCES src/scenario.cc src/read_values.cc src/read_initial.cc src/read_events.cc src/read_environment.cc src/read_errors.cc src/yaml_read.cc
  DEPENDS b720_analysis b720_model b720_autopilot b720_ils b720_landing yaml-cpp)
