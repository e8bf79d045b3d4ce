// SPDX-License-Identifier: MIT
#include "b720/cli/campaign_command.h"

#include "b720/core/signals.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iostream>
#include <string>
#include <thread>

#include "b720/campaign/campaign.h"
#include "b720/campaign/campaign_folder.h"
#include "b720/campaign/cluster.h"
#include "b720/campaign/executor.h"
#include "b720/campaign/kept_runs.h"
#include "b720/campaign/outputs.h"
#include "b720/cli/exit_status.h"
#include "b720/cli/terminal_text.h"
#include "b720/output/output_file.h"
#include "b720/output/run_files.h"
#include "b720/run/runner.h"

namespace b720::cli {

struct CampaignArgs {
  std::string campaign, out, summary, scenario_out;
  std::string keep;    ///< --keep OUTCOME[,OUTCOME]
  long keep_max = -1;  ///< --keep-max N (-1: not given)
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

/// A whole number in decimal digits: CLI11 also reads 0x1, 0o7 and 0b1, which no one means here.
CLI::Validator Decimal() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const bool digits = !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char ch) { return ch >= '0' && ch <= '9'; });
        return digits ? "" : "value " + text + " is not a whole number in decimal digits";
      },
      "DECIMAL");
}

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

/// Rank 0's end of a campaign: the rows not yet written (all of them under MPI), the other
/// outputs, the folder renamed into place; the exit status.
int FinishOutputs(const Campaign& c, const std::string& out, CampaignFolder& folder, const std::vector<RunRecord>& done, long rows, bool interrupted,
                  int threads, const std::function<bool(const RunRecord&)>& write_row, std::ostream& err) {
  for (std::size_t k = static_cast<std::size_t>(rows); k < done.size(); ++k) {
    if (!write_row(done[k])) break;
    ++rows;
  }
  const bool runs_failed = !folder.failed_file().empty();
  const std::vector<RunRecord> written(done.begin(), done.begin() + rows);
  const std::string output_error = runs_failed ? "runs.csv: " + std::string(std::strerror(folder.error())) : "";
  // A failed runs.csv still gets its summary, marking it incomplete (if the disk takes that much).
  const bool summary_ok = folder.Write("summary.json", CampaignSummaryJson(c, written, (interrupted || runs_failed) && rows < c.runs, output_error));
  std::string why;
  // The kept runs of a campaign flown whole (an interrupted one keeps none: its later runs are missing).
  std::vector<long> kept;
  bool kept_ok = true, kept_interrupted = false;
  if (!runs_failed && c.keep.max > 0 && !interrupted && rows == c.runs) {
    kept = RunsToKeep(c, written);
    std::vector<int> expected;
    for (const long r : kept) expected.push_back(written[static_cast<std::size_t>(r)].outcome);
    kept_ok = kept.empty() || WriteKeptRuns(c, kept, expected, folder.kept_runs(), threads, &kept_interrupted, &why);
    if (kept_interrupted) {
      // Every run was flown and written: the campaign is whole, only its kept runs are not.
      err << "b720 campaign: note: interrupted while the kept runs were flown again: none is kept (the campaign's outputs are complete)\n";
      kept.clear();
      kept_ok = true;
      why.clear();
    }
  } else if (c.keep.max > 0 && interrupted) {
    err << "b720 campaign: note: interrupted: no run is kept (keep chooses among every run)\n";
  }
  const bool ok = !runs_failed && summary_ok && kept_ok && folder.Write("scenario.yaml", c.scenario_text) &&
                  folder.Write("campaign.yaml", ResolvedCampaignYaml(c, "scenario.yaml")) && folder.Commit(&why);
  Progress total;
  total.done = rows;
  for (const RunRecord& r : written) ++total.outcomes[r.outcome];
  std::cout << EscapeForTerminal(c.name) << ": " << total.done << " of " << c.runs << " runs" << (total.done < c.runs ? " (interrupted)" : "") << (total.done > 0 ? "," : "")
            << OutcomeCounts(total) << std::endl;
  if (!ok) {
    // What was flown is kept, beside DIR and named partial, never mixed into it.
    if (why.empty()) why = folder.failed_file() + ": " + std::strerror(folder.error());
    err << "b720 campaign: error: " << why << "; " << (runs_failed ? "the campaign stopped; " : "") << "the " << rows << " runs written are kept in " << folder.partial()
        << (summary_ok ? " (its summary.json says what is missing)" : "") << ", and the output folder is as it was\n";
    return kExitUsage;  // "wrote" would not be true
  }
  std::cout << "wrote";
  for (const char* f : {"runs.csv", "summary.json", "campaign.yaml", "scenario.yaml"}) {
    std::cout << (*f == 'r' ? " " : ", ") << EscapeForTerminal((std::filesystem::path(out) / f).string());
  }
  if (c.keep.max > 0 && !interrupted && !kept_interrupted) {
    std::cout << ", " << kept.size() << (kept.size() == 1 ? " kept run" : " kept runs") << " in " << EscapeForTerminal((std::filesystem::path(out) / CampaignFolder::kKeptRuns).string());
  }
  std::cout << std::endl;
  if (!folder.note().empty()) err << "b720 campaign: warning: " << EscapeForTerminal(folder.note()) << "\n";
  if (total.done < c.runs || kept_interrupted) return kExitInterrupted;
  if (total.outcomes[kScenarioRefused] == total.done) {
    // Nothing flew: the dispersions and the base together are a scenario refused at load.
    err << "b720 campaign: error: no run was flown: the scenario refused every run's draws (outcome scenario_refused; runs.csv gives each message)\n";
    return kExitUsage;
  }
  return kExitSuccess;
}

}  // namespace

