// SPDX-License-Identifier: MIT
// b720: the command-line front door. Each subcommand lives in its own file.

#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "b720/cli/coeff_command.h"
#include "b720/cli/flight_commands.h"

int main(int argc, char** argv) {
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

  CLI11_PARSE(app, argc, argv);

  if (coeff->parsed()) {
    if (list) {
      b720::cli::ListEntries(std::cout);
      return 0;
    }
    if (id.empty()) {
      std::cerr << "b720 coeff: error: give an id, or --list\n";
      return 2;
    }
    return b720::cli::RunCoeff(id, assignments, std::cout, std::cerr);
  }
  if (const int rc = b720::cli::RunFlightCommand(flight); rc >= 0) return rc;
  if (data->parsed()) {
    b720::cli::PrintDataSummary(std::cout);
    return 0;
  }
  return 0;
}
