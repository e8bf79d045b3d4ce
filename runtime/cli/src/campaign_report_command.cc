// SPDX-License-Identifier: MIT
#include "b720/cli/campaign_report_command.h"

#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "b720/campaign_report/breakdown.h"
#include "b720/campaign_report/compare.h"
#include "b720/cli/exit_status.h"
#include "b720/cli/terminal_text.h"
#include "b720/output/output_file.h"

namespace b720::cli {

struct CampaignReportArgs {
  std::string dir, a, b, out;
  std::vector<std::string> by, metrics;
  int top = 10;
};

namespace {

namespace fs = std::filesystem;
using namespace b720::campaign_report;

/// A folder as an absolute, normal path without a trailing separator: "." and "a/" have names.
fs::path FolderPath(const std::string& dir) {
  fs::path p = fs::absolute(fs::path(dir)).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p;
}

/// DIR's sibling: out/autoland -> out/autoland<suffix> (beside the folder, never in it: a
/// campaign run again replaces its folder whole).
std::string Beside(const std::string& dir, const std::string& suffix) {
  return FolderPath(dir).string() + suffix;
}

/// Writes PREFIX.csv and PREFIX.json, each atomically, after checking neither is an input.
bool WriteOutputs(const std::string& prefix, const std::vector<std::string>& inputs, const std::string& csv, const std::string& json, std::ostream& err,
                  const char* who) {
  const std::string csv_path = prefix + ".csv", json_path = prefix + ".json";
  if (const std::string why = output::CheckTargets(inputs, {{"-o (csv)", csv_path}, {"-o (json)", json_path}}); !why.empty()) {
    err << "b720 campaign " << who << ": error: " << why << "\n";
    return false;
  }
  for (const auto& [path, text] : {std::pair{csv_path, &csv}, std::pair{json_path, &json}}) {
    std::string why;
    std::optional<output::OutputFile> f = output::OutputFile::Open(path, &why);
    if (!f || !f->Write(text->data(), text->size()) || !f->Commit(&why)) {
      err << "b720 campaign " << who << ": error: " << path << ": " << (why.empty() && f ? std::strerror(f->error()) : why) << "\n";
      return false;
    }
  }
  std::cout << "wrote " << EscapeForTerminal(csv_path) << ", " << EscapeForTerminal(json_path) << "\n";
  return true;
}

std::vector<std::string> Inputs(const CampaignRuns& c) {
  return {c.runs_csv, (fs::path(c.dir) / "summary.json").string()};
}

int Report(const CampaignReportArgs& a, std::ostream& err) {
  std::string why;
  const std::optional<CampaignRuns> c = ReadCampaignRuns(a.dir, &why);
  if (!c) {
    err << "b720 campaign report: " << why << "\n";
    return kExitUsage;
  }
  std::vector<ByArgument> by;
  for (const std::string& t : a.by) {
    std::optional<ByArgument> x = ParseBy(t, &why);
    if (!x) {
      err << "b720 campaign report: " << why << "\n";
      return kExitUsage;
    }
    by.push_back(std::move(*x));
  }
  const std::optional<Breakdown> b = MakeBreakdown(*c, by, a.metrics.empty() ? DefaultMetrics(*c) : a.metrics, &why);
  if (!b) {
    err << "b720 campaign report: " << why << "\n";
    return kExitUsage;
  }
  std::string suffix = ".by";
  for (const ByArgument& x : by) suffix += "-" + x.column;
  const std::string prefix = a.out.empty() ? Beside(a.dir, suffix) : a.out;
  std::cout << EscapeForTerminal(BreakdownText(*b), /*keep_newlines=*/true) << "\n";
  return WriteOutputs(prefix, Inputs(*c), BreakdownCsv(*b), BreakdownJson(*b), err, "report") ? kExitSuccess : kExitUsage;
}

int CompareCommand(const CampaignReportArgs& a, std::ostream& err) {
  std::string why;
  const std::optional<CampaignRuns> x = ReadCampaignRuns(a.a, &why);
  if (!x) {
    err << "b720 campaign compare: " << why << "\n";
    return kExitUsage;
  }
  const std::optional<CampaignRuns> y = ReadCampaignRuns(a.b, &why);
  if (!y) {
    err << "b720 campaign compare: " << why << "\n";
    return kExitUsage;
  }
  const std::optional<Comparison> c = Compare(*x, *y, a.metrics.empty() ? DefaultMetrics(*x) : a.metrics, a.top, &why);
  if (!c) {
    err << "b720 campaign compare: " << why << "\n";
    return kExitUsage;
  }
  std::error_code same_ec;
  if (fs::equivalent(a.a, a.b, same_ec)) err << "b720 campaign compare: warning: A and B are the same folder: every difference is zero\n";
  for (const std::string& w : c->warnings) err << "b720 campaign compare: warning: " << EscapeForTerminal(w) << "\n";
  std::cout << EscapeForTerminal(ComparisonText(*c), /*keep_newlines=*/true) << "\n";
  const std::string prefix = a.out.empty() ? Beside(a.b, ".vs-" + FolderPath(a.a).filename().string()) : a.out;
  std::vector<std::string> inputs = Inputs(*x);
  for (const std::string& f : Inputs(*y)) inputs.push_back(f);
  return WriteOutputs(prefix, inputs, ComparisonCsv(*c), ComparisonJson(*c), err, "compare") ? kExitSuccess : kExitUsage;
}

}  // namespace

CampaignReportCommands AddCampaignReportCommands(CLI::App& campaign) {
  CampaignReportCommands cmd;
  cmd.args = std::make_shared<CampaignReportArgs>();
  CampaignReportArgs& a = *cmd.args;
  CLI::App* r = campaign.add_subcommand("report", "Break a campaign's runs down by a column: outcome fractions (Wilson 95 %) and metric means per bin");
  r->add_option("dir", a.dir, "The campaign's output folder (holding runs.csv)")->required();
  r->add_option("--by", a.by, "PATH[=E0,E1,...]: a runs.csv column and its bin edges (default: about 5 round bins; words by value); twice: crossed")
      ->required()
      ->allow_extra_args(false);
  r->add_option("--metric", a.metrics, "A numeric runs.csv column whose mean each bin shows (repeatable; default sink_rate_fps, "
                                       "distance_past_threshold_ft, lateral_offset_ft)")
      ->allow_extra_args(false);
  r->add_option("-o,--output", a.out, "PREFIX: write PREFIX.csv and PREFIX.json (default: beside DIR, DIR.by-PATH.csv/.json)");
  cmd.report = r;
  CLI::App* c = campaign.add_subcommand("compare", "Compare two campaigns on the same seed run by run: outcome transitions, paired metric differences");
  c->add_option("a", a.a, "Campaign folder A")->required();
  c->add_option("b", a.b, "Campaign folder B (differences are B - A)")->required();
  c->add_option("--metric", a.metrics, "A numeric runs.csv column to pair (repeatable; default as report's)")->allow_extra_args(false);
  c->add_option("--top", a.top, "How many of the runs that changed most to list (default 10)")->check(CLI::Range(0, 1000000));
  c->add_option("-o,--output", a.out, "PREFIX: write PREFIX.csv (one row per paired run) and PREFIX.json (default: beside B, B.vs-A.csv/.json)");
  cmd.compare = c;
  return cmd;
}

int RunCampaignReportCommand(const CampaignReportCommands& cmd) {
  TerminalSafeBuf safe_err_buf(std::cerr.rdbuf());
  std::ostream err(&safe_err_buf);
  if (cmd.report->parsed()) return Report(*cmd.args, err);
  if (cmd.compare->parsed()) return CompareCommand(*cmd.args, err);
  return -1;
}

}  // namespace b720::cli
