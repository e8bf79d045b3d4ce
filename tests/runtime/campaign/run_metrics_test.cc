// SPDX-License-Identifier: MIT
// The run metrics of runs.csv (run_metrics.h): on synthetic rows (the gates' interpolation, the
// flare's balloon and largest sink, the throttle retard that holds and the one undone), and on a
// flown approach against values worked out independently from the same output rows (what
// `b720 run` writes to its CSV): the threshold-crossing height, the flare's engagement, the
// sinks at the gates, the retard, the wind components with their signs. The criteria's
// requirements against landing.yaml, and the summary's requirement block.

#include "b720/campaign/run_metrics.h"

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include <gtest/gtest.h>

#include "b720/autopilot/mode_logic.h"
#include "b720/campaign/campaign.h"
#include "b720/campaign/outputs.h"
#include "b720/campaign/run_record.h"
#include "b720/core/units.h"
#include "b720/run/runner.h"
#include "b720/scenario/scenario.h"
#include "b720/tables/common/scenario_limits_constants.h"
#include "b720/tables/ground/gear_constants.h"
#include "b720/tables/ground/landing_constants.h"

namespace {

using namespace b720;
using namespace b720::campaign;

sim::Scenario Load(const std::string& yaml) {
  sim::ScenarioError err;
  auto sc = sim::LoadScenarioText(yaml, "metrics.yaml", &err);
  EXPECT_TRUE(sc.has_value()) << err.Format();
  return *sc;
}

// On the glide slope 3 nmi out, flare to touchdown; the throttles held at the trim's, then to
// idle at the flare's engagement (no speed hold: it would reach idle on its own on the way down,
// and that would be the retard); a steady 10 kt wind from 330 deg (no shear: the same at every height).
const std::string kFlare = R"(name: metrics_flare
initial:
  trim: {altitude_ft: 1008, keas: 140, flaps_deg: 50, gear: down, gamma_deg: -3, heading_deg: 0}
  north_ft: -18228
environment:
  runway: {threshold_north_ft: 0, threshold_east_ft: 0, heading_deg: 0, length_ft: 10000, elevation_ft: 0}
  wind_speed_kt: 10
  wind_from_deg: 330
simulation: {duration_s: 150, rate_hz: 100, output_rate_hz: 10, controls: cockpit}
events:
  - when: {t_s: 0}
    do: [{engage: [pitch, roll, yaw]}, {select: localizer}, {select: gs_man}]
  - when: {mode_engaged: flare}
    do: [{throttle: 0.0}]
)";

struct Row {
  double t_s, h_gear_ft, sink_fps, along_ft, throttle, ve_kt;
  int pitch_mode;
};

/// Where the rows' `h` passes `at` going down, interpolated by `value` (first time), else NaN.
template <typename F>
double AtHeight(const std::vector<Row>& rows, double at, F value) {
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i - 1].h_gear_ft > at && rows[i].h_gear_ft <= at) {
      const double f = (rows[i - 1].h_gear_ft - at) / (rows[i - 1].h_gear_ft - rows[i].h_gear_ft);
      return value(rows[i - 1]) + f * (value(rows[i]) - value(rows[i - 1]));
    }
  }
  return NAN;
}

