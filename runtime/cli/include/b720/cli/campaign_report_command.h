// SPDX-License-Identifier: MIT
#pragma once

// `b720 campaign report DIR --by PATH[=EDGES] [--metric M] [-o PREFIX]` and
// `b720 campaign compare A B [--metric M] [--top N] [-o PREFIX]`: subcommands of `campaign`
// that read campaign folders back (runtime/campaign_report/).

#include <memory>

#include <CLI/CLI.hpp>

namespace b720::cli {

struct CampaignReportArgs;

struct CampaignReportCommands {
  CLI::App* report = nullptr;
  CLI::App* compare = nullptr;
  std::shared_ptr<CampaignReportArgs> args;
};

CampaignReportCommands AddCampaignReportCommands(CLI::App& campaign);
/// Runs whichever of the two was parsed, or returns -1 when neither was.
int RunCampaignReportCommand(const CampaignReportCommands& cmd);

}  // namespace b720::cli
