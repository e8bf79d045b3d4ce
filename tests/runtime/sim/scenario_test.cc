// SPDX-License-Identifier: MIT
// Scenario parsing: errors name file:line:column and key; schedules shape the inputs.

#include "b720/scenario/scenario.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <locale>
#include <sstream>
#include <vector>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "b720/output/run_files.h"
#include "b720/output/csv_row.h"
#include "b720/run/runner.h"

namespace {

using namespace b720::sim;

std::string Write(const std::string& name, const std::string& text) {
  const std::string p = ::testing::TempDir() + name;
  std::ofstream(p) << text;
  return p;
}

const char* const kOk =
    "name: t\n"
    "initial:\n"
    "  trim: {altitude_ft: 20000, mach: 0.4}\n"
    "simulation: {duration_s: 2, rate_hz: 100, output_rate_hz: 10}\n";

TEST(ScenarioTest, LoadsAndTrims) {
  ScenarioError err;
  const auto sc = LoadScenario(Write("ok.yaml", kOk), &err);
  ASSERT_TRUE(sc.has_value()) << err.Format();
  EXPECT_TRUE(sc->trimmed);
  EXPECT_GT(sc->x0[b720::eom::kTrueAirspeedFps], 400.0);
}

TEST(ScenarioTest, UnknownKeyNamesLineAndKey) {
  ScenarioError err;
  const std::string p = Write("bad1.yaml", std::string(kOk) + "inputz: []\n");
  EXPECT_FALSE(LoadScenario(p, &err).has_value());
  EXPECT_EQ(err.line, 5);
  EXPECT_EQ(err.column, 1);
  EXPECT_EQ(err.key, "inputz");
  EXPECT_NE(err.Format().find(p + ":5:1: error: unknown key 'inputz'"), std::string::npos) << err.Format();
}

TEST(ScenarioTest, OutOfRangeAndInconsistentValuesAreErrors) {
  ScenarioError err;
  EXPECT_FALSE(LoadScenario(Write("bad2.yaml", "initial:\n  trim: {altitude_ft: 20000, mach: 0.4}\nsimulation: {duration_s: -1}\n"), &err));
  EXPECT_EQ(err.key, "duration_s");
  EXPECT_EQ(err.line, 3);
  EXPECT_FALSE(LoadScenario(Write("bad3.yaml", "initial:\n  trim: {altitude_ft: 20000, mach: 0.4}\nsimulation: {rate_hz: 50, output_rate_hz: 100}\n"), &err));
  EXPECT_EQ(err.key, "output_rate_hz");
  EXPECT_FALSE(LoadScenario(Write("bad4.yaml", "initial:\n  trim: {altitude_ft: 20000, mach: 0.4, gear: sideways}\n"), &err));
  EXPECT_EQ(err.key, "gear");
  EXPECT_FALSE(LoadScenario(Write("bad5.yaml", "initial:\n  trim: {altitude_ft: 20000, mach: 0.12}\n"), &err));
  EXPECT_EQ(err.key, "initial.trim");
  EXPECT_NE(err.message.find("no trim"), std::string::npos);
  EXPECT_FALSE(LoadScenario(Write("bad6.yaml", "initial: {trim: {altitude_ft: 1000, mach: 0.3\n"), &err));
  EXPECT_GT(err.line, 0);
}

TEST(ScenarioTest, InputShapes) {
  ScenarioError err;
  const auto sc = LoadScenario(Write("shapes.yaml", std::string(kOk) +
                                                        "inputs:\n"
                                                        "  - {channel: elevator_deg, shape: doublet, start_s: 1, duration_s: 2, amplitude: 1}\n"
                                                        "  - {channel: rudder_deg, shape: ramp, start_s: 0, duration_s: 1, amplitude: 4}\n"
                                                        "  - {channel: flaps_deg, shape: step, start_s: 0.5, to: 30}\n"
                                                        "  - {channel: throttle, engine: 2, shape: step, start_s: 0, amplitude: 0.1}\n"),
                               &err);
  ASSERT_TRUE(sc.has_value()) << err.Format();
  const double de0 = sc->u0.elevator_deg;
  EXPECT_DOUBLE_EQ(ControlsAt(*sc, sc->u0, 0.5).elevator_deg, de0);
  EXPECT_DOUBLE_EQ(ControlsAt(*sc, sc->u0, 1.5).elevator_deg, de0 + 1.0);
  EXPECT_DOUBLE_EQ(ControlsAt(*sc, sc->u0, 2.5).elevator_deg, de0 - 1.0);
  EXPECT_DOUBLE_EQ(ControlsAt(*sc, sc->u0, 3.5).elevator_deg, de0);
  EXPECT_DOUBLE_EQ(ControlsAt(*sc, sc->u0, 0.25).rudder_deg, 1.0);
  EXPECT_DOUBLE_EQ(ControlsAt(*sc, sc->u0, 0.6).flap_cmd_deg, 30.0);
  EXPECT_DOUBLE_EQ(ControlsAt(*sc, sc->u0, 0.1).throttle[1], sc->u0.throttle[1] + 0.1);
  EXPECT_DOUBLE_EQ(ControlsAt(*sc, sc->u0, 0.1).throttle[0], sc->u0.throttle[0]);
}

TEST(RunnerTest, CsvIsCompleteAndSummaryHasTheInterfaceKeys) {
  ScenarioError err;
  const auto sc = LoadScenario(Write("run.yaml", kOk), &err);
  ASSERT_TRUE(sc.has_value());
  RunOptions o;
  o.csv_path = ::testing::TempDir() + "run.csv";
  o.summary_path = ::testing::TempDir() + "run.json";
  std::ostringstream e;
  const RunResult r = RunScenarioToFiles(*sc, o, e);
  EXPECT_EQ(r.exit_code, 0);
  std::ifstream c(o.csv_path);
  std::string line;
  int rows = 0;
  std::getline(c, line);
  EXPECT_EQ(line.rfind("t_s,north_ft,east_ft,h_ft,V_fps,alpha_deg", 0), 0u);
  while (std::getline(c, line)) ++rows;
  EXPECT_EQ(rows, 21);  // 2 s at 10 Hz, both ends
  std::ifstream s(o.summary_path);
  const std::string js((std::istreambuf_iterator<char>(s)), std::istreambuf_iterator<char>());
  for (const char* k : {"\"end_state\"", "\"envelope_events\"", "\"touchdown\":null", "\"status\":\"completed\""}) {
    EXPECT_NE(js.find(k), std::string::npos) << k;
  }
}

}  // namespace

