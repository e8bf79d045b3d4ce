// SPDX-License-Identifier: MIT
#include "b720/cli/campaign_command.h"

#include "b720/core/signals.h"

#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>

#include "b720/campaign/campaign.h"
#include "b720/campaign/cluster.h"
#include "b720/campaign/executor.h"
#include "b720/campaign/outputs.h"
#include "b720/cli/exit_status.h"
#include "b720/cli/terminal_text.h"
#include "b720/output/output_file.h"
#include "b720/output/run_files.h"
#include "b720/run/runner.h"

namespace b720::cli {

struct CampaignArgs {
  std::string campaign, out, summary, scenario_out;
  int threads = 0;
  long run = -1;
  bool quiet = false;
};

namespace {

using namespace b720::campaign;

std::string Clock(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--";
  const long t = std::lround(s);
  char b[32];
  if (t >= 3600) std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  else std::snprintf(b, sizeof b, "%ld:%02ld", t / 60, t % 60);
  return b;
}

std::string OutcomeCounts(const Progress& p) {
  std::string s;
  for (int k = 0; k < kCampaignOutcomes; ++k) {
    if (p.outcomes[k] == 0) continue;
    s += "  " + std::string(CampaignOutcomeName(k)) + " " + std::to_string(p.outcomes[k]);
  }
  return s;
}

/// On a terminal, one line redrawn in place; otherwise a line at every 10 %.
class ProgressReport {
 public:
  ProgressReport(std::string name, bool quiet) : name_(std::move(name)), tty_(::isatty(STDERR_FILENO) == 1), quiet_(quiet) {}
  void operator()(const Progress& p) {
    if (quiet_) return;
    const double rate = p.elapsed_s > 0 ? p.done / p.elapsed_s : 0.0;
    const double eta = rate > 0 ? (p.total - p.done) / rate : NAN;
    char head[160];
    std::snprintf(head, sizeof head, "%ld/%ld runs %3d%%  %.1f runs/s  ETA %s", p.done, p.total,
                  p.total > 0 ? static_cast<int>(100 * p.done / p.total) : 100, rate, Clock(eta).c_str());
    const std::string tail = OutcomeCounts(p) + (p.stopping ? "  (interrupted: finishing the runs in flight)" : "");
    if (tty_) {
      constexpr int kBar = 24;
      const int filled = p.total > 0 ? static_cast<int>(kBar * p.done / p.total) : kBar;
      const std::string bar = std::string(filled, '#') + std::string(kBar - filled, '.');
      std::cerr << "\r\x1b[K" << EscapeForTerminal(name_) << " [" << bar << "] " << head << tail << std::flush;
      last_tty_ = true;
      return;
    }
    const int decile = p.total > 0 ? static_cast<int>(10 * p.done / p.total) : 10;
    if (decile > decile_ || (p.stopping && !said_stopping_)) {
      decile_ = decile;
      said_stopping_ = p.stopping;
      std::cerr << EscapeForTerminal(name_) << ": " << head << tail << "\n" << std::flush;
    }
  }
  void End() {
    if (last_tty_) std::cerr << "\n";
  }

