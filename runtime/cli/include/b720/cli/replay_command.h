// SPDX-License-Identifier: MIT
#pragma once

// `b720 replay RECORD.csv`: a record played back in real time to FlightGear and the panel.

#include <memory>

#include <CLI/CLI.hpp>

namespace b720::cli {

struct ReplayArgs;

struct ReplayCommand {
  CLI::App* app = nullptr;
  std::shared_ptr<ReplayArgs> args;
};

ReplayCommand AddReplayCommand(CLI::App& app);
/// Exit status: 0, 2 (an unreadable or malformed record, a bad option), 130.
int RunReplay(const ReplayArgs& args);

}  // namespace b720::cli
