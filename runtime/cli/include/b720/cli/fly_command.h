// SPDX-License-Identifier: MIT
#pragma once

// `b720 fly SCENARIO`: the scenario flown in real time, with FlightGear's packets, controls in
// and the browser panel (docs/flightgear.md, docs/panel-protocol.md).

#include <memory>

#include <CLI/CLI.hpp>

namespace b720::cli {

struct FlyArgs;

struct FlyCommand {
  CLI::App* app = nullptr;
  std::shared_ptr<FlyArgs> args;
};

FlyCommand AddFlyCommand(CLI::App& app);
/// Exit status: 0, 2 (a bad scenario, option or output; a port that cannot be opened), 130.
int RunFly(const FlyArgs& args);

}  // namespace b720::cli
