// SPDX-License-Identifier: MIT
#pragma once

// `b720 trim`, `b720 linearize` and `b720 run`: registration on the CLI11 app and their
// handlers. Each handler returns the process exit status.

#include <CLI/CLI.hpp>

namespace b720::cli {

/// Adds the three subcommands; the returned callback runs whichever was parsed (or returns -1).
struct FlightCommands {
  CLI::App* trim = nullptr;
  CLI::App* linearize = nullptr;
  CLI::App* run = nullptr;
};

FlightCommands AddFlightCommands(CLI::App& app);
int RunFlightCommand(const FlightCommands& cmds);

}  // namespace b720::cli
