// SPDX-License-Identifier: MIT
#include "b720/cli/fly_command.h"

#include "b720/core/read_file.h"
#include "b720/core/signals.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <functional>
#include <csignal>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "b720/cli/exit_status.h"
#include "b720/cli/host_port.h"
#include "b720/cli/option_checks.h"
#include "b720/cli/terminal_text.h"
#include "b720/output/output_file.h"
#include "b720/panel/panel_server.h"
#include "b720/realtime/session.h"
#include "b720/output/csv_row.h"
#include "b720/output/json.h"
#include "b720/output/run_files.h"
#include "b720/run/runner.h"
#include "b720/tables/common/realtime_constants.h"
#include "b720/core/units.h"

namespace b720::cli {

struct FlyArgs {
  std::string scenario, csv, summary, fdm_out, bind = "127.0.0.1", panel_bind = "127.0.0.1", site, vertical = "height";
  double time_scale = 1.0, fdm_rate_hz = tables::common::kFdmRateDefaultHz;
  int ctrls_in = 0, controls_in = 0, panel = -1;
  std::vector<std::string> panel_allow_host;
  bool hold = true;
};

namespace {

/// The scenario moved to a reposition point: trimmed there on the extended centreline with the
/// autopilot on LOCALIZER, ALT HOLD and GS AUTO, the scenario's loading, weather and runway kept,
/// its events replaced (they were written for its own start).
std::optional<sim::Scenario> Repositioned(const std::string& text, const std::string& path, const sim::Scenario& original,
                                          const panel::RepositionPoint& p, std::string* why) {
  YAML::Node root = YAML::Load(text);
  const ils::Runway& r = original.runway;
  const double hdg = units::DegToRad(r.heading_deg);
  YAML::Node trim;
  trim["altitude_ft"] = core::FormatNumber(r.elevation_ft + p.height_ft);
  trim["keas"] = core::FormatNumber(p.keas);
  trim["flaps_deg"] = core::FormatNumber(p.flaps_deg);
  trim["gear"] = "down";
  trim["heading_deg"] = core::FormatNumber(r.heading_deg);
  trim["weight_lbf"] = core::FormatNumber(original.options.mass.weight_lbf);
  trim["cg_mac"] = core::FormatNumber(original.options.mass.cg_mac);
  YAML::Node ini;
  ini["trim"] = trim;
  ini["north_ft"] = core::FormatNumber(r.threshold_north_ft - p.range_ft * std::cos(hdg));
  ini["east_ft"] = core::FormatNumber(r.threshold_east_ft - p.range_ft * std::sin(hdg));
  root["initial"] = ini;
  YAML::Node ev = YAML::Load("[{when: {t_s: 0}, do: [{engage: [pitch, roll, yaw]}, {select: localizer}, {select: alt_hold}, {select: gs_auto}]}]");
  root["events"] = ev;
  YAML::Node pilot = root["pilot"] ? root["pilot"] : YAML::Node(YAML::NodeType::Map);
  pilot["speed_hold_keas"] = core::FormatNumber(p.keas);
  root["pilot"] = pilot;
  root["simulation"]["controls"] = "cockpit";
  root.remove("inputs");
  // Plain scalars, as typed in a file (numbers set from code carry no tag).
  std::function<void(YAML::Node)> plain = [&](YAML::Node n) {
    if (n.IsScalar()) n.SetTag("?");
    else if (n.IsMap())
      for (auto kv : n) plain(kv.second);
    else if (n.IsSequence())
      for (auto x : n) plain(x);
  };
  plain(root);
  sim::ScenarioError err;
  auto sc = sim::LoadScenarioNode(root, path, &err);
  if (!sc) *why = "reposition " + p.name + ": " + err.Format();
  return sc;
}

void WriteRealtime(const realtime::PacingStats& s, double time_scale, sim::JsonWriter* wp) {
  sim::JsonWriter& w = *wp;
  w.BeginObject().Key("frames").Value(s.frames).Key("overruns").Value(s.overruns).Key("slips").Value(s.slips);
  w.Key("slipped_s").Value(s.slipped_s).Key("max_late_ms").Value(s.max_late_ms).Key("frame_p50_ms").Value(s.frame_p50_ms);
  w.Key("frame_p99_ms").Value(s.frame_p99_ms).Key("compute_p50_ms").Value(s.compute_p50_ms).Key("compute_p99_ms").Value(s.compute_p99_ms);
  w.Key("sim_minus_wall_s").Value(s.sim_minus_wall_s).Key("time_scale").Value(time_scale).EndObject();
}

}  // namespace

FlyCommand AddFlyCommand(CLI::App& app) {
  FlyCommand cmd;
  cmd.args = std::make_shared<FlyArgs>();
  FlyArgs& a = *cmd.args;
  CLI::App* c = app.add_subcommand("fly", "Fly a scenario in real time: FlightGear visuals, controls in, the browser panel (docs/flightgear.md, docs/panel-protocol.md)");
  c->add_option("scenario", a.scenario, "Scenario YAML")->required()->check(CLI::ExistingFile);
  c->add_option("--time-scale", a.time_scale, "Simulated seconds per wall second (default 1)")->check(TimeScaleCheck());
  c->add_option("--fdm-out", a.fdm_out, "Send FlightGear's native FDM packet (v24) to HOST:PORT over UDP");
  c->add_option("--fdm-rate-hz", a.fdm_rate_hz, "FDM packets per second (default: tables/common/realtime.yaml)")->check(FdmRateCheck());
  c->add_option("--ctrls-in", a.ctrls_in, "Take FlightGear's native controls packet (v27) on this UDP port")->check(CLI::Range(1, 65535));
  c->add_option("--controls-in", a.controls_in, "Take JSON controls (docs/panel-protocol.md) on this UDP port")->check(CLI::Range(1, 65535));
  c->add_option("--bind", a.bind, "Address the control ports listen on (default 127.0.0.1)");
  c->add_option("--panel", a.panel, "Serve the instrument panel on this port (0: any free port)")->check(CLI::Range(0, 65535));
  c->add_option("--panel-bind", a.panel_bind, "Address the panel listens on (default 127.0.0.1; 0.0.0.0 or :: every address)");
  c->add_option("--panel-allow-host", a.panel_allow_host,
                "A host name the panel answers besides localhost and IP addresses (repeatable; for a panel opened by name across a network)");
  c->add_option("--site", a.site, "Runway threshold for FlightGear: LAT_DEG,LON_DEG,ELEVATION_FT,TRUE_HEADING_DEG (default KACY 13)")->check(SiteCheck());
  c->add_option("--vertical", a.vertical, "FDM heights: height (above the runway, default) or tangent (the tangent plane)")
      ->check(CLI::IsMember({"height", "tangent"}));
  c->add_option("-o,--output", a.csv, "Record: the CSV of the whole session (every segment, time running on)");
  c->add_option("--summary", a.summary, "JSON summary of the last segment, with its realtime figures");
  c->add_flag("!--no-hold", a.hold, "With a panel, end when the run ends (default: hold the last state for a reset or reposition)");
  cmd.app = c;
  return cmd;
}

int RunFly(const FlyArgs& a) {
  TerminalSafeBuf safe_err_buf(std::cerr.rdbuf());
  std::ostream err(&safe_err_buf);
  // The scenario's text, for the record's copy; bounded as the loader reads it (which refuses a
  // file past the bound), so /dev/zero is not read into memory.
  std::string text;
  (void)core::ReadFileBounded(a.scenario, sim::kMaxScenarioBytes, &text);
  sim::ScenarioError se;
  const std::optional<sim::Scenario> original = sim::LoadScenario(a.scenario, &se);
  if (!original) {
    err << se.Format() << "\n";
    return kExitUsage;
  }
  if (!original->cockpit && (a.panel >= 0 || a.ctrls_in != 0 || a.controls_in != 0)) {
    err << "b720 fly: note: " << a.scenario << " flies simulation.controls: direct: the column, wheel and pedals of the panel or a controls "
        << "port move no surface (give controls: cockpit to fly it by hand)\n";
  }
  realtime::SessionOptions so;
  so.time_scale = a.time_scale;
  so.max_catchup_steps = static_cast<int>(tables::common::kMaxCatchupSteps);
  so.fdm_rate_hz = a.fdm_rate_hz;
  so.ctrls_in_port = static_cast<std::uint16_t>(a.ctrls_in);
  so.controls_in_port = static_cast<std::uint16_t>(a.controls_in);
  so.bind_address = a.bind;
  so.stale_timeout_s = tables::common::kStaleInputTimeoutS;
  so.panel_rate_hz = tables::common::kPanelRateHz;
  so.site = realtime::KacyRunway13();
  so.vertical = a.vertical == "tangent" ? realtime::VerticalReference::kTangentPlane : realtime::VerticalReference::kHeightAboveRunway;
  so.stop = core::StopRequested();
  std::string why;
  if (!a.site.empty() && !ParseSite(a.site, &so.site, &why)) {
    err << "b720 fly: error: " << why << "\n";
    return kExitUsage;
  }
  if (!a.fdm_out.empty() && !SplitHostPort(a.fdm_out, &so.fdm_host, &so.fdm_port)) {
    err << "b720 fly: error: --fdm-out " << a.fdm_out << ": give HOST:PORT (port 1 .. 65535)\n";
    return kExitUsage;
  }
  if (const std::string w = output::CheckTargets({a.scenario}, {{"-o", a.csv}, {"--summary", a.summary}}); !w.empty()) {
    err << "b720 fly: error: " << w << "\n";
    return kExitUsage;
  }
  std::unique_ptr<realtime::Session> session = realtime::Session::Open(so, &why);
  if (!session) {
    err << "b720 fly: error: " << why << "\n";
    return kExitUsage;
  }
  std::unique_ptr<panel::PanelServer> server;
  if (a.panel >= 0) {
    server = panel::PanelServer::Start(session.get(), panel::PanelOptions{a.panel_bind, a.panel, a.panel_allow_host}, &why);
    if (!server) {
      err << "b720 fly: error: " << why << "\n";
      return kExitUsage;
    }
    // The address first, on its own line, so that a script can read it.
    std::cout << "panel: " << server->url() << std::endl;
    if (server->everywhere()) err << "b720 fly: note: the panel listens on every address: anyone who can reach this machine can open it and fly\n";
  }
  std::optional<output::OutputFile> csv;
  if (!a.csv.empty()) {
    std::optional<output::OutputFile> f = output::OutputFile::Open(a.csv, &why);
    if (f) csv.emplace(std::move(*f));
    if (!csv) {
      err << "b720 fly: error: -o " << a.csv << ": " << why << "\n";
      return kExitUsage;
    }
  }
  core::InstallStopSignals(core::StopSignalSet::kLive);
  // The record: every segment's rows, its time running on from the segment before.
  std::string row = sim::CsvHeader();
  bool write_ok = !csv || csv->Write(row.data(), row.size());
  sim::CsvRowFormatter fmt;
  double t_offset = 0.0;
  const auto sink = [&](double t, const eom::StateVector& x, const eom::Controls& u, const eom::Outputs& y, const sim::RowExtras& e) {
    if (!csv || !write_ok) return;
    row.clear();
    fmt.Append(&row, t_offset + t, x, u, y, e);
    write_ok = csv->Write(row.data(), row.size());
  };
  sim::Scenario sc = *original;
  sim::RunOutcome out;
  int segments = 0;
  for (;;) {
    session->BeginSegment(sc);
    ++segments;
    out = sim::Simulate(sc, sink, core::StopRequested(), session.get());
    realtime::Session::NextSegment next = session->TakeNext();
    if (next.next == realtime::Session::Next::kEnd && *core::StopRequested() == 0 && server && a.hold && out.status != sim::RunStatus::kInterrupted) {
      // The run ended by itself (touchdown, a crash): the panel shows it until the instructor
      // resets or repositions, or Ctrl-C.
      session->Hold(sim::OutcomeName(out.outcome));
      next = session->TakeNext();
    }
    if (*core::StopRequested() != 0 || next.next == realtime::Session::Next::kEnd) break;
    t_offset += out.t_end_s;
    if (next.next == realtime::Session::Next::kReset) {
      sc = *original;
      continue;
    }
    const std::string& point = next.point;
    for (const auto& p : panel::RepositionPoints()) {
      if (p.name != point) continue;
      std::optional<sim::Scenario> moved = Repositioned(text, original->path, *original, p, &why);
      if (moved) sc = std::move(*moved);
      else err << "b720 fly: " << why << "\n";
    }
  }
  session->Quit();
  server.reset();  // stops serving before the session goes
  const realtime::PacingStats ps = session->Pacing();
  std::string output_error;
  if (csv) {
    std::string cerr_why;
    if (!write_ok) output_error = "-o " + a.csv + ": " + std::strerror(csv->error());
    else if (!csv->Commit(&cerr_why)) output_error = "-o " + a.csv + ": " + cerr_why;
  }
  if (!a.summary.empty()) {
    // The run's summary, and what real time adds to it: its segments and its pacing.
    sim::JsonWriter w;
    w.BeginObject();
    sim::WriteSummaryFields(sc, out, output_error, &w);
    w.Key("segments").Value(segments).Key("realtime");
    WriteRealtime(ps, session->time_scale(), &w);
    w.EndObject();
    const std::string j = w.str() + "\n";
    std::optional<output::OutputFile> f = output::OutputFile::Open(a.summary, &why);
    if (!f || !f->Write(j.data(), j.size()) || !f->Commit(&why)) {
      err << "b720 fly: error: --summary " << a.summary << ": " << why << "\n";
      return kExitUsage;
    }
  }
  char line[300];
  std::snprintf(line, sizeof line,
                "%s: %s at t = %.2f s; %ld frames, %ld overruns, %ld slips, max late %.2f ms, frame p50 %.2f / p99 %.2f ms, compute p99 %.3f ms\n",
                sc.name.c_str(), sim::OutcomeName(out.outcome), out.t_end_s, ps.frames, ps.overruns, ps.slips, ps.max_late_ms, ps.frame_p50_ms,
                ps.frame_p99_ms, ps.compute_p99_ms);
  std::cout << EscapeForTerminal(line, true);
  if (!output_error.empty()) {
    err << "b720 fly: error: " << output_error << "\n";
    return kExitUsage;
  }
  return *core::StopRequested() != 0 ? kExitInterrupted : kExitSuccess;
}

}  // namespace b720::cli
