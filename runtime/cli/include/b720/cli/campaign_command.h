// SPDX-License-Identifier: MIT
#pragma once

// `b720 campaign CAMPAIGN.yaml -o DIR [-j N]` (and `--run I`): registration and handler.

#include <memory>

#include <CLI/CLI.hpp>

namespace b720::cli {

struct CampaignArgs;

struct CampaignCommand {
  CLI::App* app = nullptr;
  std::shared_ptr<CampaignArgs> args;
};

CampaignCommand AddCampaignCommand(CLI::App& app);
/// The process exit status: 0, 2 (usage, a bad campaign, an output that cannot be written),
/// 130 (interrupted: the outputs hold the runs done).
int RunCampaign(const CampaignArgs& args);

}  // namespace b720::cli
