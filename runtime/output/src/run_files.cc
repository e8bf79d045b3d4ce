// SPDX-License-Identifier: MIT
#include "b720/output/run_files.h"

#include "b720/core/signals.h"

#include <algorithm>
#include <csignal>
#include <cerrno>
#include <cstring>
#include <unistd.h>
#include <charconv>
#include <map>
#include <queue>
#include <cmath>
#include <cstdio>

#include "b720/environment/gust.h"
#include "b720/ground/airframe.h"
#include "b720/ground/gear.h"
#include "b720/tables/ground/gear_constants.h"
#include "b720/environment/turbulence.h"
#include "b720/tables/aircraft/aircraft_constants.h"
#include "b720/tables/aircraft/domain_constants.h"
#include "b720/tables/autopilot/pilot_aid_constants.h"
#include "b720/tables/common/run_limits_constants.h"
#include "b720/model/aircraft_model.h"
#include "b720/core/rigid_body.h"
#include "b720/core/float_mode.h"
#include "b720/model/integrator.h"
#include "b720/output/output_file.h"
#include "b720/output/json.h"
#include "b720/aircraft/model_domain.h"
#include "b720/run/pilot_aid.h"
#include "b720/tables/controls/elevator_constants.h"
#include "b720/tables/controls/rudder_constants.h"
#include "b720/tables/ground/rollout_constants.h"
#include "b720/tables/support.h"
#include "b720/core/units.h"

#include "b720/output/csv_row.h"
#include "b720/run/envelope.h"

