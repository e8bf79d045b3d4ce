// SPDX-License-Identifier: MIT
#include "b720/cli/flight_commands.h"

#include "b720/core/signals.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "b720/aircraft/mass_properties.h"
#include "b720/cli/exit_status.h"
#include "b720/cli/option_checks.h"
#include "b720/cli/terminal_text.h"
#include "b720/cli/trim_json.h"
#include "b720/state/state.h"
#include "b720/run/envelope.h"
#include "b720/output/json.h"
#include "b720/analysis/linearize.h"
#include "b720/analysis/margins.h"
#include "b720/autopilot/flare_law.h"
#include "b720/output/run_files.h"
#include "b720/run/runner.h"
#include "b720/scenario/scenario.h"
#include "b720/analysis/trim.h"
#include "b720/tables/aero/lift_constants.h"
#include "b720/tables/aircraft/envelope_constants.h"
#include "b720/tables/common/run_limits_constants.h"
#include "b720/tables/common/scenario_limits_constants.h"
#include "b720/tables/controls/elevator_constants.h"
#include "b720/core/units.h"

namespace b720::cli {
namespace {

using namespace b720::sim;
using namespace b720::eom;
using units::RadToDeg;

struct RunArgs {
  std::string scenario, csv, summary, expect;
  double max_output_mb = b720::tables::common::kCsvOutputMaxMb;
};


void AddTrimOptions(CLI::App* c, TrimArgs* a) {
  namespace lim = b720::tables::common;
  namespace tc = b720::tables::controls;
  // The ranges the scenario loader gives initial.trim (tables/common/scenario_limits.yaml): a
  // trim asked for on the command line is the same request.
  const std::string loader = "the scenario loader's range (tables/common/scenario_limits.yaml)";
  c->add_option("--altitude-ft", a->req.altitude_ft, "Altitude [ft]")->required()->check(FiniteIn(lim::kScenarioAltitudeMinFt, lim::kScenarioAltitudeMaxFt, "ft", loader));
  auto* m = c->add_option("--mach", a->mach, "Mach number")->check(FiniteIn(lim::kScenarioMachMin, lim::kScenarioMachMax, "", loader));
  auto* k = c->add_option("--keas", a->keas, "Equivalent airspeed [kt]")->check(FiniteIn(lim::kScenarioKeasMinKt, lim::kScenarioKeasMaxKt, "kt", loader));
  m->excludes(k);
  // The flap settings the data cover (envelope.yaml); no other flap setting exists to trim at.
  c->add_option("--flaps", a->req.flaps_deg, "Trailing-edge flaps [deg]")
      ->default_val(0.0)
      ->check(FiniteIn(b720::tables::aircraft::kEnvelopeFlapMinDeg, b720::tables::aircraft::kEnvelopeFlapMaxDeg,
                       "deg", "the flap settings the data cover (tables/aircraft/envelope.yaml)"));
  c->add_option("--gear", a->gear, "up or down")->check(CLI::IsMember({"up", "down"}))->default_val("up");
  c->add_option("--gamma-deg", a->req.gamma_deg, "Flight-path angle [deg]")->default_val(0.0)->check(FiniteIn(-lim::kScenarioGammaMaxDeg, lim::kScenarioGammaMaxDeg, "deg", loader));
  c->add_option("--bank-deg", a->req.bank_deg, "Bank angle for a steady coordinated turn [deg]")->default_val(0.0)->check(FiniteIn(-lim::kScenarioBankMaxDeg, lim::kScenarioBankMaxDeg, "deg", loader));
  c->add_option("--trim-with", a->pitch, "stabilizer (elevator held at 0) or elevator (stabilizer held)")
      ->check(CLI::IsMember({"stabilizer", "elevator"}))->default_val("stabilizer");
  c->add_option("--stabilizer-deg", a->req.fixed_stabilizer_deg, "Stabilizer when trimming with the elevator")
      ->default_val(b720::tables::aero::kStabilizerReferenceDeg)
      ->check(FiniteIn(tc::kStabilizerMinDeg, tc::kStabilizerMaxDeg, "deg", "the stabilizer's travel (tables/controls/elevator.yaml)"));
  // Sanity bounds only: the loading envelope itself is aircraft::CheckLoading's (mass.yaml).
  c->add_option("--weight-lbf", a->weight_lbf, "Gross weight [lbf] (tables/aircraft/mass.yaml envelope)")->default_val(a->weight_lbf)->check(FiniteIn(0.0, lim::kScenarioWeightMaxLbf, "lbf", loader));
  c->add_option("--cg-mac", a->cg_mac, "Centre of gravity [fraction of MAC]")->default_val(a->cg_mac)->check(FiniteIn(-lim::kScenarioCgMax, lim::kScenarioCgMax, "", loader));
  c->add_option("--isa-deviation-degC", a->isa_deviation_degC, "Temperature offset from the standard atmosphere [deg C]")
      ->default_val(0.0)->check(FiniteIn(-lim::kScenarioIsaDeviationMaxDegC, lim::kScenarioIsaDeviationMaxDegC, "deg C", loader));
  c->add_option("--failed-engine", a->failed_engines, "Engine failed (windmilling), 1..4; repeatable")->check(CLI::Range(1, 4));
  c->add_flag("--json", a->json, "Print one JSON object");
  c->add_flag("--allow-outside-data", a->allow_outside_data,
              "Exit 0 even when the trimmed point lies outside the model's data (tables/aircraft/envelope.yaml)");
}

std::string ViolationList(const std::vector<EnvelopeViolation>& v) {
  std::string s;
  char buf[160];
  for (const auto& e : v) {
    std::snprintf(buf, sizeof(buf), "%s%s = %.6g outside [%s, %s]", s.empty() ? "" : ", ", e.variable.c_str(), e.value,
                  core::FormatNumber(e.min).c_str(), core::FormatNumber(e.max).c_str());
    s += buf;
  }
  return s;
}

// Says on stderr that the trimmed point lies outside the data; returns the exit status that implies.
int ReportOutsideData(const char* command, const std::vector<EnvelopeViolation>& v, bool allowed) {
  if (v.empty()) return kExitSuccess;
  std::cerr << "b720 " << command << ": " << (allowed ? "warning" : "error")
            << ": the trimmed point lies outside the model's data (tables/aircraft/envelope.yaml): " << ViolationList(v)
            << (allowed ? " (accepted: --allow-outside-data)" : "; --allow-outside-data accepts it") << "\n";
  return allowed ? kExitSuccess : kExitExpectationFailed;
}

void PrintDataLine(const std::vector<EnvelopeViolation>& v) {
  if (v.empty()) std::printf("  within the model's data (tables/aircraft/envelope.yaml): yes\n");
  else std::printf("  within the model's data (tables/aircraft/envelope.yaml): NO: %s\n", ViolationList(v).c_str());
}

int RunTrim(TrimArgs& a) {
  if (std::string why; !FinishTrimArgs(&a, &why)) {
    std::cerr << "b720: error: " << why << "\n";
    return kExitUsage;
  }
  const TrimResult r = Trim(a.req, a.opt);
  const auto outside = DataViolations(r);
  if (a.json) {
    std::cout << TrimJson(r, outside) << "\n";
  } else {
    std::printf("trim %s at %.0f ft, %.1f KEAS (Mach %.3f), flaps %.0f, gear %s, gamma %.2f deg, bank %.1f deg\n",
                r.converged ? "converged" : "FAILED", r.x[kAltitudeFt], r.y.ve_kt, r.y.mach, a.req.flaps_deg, a.gear.c_str(),
                a.req.gamma_deg, a.req.bank_deg);
    if (!r.converged) std::printf("  %s\n", r.message.c_str());
    std::printf("  alpha %.4f deg  theta %.4f deg  beta %.4f deg\n", RadToDeg(r.x[kAlphaRad]), RadToDeg(r.x[kThetaRad]), RadToDeg(r.x[kBetaRad]));
    std::printf("  stabilizer %.4f deg  elevator %.4f deg  aileron %.4f deg  rudder %.4f deg\n", r.x[kStabilizerDeg], r.u.elevator_deg,
                r.u.aileron_deg, r.u.rudder_deg);
    std::printf("  throttle %.4f  thrust %.1f / %.1f / %.1f / %.1f lbf  CL %.4f  CD %.5f  n_z %.4f  turn rate %.4f deg/s\n", r.throttle,
                r.x[kThrust1Lbf], r.x[kThrust2Lbf], r.x[kThrust3Lbf], r.x[kThrust4Lbf], r.y.c_l, r.y.c_d, r.y.n_z, RadToDeg(r.turn_rate_radps));
    std::printf("  weight %.0f lbf  cg %.3f MAC\n", a.opt.mass.weight_lbf, a.opt.mass.cg_mac);
    std::printf("  residual (largest steady-state derivative) %.3g after %d Newton iterations\n", r.residual, r.iterations);
    if (r.converged) PrintDataLine(outside);
  }
  std::fflush(stdout);  // the result first, then what stderr says about it
  if (!r.converged) return kExitNoTrim;
  return ReportOutsideData("trim", outside, a.allow_outside_data);
}

int RunLinearize(TrimArgs& a) {
  if (std::string why; !FinishTrimArgs(&a, &why)) {
    std::cerr << "b720: error: " << why << "\n";
    return kExitUsage;
  }
  const TrimResult r = Trim(a.req, a.opt);
  if (!r.converged) {
    std::cerr << "b720 linearize: error: trim failed: " << r.message << "\n";
    return kExitNoTrim;
  }
  const auto outside = DataViolations(r);
  const Linearization lin = Linearize(r.x, r.u, a.req.env, a.opt);
  if (a.json) {
    std::cout << LinearizeJson(r, outside, lin) << "\n";
    std::fflush(stdout);
    return ReportOutsideData("linearize", outside, a.allow_outside_data);
  }
  std::printf("linearized at %.0f ft, %.1f KEAS, flaps %.0f, gear %s (alpha %.3f deg)\n", r.x[kAltitudeFt], r.y.ve_kt, a.req.flaps_deg,
              a.gear.c_str(), RadToDeg(r.x[kAlphaRad]));
  PrintDataLine(outside);
  std::printf("  %-26s %12s %12s %10s %8s %10s\n", "mode", "re [1/s]", "im [rad/s]", "wn [rad/s]", "zeta", "t1/2 [s]");
  for (const auto& m : lin.modes) {
    const double t = std::isnan(m.t_half_s) ? -m.t_double_s : m.t_half_s;
    std::printf("  %-26s %12.5f %12.5f %10.4f %8.4f %10.2f%s\n", m.name.c_str(), m.eigenvalue_re, m.eigenvalue_im, m.wn_radps, m.zeta,
                std::fabs(t), std::isnan(m.t_half_s) ? " (doubles)" : "");
  }
  std::fflush(stdout);  // the result first, then what stderr says about it
  return ReportOutsideData("linearize", outside, a.allow_outside_data);
}

int RunMargins(TrimArgs& a, double tailwind_kt) {
  if (std::string why; !FinishTrimArgs(&a, &why)) {
    std::cerr << "b720: error: " << why << "\n";
    return kExitUsage;
  }
  const TrimResult r = Trim(a.req, a.opt);
  if (!r.converged) {
    std::cerr << "b720 margins: error: trim failed: " << r.message << "\n";
    return kExitNoTrim;
  }
  const auto outside = DataViolations(r);
  const Linearization lin = Linearize(r.x, r.u, a.req.env, a.opt);
  auto ms = AutopilotMargins(lin);
  // The localizer's track loop at this height on the path, at the ground speed the tailwind gives.
  const double ground_speed_fps = r.x[kTrueAirspeedFps] * std::cos(r.y.gamma_rad) + tailwind_kt * units::kFpsPerKt;
  ms.push_back(LocalizerTrackMargins(lin, r.x[kAltitudeFt], ground_speed_fps));
  // Below 60 ft the flare's and the align's roll law fly that loop (flown only in the flare).
  if (r.x[kAltitudeFt] <= autopilot::FlareEngageHeightFt()) {
    for (const auto& m : FlareLocalizerMargins(lin, r.x[kAltitudeFt], ground_speed_fps)) ms.push_back(m);
  }
  if (a.json) {
    JsonWriter j;
    j.BeginObject();
    WriteDataJson(j, r, outside);
    j.Key("loops").BeginArray();
    for (const auto& m : ms) {
      j.BeginObject().Key("loop").Value(m.loop).Key("gain_margin_db").Value(m.gain_margin_db);
      j.Key("phase_crossover_rad_s").Value(m.phase_crossover_radps).Key("phase_margin_deg").Value(m.phase_margin_deg);
      j.Key("gain_crossover_rad_s").Value(m.gain_crossover_radps).Key("min_closed_loop_zeta").Value(m.min_closed_loop_zeta);
      j.Key("max_closed_loop_re").Value(m.max_closed_loop_re).Key("gain_reduction_margin_db").Value(m.gain_reduction_margin_db).EndObject();
    }
    j.EndArray().EndObject();
    std::cout << j.str() << "\n";
    std::fflush(stdout);
    return ReportOutsideData("margins", outside, a.allow_outside_data);
  }
  std::printf("autopilot loop margins at %.0f ft, %.1f KEAS, flaps %.0f, gear %s (linear plant, servo lag, linkage gearing)\n",
              r.x[kAltitudeFt], r.y.ve_kt, a.req.flaps_deg, a.gear.c_str());
  PrintDataLine(outside);
  std::printf("  %-34s %8s %11s %9s %10s %9s %10s %12s\n", "loop", "GM [dB]", "w180 [r/s]", "PM [deg]", "wc [r/s]", "min zeta",
              "max re", "GM down [dB]");
  for (const auto& m : ms) {
    std::printf("  %-34s %8.1f %11.3f %9.1f %10.3f %9.3f %10.4f %12.1f\n", m.loop.c_str(), m.gain_margin_db, m.phase_crossover_radps,
                m.phase_margin_deg, m.gain_crossover_radps, m.min_closed_loop_zeta, m.max_closed_loop_re, m.gain_reduction_margin_db);
  }
  std::fflush(stdout);  // the result first, then what stderr says about it
  return ReportOutsideData("margins", outside, a.allow_outside_data);
}

int RunScenario(const RunArgs& a) {
  // Paths and scenario strings (a name, an unknown key) reach the terminal in the messages and
  // the report: their control characters are escaped on the way.
  TerminalSafeBuf safe_err_buf(std::cerr.rdbuf());
  std::ostream safe_err(&safe_err_buf);
  ScenarioError err;
  const auto sc = LoadScenario(a.scenario, &err);
  if (!sc) {
    safe_err << err.Format() << "\n";
    return kExitUsage;
  }
  core::InstallStopSignals(core::StopSignalSet::kRun);
  RunOptions ro;
  ro.csv_path = a.csv;
  ro.summary_path = a.summary;
  ro.max_output_mb = a.max_output_mb;
  if (!a.expect.empty()) ro.expect = OutcomeFromName(a.expect);  // the option's check has vetted the name
  const RunResult res = RunScenarioToFiles(*sc, ro, safe_err);
  safe_err.flush();
  std::cout << EscapeForTerminal(res.report, /*keep_newlines=*/true);
  return res.exit_code;
}

}  // namespace

struct FlightArgs {
  TrimArgs trim, lin, margins;
  double margins_tailwind_kt = 0.0;
  RunArgs run;
};

FlightCommands AddFlightCommands(CLI::App& app) {
  FlightCommands c;
  c.args = std::make_shared<FlightArgs>();
  TrimArgs& g_trim = c.args->trim;
  TrimArgs& g_lin = c.args->lin;
  RunArgs& g_run = c.args->run;
  c.trim = app.add_subcommand("trim", "Trim for steady wings-level or turning flight");
  AddTrimOptions(c.trim, &g_trim);
  c.linearize = app.add_subcommand("linearize", "Trim, then linearise: A, B, C, D, eigenvalues and named modes");
  AddTrimOptions(c.linearize, &g_lin);
  c.margins = app.add_subcommand("margins", "Trim, linearise, and report the autopilot loops' gain and phase margins");
  AddTrimOptions(c.margins, &c.args->margins);
  c.margins->add_option("--tailwind-kt", c.args->margins_tailwind_kt, "Steady tailwind along the runway for the localizer track loop [kt] (- headwind)")
      ->default_val(0.0)->check(FiniteIn(-b720::tables::common::kScenarioWindSpeedMaxKt, b720::tables::common::kScenarioWindSpeedMaxKt, "kt", "the scenario limit on the wind"));
  c.run = app.add_subcommand("run", "Fly a scenario YAML; write a CSV trajectory and a JSON summary");
  c.run->add_option("scenario", g_run.scenario, "Scenario YAML")->required()->check(CLI::ExistingFile);
  c.run->add_option("-o,--output", g_run.csv, "CSV output (written as the run goes)");
  c.run->add_option("--summary", g_run.summary, "JSON summary output");
  c.run->add_option("--max-output-mb", g_run.max_output_mb,
                    "Largest CSV the run may write, estimated before it starts [MB, 10^6 bytes] (default: tables/common/run_limits.yaml)")
      ->default_val(g_run.max_output_mb)
      ->check(FiniteIn(0.0, 1e9, "MB", "the CSV size limit"));
  {
    std::vector<std::string> names(std::begin(kOutcomeNames), std::end(kOutcomeNames));
    c.run->add_option("--expect", g_run.expect, "Exit 4 unless the run's outcome is this one")->check(CLI::IsMember(names));
  }
  return c;
}

int RunFlightCommand(const FlightCommands& c) {
  if (c.trim->parsed()) return RunTrim(c.args->trim);
  if (c.linearize->parsed()) return RunLinearize(c.args->lin);
  if (c.run->parsed()) return RunScenario(c.args->run);
  if (c.margins->parsed()) return RunMargins(c.args->margins, c.args->margins_tailwind_kt);
  return -1;
}

}  // namespace b720::cli