 private:
  std::string name_;
  bool tty_, quiet_;
  bool last_tty_ = false, said_stopping_ = false;
  int decile_ = 0;
};

bool WriteFile(const std::string& path, const std::string& text, std::ostream& err) {
  std::string why;
  std::optional<output::OutputFile> f = output::OutputFile::Open(path, &why);
  if (!f) {
    err << "b720 campaign: error: " << path << ": " << why << "\n";
    return false;
  }
  if (!f->Write(text.data(), text.size()) || !f->Commit(&why)) {
    err << "b720 campaign: error: " << path << ": " << (why.empty() ? std::strerror(f->error()) : why) << "\n";
    return false;
  }
  return true;
}

/// `--run i`: run i alone, as the campaign flies it: its runs.csv row on stdout, and with -o,
/// --summary or --scenario-out the same files `b720 run` writes.
int RunSingle(const Campaign& c, const CampaignArgs& a, std::ostream& err) {
  if (a.run >= c.runs) {
    err << "b720 campaign: error: --run " << a.run << ": the campaign has runs 0 to " << c.runs - 1 << "\n";
    return kExitUsage;
  }
  if (const std::string why = output::CheckTargets({c.path, c.scenario_path}, {{"-o", a.out}, {"--summary", a.summary}, {"--scenario-out", a.scenario_out}});
      !why.empty()) {
    err << "b720 campaign: error: " << why << "\n";
    return kExitUsage;
  }
  const RunBuilder builder(c);
  const RunDraws draws = DrawRun(c, a.run);
  if (!a.scenario_out.empty() && !WriteFile(a.scenario_out, builder.Text(draws), err)) return kExitUsage;
  core::InstallStopSignals(core::StopSignalSet::kRun);
  const RunRecord rec = RunOne(c, builder, a.run);
  std::string row = RunsCsvHeader(c);
  AppendRunsCsvRow(c, rec, &row);
  std::cout << EscapeForTerminal(row, /*keep_newlines=*/true) << std::flush;
  if (a.out.empty() && a.summary.empty()) return kExitSuccess;
  sim::ScenarioError se;
  const std::optional<sim::Scenario> sc = builder.Build(draws, &se);
  if (!sc) {
    err << "b720 campaign: run " << a.run << ": " << se.Format() << "\n";
    return kExitUsage;
  }
  sim::RunOptions ro;
  ro.csv_path = a.out;
  ro.summary_path = a.summary;
  const sim::RunResult res = sim::RunScenarioToFiles(*sc, ro, err);
  err << EscapeForTerminal(res.report, /*keep_newlines=*/true);
  return res.exit_code;
}

}  // namespace

CampaignCommand AddCampaignCommand(CLI::App& app) {
  CampaignCommand cmd;
  cmd.args = std::make_shared<CampaignArgs>();
  CampaignArgs& a = *cmd.args;
  CLI::App* c = app.add_subcommand("campaign", "Fly a Monte Carlo campaign of dispersed runs (CAMPAIGN.yaml); write runs.csv, summary.json");
  c->add_option("campaign", a.campaign, "Campaign YAML")->required()->check(CLI::ExistingFile);
  c->add_option("-o,--output", a.out, "Output folder (made if missing); with --run, the run's CSV trajectory");
  c->add_option("-j,--jobs", a.threads, "Threads (default: the machine's hardware concurrency)")->check(CLI::Range(1, 1024));
  c->add_option("--run", a.run, "Fly run I alone: its runs.csv row on stdout, -o/--summary as b720 run writes them")->check(CLI::Range(0L, 999999999L));
  c->add_option("--summary", a.summary, "With --run: the run's JSON summary");
  c->add_option("--scenario-out", a.scenario_out, "With --run: the run's scenario as YAML (b720 run flies it the same)");
  c->add_flag("-q,--quiet", a.quiet, "No progress on stderr");
  cmd.app = c;
  return cmd;
}

int RunCampaign(const CampaignArgs& a) {
  TerminalSafeBuf safe_err_buf(std::cerr.rdbuf());
  std::ostream err(&safe_err_buf);
  CampaignError ce;
  const std::optional<Campaign> c = LoadCampaign(a.campaign, &ce);
  if (!c) {
    err << ce.Format() << "\n";
    return kExitUsage;
  }
  if (a.run >= 0) return RunSingle(*c, a, err);
  if (!a.summary.empty() || !a.scenario_out.empty()) {
    err << "b720 campaign: error: --summary and --scenario-out belong to --run (a campaign writes DIR/summary.json)\n";
    return kExitUsage;
  }
  if (a.out.empty()) {
    err << "b720 campaign: error: give the output folder, -o DIR\n";
    return kExitUsage;
  }
  const Cluster cluster;
  const bool root = cluster.rank() == 0;
  namespace fs = std::filesystem;
  const fs::path dir(a.out);
  const std::string runs_csv = (dir / "runs.csv").string(), summary = (dir / "summary.json").string(),
                    resolved = (dir / "campaign.yaml").string(), scenario_copy = (dir / "scenario.yaml").string();
  bool bad_output = false;
  if (root) {
    std::error_code ec;
    const std::string its = "-o " + a.out + ": its ";
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
      err << "b720 campaign: error: -o " << a.out << " exists and is not a folder; nothing was written\n";
      bad_output = true;
    } else if (fs::create_directories(dir, ec); ec) {
      err << "b720 campaign: error: -o " << a.out << ": " << ec.message() << "\n";
      bad_output = true;
    } else if (const std::string why = output::CheckTargets({c->path, c->scenario_path}, {{its + "runs.csv", runs_csv}, {its + "summary.json", summary},
                                                                                         {its + "campaign.yaml", resolved}, {its + "scenario.yaml", scenario_copy}});
               !why.empty()) {
      // The outputs never replace the campaign or its scenario (an -o naming their folder).
      err << "b720 campaign: error: " << why << "; nothing was written\n";
      bad_output = true;
    } else {
      // Each output can be made now (not a folder, its folder writable): found before the runs
      // are flown, not after. The trial files are removed at once.
      for (const std::string& path : {runs_csv, summary, scenario_copy, resolved}) {
        std::string why;
        std::optional<output::OutputFile> f = output::OutputFile::Open(path, &why);
        if (!f) {
          err << "b720 campaign: error: " << path << ": " << why << "; nothing was written\n";
          bad_output = true;
          break;
        }
        f->Abandon();
      }
    }
  }
  if (cluster.Any(bad_output)) return kExitUsage;  // every rank stops, not only rank 0
  // The first interrupt lets the runs in flight finish (their results are kept); a second one cuts
  // them short too. Either way the outputs are written, complete for the runs done.
  core::InstallStopSignals(core::StopSignalSet::kCampaign);
  ExecuteOptions opt;
  opt.threads = a.threads > 0 ? a.threads : std::max(1u, std::thread::hardware_concurrency());
  opt.stop_taking = core::StopSignalCount();
  opt.stop_now = core::StopNowRequested();
  ProgressReport progress(c->name + (cluster.size() > 1 ? " (rank 0 of " + std::to_string(cluster.size()) + ")" : ""), a.quiet || !root);
  opt.progress = [&](const Progress& p) { progress(p); };
  const std::vector<long> mine = cluster.MyRuns(c->runs);
  const std::vector<RunRecord> records = Execute(*c, mine, opt);
  progress.End();
  const std::vector<RunRecord> done = cluster.Gather(records, c->dispersions.size());
  const bool interrupted = cluster.Any(*core::StopSignalCount() != 0);
  if (!root) return interrupted ? kExitInterrupted : kExitSuccess;
  std::string csv = RunsCsvHeader(*c);
  for (const RunRecord& r : done) AppendRunsCsvRow(*c, r, &csv);
  const bool ok = WriteFile(runs_csv, csv, err) && WriteFile(summary, CampaignSummaryJson(*c, done, interrupted && static_cast<long>(done.size()) < c->runs), err) &&
                  WriteFile(scenario_copy, c->scenario_text, err) && WriteFile(resolved, ResolvedCampaignYaml(*c, "scenario.yaml"), err);
  Progress total;
  total.done = static_cast<long>(done.size());
  for (const RunRecord& r : done) ++total.outcomes[r.outcome];
  std::cout << EscapeForTerminal(c->name) << ": " << total.done << " of " << c->runs << " runs" << (total.done < c->runs ? " (interrupted)" : "") << (total.done > 0 ? "," : "") << OutcomeCounts(total) << "\n";
  if (!ok) return kExitUsage;  // the error said which output; "wrote" would not be true
  std::cout << "wrote " << EscapeForTerminal(runs_csv) << ", " << EscapeForTerminal(summary) << ", " << EscapeForTerminal(resolved) << ", "
            << EscapeForTerminal(scenario_copy) << "\n";
  return total.done < c->runs ? kExitInterrupted : kExitSuccess;
}

}  // namespace b720::cli