CampaignCommand AddCampaignCommand(CLI::App& app) {
  CampaignCommand cmd;
  cmd.args = std::make_shared<CampaignArgs>();
  CampaignArgs& a = *cmd.args;
  CLI::App* c = app.add_subcommand("campaign", "Fly a Monte Carlo campaign of dispersed runs (CAMPAIGN.yaml); write runs.csv, summary.json");
  // Not required() here: `campaign report DIR` and `campaign compare A B` give none (RunCampaign checks).
  c->add_option("campaign", a.campaign, "Campaign YAML")->check(CLI::ExistingFile);
  c->add_option("-o,--output", a.out, "Output folder (made if missing, an earlier campaign's replaced whole); with --run, the run's CSV trajectory");
  c->add_option("-j,--jobs", a.threads, "Threads (default: the machine's hardware concurrency)")->check(Decimal())->check(CLI::Range(1, 1024));
  c->add_option("--run", a.run, "Fly run I alone: its runs.csv row on stdout, -o/--summary as b720 run writes them")->check(Decimal())->check(CLI::Range(0L, 999999999L));
  c->add_option("--summary", a.summary, "With --run: the run's JSON summary");
  c->add_option("--scenario-out", a.scenario_out, "With --run: the run's scenario as YAML (b720 run flies it the same)");
  c->add_option("--keep", a.keep, "Keep the runs ending so (OUTCOME[,OUTCOME]): their trajectory CSV and summary in DIR/runs/");
  c->add_option("--keep-max", a.keep_max, "With --keep: keep the first N such runs, in run order (default 50)")->check(Decimal());
  c->add_flag("-q,--quiet", a.quiet, "No progress on stderr");
  cmd.app = c;
  return cmd;
}

