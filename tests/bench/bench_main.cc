// SPDX-License-Identifier: MIT
// b720 benchmark suite (`cmake --build build --target bench`, docs/performance.md):
// generated lookups against a generic std::vector/upper_bound interpreter built from the
// same YAML, one derivative evaluation, one RK4 step, and whole runs of the default approach
// with and without full CSV logging.

#include <sys/resource.h>
#include <sys/utsname.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "b720/campaign/campaign.h"
#include "b720/campaign/executor.h"
#include "b720/campaign/outputs.h"
#include "b720/environment/turbulence.h"
#include "b720/realtime/session.h"
#include "b720/model/aircraft_model.h"
#include "b720/core/float_mode.h"
#include "b720/output/csv_row.h"
#include "b720/model/integrator.h"
#include "b720/output/run_files.h"
#include "b720/run/runner.h"
#include "b720/scenario/scenario.h"
#include "b720/analysis/trim.h"
#include "b720/tables/aero/drag.h"
#include "b720/tables/aircraft/aircraft_constants.h"
#include "b720/tables/aero/ground_effect.h"
#include "b720/tables/aero/lift.h"
#include "b720/tables/aero/pitch.h"
#include "b720/tables/atmosphere/atmosphere.h"
#include "../common/reference_conditions.h"
#include "generic_table.h"

namespace {

using namespace b720;

// Inputs cycle through a fixed pseudo-random set so the branch predictor cannot learn one point.
struct Inputs {
  std::vector<double> a, b, c;
  explicit Inputs(double a0, double a1, double b0, double b1, double c0, double c1) {
    std::mt19937_64 rng(720);
    std::uniform_real_distribution<double> da(a0, a1), db(b0, b1), dc(c0, c1);
    for (int i = 0; i < 1024; ++i) {
      a.push_back(da(rng));
      b.push_back(db(rng));
      c.push_back(dc(rng));
    }
  }
};

const std::string kTables = B720_TABLES_DIR;

void BM_Generated1D_GroundEffect(benchmark::State& st) {
  Inputs in(0, 220, 0, 1, 0, 1);
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(tables::aero::GroundEffectFactor(in.a[i++ & 1023]));
  }
}
void BM_Generic1D_GroundEffect(benchmark::State& st) {
  bench::GenericTable t(kTables, "aero/ground_effect.yaml", "ground_effect_factor");
  Inputs in(0, 220, 0, 1, 0, 1);
  std::size_t i = 0;
  std::vector<double> x(1);
  for (auto _ : st) {
    x[0] = in.a[i++ & 1023];
    benchmark::DoNotOptimize(t.Eval(x));
  }
}
void BM_Generated2D_ClBasic(benchmark::State& st) {
  Inputs in(0, 16, 0, 50, 0, 1);
  std::size_t i = 0;
  for (auto _ : st) {
    const std::size_t k = i++ & 1023;
    benchmark::DoNotOptimize(tables::aero::ClBasic(in.a[k], in.b[k]));
  }
}
void BM_Generic2D_ClBasic(benchmark::State& st) {
  bench::GenericTable t(kTables, "aero/lift.yaml", "cl_basic");
  Inputs in(0, 16, 0, 50, 0, 1);
  std::size_t i = 0;
  std::vector<double> x(2);
  for (auto _ : st) {
    const std::size_t k = i++ & 1023;
    x[0] = in.a[k];
    x[1] = in.b[k];
    benchmark::DoNotOptimize(t.Eval(x));
  }
}
void BM_Generated3D_CdBasic(benchmark::State& st) {
  Inputs in(0, 1.8, 0, 50, 0, 1);
  std::size_t i = 0;
  for (auto _ : st) {
    const std::size_t k = i++ & 1023;
    benchmark::DoNotOptimize(tables::aero::CdBasic(in.a[k], in.b[k], in.c[k]));
  }
}
void BM_Generic3D_CdBasic(benchmark::State& st) {
  bench::GenericTable t(kTables, "aero/drag.yaml", "cd_basic");
  Inputs in(0, 1.8, 0, 50, 0, 1);
  std::size_t i = 0;
  std::vector<double> x(3);
  for (auto _ : st) {
    const std::size_t k = i++ & 1023;
    x[0] = in.a[k];
    x[1] = in.b[k];
    x[2] = in.c[k];
    benchmark::DoNotOptimize(t.Eval(x));
  }
}
void BM_GeneratedFormula_DcmElevator(benchmark::State& st) {
  Inputs in(-20, 15, 100, 300, 0, 1);
  std::size_t i = 0;
  for (auto _ : st) {
    const std::size_t k = i++ & 1023;
    benchmark::DoNotOptimize(tables::aero::DcmElevator(in.a[k], in.b[k]));
  }
}
void BM_GeneratedFormula_AtmospherePressure(benchmark::State& st) {
  Inputs in(0, 20000, 0, 1, 0, 1);
  std::size_t i = 0;
  for (auto _ : st) benchmark::DoNotOptimize(tables::atmosphere::AtmospherePressure(in.a[i++ & 1023]));
}

