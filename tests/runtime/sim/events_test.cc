// SPDX-License-Identifier: MIT
// Scenario events fire on crossing (a condition already true when armed waits to become true
// again), times fire when reached, and `after` chains an event to a named earlier one.

#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "b720/run/runner.h"
#include "b720/scenario/scenario.h"

namespace {

using namespace b720::sim;

// Cruise at 20,000 ft, descending: a gentle nose-down elevator step in direct mode.
RunOutcome FlyWith(const std::string& events) {
  ScenarioError err;
  const auto sc = LoadScenarioText(R"(name: events
initial:
  trim: {altitude_ft: 20000, mach: 0.4}
simulation: {duration_s: 60, rate_hz: 50, output_rate_hz: 10}
inputs:
  - {channel: elevator_deg, shape: step, start_s: 1.0, amplitude: 0.5}
events:
)" + events,
                                   "events.yaml", &err);
  EXPECT_TRUE(sc) << err.Format();
  return sc ? Simulate(*sc, nullptr) : RunOutcome{};
}

double FirstTime(const RunOutcome& o, const std::string& what) {
  for (const auto& e : o.mode_events) {
    if (e.what == what) return e.t_s;
  }
  return -1.0;
}

TEST(EventsTest, AConditionTrueAtTheStartDoesNotFireThere) {
  // From 20,000 ft (descending): above 19,000 holds at t = 0 and is never crossed, so it does not
  // fire (the old fire-while-true rule fired it at t = 0); below 19,990 is crossed on the way down.
  const RunOutcome o = FlyWith("  - when: {altitude_above_ft: 19000}\n    do: [{flaps_deg: 10}]\n"
                               "  - when: {altitude_below_ft: 19990}\n    do: [{flaps_deg: 20}]\n");
  EXPECT_LT(FirstTime(o, "flaps 10"), 0.0);
  const double t20 = FirstTime(o, "flaps 20");
  EXPECT_GT(t20, 1.0);  // only once the descent has begun
}

TEST(EventsTest, AConditionTrueAtTheStartFiresWhenItIsCrossedAgain) {
  // Down from 20,000 ft (nose-down step), then up through it (nose-up step at 12 s): above
  // 19,990 ft holds at t = 0 but fires only on the climb back through it, near 22.5 s.
  ScenarioError err;
  const auto sc = LoadScenarioText(R"(name: climb_back
initial:
  trim: {altitude_ft: 20000, mach: 0.4}
simulation: {duration_s: 40, rate_hz: 50, output_rate_hz: 10}
inputs:
  - {channel: elevator_deg, shape: step, start_s: 1.0, amplitude: 0.5}
  - {channel: elevator_deg, shape: step, start_s: 12.0, amplitude: -1.5}
events:
  - when: {altitude_above_ft: 19990}
    do: [{flaps_deg: 10}]
)", "climb_back.yaml", &err);
  ASSERT_TRUE(sc) << err.Format();
  const RunOutcome o = Simulate(*sc, nullptr);
  const double t = FirstTime(o, "flaps 10");
  EXPECT_GT(t, 15.0);
  EXPECT_LT(t, 30.0);
}

TEST(EventsTest, AModeEngagedAtTheStartCountsAsACrossing) {
  // ALT HOLD selected at t = 0 engages at once; the mode_engaged event fires then, not never.
  ScenarioError err;
  const auto sc = LoadScenarioText(R"(name: mode_at_start
initial:
  trim: {altitude_ft: 5000, keas: 200, flaps_deg: 0}
simulation: {duration_s: 5, rate_hz: 50, output_rate_hz: 10, controls: cockpit}
events:
  - when: {t_s: 0}
    do: [{engage: [pitch, roll, yaw]}, {select: [localizer, alt_hold]}]
  - when: {mode_engaged: altitude_hold}
    do: [{flaps_deg: 10}]
)", "mode_at_start.yaml", &err);
  ASSERT_TRUE(sc) << err.Format();
  const RunOutcome o = Simulate(*sc, nullptr);
  EXPECT_NEAR(FirstTime(o, "flaps 10"), 0.0, 1e-9);
}

TEST(EventsTest, ATimeOfZeroFiresAtTheStart) {
  const RunOutcome o = FlyWith("  - when: {t_s: 0}\n    do: [{flaps_deg: 10}]\n");
  EXPECT_DOUBLE_EQ(FirstTime(o, "flaps 10"), 0.0);
}

TEST(EventsTest, AfterChainsWithADelay) {
  const RunOutcome o = FlyWith("  - name: first\n    when: {t_s: 5}\n    do: [{flaps_deg: 10}]\n"
                               "  - after: {event: first, delay_s: 3}\n    do: [{flaps_deg: 20}]\n"
                               "  - after: first\n    when: {altitude_above_ft: 19000}\n    do: [{flaps_deg: 30}]\n");
  EXPECT_NEAR(FirstTime(o, "flaps 10"), 5.0, 1e-9);
  EXPECT_NEAR(FirstTime(o, "flaps 20"), 8.0, 1e-9);
  EXPECT_LT(FirstTime(o, "flaps 30"), 0.0);  // armed while already above 19,000 ft: no crossing
}