namespace {

using namespace b720::sim;

TEST(RunnerGuardTest, StopFlagEndsTheRunAfterTheCurrentStep) {
  ScenarioError err;
  const auto sc = LoadScenario(Write("stop.yaml", kOk), &err);
  ASSERT_TRUE(sc.has_value());
  volatile int stop = 0;
  int rows = 0;
  const RunOutcome o = Simulate(*sc, [&](double t, const auto&, const auto&, const auto&, const auto&) {
    ++rows;
    if (t >= 0.5) stop = 1;
  }, &stop);
  EXPECT_EQ(o.status, RunStatus::kInterrupted);
  EXPECT_NEAR(o.t_end_s, 0.5, 0.011);
  EXPECT_EQ(rows, 6);  // 0.0 .. 0.5 at 10 Hz
  EXPECT_NE(SummaryJson(*sc, o).find("\"interrupted\":true"), std::string::npos);
}

TEST(RunnerGuardTest, OutputsAppearOnlyUnderTheirFinalNames) {
  ScenarioError err;
  const auto sc = LoadScenario(Write("names.yaml", kOk), &err);
  ASSERT_TRUE(sc.has_value());
  const std::string dir = ::testing::TempDir() + "names_out/";
  std::filesystem::create_directories(dir);
  RunOptions o;
  o.csv_path = dir + "a.csv";
  o.summary_path = dir + "a.json";
  std::ostringstream e;
  EXPECT_EQ(RunScenarioToFiles(*sc, o, e).exit_code, 0);
  std::vector<std::string> names;
  for (const auto& f : std::filesystem::directory_iterator(dir)) names.push_back(f.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"a.csv", "a.json"}));
  // An unwritable destination fails cleanly and leaves nothing behind.
  o.csv_path = dir + "no_such_dir/b.csv";
  o.summary_path.clear();
  EXPECT_EQ(RunScenarioToFiles(*sc, o, e).exit_code, 2);
}

// A decimal-comma C++ global locale (as a de_DE host program might install) must change
// neither what a scenario parses to nor a single byte of the CSV.
struct CommaDecimal : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
  char do_thousands_sep() const override { return '.'; }
  std::string do_grouping() const override { return "\3"; }
};

std::string FlyToString(const Scenario& sc) {
  std::string csv = CsvHeader();
  Simulate(sc, [&](double t, const auto& x, const auto& u, const auto& y, const auto& ex) { AppendCsvRow(&csv, t, x, u, y, ex); });
  return csv;
}

TEST(DeterminismTest, CsvDoesNotDependOnTheLocaleOrTheOutputPath) {
  ScenarioError err;
  const std::string path = Write("loc.yaml", std::string(kOk) + "inputs:\n  - {channel: elevator_deg, shape: doublet, start_s: 0.2, duration_s: 1, amplitude: 1.5}\n");
  const auto plain = LoadScenario(path, &err);
  ASSERT_TRUE(plain.has_value());
  const std::string ref = FlyToString(*plain);
  const std::locale old = std::locale::global(std::locale(std::locale::classic(), new CommaDecimal));
  const auto comma = LoadScenario(path, &err);
  std::string got;
  if (comma) got = FlyToString(*comma);
  std::locale::global(old);
  ASSERT_TRUE(comma.has_value()) << err.Format();
  EXPECT_EQ(got, ref);
  // Same bytes whatever the output file is called.
  RunOptions a, b;
  a.csv_path = ::testing::TempDir() + "det_a.csv";
  b.csv_path = ::testing::TempDir() + "sub_det_b.csv";
  std::ostringstream e;
  RunScenarioToFiles(*plain, a, e);
  RunScenarioToFiles(*plain, b, e);
  std::ifstream fa(a.csv_path, std::ios::binary), fb(b.csv_path, std::ios::binary);
  const std::string sa((std::istreambuf_iterator<char>(fa)), {}), sb((std::istreambuf_iterator<char>(fb)), {});
  EXPECT_EQ(sa, sb);
  EXPECT_EQ(sa, ref);
}

}  // namespace