sim::TrimResult TrimAt(bool approach) {
  return sim::Trim(approach ? b720::testing::ApproachTrim() : b720::testing::CruiseTrim());
}

/// The full model as a run flies it: cockpit controls, so the spring-tab surfaces, the rudder
/// PCU and the three autopilot servos are states with their own dynamics (the direct-surface
/// mode a trim uses skips all of that and would flatter the figures).
struct FullModel {
  eom::StateVector x;
  eom::Controls u;
};
FullModel FullModelAt(bool approach) {
  FullModel m;
  sim::ToCockpitControls(TrimAt(approach), &m.x, &m.u);
  return m;
}

void BM_Derivative(benchmark::State& st) {
  const sim::FlushSubnormals ftz;  // as a run integrates (float_mode.h)
  const FullModel m = FullModelAt(st.range(0) == 1);
  eom::StateVector d;
  const eom::Environment env{};
  for (auto _ : st) {
    eom::Derivatives(m.x, m.u, env, eom::ModelOptions{}, &d, nullptr);
    benchmark::DoNotOptimize(d);
  }
  st.SetLabel(st.range(0) == 1 ? "approach, cockpit controls" : "cruise, cockpit controls");
}

void BM_Rk4Step(benchmark::State& st) {
  const sim::FlushSubnormals ftz;  // as a run integrates: near the trim some states decay to 1e-320
  const FullModel m = FullModelAt(st.range(0) == 1);
  eom::StateVector x = m.x;
  const eom::Environment env{};
  auto f = [&](double, const eom::StateVector& s, eom::StateVector* d) { eom::Derivatives(s, m.u, env, eom::ModelOptions{}, d, nullptr); };
  double time = 0.0;
  for (auto _ : st) {
    sim::Step(sim::Method::kRk4, f, time, 0.01, &x);
    time += 0.01;
    benchmark::DoNotOptimize(x);
    if (time > 100.0) {  // stay near the trim point
      x = m.x;
      time = 0.0;
    }
  }
  st.SetLabel(st.range(0) == 1 ? "approach, cockpit controls" : "cruise, cockpit controls");
}