namespace b720::sim {
namespace {

using namespace b720::eom;
using units::RadToDeg;

}  // namespace



std::string SummaryJson(const Scenario& sc, const RunOutcome& o, const std::string& output_error) {
  JsonWriter j;
  j.BeginObject();
  WriteSummaryFields(sc, o, output_error, &j);
  j.EndObject();
  return j.str() + "\n";
}

void WriteSummaryFields(const Scenario& sc, const RunOutcome& o, const std::string& output_error, JsonWriter* jw) {
  JsonWriter& j = *jw;
  j.Key("scenario").Value(sc.name);
  j.Key("output_error");
  if (output_error.empty()) j.Null();
  else j.Value(output_error);
  static const char* const kStatus[] = {"completed", "touchdown", "diverged", "envelope_error", "interrupted",
                                        "stopped",   "crashed",   "low_airspeed", "left_model"};
  j.Key("outcome").Value(OutcomeName(o.outcome));
  j.Key("conditions").Value(ConditionsText(sc));
  j.Key("status").Value(kStatus[static_cast<int>(o.status)]);
  j.Key("interrupted").Value(o.status == RunStatus::kInterrupted);
  j.Key("message").Value(o.message);
  j.Key("runway").BeginObject().Key("threshold_north_ft").Value(sc.runway.threshold_north_ft);
  j.Key("threshold_east_ft").Value(sc.runway.threshold_east_ft).Key("heading_deg").Value(sc.runway.heading_deg);
  j.Key("length_ft").Value(sc.runway.length_ft).Key("width_ft").Value(sc.runway.width_ft).Key("elevation_ft").Value(sc.runway.elevation_ft);
  j.EndObject();
  j.Key("integrator").Value(MethodName(sc.method));
  j.Key("rate_hz").Value(sc.rate_hz);
  j.Key("t_end_s").Value(o.t_end_s);
  j.Key("steps").Value(static_cast<double>(o.steps));
  const StateVector& x = o.x_end;
  j.Key("end_state").BeginObject();
  j.Key("t_s").Value(o.t_end_s).Key("north_ft").Value(x[kNorthFt]).Key("east_ft").Value(x[kEastFt]).Key("h_ft").Value(x[kAltitudeFt]);
  j.Key("V_fps").Value(x[kTrueAirspeedFps]).Key("ve_kt").Value(o.y_end.ve_kt).Key("mach").Value(o.y_end.mach);
  j.Key("alpha_deg").Value(RadToDeg(x[kAlphaRad])).Key("beta_deg").Value(RadToDeg(x[kBetaRad]));
  j.Key("p_degps").Value(RadToDeg(x[kPRadps])).Key("q_degps").Value(RadToDeg(x[kQRadps])).Key("r_degps").Value(RadToDeg(x[kRRadps]));
  j.Key("phi_deg").Value(RadToDeg(x[kPhiRad])).Key("theta_deg").Value(RadToDeg(x[kThetaRad])).Key("psi_deg").Value(RadToDeg(x[kPsiRad]));
  j.Key("thrust_lbf").BeginArray();
  for (int i = 0; i < 4; ++i) j.Value(x[kThrust1Lbf + i]);
  j.EndArray();
  j.Key("flap_deg").Value(x[kFlapDeg]).Key("gear").Value(x[kGear]).Key("stabilizer_deg").Value(x[kStabilizerDeg]);
  j.EndObject();
  j.Key("envelope_events").BeginArray();
  for (const auto& e : o.envelope_events) {
    j.BeginObject().Key("t_s").Value(e.t_s).Key("variable").Value(e.variable).Key("value").Value(e.value);
    j.Key("limit").Value(e.limit).Key("event").Value(e.left ? "left" : "returned").EndObject();
  }
  j.EndArray();
  j.Key("mode_events").BeginArray();
  for (const auto& e : o.mode_events) j.BeginObject().Key("t_s").Value(e.t_s).Key("event").Value(e.what).EndObject();
  j.EndArray();
  j.Key("mode_engaged_t_s").BeginObject().Key("localizer").Value(o.t_localizer_s < 0 ? NAN : o.t_localizer_s);
  j.Key("glideslope").Value(o.t_glideslope_s < 0 ? NAN : o.t_glideslope_s).Key("flare").Value(o.t_flare_s < 0 ? NAN : o.t_flare_s);
  j.Key("go_around").Value(o.t_go_around_s < 0 ? NAN : o.t_go_around_s);
  j.EndObject();
  // The approach guards (autopilot/approach_guard.h): why a go-around started, and every alert.
  j.Key("go_around_reason");
  if (o.go_around_reason.empty()) j.Null();
  else j.Value(o.go_around_reason);
  j.Key("alerts").BeginArray();
  for (const auto& a : o.alerts) j.BeginObject().Key("t_s").Value(a.t_s).Key("what").Value(a.what).Key("why").Value(a.why).EndObject();
  j.EndArray();
  j.Key("touchdown");
  if (o.touchdown) {
    const Touchdown& t = *o.touchdown;
    j.BeginObject().Key("t_s").Value(t.t_s).Key("distance_past_threshold_ft").Value(t.distance_past_threshold_ft);
    j.Key("lateral_offset_ft").Value(t.lateral_offset_ft).Key("sink_rate_fps").Value(t.sink_rate_fps);
    j.Key("pitch_deg").Value(t.pitch_deg).Key("bank_deg").Value(t.bank_deg).Key("airspeed_kt").Value(t.airspeed_kt);
    j.Key("ve_kt").Value(t.ve_kt).Key("north_ft").Value(t.north_ft).Key("east_ft").Value(t.east_ft);
    j.Key("heading_deg").Value(t.heading_deg).Key("crab_deg").Value(t.crab_deg).Key("ground_speed_kt").Value(t.ground_speed_kt);
    j.Key("vertical_load_factor").Value(t.vertical_load_factor).Key("peak_vertical_load_factor").Value(t.peak_vertical_load_factor);
    j.Key("peak_gear_load_lbf").Value(t.peak_gear_load_lbf).Key("peak_gear_load_factor").Value(t.peak_gear_load_factor);
    j.Key("peak_gear_side_force_lbf").Value(t.peak_gear_side_force_lbf).Key("side_load_ratio").Value(t.side_load_ratio);
    j.Key("min_nacelle_clearance_ft").Value(t.min_nacelle_clearance_ft).Key("min_wingtip_clearance_ft").Value(t.min_wingtip_clearance_ft);
    j.Key("max_outboard_gear_from_centreline_ft").Value(t.max_outboard_gear_from_centreline_ft);
    j.Key("on_runway").Value(t.on_runway);
    j.Key("nose_gear_first").Value(t.nose_gear_first).Key("t_first_contact_s").Value(t.t_first_contact_s);
    j.Key("criteria").BeginObject();
    for (const landing::Criterion& c : *o.criteria) {
      j.Key(c.name).BeginObject().Key("value").Value(c.value).Key("min").Value(c.min).Key("max").Value(c.max);
      j.Key("unit").Value(c.unit).Key("pass").Value(c.pass).EndObject();
    }
    j.EndObject().EndObject();
  } else {
    j.Null();
  }
  j.Key("rollout");
  if (o.rollout) {
    const Rollout& r = *o.rollout;
    j.BeginObject().Key("t_nose_gear_s").Value(r.t_nose_gear_s);
    j.Key("max_lateral_offset_ft").Value(r.max_lateral_offset_ft).Key("stopped").Value(r.stopped).Key("t_stop_s").Value(r.t_stop_s);
    j.Key("stop_distance_past_threshold_ft").Value(r.stop_distance_past_threshold_ft);
    j.Key("stop_lateral_offset_ft").Value(r.stop_lateral_offset_ft).Key("stopped_on_runway").Value(r.stopped_on_runway);
    j.Key("t_excursion_s").Value(r.t_excursion_s).Key("excursion_distance_past_threshold_ft").Value(r.excursion_distance_past_threshold_ft);
    j.Key("excursion_lateral_offset_ft").Value(r.excursion_lateral_offset_ft).EndObject();
  } else {
    j.Null();
  }
  j.Key("crash");
  if (o.crash) {
    const Crash& c = *o.crash;
    j.BeginObject().Key("t_s").Value(c.t_s).Key("what").Value(c.what).Key("distance_past_threshold_ft").Value(c.distance_past_threshold_ft);
    j.Key("lateral_offset_ft").Value(c.lateral_offset_ft).Key("sink_rate_fps").Value(c.sink_rate_fps).Key("pitch_deg").Value(c.pitch_deg);
    j.Key("bank_deg").Value(c.bank_deg).Key("ground_speed_kt").Value(c.ground_speed_kt).EndObject();
  } else {
    j.Null();
  }
}

RunResult RunScenarioToFiles(const Scenario& sc, const RunOptions& opt, std::ostream& err) {
  RunResult res;
  if (sc.envelope_is_error) {
    // Refuse before any output exists: the data are not valid at the initial state.
    StateVector d;
    Outputs y;
    const Controls u = ControlsAt(sc, sc.u0, 0.0);
    Derivatives(sc.x0, u, sc.env, sc.options, &d, &y);
    EnvelopeMonitor m;
    if (m.Check(0.0, sc.x0, y)) {
      const auto& e = m.events().front();
      err << "b720 run: error: initial state is outside the model envelope: " << e.variable << " = " << core::FormatNumber(e.value)
          << " (limit " << core::FormatNumber(e.limit) << "); nothing was written\n";
      res.exit_code = 2;
      return res;
    }
  }
  if (!opt.csv_path.empty()) {
    // The CSV's size, estimated before the first step for the whole duration (a run may end
    // sooner): rows at output_rate_hz plus the t = 0 row, each about csv_row_typical bytes.
    namespace tl = b720::tables::common;
    const long n_steps = std::lround(sc.duration_s * sc.rate_hz);
    const long rows = 1 + n_steps / std::max(1L, std::lround(sc.rate_hz / sc.output_rate_hz));
    const double mb = (static_cast<double>(CsvHeader().size()) + static_cast<double>(rows) * tl::kCsvRowTypicalBytes) / 1e6;
    if (mb > opt.max_output_mb) {
      err << sc.path << ":" << sc.output_rate_line << ":" << sc.output_rate_column << ": error: the CSV would be about "
          << core::FormatNumber(std::round(mb * 10.0) / 10.0) << " MB (" << rows << " rows of about " << core::FormatNumber(tl::kCsvRowTypicalBytes)
          << " bytes: duration_s " << core::FormatNumber(sc.duration_s) << " at output_rate_hz " << core::FormatNumber(sc.output_rate_hz)
          << "), more than the " << core::FormatNumber(opt.max_output_mb)
          << " MB limit (tables/common/run_limits.yaml csv_output_max); lower output_rate_hz or duration_s, or raise the limit with "
             "--max-output-mb; nothing was written\n";
      res.exit_code = 2;
      return res;
    }
  }
  // Outputs are checked and opened before the first step (output/output_file.h): a bad path,
  // outputs that name each other or the scenario, stop here with nothing written. Each goes to
  // a new file beside its target and is put in place when the run ends, however it ends: a
  // reader never sees half a file under the final name, and after a failure the file is
  // complete up to the failure point.
  if (const std::string why = output::CheckTargets({sc.path}, {{"-o", opt.csv_path}, {"--summary", opt.summary_path}}); !why.empty()) {
    err << "b720 run: error: " << why << "; nothing was written\n";
    res.exit_code = 2;
    return res;
  }
  std::optional<output::OutputFile> csv, summary;
  std::string open_err;
  auto open = [&](const std::string& path, std::optional<output::OutputFile>* f) {
    if (path.empty()) return true;
    std::optional<output::OutputFile> o = output::OutputFile::Open(path, &open_err);
    if (!o) return false;
    f->emplace(std::move(*o));
    return true;
  };
  if (!open(opt.csv_path, &csv) || !open(opt.summary_path, &summary)) {
    err << "b720 run: error: " << open_err << "; nothing was written\n";
    res.exit_code = 2;
    return res;  // a temporary file already made goes with its OutputFile
  }
  std::string buf = CsvHeader();
  buf.reserve((1 << 20) + 4096);
  bool csv_ok = true;
  auto flush = [&] {
    if (csv && csv_ok && !buf.empty()) csv_ok = csv->Write(buf.data(), buf.size());
    buf.clear();
  };
  RowSink sink;
  CsvRowFormatter csv_rows;
  if (csv) {
    sink = [&](double t, const StateVector& x, const Controls& u, const Outputs& y, const RowExtras& e) {
      csv_rows.Append(&buf, t, x, u, y, e);
      // Written as the run goes: whole rows only, so the file is valid up to any failure.
      if (buf.size() > (1 << 20)) flush();
    };
  }
  if (opt.row_sink) {
    sink = [&, csv_sink = std::move(sink)](double t, const StateVector& x, const Controls& u, const Outputs& y, const RowExtras& e) {
      if (csv_sink) csv_sink(t, x, u, y, e);
      opt.row_sink(t, x, u, y, e);
    };
  }
  res.outcome = Simulate(sc, sink, core::StopRequested());
  flush();
  // A failed output write takes precedence over how the run ended (exit 2), and the summary,
  // if it can still be written, says so.
  std::string output_error;
  if (csv) {
    std::string cerr_text;
    if (!csv_ok) {
      output_error = "writing '" + opt.csv_path + "' failed: " + std::strerror(csv->error());
      csv->Abandon();
    } else if (!csv->Commit(&cerr_text)) {
      output_error = cerr_text;
    }
  }
  if (!output_error.empty()) {
    err << "b720 run: error: " << output_error << "\n";
    res.exit_code = 2;
  }
  const RunOutcome& o = res.outcome;
  if (summary) {
    const std::string js = SummaryJson(sc, o, output_error);
    std::string serr;
    if (!summary->Write(js.data(), js.size())) {
      serr = "writing '" + opt.summary_path + "' failed: " + std::strerror(summary->error());
      summary->Abandon();
    } else {
      summary->Commit(&serr);
    }
    if (!serr.empty()) {
      err << "b720 run: error: " << serr << "\n";
      res.exit_code = 2;
    }
  }
  char line[512];
  static const char* const kWhat[] = {"completed", "touchdown", "diverged", "left the envelope", "interrupted", "stopped", "crashed",
                                      "ended at the airspeed floor", "left the model"};
  std::snprintf(line, sizeof(line), "%s: %s at t = %.2f s (%ld steps, %s at %.0f Hz)\n", sc.name.c_str(), kWhat[static_cast<int>(o.status)],
                o.touchdown && o.status == RunStatus::kTouchdown ? o.touchdown->t_s : o.t_end_s, o.steps, MethodName(sc.method), sc.rate_hz);
  res.report = line;
  res.report += std::string("outcome: ") + OutcomeName(o.outcome) + "\n";
  if (o.criteria) {
    std::string failed;
    for (const landing::Criterion& c : *o.criteria) {
      if (!c.pass) failed += (failed.empty() ? "" : ", ") + std::string(c.name);
    }
    if (!failed.empty()) res.report += "criteria not met: " + failed + "\n";
  }
  if (o.touchdown) {
    const Touchdown& t = *o.touchdown;
    std::snprintf(line, sizeof(line),
                  "touchdown: %.0f ft past threshold, %.1f ft lateral, sink %.2f ft/s, pitch %.2f deg, bank %.2f deg, %.1f kt (%.1f KEAS)\n",
                  t.distance_past_threshold_ft, t.lateral_offset_ft, t.sink_rate_fps, t.pitch_deg, t.bank_deg, t.airspeed_kt, t.ve_kt);
    res.report += line;
    // The landing's load over the landing-load window: the gear's (oleos and tyres) and n_z.
    std::snprintf(line, sizeof(line), "landing load: peak gear load %.0f lbf (%.2f of the weight), peak n_z %.2f g\n", t.peak_gear_load_lbf,
                  t.peak_gear_load_factor, t.peak_vertical_load_factor);
    res.report += line;
  }
  if (o.rollout && o.rollout->stopped) {
    const Rollout& r = *o.rollout;
    std::snprintf(line, sizeof(line), "rollout: stopped %s at t = %.2f s, %.0f ft past threshold, %.1f ft lateral (nose gear at %.2f s)\n",
                  r.stopped_on_runway ? "on the runway" : "after a runway excursion", r.t_stop_s, r.stop_distance_past_threshold_ft,
                  r.stop_lateral_offset_ft, r.t_nose_gear_s);
    res.report += line;
  }
  if (o.crash) {
    const Crash& c = *o.crash;
    std::snprintf(line, sizeof(line), "crash: %s at t = %.2f s, %.0f ft past threshold, %.1f ft lateral, sink %.1f ft/s, pitch %.1f deg, bank %.1f deg\n",
                  c.what.c_str(), c.t_s, c.distance_past_threshold_ft, c.lateral_offset_ft, c.sink_rate_fps, c.pitch_deg, c.bank_deg);
    res.report += line;
  }
  for (const auto& e : o.mode_events) {
    std::snprintf(line, sizeof(line), "  t = %8.2f s  %s\n", e.t_s, e.what.c_str());
    res.report += line;
  }
  for (const auto& e : o.envelope_events) {
    std::snprintf(line, sizeof(line), "envelope %s: %s = %.8g at t = %.2f s (limit %.8g)\n", e.left ? "warning, left" : "returned",
                  e.variable.c_str(), e.value, e.t_s, e.limit);
    res.report += line;
  }
  const bool output_failed = res.exit_code == 2;
  // Exit status (README): 0, 2 usage/input or a lost output, 3 diverged or left the model,
  // 4 expectation failed (--expect, or the scenario's simulation.envelope: error), 130 interrupted. How the
  // flight went is the outcome's to say; without --expect a crash is a result, not a failure of
  // the program. An outcome --expect asked for is no error, however it ended.
  const bool as_expected = opt.expect && o.status != RunStatus::kInterrupted && o.outcome == *opt.expect;
  const char* const error_tag = as_expected ? "" : "error: ";
  if (o.status == RunStatus::kDiverged || o.status == RunStatus::kLeftModel) {
    err << "b720 run: " << error_tag << o.message << "\n";
    res.exit_code = 3;
  } else if (o.status == RunStatus::kEnvelopeError) {
    err << "b720 run: " << error_tag << o.message << "\n";
    res.exit_code = 4;
  } else if (o.status == RunStatus::kCrashed || o.status == RunStatus::kLowAirspeed) {
    err << "b720 run: " << o.message << "\n";
  } else if (o.status == RunStatus::kInterrupted) {
    err << "b720 run: " << o.message << "; outputs are complete up to it\n";
    res.exit_code = 130;
  }
  if (opt.expect && o.status != RunStatus::kInterrupted) {
    if (o.outcome != *opt.expect) {
      err << "b720 run: expected outcome " << OutcomeName(*opt.expect) << ", got " << OutcomeName(o.outcome) << "\n";
      res.exit_code = 4;
    } else {
      res.exit_code = 0;  // the outcome asked for, even diverged or left_model
    }
  }
  if (output_failed) res.exit_code = 2;  // a lost output outranks how the flight ended
  return res;
}

}  // namespace b720::sim