TEST(RunMetricsTest, AFlownApproachAgreesWithItsOwnRows) {
  const sim::Scenario sc = Load(kFlare);
  RunMetricsWatch watch(sc);
  std::vector<Row> rows;
  const sim::RunOutcome out = sim::Simulate(sc, [&](double t, const eom::StateVector& x, const eom::Controls& u, const eom::Outputs& y,
                                                    const sim::RowExtras& e) {
    watch.Row(t, x, u, y, e);
    rows.push_back(Row{t, y.h_gear_ft, -y.h_dot_gear_fps, e.ils.along_ft, u.throttle[0], y.ve_kt, e.pitch_mode});
    (void)x;
  });
  ASSERT_TRUE(out.touchdown.has_value());
  ASSERT_GT(out.t_flare_s, 0.0);
  std::array<double, kMetrics> m;
  m.fill(NAN);
  watch.Finish(out, &m);

  // The threshold: the CSV's cg crossing, interpolated; the metric takes the wheels' (3 ft aft),
  // within a foot of it on a 3 deg path.
  double h_threshold = NAN;
  for (std::size_t i = 1; i < rows.size() && std::isnan(h_threshold); ++i) {
    if (rows[i - 1].along_ft < 0.0 && rows[i].along_ft >= 0.0) {
      const double f = -rows[i - 1].along_ft / (rows[i].along_ft - rows[i - 1].along_ft);
      h_threshold = rows[i - 1].h_gear_ft + f * (rows[i].h_gear_ft - rows[i - 1].h_gear_ft);
    }
  }
  ASSERT_FALSE(std::isnan(h_threshold));
  EXPECT_NEAR(m[kThresholdHeight], h_threshold, 1.0);
  EXPECT_GT(m[kThresholdHeight], 20.0);  // over the threshold on the glide path, not on the ground
  EXPECT_LT(m[kThresholdHeight], 90.0);

  // The flare: between the last row before the mode and the first row in it.
  std::size_t k = 0;
  while (k < rows.size() && rows[k].pitch_mode != static_cast<int>(autopilot::PitchMode::kFlare)) ++k;
  ASSERT_LT(k, rows.size());
  ASSERT_GT(k, 0u);
  EXPECT_GE(m[kFlareEngageHeight], rows[k].h_gear_ft - 1e-9);
  EXPECT_LE(m[kFlareEngageHeight], rows[k - 1].h_gear_ft + 1e-9);
  EXPECT_NEAR(m[kFlareToContact], out.touchdown->t_s - out.t_flare_s, 1e-12);
  EXPECT_NEAR(m[kFlareSpeedLoss], rows[k].ve_kt - out.touchdown->ve_kt, 0.5);
  double max_sink = out.touchdown->sink_rate_fps;
  for (std::size_t i = k; i < rows.size(); ++i) max_sink = std::fmax(max_sink, rows[i].sink_fps);
  EXPECT_NEAR(m[kMaxFlareSink], max_sink, 1e-9);
  EXPECT_GE(m[kFlareBalloon], 0.0);

  // The retard: the crew's log says when the throttles went to idle; the first row after it.
  double t_cut = NAN;
  for (const auto& ev : out.mode_events) {
    if (std::isnan(t_cut) && ev.what.rfind("pilot: throttles 0", 0) == 0) t_cut = ev.t_s;
  }
  ASSERT_FALSE(std::isnan(t_cut));
  std::size_t r = 0;
  while (r < rows.size() && rows[r].t_s < t_cut) ++r;
  ASSERT_LT(r, rows.size());
  EXPECT_NEAR(m[kRetardHeight], rows[r].h_gear_ft, 1.5);
  EXPECT_NEAR(m[kRetardHeight], m[kFlareEngageHeight], 2.5);  // the event acts at the flare's step

  // The sinks at the gates, from the rows.
  namespace tg = tables::ground;
  EXPECT_NEAR(m[kSinkHigh], AtHeight(rows, tg::kSinkGateHighHeightFt, [](const Row& w) { return w.sink_fps; }), 1e-9);
  EXPECT_NEAR(m[kSinkMiddle], AtHeight(rows, tg::kSinkGateMiddleHeightFt, [](const Row& w) { return w.sink_fps; }), 1e-9);
  EXPECT_NEAR(m[kSinkLow], AtHeight(rows, tg::kSinkGateLowHeightFt, [](const Row& w) { return w.sink_fps; }), 1e-9);
  EXPECT_GT(m[kSinkHigh], 5.0);  // on the 3 deg path at 140 kt: about 12 ft/s

  // 10 kt from 330 deg onto runway 0: 8.66 kt of headwind, 5 kt of crosswind from the left (-).
  EXPECT_NEAR(m[kHeadwind], 10.0 * std::cos(units::DegToRad(30.0)), 1e-6);
  EXPECT_NEAR(m[kCrosswind], -5.0, 1e-6);
  EXPECT_NEAR(m[kW20], 10.0, 1e-6);
  // Drift: the track against the runway at contact, from the touchdown record's own heading and crab.
  EXPECT_NEAR(m[kDrift], out.touchdown->heading_deg - out.touchdown->crab_deg, 1e-9);
  // The landing window: the gear carried the landing; nothing struck; the wheels on the runway.
  EXPECT_GT(m[kSideLoadRatio], 0.0);
  EXPECT_LT(m[kSideLoadRatio], 1.0);
  EXPECT_GT(m[kMinNacelleClearance], 1.0);
  EXPECT_LT(m[kMinNacelleClearance], 10.0);
  EXPECT_GT(m[kMinWingtipClearance], m[kMinNacelleClearance]);
  EXPECT_GE(m[kMaxOutboardGear], tables::ground::kMainGearYFt - std::fabs(out.touchdown->lateral_offset_ft) - 0.5);
  EXPECT_LE(m[kMaxOutboardGear], tables::ground::kMainGearYFt + std::fabs(out.touchdown->lateral_offset_ft) + 3.0);
}