/// RK4 step at the approach trim in moderate turbulence: the Dryden filters advanced once per
/// step (as a run does), the disturbance held over the step's four derivatives.
void BM_Rk4StepTurbulence(benchmark::State& st) {
  const sim::FlushSubnormals ftz;
  const FullModel m = FullModelAt(true);
  eom::StateVector x = m.x;
  eom::Environment env{};
  environment::TurbulenceSpec spec;
  spec.on = true;
  spec.seed = 3;
  environment::DrydenTurbulence turb(spec, tables::aircraft::kWingSpanFt, 0.01);
  auto f = [&](double, const eom::StateVector& s, eom::StateVector* d) { eom::Derivatives(s, m.u, env, eom::ModelOptions{}, d, nullptr); };
  double time = 0.0;
  for (auto _ : st) {
    const environment::TurbulenceSample ts = turb.Next(x[eom::kAltitudeFt], x[eom::kTrueAirspeedFps]);
    env.disturbance = eom::AirDisturbance{true, ts.u_fps, ts.v_fps, ts.w_fps, ts.p_radps, ts.q_radps, ts.r_radps};
    sim::Step(sim::Method::kRk4, f, time, 0.01, &x);
    time += 0.01;
    benchmark::DoNotOptimize(x);
    if (time > 20.0) {  // stay near the trim point
      x = m.x;
      time = 0.0;
    }
  }
  st.SetLabel("approach, cockpit controls, moderate Dryden turbulence");
}

sim::Scenario ApproachScenario(double output_rate_hz) {
  sim::ScenarioError err;
  auto sc = sim::LoadScenario(std::string(B720_SCENARIO_DIR) + "/approach.yaml", &err);
  if (!sc) {
    std::fprintf(stderr, "%s\n", err.Format().c_str());
    std::abort();
  }
  sc->output_rate_hz = output_rate_hz;
  return *sc;
}

