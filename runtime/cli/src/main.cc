// SPDX-License-Identifier: MIT
// b720: the command-line front door. Each subcommand lives in its own file.

#include <clocale>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "b720/cli/campaign_command.h"
#include "b720/cli/campaign_report_command.h"
#include "b720/cli/coeff_command.h"
#include "b720/cli/exit_status.h"
#include "b720/cli/flight_commands.h"
#include "b720/cli/fly_command.h"
#include "b720/cli/replay_command.h"
#include "b720/cli/terminal_text.h"
#include "b720/cli/validate_command.h"

int main(int argc, char** argv) {
  // The user's locale for everything but numbers and messages: CLI11 parses option values with
  // strtold and the reports print with printf (LC_NUMERIC), and strerror text reaches the summary
  // (LC_MESSAGES). tests/bad_input/test_bad_input.py runs every subcommand under de_DE and fr_FR.
  std::setlocale(LC_ALL, "");
  std::setlocale(LC_NUMERIC, "C");
  std::setlocale(LC_MESSAGES, "C");
  CLI::App app{"b720: Boeing 720B nonlinear simulation (DOT/TSC model)"};
  app.require_subcommand(1);

  auto* coeff = app.add_subcommand("coeff", "Evaluate a table, formula, linkage or constant by id");
  std::string id;
  std::vector<std::string> assignments;
  bool list = false;
  coeff->add_option("id", id, "Entry id (see --list)");
  coeff->add_option("inputs", assignments, "NAME=VALUE for each input, in the entry's units");
  coeff->add_flag("--list", list, "List every id with its units and provenance");

  auto* data = app.add_subcommand("data", "Print the provenance summary of the data set");
  const auto flight = b720::cli::AddFlightCommands(app);
  const auto campaign = b720::cli::AddCampaignCommand(app);
  const auto campaign_report = b720::cli::AddCampaignReportCommands(*campaign.app);
  const auto fly = b720::cli::AddFlyCommand(app);
  const auto replay = b720::cli::AddReplayCommand(app);
  const auto validate = b720::cli::AddValidateCommand(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help is a ParseError with status 0: CLI11 prints it. Every other one is a usage error,
    // exit 2 whatever CLI11's own code (105-114); its message echoes the argument, escaped.
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    std::cerr << "b720: error: " << b720::cli::EscapeForTerminal(e.what()) << "\nRun with --help for more information.\n";
    return b720::cli::kExitUsage;
  }

  if (coeff->parsed()) {
    if (list) {
      b720::cli::ListEntries(std::cout);
      return b720::cli::kExitSuccess;
    }
    if (id.empty()) {
      std::cerr << "b720 coeff: error: give an id, or --list\n";
      return b720::cli::kExitUsage;
    }
    return b720::cli::RunCoeff(id, assignments, std::cout, std::cerr);
  }
  if (const int rc = b720::cli::RunFlightCommand(flight); rc >= 0) return rc;
  if (const int rc = b720::cli::RunCampaignReportCommand(campaign_report); rc >= 0) return rc;
  if (campaign.app->parsed()) return b720::cli::RunCampaign(*campaign.args);
  if (fly.app->parsed()) return b720::cli::RunFly(*fly.args);
  if (replay.app->parsed()) return b720::cli::RunReplay(*replay.args);
  if (validate.app->parsed()) return b720::cli::RunValidate(*validate.args);
  if (data->parsed()) {
    b720::cli::PrintDataSummary(std::cout);
    return b720::cli::kExitSuccess;
  }
  return b720::cli::kExitSuccess;
}