TEST(EventsTest, AChainedEventWaitsForItsPredecessor) {
  // The predecessor never fires (its altitude is never reached), so neither does the follower.
  const RunOutcome o = FlyWith("  - name: never\n    when: {altitude_above_ft: 30000}\n    do: [{flaps_deg: 10}]\n"
                               "  - after: never\n    do: [{flaps_deg: 20}]\n");
  EXPECT_LT(FirstTime(o, "flaps 10"), 0.0);
  EXPECT_LT(FirstTime(o, "flaps 20"), 0.0);
}

TEST(EventsTest, AnEventAtTheFinalTimeFires) {
  // The run is 60 s: the last look at the events is at t = 60, after the last step.
  const RunOutcome o = FlyWith("  - name: late\n    when: {t_s: 50}\n    do: [{flaps_deg: 10}]\n"
                               "  - after: {event: late, delay_s: 10}\n    do: [{flaps_deg: 20}]\n"
                               "  - when: {t_s: 60}\n    do: [{flaps_deg: 30}]\n");
  EXPECT_EQ(o.status, RunStatus::kCompleted);
  EXPECT_NEAR(FirstTime(o, "flaps 10"), 50.0, 1e-9);
  EXPECT_NEAR(FirstTime(o, "flaps 20"), 60.0, 1e-9);
  EXPECT_NEAR(FirstTime(o, "flaps 30"), 60.0, 1e-9);
}

TEST(EventsTest, EventsDueTogetherActInTheScenariosOrder) {
  // Listed late-first: each fires at its own time, and the two due at 5 s act in the order listed
  // (the log keeps that order; the last action wins), whatever order they wait in.
  const RunOutcome o = FlyWith("  - when: {t_s: 9}\n    do: [{flaps_deg: 30}]\n"
                               "  - when: {t_s: 5}\n    do: [{flaps_deg: 20}]\n"
                               "  - when: {altitude_below_ft: 30000}\n    do: [{gear: down}]\n"  // true from the start: never crosses
                               "  - when: {t_s: 5}\n    do: [{flaps_deg: 10}]\n"
                               "  - when: {t_s: 0}\n    do: [{airbrake_deg: 5}]\n");
  std::vector<std::pair<double, std::string>> log;
  for (const auto& e : o.mode_events) log.emplace_back(e.t_s, e.what);
  const std::vector<std::pair<double, std::string>> want = {{0.0, "speed brakes 5"}, {5.0, "flaps 20"}, {5.0, "flaps 10"}, {9.0, "flaps 30"}};
  ASSERT_EQ(log.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_NEAR(log[i].first, want[i].first, 1e-9) << i;
    EXPECT_EQ(log[i].second, want[i].second) << i;
  }
}

TEST(EventsTest, FiftyThousandEventsThatNeverFire) {
  // At the cap (tables/common/run_limits.yaml scenario_events_max): events chained to one that
  // never fires (with and without a time of their own) and conditions never crossed, around one
  // that fires. Only the result is checked here; what pending events cost a step is measured by
  // the bench target (BM_StepWithPendingEvents).
  std::string events = "  - name: never\n    when: {altitude_above_ft: 30000}\n    do: [{flaps_deg: 40}]\n";
  for (int i = 2; i < 50000; ++i) {
    if (i % 100 == 0) events += "  - {when: {altitude_above_ft: 30000}, do: [{gear: down}]}\n";
    else if (i % 2 == 0) events += "  - {after: never, do: [{gear: down}]}\n";
    else events += "  - {after: never, when: {t_s: 20}, do: [{gear: down}]}\n";
  }
  events += "  - when: {t_s: 30}\n    do: [{flaps_deg: 10}]\n";
  ScenarioError err;
  const auto sc = LoadScenarioText("name: many\ninitial:\n  trim: {altitude_ft: 20000, mach: 0.4}\n"
                                   "simulation: {duration_s: 60, rate_hz: 50, output_rate_hz: 10}\nevents:\n" + events,
                                   "many.yaml", &err);
  ASSERT_TRUE(sc) << err.Format();
  ASSERT_EQ(sc->events.size(), 50000u);
  const RunOutcome o = Simulate(*sc, nullptr);
  EXPECT_EQ(o.status, RunStatus::kCompleted);
  ASSERT_EQ(o.mode_events.size(), 1u);
  EXPECT_EQ(o.mode_events[0].what, "flaps 10");
  EXPECT_NEAR(o.mode_events[0].t_s, 30.0, 1e-9);
}

}  // namespace