void BM_ApproachRun(benchmark::State& st) {
  const bool logging = st.range(0) == 1, turbulent = st.range(0) == 2;
  sim::Scenario sc = ApproachScenario(logging ? 100.0 : 0.001);
  if (turbulent) {
    sc.turbulence.on = true;
    sc.turbulence.seed = 7;
  }
  double sim_s = 0.0, bytes = 0.0, values = 0.0;
  for (auto _ : st) {
    sim::RunOptions o;
    if (logging) o.csv_path = "/tmp/b720_bench_approach.csv";
    std::ostringstream err;
    const auto r = sim::RunScenarioToFiles(sc, o, err);
    sim_s += r.outcome.t_end_s;
    if (logging) {
      std::ifstream f(o.csv_path, std::ios::ate | std::ios::binary);
      bytes += static_cast<double>(f.tellg());
      values += static_cast<double>(r.outcome.steps + 1) * static_cast<double>(sim::kCsvColumns);
    }
  }
  st.counters["sim_s_per_wall_s"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  if (logging) {
    st.counters["csv_bytes_per_s"] = benchmark::Counter(bytes, benchmark::Counter::kIsRate);
    st.counters["csv_values_per_s"] = benchmark::Counter(values, benchmark::Counter::kIsRate);
  }
  st.SetLabel(logging ? "CSV every column every step" : (turbulent ? "no logging, moderate Dryden turbulence" : "no logging"));
}

/// A cruise run with N time events pending (due at t = 100 s, after the 20 s flown): event
/// checking costs the events that can fire now, so a step with N = 10,000 should cost what one
/// with N = 0 does (us_per_step; the queue is built once per run, about 0.1 ms for 10,000). The
/// run is ended at 20 s through the stop flag, set from the 10 Hz row sink.
void BM_StepWithPendingEvents(benchmark::State& st) {
  std::string text = "name: pending\ninitial:\n  trim: {altitude_ft: 20000, mach: 0.4}\nsimulation: {duration_s: 100}\n";
  if (st.range(0) > 0) text += "events:\n";
  for (long i = 0; i < st.range(0); ++i) text += "  - {when: {t_s: 100}, do: [{gear: down}]}\n";
  sim::ScenarioError err;
  const auto sc = sim::LoadScenarioText(text, "pending.yaml", &err);
  if (!sc) {
    std::fprintf(stderr, "%s\n", err.Format().c_str());
    std::abort();
  }
  volatile int stop = 0;
  const sim::RowSink sink = [&](double t, const eom::StateVector&, const eom::Controls&, const eom::Outputs&, const sim::RowExtras&) {
    if (t >= 20.0 - 1e-9) stop = 1;
  };
  double steps = 0.0;
  for (auto _ : st) {
    stop = 0;
    const sim::RunOutcome o = sim::Simulate(*sc, sink, &stop);
    steps += static_cast<double>(o.steps);
  }
  st.counters["us_per_step"] = benchmark::Counter(steps * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  st.SetLabel(std::to_string(st.range(0)) + " pending time events, cruise, 100 Hz");
}

void BM_CsvRowFormatting(benchmark::State& st) {
  const auto t = TrimAt(false);
  eom::StateVector d;
  eom::Outputs y;
  eom::Derivatives(t.x, t.u, eom::Environment{}, eom::ModelOptions{}, &d, &y);
  sim::RowExtras e{};
  std::string buf;
  buf.reserve(1 << 20);
  for (auto _ : st) {
    buf.clear();
    sim::AppendCsvRow(&buf, 1.23, t.x, t.u, y, e);
    benchmark::DoNotOptimize(buf.data());
  }
  st.counters["ns_per_value"] =
      benchmark::Counter(static_cast<double>(sim::kCsvColumns), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

/// The default campaign (scenarios/campaigns/autoland.yaml: light-to-moderate turbulence, no
/// trajectory logging, runs.csv rows only) on N threads: wall time and real-time factor.
campaign::Campaign DefaultCampaign(long runs) {
  campaign::CampaignError err;
  auto c = campaign::LoadCampaign(std::string(B720_SCENARIO_DIR) + "/campaigns/autoland.yaml", &err);
  if (!c) {
    std::fprintf(stderr, "%s\n", err.Format().c_str());
    std::abort();
  }
  c->runs = runs;
  return *c;
}

double FlyCampaign(const campaign::Campaign& c, int threads, double* sim_s) {
  std::vector<long> runs(static_cast<std::size_t>(c.runs));
  for (long i = 0; i < c.runs; ++i) runs[i] = i;
  campaign::ExecuteOptions o;
  o.threads = threads;
  const auto t0 = std::chrono::steady_clock::now();
  const auto records = campaign::Execute(c, runs, o);
  std::string csv = campaign::RunsCsvHeader(c);
  for (const auto& r : records) campaign::AppendRunsCsvRow(c, r, &csv);
  benchmark::DoNotOptimize(csv.data());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const auto& r : records) *sim_s += r.metrics[campaign::kEndTime];
  return wall;
}

void BM_DefaultCampaign(benchmark::State& st) {
  const campaign::Campaign c = DefaultCampaign(st.range(1));
  const int threads = static_cast<int>(st.range(0));
  double sim_s = 0.0, wall = 0.0;
  for (auto _ : st) wall += FlyCampaign(c, threads, &sim_s);
  st.counters["runs_per_s"] = benchmark::Counter(static_cast<double>(c.runs) * st.iterations() / wall);
  st.counters["sim_s_per_wall_s_per_thread"] = benchmark::Counter(sim_s / wall / threads);
  st.SetLabel(std::to_string(c.runs) + " runs on " + std::to_string(threads) + " threads, runs.csv only");
}

/// -j 1 against -j 2 on the same 200 runs, in one benchmark run: the ratio of the wall times.
void BM_CampaignScaling(benchmark::State& st) {
  const campaign::Campaign c = DefaultCampaign(200);
  double one = 0.0, two = 0.0, sim_s = 0.0;
  for (auto _ : st) {
    one += FlyCampaign(c, 1, &sim_s);
    two += FlyCampaign(c, 2, &sim_s);
  }
  st.counters["wall_j1_s"] = benchmark::Counter(one / st.iterations());
  st.counters["wall_j2_s"] = benchmark::Counter(two / st.iterations());
  st.counters["speedup_j2_over_j1"] = benchmark::Counter(one / two);
  st.SetLabel("200 runs of the default campaign, -j 1 then -j 2");
}

/// 60 s of the default approach flown in real time through the b720 fly session (no sockets,
/// no panel): the pacing figures a pilot in the loop gets on this machine. A diagnostic, not a
/// speed: it takes 60 s of wall time whatever the machine does.
void BM_RealTimePacing(benchmark::State& st) {
  sim::Scenario sc = ApproachScenario(10.0);
  sc.duration_s = static_cast<double>(st.range(0));
  realtime::PacingStats ps;
  for (auto _ : st) {
    std::string err;
    auto session = realtime::Session::Open(realtime::SessionOptions{}, &err);
    session->BeginSegment(sc);
    const auto out = sim::Simulate(sc, nullptr, nullptr, session.get());
    benchmark::DoNotOptimize(out.t_end_s);
    ps = session->Pacing();
  }
  st.counters["frames"] = benchmark::Counter(static_cast<double>(ps.frames));
  st.counters["overruns"] = benchmark::Counter(static_cast<double>(ps.overruns));
  st.counters["slips"] = benchmark::Counter(static_cast<double>(ps.slips));
  st.counters["max_late_ms"] = benchmark::Counter(ps.max_late_ms);
  st.counters["frame_p50_ms"] = benchmark::Counter(ps.frame_p50_ms);
  st.counters["frame_p99_ms"] = benchmark::Counter(ps.frame_p99_ms);
  st.counters["compute_p99_ms"] = benchmark::Counter(ps.compute_p99_ms);
  st.counters["sim_minus_wall_ms"] = benchmark::Counter(ps.sim_minus_wall_s * 1e3);
  st.SetLabel("the default approach's first 60 s at 100 Hz, paced to the wall clock");
}

BENCHMARK(BM_Generated1D_GroundEffect);
BENCHMARK(BM_Generic1D_GroundEffect);
BENCHMARK(BM_Generated2D_ClBasic);
BENCHMARK(BM_Generic2D_ClBasic);
BENCHMARK(BM_Generated3D_CdBasic);
BENCHMARK(BM_Generic3D_CdBasic);
BENCHMARK(BM_GeneratedFormula_DcmElevator);
BENCHMARK(BM_GeneratedFormula_AtmospherePressure);
BENCHMARK(BM_Derivative)->Arg(0)->Arg(1);
// Median for the target; the minimum as well, the repetition least disturbed by the host.
BENCHMARK(BM_Rk4Step)->Arg(0)->Arg(1)->Repetitions(9)->ReportAggregatesOnly(true)->ComputeStatistics("min", [](const std::vector<double>& v) {
  return *std::min_element(v.begin(), v.end());
});
BENCHMARK(BM_Rk4StepTurbulence)->Repetitions(9)->ReportAggregatesOnly(true)->ComputeStatistics("min", [](const std::vector<double>& v) {
  return *std::min_element(v.begin(), v.end());
});
BENCHMARK(BM_CsvRowFormatting);
BENCHMARK(BM_StepWithPendingEvents)->Arg(0)->Arg(10000)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
// Rates per wall second (UseRealTime): a real-time factor counts the time spent waiting on writes too.
BENCHMARK(BM_RealTimePacing)->Arg(60)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_DefaultCampaign)->Args({2, 1000})->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_CampaignScaling)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_ApproachRun)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

}  // namespace

// The machine header and the memory trailer go to stderr: stdout carries only the
// reporter's output, so `--benchmark_format=json | python3 -m json.tool` reads it whole.
int main(int argc, char** argv) {
  utsname u{};
  uname(&u);
  std::fprintf(stderr, "machine: %s %s %s, %u hardware threads\n", u.sysname, u.release, u.machine, std::thread::hardware_concurrency());
  std::fprintf(stderr, "compiler: %s %s, flags: %s\n", "g++", __VERSION__, B720_BENCH_FLAGS);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::fprintf(stderr, "peak resident memory of the benchmark process: %ld KiB\n", ru.ru_maxrss);
  return 0;
}