// Synthetic rows: up the runway 100 ft a row, 10 ft lower a row with a flare from 60 ft and a
// climb of 5 ft from 40 ft; the throttles up once (undone), then cut in two moves from 45 ft; the
// attitude rises through the flare with two falls (1.5 and 0.5 deg below its highest so far),
// after a 4 deg fall before the flare that does not count; the command likewise (2 and 0.75 deg,
// after 3 deg before the flare).
TEST(RunMetricsTest, SyntheticRowsGiveTheGatesBalloonAndRetard) {
  const sim::Scenario sc = Load(kFlare);
  RunMetricsWatch watch(sc);
  const std::vector<double> h = {120, 110, 100, 90, 80, 70, 60, 50, 45, 40, 43, 45, 30, 20, 10, 0};
  const std::vector<double> thr = {.5, .6, .5, .5, .5, .5, .5, .5, .3, .0, .0, .0, .0, .0, .0, .0};
  const std::vector<double> pitch_deg = {6, 2, 2, 2, 2, 2, 3, 5, 6, 4.5, 5, 7, 6.5, 8, 8, 8};
  // The command: a 3 deg fall before the flare (not counted), then 2 deg and 0.75 deg falls.
  const std::vector<double> cmd_deg = {8, 5, 5, 5, 5, 5, 4, 7, 5, 6, 6, 8, 7.25, 8, 9, 9};
  for (std::size_t i = 0; i < h.size(); ++i) {
    eom::StateVector x{};
    eom::Controls u;
    eom::Outputs y{};
    sim::RowExtras e{};
    u.throttle.fill(thr[i]);
    x[eom::kThetaRad] = units::DegToRad(pitch_deg[i]);
    e.theta_cmd_deg = cmd_deg[i];
    y.h_gear_ft = h[i];
    y.h_dot_gear_fps = -(5.0 + i);  // the sink grows a foot per second a row
    y.ve_kt = 140.0 - i;
    x[eom::kNorthFt] = -1000.0 + 100.0 * i;
    e.ils.along_ft = x[eom::kNorthFt];
    e.pitch_mode = static_cast<int>(h[i] <= 60 ? autopilot::PitchMode::kFlare : autopilot::PitchMode::kGlideslope);
    watch.Row(0.1 * i, x, u, y, e);
  }
  sim::RunOutcome out;
  out.t_flare_s = 0.55;  // halfway between the 70 ft and 60 ft rows
  out.touchdown = sim::Touchdown{};
  out.touchdown->t_s = 1.5;
  out.touchdown->ve_kt = 124.0;
  out.touchdown->sink_rate_fps = 3.0;
  out.touchdown->heading_deg = 2.0;
  out.touchdown->crab_deg = 3.0;
  std::array<double, kMetrics> m;
  m.fill(NAN);
  watch.Finish(out, &m);
  EXPECT_DOUBLE_EQ(m[kSinkHigh], 7.0);     // the 100 ft row
  EXPECT_DOUBLE_EQ(m[kSinkMiddle], 12.0);  // the 50 ft row
  EXPECT_DOUBLE_EQ(m[kSinkLow], 18.0);     // the 20 ft row
  EXPECT_DOUBLE_EQ(m[kFlareEngageHeight], 65.0);
  EXPECT_DOUBLE_EQ(m[kFlareToContact], 0.95);
  EXPECT_DOUBLE_EQ(m[kFlareSpeedLoss], 134.5 - 124.0);
  EXPECT_DOUBLE_EQ(m[kFlareBalloon], 5.0);   // 40 -> 45 ft
  EXPECT_NEAR(m[kFlarePitchDown], 1.5, 1e-12);  // 6 -> 4.5 deg at 40 ft
  EXPECT_DOUBLE_EQ(m[kFlareCommandPitchDown], 2.0);  // 7 -> 5 deg at 45 ft
  EXPECT_DOUBLE_EQ(m[kMaxFlareSink], 20.0);  // the last row's
  EXPECT_DOUBLE_EQ(m[kRetardHeight], 45.0);  // not 100 ft, where a reduction was held level
  EXPECT_DOUBLE_EQ(m[kDrift], -1.0);         // track = heading - crab, against runway 0
  EXPECT_NEAR(m[kW20], 10.0, 1e-9);          // the scenario's steady wind, no shear
  EXPECT_DOUBLE_EQ(m[kHeadwind], 0.0);       // the rows carry no wind
  // The wheels (about 3 ft behind the cg at this cg, the arm pitched with the body) pass the
  // threshold a few feet into the 43 -> 45 ft row pair.
  const double arm_x_ft = tables::ground::kMainGearXFt + sc.options.mass.cg_aft_of_reference_ft;
  const auto along = [&](int i) {
    const double th = units::DegToRad(pitch_deg[i]);
    return -1000.0 + 100.0 * i + arm_x_ft * std::cos(th) + tables::ground::kMainGearZFt * std::sin(th);
  };
  EXPECT_NEAR(m[kThresholdHeight], 43.0 + 2.0 * along(10) / (along(10) - along(11)), 1e-9);
}

}  // namespace