int RunCampaign(const CampaignArgs& a) {
  TerminalSafeBuf safe_err_buf(std::cerr.rdbuf());
  std::ostream err(&safe_err_buf);
  // First: under mpirun only rank 0 speaks, and --run is flown by rank 0 alone.
  const Cluster cluster;
  const bool root = cluster.rank() == 0;
  std::ostream null_out(nullptr);
  std::ostream& say = root ? err : null_out;
  if (a.campaign.empty()) {
    say << "b720 campaign: error: give the campaign file, CAMPAIGN.yaml (or a subcommand: report, compare)\n";
    return kExitUsage;
  }
  CampaignError ce;
  std::optional<Campaign> c = LoadCampaign(a.campaign, &ce);
  if (!c) {
    say << ce.Format() << "\n";
    return kExitUsage;
  }
  if (a.run >= 0 && (!a.keep.empty() || a.keep_max >= 0)) {
    say << "b720 campaign: error: --keep and --keep-max belong to a campaign (with --run, -o writes the run's trajectory)\n";
    return kExitUsage;
  }
  if (a.run >= 0) return root ? RunSingle(*c, a, err) : kExitSuccess;
  if (const std::string why = KeepFromCommandLine(a.keep, a.keep_max, &c->keep); !why.empty()) {
    say << "b720 campaign: error: " << why << "\n";
    return kExitUsage;
  }
  if (!a.summary.empty() || !a.scenario_out.empty()) {
    say << "b720 campaign: error: --summary and --scenario-out belong to --run (a campaign writes DIR/summary.json)\n";
    return kExitUsage;
  }
  if (a.out.empty()) {
    say << "b720 campaign: error: give the output folder, -o DIR\n";
    return kExitUsage;
  }
  // Checked, locked and begun before the runs are flown: an output that cannot be made is found
  // now, not after.
  std::string why;
  std::optional<CampaignFolder> folder = root ? CampaignFolder::Prepare(a.out, {c->path, c->scenario_path}, &why) : std::nullopt;
  if (root) {
    if (!folder) {
      err << "b720 campaign: error: " << why << "\n";
    } else if (!folder->AppendRuns(RunsCsvHeader(*c))) {
      err << "b720 campaign: error: " << folder->failed_file() << ": " << std::strerror(folder->error()) << "; nothing was written\n";
      folder->Discard();
      folder.reset();
    }
  }
  if (cluster.Any(root && !folder)) return kExitUsage;  // every rank stops, not only rank 0
  // The first interrupt lets the runs in flight finish (their results are kept); a second one cuts
  // them short too. Either way the outputs are written, complete for the runs done.
  core::InstallStopSignals(core::StopSignalSet::kCampaign);
  ExecuteOptions opt;
  opt.threads = a.threads > 0 ? a.threads : std::max(1u, std::thread::hardware_concurrency());
  opt.stop_taking = core::StopSignalCount();
  opt.stop_now = core::StopNowRequested();
  ProgressReport progress(c->name + (cluster.size() > 1 ? " (rank 0 of " + std::to_string(cluster.size()) + ")" : ""), a.quiet || !root);
  opt.progress = [&](const Progress& p) { progress(p); };
  long rows = 0;
  const std::function<bool(const RunRecord&)> write_row = [&](const RunRecord& r) {
    std::string row;
    AppendRunsCsvRow(*c, r, &row);
    return folder->AppendRuns(row);
  };
  // runs.csv grows as the runs finish, in run order, when this process flies them all (a write
  // that fails stops the campaign). Under MPI rank 0 holds only its share until the gather.
  if (root && cluster.size() == 1) {
    opt.in_order = [&](const RunRecord& r) { return write_row(r) && ++rows > 0; };
  }
  const std::vector<RunRecord> records = Execute(*c, cluster.MyRuns(c->runs), opt);
  progress.End();
  const std::vector<RunRecord> done = cluster.Gather(records, c->dispersions.size());
  const bool interrupted = cluster.Any(*core::StopSignalCount() != 0);
  // Rank 0 speaks for the job: the others end with 0 once it has written (a rank ending non-zero
  // first would make mpirun end the job, rank 0 with it).
  const int status = root ? FinishOutputs(*c, a.out, *folder, done, rows, interrupted, opt.threads, write_row, err) : kExitSuccess;
  cluster.Barrier();
  return status;
}

}  // namespace b720::cli
