# SPDX-License-Identifier: MIT
# The run loop: integration, the crew, contact, the judge, the envelope monitor, the live link.
b720_floor(run
  SOURCES src/actions.cc src/contact.cc src/crew.cc src/envelope.cc src/events.cc src/live_exchange.cc src/pilot_aid.cc src/stall_warning.cc
          src/rollout_crew.cc src/run_state.cc src/runner.cc src/scenario_pilot.cc src/stepper.cc
  DEPENDS b720_scenario b720_model b720_autopilot b720_landing)
