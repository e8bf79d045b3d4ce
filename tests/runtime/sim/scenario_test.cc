// SPDX-License-Identifier: MIT
// Scenario parsing: errors name file:line:column and key; schedules shape the inputs.

#include "b720/sim/scenario.h"

#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "b720/sim/runner.h"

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
  EXPECT_GT(sc->x0[b720::eom::kV], 400.0);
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
