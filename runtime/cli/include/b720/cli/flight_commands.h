// SPDX-License-Identifier: MIT
#pragma once

// `b720 trim`, `b720 linearize` and `b720 run`: registration on the CLI11 app and their
// handlers. Each handler returns the process exit status.

#include <memory>

#include <CLI/CLI.hpp>

namespace b720::cli {

struct FlightArgs;

/// The three subcommands and the storage their options parse into.
struct FlightCommands {
  CLI::App* trim = nullptr;
  CLI::App* linearize = nullptr;
  CLI::App* run = nullptr;
  CLI::App* margins = nullptr;
  std::shared_ptr<FlightArgs> args;
};

FlightCommands AddFlightCommands(CLI::App& app);
/// Runs whichever subcommand was parsed; -1 when none of them was.
int RunFlightCommand(const FlightCommands& cmds);

}  // namespace b720::cli
