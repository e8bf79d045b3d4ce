// SPDX-License-Identifier: MIT
// The off-nominal matrix (autoland issue): scenarios/approach.yaml with one condition changed
// per case, each flown to touchdown (or on, for the go-around) and judged by the summary's
// outcome and touchdown criteria. With B720_MATRIX_OUT set, every case also writes its CSV and
// summary there (the `matrix` target makes docs/autopilot.md's table from them).

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "b720/output/run_files.h"
#include "b720/run/runner.h"
#include "b720/scenario/scenario.h"
#include "b720/core/units.h"

namespace {

using namespace b720::sim;

struct Case {
  std::string name;
  std::string description;
  std::function<void(YAML::Node&)> change;
  Outcome expect;
  double lateral_max_ft;  ///< |lateral| at touchdown, when the outcome is a landing
};

std::string ReadFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

YAML::Node Event(const std::string& flow) { return YAML::Load(flow); }

const std::vector<Case>& Cases() {
  static const std::vector<Case> cases = [] {
    std::vector<Case> c;
    auto wind = [](double speed_kt, double from_deg) {
      return [=](YAML::Node& s) {
        s["environment"]["wind_speed_kt"] = speed_kt;
        s["environment"]["wind_from_deg"] = from_deg;
      };
    };
    c.push_back({"calm", "calm air", [](YAML::Node&) {}, Outcome::kLanded, 27.0});
    c.push_back({"headwind_25", "wind 360/25 kt", wind(25, 0), Outcome::kLanded, 27.0});
    c.push_back({"tailwind_10", "wind 180/10 kt", wind(10, 180), Outcome::kLanded, 27.0});
    c.push_back({"crosswind_15_left", "wind 270/15 kt (from the left)", wind(15, 270), Outcome::kLanded, 27.0});
    c.push_back({"crosswind_15_right", "wind 090/15 kt (from the right)", wind(15, 90), Outcome::kLanded, 27.0});
    c.push_back({"crosswind_25", "wind 270/25 kt", wind(25, 270), Outcome::kLanded, 27.0});
    c.push_back({"isa_plus_25", "ISA +25 degC", [](YAML::Node& s) { s["environment"]["isa_deviation_degC"] = 25; }, Outcome::kLanded, 27.0});
    c.push_back({"isa_minus_25", "ISA -25 degC", [](YAML::Node& s) { s["environment"]["isa_deviation_degC"] = -25; }, Outcome::kLanded, 27.0});
    c.push_back({"weight_160000", "160,000 lb", [](YAML::Node& s) { s["initial"]["trim"]["weight_lbf"] = 160000; }, Outcome::kLanded, 27.0});
    c.push_back({"weight_200000", "200,000 lb", [](YAML::Node& s) { s["initial"]["trim"]["weight_lbf"] = 200000; }, Outcome::kLanded, 27.0});
    c.push_back({"cg_forward", "cg 0.12 MAC (forward limit)", [](YAML::Node& s) { s["initial"]["trim"]["cg_mac"] = 0.12; }, Outcome::kLanded, 27.0});
    c.push_back({"cg_aft", "cg 0.32 MAC (aft limit)", [](YAML::Node& s) { s["initial"]["trim"]["cg_mac"] = 0.32; }, Outcome::kLanded, 27.0});
    for (int seed = 1; seed <= 5; ++seed) {
      // Issue 24 so far (the flare on radio height with the retard, the approach guards, the
      // localizer gain 40 and the align of the lateral helper, merged): seeds 3 and 5 land inside
      // the criteria, 1 (sink), 2 (pitch -0.4 deg at contact) and 4 (nacelle clearance) outside;
      // before issue 24 seed 1 was outside and 2-5 inside, while the twenty seeds of
      // MatrixStatisticsTest went from 11 to 12 inside and 1 to 0 crashed. Seed 4 lands inside
      // since the landing window is flown by the rollout crew with the wings held level (its
      // nacelle clearance was the held controls'). The test fails when an outcome changes either
      // way, so a fix is noticed. With the glide slope's vertical-speed path and the flare's height
      // schedule (flare.yaml) seeds 1 and 2 land inside and 5 outside. With the flare's sensed
      // sink cap, fixed tau and the attitude integral held while floating (issue 24's third
      // session) seed 1 lands 31.4 ft off the centreline (lateral, outside; 2-4 inside). With the
      // flare's roll loop the align's and the localizer's complementary path (localizer_blend.yaml,
      // the lateral session) all five land inside.
      const Outcome expect = Outcome::kLanded;
      c.push_back({"turbulence_moderate_" + std::to_string(seed), "moderate Dryden turbulence, seed " + std::to_string(seed),
                   [seed](YAML::Node& s) { s["environment"]["turbulence"] = Event("{model: dryden, intensity: moderate, seed: " + std::to_string(seed) + "}"); },
                   expect, 27.0});
    }
    c.push_back({"engine_1_fails_1000ft", "engine 1 fails at 1,000 ft above the runway",
                 [](YAML::Node& s) { s["events"].push_back(Event("{when: {altitude_below_ft: 1000}, do: [{engine_fail: 1}]}")); }, Outcome::kLanded, 27.0});
    // 45 deg intercept from 2 dots left of the localizer 12 nmi out, level at 3,000 ft with flaps
    // 30, ALT HOLD and GS AUTO armed from the start (the planned descent has nothing to do).
    c.push_back({"intercept_45", "45 deg intercept from 2 dots at 12 nmi, 3,000 ft",
                 [](YAML::Node& s) {
                   s["initial"]["trim"] = Event("{altitude_ft: 3000, keas: 180, flaps_deg: 30, gear: up, heading_deg: 45}");
                   s["initial"]["north_ft"] = -72912.0;
                   s["initial"]["east_ft"] = -2670.0;  // two dots: the 1.82 deg full scale at 83,912 ft from the antenna
                   YAML::Node events(YAML::NodeType::Sequence);
                   events.push_back(Event("{when: {t_s: 0}, do: [{engage: [pitch, roll, yaw]}, {select: [localizer, alt_hold, gs_auto]}, {speed_keas: 180}]}"));
                   for (const auto& e : s["events"]) {
                     const YAML::Node w = e["when"];
                     // The cruise start, the descent, and the hand-over to ALT HOLD it ends with.
                     if (w["t_s"] || (w["mode_engaged"] && w["mode_engaged"].as<std::string>() == "altitude_hold")) continue;
                     events.push_back(e);
                   }
                   s["events"] = events;
                 },
                 Outcome::kLanded, 27.0});
    // Go-around at 200 ft: climb away, gear up, flaps 30 and the speed hold at 160 KEAS from
    // 1,000 ft, ALT HOLD selected at 2,500 ft; no touchdown.
    c.push_back({"go_around_200ft", "go-around commanded at 200 ft",
                 [](YAML::Node& s) {
                   s["events"].push_back(Event("{name: ga, when: {altitude_below_ft: 200}, do: [{go_around: true}]}"));
                   s["events"].push_back(Event("{after: {event: ga, delay_s: 8}, do: [{gear: up}]}"));
                   s["events"].push_back(Event("{after: ga, when: {altitude_above_ft: 1000}, do: [{flaps_deg: 30}, {speed_keas: 160}]}"));
                   s["events"].push_back(Event("{after: ga, when: {altitude_above_ft: 2500}, do: [{select: alt_hold}, {speed_keas: 180}]}"));
                 },
                 Outcome::kNoTouchdown, 0.0});
    return c;
  }();
  return cases;
}

struct Row {
  double t_s, h_ft, alpha_deg, loc_dots;
  int roll_mode;
};

struct Flown {
  Scenario sc;
  RunOutcome out;
  std::vector<Row> rows;
};

Flown Fly(const Case& c) {
  YAML::Node s = YAML::Load(ReadFile(std::string(B720_SCENARIO_DIR) + "/approach.yaml"));
  c.change(s);
  YAML::Emitter em;
  em << s;
  ScenarioError err;
  const auto sc = LoadScenarioText(em.c_str(), "approach.yaml (" + c.name + ")", &err);
  EXPECT_TRUE(sc.has_value()) << err.Format();
  Flown f;
  if (!sc) return f;
  f.sc = *sc;
  f.out = Simulate(*sc, [&](double t, const auto& x, const auto&, const auto&, const RowExtras& e) {
    f.rows.push_back(Row{t, x[b720::eom::kAltitudeFt], b720::units::RadToDeg(x[b720::eom::kAlphaRad]), e.ils.loc_dots, e.roll_mode});
  });
  if (const char* dir = std::getenv("B720_MATRIX_OUT"); dir != nullptr && *dir != '\0') {
    f.sc.name = c.name;
    RunOptions ro;
    ro.csv_path = std::string(dir) + "/" + c.name + ".csv";
    ro.summary_path = std::string(dir) + "/" + c.name + ".json";
    std::ostringstream sink;
    RunScenarioToFiles(f.sc, ro, sink);
  }
  return f;
}

// gtest prints a parameter by its name, not its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class MatrixTest : public ::testing::TestWithParam<Case> {};

TEST_P(MatrixTest, LandsInsideTheCriteria) {
  const Case& c = GetParam();
  const Flown f = Fly(c);
  const RunOutcome& o = f.out;
  std::string log;
  for (const auto& e : o.mode_events) log += "  " + std::to_string(e.t_s) + " " + e.what + "\n";
  if (o.criteria) {
    for (const auto& k : *o.criteria) {
      if (!k.pass) log.append("  criterion not met: ").append(k.name).append(" = ").append(std::to_string(k.value)).append("\n");
    }
  }
  ASSERT_EQ(OutcomeName(o.outcome), std::string(OutcomeName(c.expect))) << c.description << ": " << o.message << "\n" << log;
  if (c.expect == Outcome::kLanded) {
    ASSERT_TRUE(o.touchdown);
    EXPECT_LE(std::fabs(o.touchdown->lateral_offset_ft), c.lateral_max_ft);
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, MatrixTest, ::testing::ValuesIn(Cases()), [](const auto& info) { return info.param.name; });

/// The first log line starting with `what`, or -1.
double FirstTime(const RunOutcome& o, const std::string& what) {
  for (const auto& e : o.mode_events) {
    if (e.what.rfind(what, 0) == 0) return e.t_s;
  }
  return -1.0;
}

const Case& Named(const std::string& name) {
  for (const Case& c : Cases()) {
    if (c.name == name) return c;
  }
  throw std::runtime_error("no case " + name);
}

TEST(MatrixDetailTest, CrosswindTouchdownIsAlignedByTheAutopilot) {
  const Flown f = Fly(Named("crosswind_25"));
  ASSERT_TRUE(f.out.touchdown);
  // 25 kt across at about 130 kt: a crab of atan(25/130), 11 deg, nose into the wind (left),
  // until the runway align (align.yaml) takes it off in the flare. In smooth air it stops at
  // about 5 deg (measured 5.3): the slip beyond rolls the aircraft past the align's 3 deg bank
  // limit and the align gives the rest back; the wings stay within 3 deg.
  EXPECT_LT(f.out.touchdown->crab_deg, 0.0);
  EXPECT_GT(f.out.touchdown->crab_deg, -6.0);
  EXPECT_LE(std::fabs(f.out.touchdown->bank_deg), 3.0);
  EXPECT_LE(std::fabs(f.out.touchdown->lateral_offset_ft), 27.0);
  EXPECT_GT(FirstTime(f.out, "runway align engaged"), 0.0);
}

TEST(MatrixDetailTest, InterceptCapturesWithOneOvershootOfAtMostOneDot) {
  const Flown f = Fly(Named("intercept_45"));
  double t_capture = -1.0, worst_overshoot_dots = 0.0;
  int crossings = 0;
  double last = f.rows.empty() ? 0.0 : f.rows.front().loc_dots;
  for (const Row& r : f.rows) {
    if (t_capture < 0.0 && r.roll_mode == static_cast<int>(b720::autopilot::RollMode::kLocalizer)) t_capture = r.t_s;
    if (r.h_ft < 1500.0) break;  // the capture, not the final approach
    if ((r.loc_dots > 0.0) != (last > 0.0)) ++crossings;
    last = r.loc_dots;
    if (r.loc_dots > 0.0) worst_overshoot_dots = std::fmax(worst_overshoot_dots, r.loc_dots);  // started left, at -2 dots
  }
  EXPECT_GE(t_capture, 0.0);
  // The turn onto the course starts at once (the capture path, issue 24: closing at 45 deg, 2,670
  // ft off, inside the arc and its lead) and hands over to localizer track within 10 deg of it.
  const double t_path = FirstTime(f.out, "localizer capture");
  EXPECT_GE(t_path, 0.0);
  EXPECT_LT(t_path, 5.0);
  EXPECT_LT(t_capture, 30.0);
  EXPECT_GT(worst_overshoot_dots, 0.0);
  EXPECT_LE(worst_overshoot_dots, 1.0);
  EXPECT_LE(crossings, 2);  // one overshoot and back
}

TEST(MatrixDetailTest, GoAroundClimbsWithoutStallOrEnvelopeEvent) {
  const Flown f = Fly(Named("go_around_200ft"));
  const double t_ga = f.out.t_go_around_s;
  ASSERT_GT(t_ga, 0.0);
  double h_min_ft = 1e9, alpha_max_deg = -1e9;
  for (const Row& r : f.rows) {
    if (r.t_s < t_ga) continue;
    h_min_ft = std::fmin(h_min_ft, r.h_ft);
    alpha_max_deg = std::fmax(alpha_max_deg, r.alpha_deg);
  }
  EXPECT_GT(h_min_ft, 100.0);             // the sink is arrested well above the runway
  EXPECT_LT(alpha_max_deg, 10.0);         // inside the data, far from the stall
  EXPECT_NEAR(f.rows.back().h_ft, 2600.0, 200.0);  // levelled in ALT HOLD
  for (const auto& e : f.out.envelope_events) EXPECT_LT(e.t_s, t_ga) << e.variable << " at " << e.t_s;
}

// The scenario pilot's decrab in a 25 kt crosswind: the nose comes toward the runway heading with
// the rudder, the wheel holds the wings against the sideslip, and the touchdown stays in the box.
TEST(MatrixDetailTest, DecrabAlignsTheNoseAndHoldsTheTrack) {
  Case c = Named("crosswind_25");
  const auto wind = c.change;
  c.change = [wind](YAML::Node& s) {
    wind(s);
    s["pilot"]["decrab"] = Event("{}");  // the YAML height, 20 ft
  };
  c.name = "crosswind_25_decrab";
  const Flown f = Fly(c);
  ASSERT_TRUE(f.out.touchdown) << f.out.message;
  const Touchdown& t = *f.out.touchdown;
  EXPECT_EQ(f.out.outcome, Outcome::kLanded) << f.out.message;
  // 11 deg of crab without the decrab; from 20 ft the rudder takes out more than half of it (the
  // sideslip it leaves rolls the aircraft away from the wind as fast as the wheel can hold it).
  EXPECT_LT(std::fabs(t.crab_deg), 5.5);
  EXPECT_LE(std::fabs(t.bank_deg), 5.0);
  EXPECT_LE(std::fabs(t.lateral_offset_ft), 27.0);
  EXPECT_GT(FirstTime(f.out, "pilot: decrab"), 0.0);
}

// The decision-height rule: on the beams the pilot continues; off them, goes around.
TEST(MatrixDetailTest, DecisionHeightContinuesOnTheBeamsAndGoesAroundOffThem) {
  Case on = Named("calm");
  on.change = [](YAML::Node& s) { s["pilot"]["decision_height"] = Event("{height_ft: 200}"); };
  on.name = "decision_height_on_beams";
  const Flown a = Fly(on);
  EXPECT_EQ(a.out.outcome, Outcome::kLanded) << a.out.message;
  EXPECT_GT(FirstTime(a.out, "pilot: decision height"), 0.0);
  EXPECT_LT(a.out.t_go_around_s, 0.0);
  // Limits the calm approach cannot meet (0 dots: no deviation at all) make the pilot go around.
  Case off = on;
  off.name = "decision_height_off_beams";
  off.change = [](YAML::Node& s) {
    s["pilot"]["decision_height"] = Event("{height_ft: 200, glideslope_dots: 0.0, localizer_dots: 0.0}");
    s["simulation"]["duration_s"] = 1000;
  };
  const Flown b = Fly(off);
  EXPECT_EQ(b.out.outcome, Outcome::kNoTouchdown) << b.out.message;
  EXPECT_GT(b.out.t_go_around_s, 0.0);
}

// Beyond the matrix's five seeds (on which the turbulence gains were tuned): twenty seeds of
// moderate turbulence, a guard on how often the autoland lands inside the criteria. Measured when
// this was written: 10 of 20 inside, one crash at 12 ft/s; after issue 22's plant and flare 16 of
// 20 inside (the rest outside on lateral offset or sink), none crashed; with issue 23's criteria
// (the nacelles within 1 ft of the runway in the landing window on seeds 1, 7, 8, 11, 18, 19)
// 12 of 20. None may leave the model or diverge; the guard sits two below the measurement (10),
// so that a change of a gain's last digit does not trip it but losing an eighth of the landings
// does. The criteria missed are printed. Since issue 24's approach gates a run may also end in a
// go-around with its reason and alert (seed 16: the glide slope at full scale between 1,000 and
// 500 ft; it had landed inside): 11 of 20 inside, 1 go-around, 0 crashed. Since the landing
// monitor (landing_monitor.yaml) seeds 7 and 19 go around 61-62 ft above the glide path at
// 212-285 ft: 13 inside (one of the two had landed inside), 3 go-arounds, 0 crashed.
TEST(MatrixStatisticsTest, ModerateTurbulenceTwentySeeds) {
  int inside = 0, crashed = 0;
  std::string failed;
  for (int seed = 1; seed <= 20; ++seed) {
    Case c{"turbulence_sample_" + std::to_string(seed), "moderate Dryden turbulence, seed " + std::to_string(seed),
           [seed](YAML::Node& s) { s["environment"]["turbulence"] = Event("{model: dryden, intensity: moderate, seed: " + std::to_string(seed) + "}"); },
           Outcome::kLanded, 27.0};
    const Flown f = Fly(c);
    // An approach the guards end (issue 24: the glide slope at full scale below 1,000 ft) goes
    // around with its reason and an alert; none ends in the air without one.
    const bool went_around = f.out.outcome == Outcome::kNoTouchdown && !f.out.go_around_reason.empty() && !f.out.alerts.empty();
    EXPECT_TRUE(f.out.outcome == Outcome::kLanded || f.out.outcome == Outcome::kLandedOutsideCriteria || f.out.outcome == Outcome::kCrashed ||
                went_around)
        << c.name << ": " << f.out.message;
    if (went_around) failed.append(" ").append(std::to_string(seed)).append(":go-around(").append(f.out.go_around_reason).append(")");
    inside += f.out.outcome == Outcome::kLanded;
    crashed += f.out.outcome == Outcome::kCrashed;
    if (f.out.criteria) {
      for (const auto& k : *f.out.criteria) {
        if (!k.pass) failed.append(" ").append(std::to_string(seed)).append(":").append(k.name);
      }
    }
  }
  // Raised in issue 24 (from 10 and 1): the radio-height flare and the retard give 13 and 0.
  // 14 measured with the flare's height schedule and the glide-slope damper (13 before); 13 with the
  // landing monitor, whose glide-path limit sends one landing inside around (a go-around is not a
  // landing: the price of catching the severe runs' crashes, docs/landing_monitor.md).
  // 16 with the flare's roll loop the align's and the localizer's complementary path (the lateral
  // session; 3 go-arounds and 1 long landing left, none lateral); raised to 15, one below, so a
  // last-digit change elsewhere does not trip it.
  EXPECT_GE(inside, 15) << failed;
  EXPECT_LE(crashed, 0);
  std::printf("moderate turbulence, 20 seeds: %d inside the criteria, %d crashed; outside:%s\n", inside, crashed, failed.c_str());
}

// With B720_MATRIX_OUT set, the case list for tools/autopilot_matrix.py (order, descriptions and
// expected outcomes come from here, the one place they are written).
TEST(MatrixDocs, WritesTheCaseList) {
  const char* dir = std::getenv("B720_MATRIX_OUT");
  if (dir == nullptr || *dir == '\0') GTEST_SKIP() << "B720_MATRIX_OUT not set";
  std::ofstream f(std::string(dir) + "/cases.yaml");
  for (const Case& c : Cases()) f << "- {name: " << c.name << ", description: \"" << c.description << "\", expect: " << OutcomeName(c.expect) << "}\n";
  ASSERT_TRUE(f.good());
}

// A 10,000 deg elevator step in direct mode, either way: the elevator stops at its travel (the
// CSV shows the stop) and the run ends as left_model, never a "touchdown" at 1e71 ft/s.
Scenario Runaway(double amplitude_deg) {
  ScenarioError err;
  const auto sc = LoadScenarioText(R"(name: elevator_runaway
initial:
  trim: {altitude_ft: 10000, keas: 250, flaps_deg: 0, gear: up}
simulation: {duration_s: 120, rate_hz: 100, output_rate_hz: 10}
inputs:
  - {channel: elevator_deg, shape: step, start_s: 1.0, amplitude: )" + std::to_string(amplitude_deg) + "}\n",
                                   "elevator_runaway.yaml", &err);
  EXPECT_TRUE(sc) << err.Format();
  return sc ? *sc : Scenario{};
}

TEST(MatrixDetailTest, RunawayElevatorEndsLeftModel) {
  for (const double amplitude_deg : {-10000.0, 10000.0}) {
    double elevator_min_deg = 0.0, elevator_max_deg = 0.0;
    const RunOutcome o = Simulate(Runaway(amplitude_deg), [&](double, const auto&, const auto&, const auto& y, const RowExtras&) {
      elevator_min_deg = std::fmin(elevator_min_deg, y.elevator_deg);
      elevator_max_deg = std::fmax(elevator_max_deg, y.elevator_deg);
    });
    EXPECT_EQ(o.outcome, Outcome::kLeftModel) << o.message;
    EXPECT_NE(o.message.find("domain"), std::string::npos) << o.message;
    // The stops of tables/controls/elevator.yaml: -23.5 up, 15 down.
    if (amplitude_deg < 0.0) EXPECT_DOUBLE_EQ(elevator_min_deg, -23.5);
    else EXPECT_DOUBLE_EQ(elevator_max_deg, 15.0);
    EXPECT_LT(o.t_end_s, 60.0);
  }
}

// The judgement must not depend on whether rows are written: the domain's load-factor check runs
// at 10 Hz on its own, not on the CSV's rows.
TEST(MatrixDetailTest, OutcomeIsTheSameWithAndWithoutRows) {
  auto same = [](const Scenario& sc) {
    const RunOutcome quiet = Simulate(sc, nullptr);
    int rows = 0;
    const RunOutcome loud = Simulate(sc, [&](double, const auto&, const auto&, const auto&, const RowExtras&) { ++rows; });
    EXPECT_GT(rows, 0);
    EXPECT_EQ(quiet.outcome, loud.outcome);
    EXPECT_EQ(quiet.status, loud.status);
    EXPECT_EQ(quiet.steps, loud.steps);
    EXPECT_EQ(quiet.message, loud.message);
    EXPECT_EQ(quiet.x_end, loud.x_end);
  };
  same(Runaway(10000.0));
  same(Runaway(-10000.0));
  YAML::Node s = YAML::Load(ReadFile(std::string(B720_SCENARIO_DIR) + "/approach.yaml"));
  s["environment"]["turbulence"] = Event("{model: dryden, intensity: moderate, seed: 2}");
  YAML::Emitter em;
  em << s;
  ScenarioError err;
  const auto sc = LoadScenarioText(em.c_str(), "approach.yaml (turbulence)", &err);
  ASSERT_TRUE(sc) << err.Format();
  same(*sc);
}

// A go-around commanded under the decrab: the pilot ends the decrab, the autopilot climbs away.
TEST(MatrixDetailTest, GoAroundDuringTheDecrabClimbsAway) {
  Case c = Named("crosswind_25");
  const auto wind = c.change;
  c.change = [wind](YAML::Node& s) {
    wind(s);
    // Commanded at 50 ft of altitude (38 ft of gear height), the decrab begun at 60: from 30 ft,
    // with issue 22's landing polar (L/D 7) and the JT3D's spool-up, the wheels touch before the
    // climb (a rejected landing, not this test's go-around).
    s["pilot"]["decrab"] = Event("{height_ft: 60}");
    s["events"].push_back(Event("{when: {altitude_below_ft: 50}, do: [{go_around: true}]}"));
    s["simulation"]["duration_s"] = 1000;
  };
  c.name = "go_around_under_decrab";
  const Flown f = Fly(c);
  EXPECT_EQ(f.out.outcome, Outcome::kNoTouchdown) << f.out.message;
  EXPECT_GT(f.out.t_go_around_s, 0.0);
  EXPECT_GT(FirstTime(f.out, "pilot: decrab ended"), 0.0);
  EXPECT_GT(f.rows.back().h_ft, 1000.0);
}

// A late go-around whose throttle ramp is still running at a touchdown: the rollout's idle holds.
TEST(MatrixDetailTest, RolloutThrottlesStayIdleAfterALateGoAround) {
  Case c = Named("calm");
  c.change = [](YAML::Node& s) {
    s["events"].push_back(Event("{when: {altitude_below_ft: 12}, do: [{go_around: true}]}"));
    s["simulation"]["stop"] = "duration";
    s["simulation"]["duration_s"] = 940;
  };
  c.name = "late_go_around";
  ScenarioError err;
  YAML::Node s = YAML::Load(ReadFile(std::string(B720_SCENARIO_DIR) + "/approach.yaml"));
  c.change(s);
  YAML::Emitter em;
  em << s;
  const auto sc = LoadScenarioText(em.c_str(), "late_go_around.yaml", &err);
  ASSERT_TRUE(sc) << err.Format();
  double t_rollout = -1.0, throttle_after_max = 0.0;
  const RunOutcome o = Simulate(*sc, [&](double t, const auto&, const auto& u, const auto&, const RowExtras&) {
    if (t_rollout >= 0.0 && t > t_rollout + 0.5) throttle_after_max = std::fmax(throttle_after_max, u.throttle[0]);
  });
  t_rollout = FirstTime(o, "rollout:");
  if (t_rollout < 0.0) GTEST_SKIP() << "the late go-around climbed away: " << o.message;
  const RunOutcome again = Simulate(*sc, [&](double t, const auto&, const auto& u, const auto&, const RowExtras&) {
    if (t > t_rollout + 0.5) throttle_after_max = std::fmax(throttle_after_max, u.throttle[0]);
  });
  EXPECT_EQ(throttle_after_max, 0.0) << again.message;
}

}  // namespace
