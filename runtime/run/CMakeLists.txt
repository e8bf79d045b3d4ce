# SPDX-License-Identifier: MIT
# The run loop: integration, the crew, contact, the judge, the envelope monitor, the live link.
b720_floor(run
  SOURCES src/envelope.cc src/pilot_aid.cc src/runner.cc
  DEPENDS b720_scenario b720_model b720_autopilot b720_landing)
