# SPDX-License-Identifier: MIT
# The b720 command: each subcommand, signal handling, exit codes (CLI11).
b720_floor(cli
  SOURCES src/coeff_command.cc src/flight_commands.cc src/trim_json.cc src/campaign_command.cc src/campaign_report_command.cc src/fly_command.cc src/replay_command.cc src/replay_record.cc src/validate_command.cc src/option_checks.cc src/terminal_text.cc
  DEPENDS b720_panel b720_realtime b720_campaign b720_campaign_report b720_cluster b720_validation b720_output b720_tables CLI11::CLI11)

add_executable(b720 src/main.cc)
target_link_libraries(b720 PRIVATE b720_cli)
# build/b720, where the README and scenarios expect it.
set_target_properties(b720 PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
