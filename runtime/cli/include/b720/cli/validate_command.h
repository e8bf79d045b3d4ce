// SPDX-License-Identifier: MIT
#pragma once

// `b720 validate`: the model against the published evidence of tables/validation/evidence.yaml
// (docs/validation.md).

#include <memory>

#include <CLI/CLI.hpp>

namespace b720::cli {

struct ValidateArgs;

struct ValidateCommand {
  CLI::App* app = nullptr;
  std::shared_ptr<ValidateArgs> args;
};

ValidateCommand AddValidateCommand(CLI::App& app);
/// Exit status: 0; 1 with --check when a row lies outside its band; 2 when --write fails.
int RunValidate(const ValidateArgs& args);

}  // namespace b720::cli