namespace {

using namespace b720;
using namespace b720::campaign;

// Each criterion's requirement is landing.yaml's `probability:` on the entry its limit comes
// from, read here from the YAML itself (not the generated constants the runtime reads).
TEST(CriteriaTest, RequirementsAreLandingYamlsProbabilities) {
  const YAML::Node doc = YAML::LoadFile(std::string(B720_SCENARIO_DIR) + "/../tables/ground/landing.yaml");
  const std::map<std::string, std::string> entry_of = {
      {"distance_past_threshold_ft", "touchdown_distance_min"}, {"lateral_offset_ft", "touchdown_lateral_max"},
      {"sink_rate_fps", "touchdown_sink_max"}, {"bank_deg", "touchdown_bank_max"}, {"pitch_deg", "touchdown_pitch_min"},
      {"ve_kt", "touchdown_speed_min"}, {"peak_vertical_load_factor", "touchdown_load_factor_max"},
      {"side_load_ratio", "touchdown_side_load_ratio_max"}, {"nose_gear_first", "touchdown_nose_gear_first_max"},
      {"outboard_gear_from_centreline_ft", "outboard_gear_edge_margin"}, {"nacelle_clearance_ft", "nacelle_clearance_min"},
      {"wingtip_clearance_ft", "wingtip_clearance_min"}};
  const landing::Criteria lim = CriteriaLimits();
  ASSERT_EQ(entry_of.size(), lim.size());
  int limits = 0;
  for (const landing::Criterion& c : lim) {
    ASSERT_TRUE(entry_of.count(c.name)) << c.name;
    YAML::Node entry;
    for (std::size_t i = 0; i < doc["entries"].size(); ++i) {
      if (doc["entries"][i]["id"].as<std::string>() == entry_of.at(c.name)) entry = doc["entries"][i];
    }
    ASSERT_TRUE(entry.IsDefined() && entry["probability"]) << c.name;
    EXPECT_EQ(landing::RequirementKindName(c.requirement.kind), entry["probability"]["kind"].as<std::string>()) << c.name;
    EXPECT_EQ(c.requirement.outside_at_most, entry["probability"]["outside_at_most"].as<double>()) << c.name;
    limits += c.requirement.kind == landing::RequirementKind::kLimit;
  }
  EXPECT_EQ(limits, 7);  // sink, load factor, side load, nose gear first, outboard gear, nacelle, wingtip
  // The outboard gear's limit: half the default 150 ft runway less the 5 ft margin.
  EXPECT_EQ(lim[9].max, 0.5 * tables::common::kScenarioRunwayWidthDefaultFt - tables::ground::kOutboardGearEdgeMarginFt);
}

// n touchdowns, every criterion passed, criterion k of run i valued value(i, k).
template <typename Value>
std::vector<RunRecord> Touchdowns(long n, Value value) {
  std::vector<RunRecord> done(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) {
    RunRecord& r = done[static_cast<std::size_t>(i)];
    r.run = i;
    r.touchdown = true;
    r.metrics.fill(NAN);
    for (int k = 0; k < landing::kCriteria; ++k) {
      r.criterion_value[k] = value(i, k);
      r.criterion_pass[k] = true;
    }
  }
  return done;
}

// The summary's criteria block on 1,000 touchdowns all inside: the zero-event bound, and each
// requirement shown or not by that sample (1e-6 never is).
TEST(CriteriaTest, SummaryGivesTheBoundAndWhetherTheRequirementIsShown) {
  Campaign c;
  c.name = "summary";
  c.runs = 1000;
  const landing::Criteria lim = CriteriaLimits();
  std::vector<RunRecord> done = Touchdowns(1000, [&](long i, int k) {
    return std::isnan(lim[k].max) ? lim[k].min + 1.0 : lim[k].max - 1.0 - 1e-3 * (i % 7);
  });
  done[3].criterion_pass[0] = false;  // one long landing: 1 of 1,000 outside the box's distance
  const std::string json = CampaignSummaryJson(c, done, false, "");
  const auto block = [&](const std::string& name) {
    const std::size_t a = json.find("\"" + name + "\":{\"unit\"");
    EXPECT_NE(a, std::string::npos) << name;
    return json.substr(a, json.find("}}", a) - a);
  };
  const std::string sink = block("sink_rate_fps"), distance = block("distance_past_threshold_ft");
  EXPECT_NE(sink.find("\"zero_event_upper95\":0.00299"), std::string::npos) << sink;
  EXPECT_NE(sink.find("\"kind\":\"limit\",\"outside_at_most\":1e-06,\"shown\":\"not shown by this sample size\","
                      "\"runs_for_zero_event_demonstration\":2995731"),
            std::string::npos)
      << sink;
  // 1 of 1,000: Wilson's upper end (about 0.0057) is within the box's 0.05, shown.
  EXPECT_NE(distance.find("\"kind\":\"average\",\"outside_at_most\":0.05,\"shown\":true,\"runs_for_zero_event_demonstration\":59"),
            std::string::npos)
      << distance;
  EXPECT_NE(block("wingtip_clearance_ft").find("\"shown\":\"not shown by this sample size\""), std::string::npos);
}

// The summary's peaks-over-threshold tail: sink values at the exact quantiles of an exponential
// (mean 3 ft/s), so P(sink > 10 ft/s) is exp(-10/3) = 0.0357; the estimate recovers it inside its
// interval, and a flag (nose gear first, two levels) gets no tail but the reason.
TEST(CriteriaTest, SummaryGivesThePeaksOverThresholdTail) {
  Campaign c;
  c.name = "tail";
  c.runs = 1000;
  const landing::Criteria lim = CriteriaLimits();
  int sink_k = -1;
  for (int k = 0; k < landing::kCriteria; ++k) sink_k = std::string(lim[k].name) == "sink_rate_fps" ? k : sink_k;
  ASSERT_GE(sink_k, 0);
  ASSERT_EQ(lim[sink_k].max, 10.0);  // the exponential's truth below is for a 10 ft/s limit
  std::vector<RunRecord> done = Touchdowns(1000, [&](long i, int k) {
    return k == sink_k ? -3.0 * std::log((static_cast<double>(i) + 0.5) / 1000.0) : (i % 2 == 0 ? 0.0 : 1.0);
  });
  for (RunRecord& r : done) r.criterion_pass[sink_k] = r.criterion_value[sink_k] <= 10.0;
  const std::string json = CampaignSummaryJson(c, done, false, "");
  const std::size_t a = json.find("\"sink_rate_fps\":{\"unit\"");
  ASSERT_NE(a, std::string::npos);
  const std::size_t t = json.find("\"probability_outside\":", json.find("\"pot_tail\"", a));
  ASSERT_NE(t, std::string::npos);
  const double p = std::stod(json.substr(t + 22));
  const std::size_t iv = json.find("\"interval95\":[", t);
  const double lo = std::stod(json.substr(iv + 15)), hi = std::stod(json.substr(json.find(',', iv + 15) + 1));
  const double truth = std::exp(-10.0 / 3.0);
  EXPECT_NEAR(p, truth, 0.01);
  EXPECT_LE(lo, truth);
  EXPECT_GE(hi, truth);
  const std::size_t nose = json.find("\"nose_gear_first\":{\"unit\"");
  ASSERT_NE(nose, std::string::npos);
  const std::string nose_block = json.substr(nose, json.find("\"requirement\"", nose) - nose);
  EXPECT_NE(nose_block.find("\"pot_tail\":{\"why\":\"the values take fewer than 10 levels"), std::string::npos) << nose_block;
}

}  // namespace
