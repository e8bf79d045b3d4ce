// SPDX-License-Identifier: MIT
// The event scheduler on hand-built events and synthetic states (no trim, no integration): times
// fire when reached, conditions on crossing, `after` arms a follower, the step's events come in
// the scenario's order, a mode engaged at the start counts as a crossing, and the relook.

#include "b720/run/events.h"

#include <vector>

#include <gtest/gtest.h>

#include "b720/autopilot/autopilot.h"
#include "b720/ils/ils.h"
#include "b720/scenario/scenario.h"
#include "b720/state/state.h"

namespace {

using namespace b720;
using namespace b720::sim;
using eom::kAltitudeFt;

ScenarioEvent AtTime(double t_s) {
  ScenarioEvent ev;
  ev.when = {EventCondition::kTime, t_s};
  return ev;
}

ScenarioEvent When(EventCondition::Kind kind, double value) {
  ScenarioEvent ev;
  ev.when = {kind, value};
  return ev;
}

ScenarioEvent WhenMode(EngagedMode mode) {
  ScenarioEvent ev;
  ev.when.kind = EventCondition::kModeEngaged;
  ev.when.mode = mode;
  return ev;
}

/// A follower of event `index`: with no `when` of its own it fires `delay_s` after it.
ScenarioEvent After(int index, double delay_s, std::optional<ScenarioEvent> with_when = std::nullopt) {
  ScenarioEvent ev = with_when ? *with_when : ScenarioEvent{};
  ev.after = index;
  ev.after_delay_s = delay_s;
  ev.has_when = with_when.has_value();
  return ev;
}

/// A synthetic world a condition looks at: the altitude, the ILS, an autopilot, the main gear's height.
struct World {
  eom::StateVector x{};
  ils::IlsSignals il{};
  autopilot::Autopilot ap;
  double h_gear_ft = 0.0;
  EventScheduler::Look look() const { return {x, il, ap, h_gear_ft}; }
};

/// The events that fire at step t, in the order the scheduler hands them out.
std::vector<int> StepAt(EventScheduler* s, double t, const World& w) {
  s->Begin(t);
  std::vector<int> fired;
  for (int i = s->Next(w.look()); i >= 0; i = s->Next(w.look())) fired.push_back(i);
  return fired;
}

using Fired = std::vector<int>;

TEST(EventSchedulerTest, ATimeFiresWhenReachedAndOnce) {
  const std::vector<ScenarioEvent> events = {AtTime(0.5)};
  EventScheduler s(events);
  World w;
  EXPECT_EQ(StepAt(&s, 0.0, w), Fired{});
  EXPECT_EQ(StepAt(&s, 0.49, w), Fired{});
  EXPECT_EQ(StepAt(&s, 0.5 - 1e-12, w), Fired{0});  // within the step tolerance
  EXPECT_TRUE(s.fired(0));
  EXPECT_EQ(StepAt(&s, 0.6, w), Fired{});
}

TEST(EventSchedulerTest, ATimeOfZeroFiresAtTheStart) {
  const std::vector<ScenarioEvent> events = {AtTime(0.0)};
  EventScheduler s(events);
  World w;
  EXPECT_EQ(StepAt(&s, 0.0, w), Fired{0});
}

TEST(EventSchedulerTest, AConditionFiresOnCrossingNotWhileTrue) {
  // Below 1,000 ft already at the first look: it waits until it has been false.
  const std::vector<ScenarioEvent> events = {When(EventCondition::kAltitudeBelow, 1000.0)};
  EventScheduler s(events);
  World w;
  w.x[kAltitudeFt] = 900.0;
  EXPECT_EQ(StepAt(&s, 0.0, w), Fired{});
  EXPECT_EQ(StepAt(&s, 0.1, w), Fired{});
  w.x[kAltitudeFt] = 1100.0;
  EXPECT_EQ(StepAt(&s, 0.2, w), Fired{});
  w.x[kAltitudeFt] = 999.0;
  EXPECT_EQ(StepAt(&s, 0.3, w), Fired{0});
  w.x[kAltitudeFt] = 1100.0;
  EXPECT_EQ(StepAt(&s, 0.4, w), Fired{});
  w.x[kAltitudeFt] = 900.0;
  EXPECT_EQ(StepAt(&s, 0.5, w), Fired{});  // one-shot
}

TEST(EventSchedulerTest, HeightBelowLooksAtTheMainGearNotTheCgAltitude) {
  // A runway at 5,000 ft: the cg altitude stays far above 30 ft; the gear's height crosses it.
  const std::vector<ScenarioEvent> events = {When(EventCondition::kHeightBelow, 30.0)};
  EventScheduler s(events);
  World w;
  w.x[kAltitudeFt] = 5045.0;
  w.h_gear_ft = 33.0;
  EXPECT_EQ(StepAt(&s, 0.0, w), Fired{});
  w.x[kAltitudeFt] = 5043.0;
  w.h_gear_ft = 30.0;  // not below yet
  EXPECT_EQ(StepAt(&s, 0.1, w), Fired{});
  w.x[kAltitudeFt] = 5042.9;
  w.h_gear_ft = 29.9;
  EXPECT_EQ(StepAt(&s, 0.2, w), Fired{0});
  // The cg altitude alone (below 30 ft above sea level, gear high) does not make it fire again or first.
  EventScheduler t(events);
  World v;
  v.h_gear_ft = 100.0;
  v.x[kAltitudeFt] = 100.0;
  EXPECT_EQ(StepAt(&t, 0.0, v), Fired{});
  v.x[kAltitudeFt] = 20.0;
  EXPECT_EQ(StepAt(&t, 0.1, v), Fired{});
}

TEST(EventSchedulerTest, RangeAndMarkerConditions) {
  const std::vector<ScenarioEvent> events = {When(EventCondition::kRangeBelow, 5000.0), [] {
                                               ScenarioEvent ev;
                                               ev.when.kind = EventCondition::kMarker;
                                               ev.when.marker = ils::Marker::kMiddle;
                                               return ev;
                                             }()};
  EventScheduler s(events);
  World w;
  w.il.along_ft = -6000.0;  // 6,000 ft before the threshold
  w.il.last_marker_passed = ils::Marker::kOuter;
  EXPECT_EQ(StepAt(&s, 0.0, w), Fired{});
  w.il.along_ft = -4000.0;
  EXPECT_EQ(StepAt(&s, 0.1, w), Fired{0});
  w.il.last_marker_passed = ils::Marker::kInner;  // past the middle marker counts
  EXPECT_EQ(StepAt(&s, 0.2, w), Fired{1});
}

TEST(EventSchedulerTest, EventsDueTogetherFireInTheScenariosOrder) {
  // Listed late-first; the two due at 5 s come out in the order listed, whatever order they wait in.
  const std::vector<ScenarioEvent> events = {AtTime(9.0), AtTime(5.0), When(EventCondition::kAltitudeBelow, 30000.0), AtTime(5.0),
                                             AtTime(0.0)};
  EventScheduler s(events);
  World w;
  w.x[kAltitudeFt] = 20000.0;  // below 30,000 ft from the start: never crosses
  EXPECT_EQ(StepAt(&s, 0.0, w), Fired{4});
  EXPECT_EQ(StepAt(&s, 4.0, w), Fired{});
  EXPECT_EQ(StepAt(&s, 5.0, w), (Fired{1, 3}));
  EXPECT_EQ(StepAt(&s, 9.0, w), Fired{0});
}

TEST(EventSchedulerTest, AfterArmsTheFollowerWithItsDelay) {
  World w;
  w.x[kAltitudeFt] = 20000.0;
  const std::vector<ScenarioEvent> events = {AtTime(5.0), After(0, 3.0), After(0, 0.0), After(0, 0.0, When(EventCondition::kAltitudeAbove, 19000.0))};
  EventScheduler s(events);
  EXPECT_EQ(StepAt(&s, 0.0, w), Fired{});
  // The follower with no delay fires within the step of the one it follows, after it.
  EXPECT_EQ(StepAt(&s, 5.0, w), (Fired{0, 2}));
  EXPECT_EQ(StepAt(&s, 7.99, w), Fired{});
  EXPECT_EQ(StepAt(&s, 8.0, w), Fired{1});
  // Armed at 5 s while already above 19,000 ft: it needs a crossing.
  EXPECT_EQ(StepAt(&s, 9.0, w), Fired{});
  w.x[kAltitudeFt] = 18000.0;
  EXPECT_EQ(StepAt(&s, 10.0, w), Fired{});
  w.x[kAltitudeFt] = 19500.0;
  EXPECT_EQ(StepAt(&s, 11.0, w), Fired{3});
}

TEST(EventSchedulerTest, AFollowerWaitsForItsPredecessor) {
  World w;
  w.x[kAltitudeFt] = 20000.0;
  const std::vector<ScenarioEvent> events = {When(EventCondition::kAltitudeAbove, 30000.0), After(0, 0.0), After(0, 0.0, AtTime(2.0))};
  EventScheduler s(events);
  for (double t = 0.0; t < 10.0; t += 1.0) EXPECT_EQ(StepAt(&s, t, w), Fired{}) << t;
  w.x[kAltitudeFt] = 30001.0;
  // The predecessor crosses at 10 s; the timed follower's 2 s has passed: due at its arming.
  EXPECT_EQ(StepAt(&s, 10.0, w), (Fired{0, 1, 2}));
}

TEST(EventSchedulerTest, AModeConditionSeesTheAutopilotAsTheStepsActionsLeaveIt) {
  // No mode is engaged before the run: one engaged at the first look has crossed. The look reads
  // the autopilot live, so an action of an earlier event in the same step counts.
  const std::vector<ScenarioEvent> events = {AtTime(0.0), WhenMode(EngagedMode::kGoAround), WhenMode(EngagedMode::kAltitudeHold)};
  EventScheduler s(events);
  World w;
  s.Begin(0.0);
  ASSERT_EQ(s.Next(w.look()), 0);
  const autopilot::Sensors sensed{};
  w.ap.Engage(true, true, true, sensed);  // event 0's actions: engage, go around
  ASSERT_EQ(w.ap.GoAround(sensed), "");
  EXPECT_EQ(s.Next(w.look()), 1);
  EXPECT_EQ(s.Next(w.look()), -1);
  EXPECT_EQ(StepAt(&s, 0.1, w), Fired{});
}

TEST(EventSchedulerTest, HoldsEachModeFromTheAutopilotsModes) {
  World w;
  const autopilot::Sensors sensed{};
  EventCondition c{EventCondition::kModeEngaged};
  for (const EngagedMode m : {EngagedMode::kLocalizer, EngagedMode::kAltitudeHold, EngagedMode::kGlideslope, EngagedMode::kFlare, EngagedMode::kGoAround}) {
    c.mode = m;
    EXPECT_FALSE(EventScheduler::Holds(c, 0.0, w.look()));
  }
  w.ap.Engage(true, true, true, sensed);
  ASSERT_EQ(w.ap.Select(autopilot::Selector::kManual, true, sensed), "");  // ALT HOLD alone is no row of Table 23
  ASSERT_EQ(w.ap.Select(autopilot::Selector::kAltHold, true, sensed), "");
  c.mode = EngagedMode::kAltitudeHold;
  EXPECT_TRUE(EventScheduler::Holds(c, 0.0, w.look()));
  c.mode = EngagedMode::kGlideslope;
  EXPECT_FALSE(EventScheduler::Holds(c, 0.0, w.look()));
}

TEST(EventSchedulerTest, RelookTakesTheFirstLookAgainAfterTheDisturbance) {
  // At t = 0 above 1,000 ft (false), then initial.disturbance puts the aircraft below it: the
  // relook sees it true, so staying below is no crossing.
  const std::vector<ScenarioEvent> events = {When(EventCondition::kAltitudeBelow, 1000.0), When(EventCondition::kAltitudeBelow, 1000.0)};
  EventScheduler with_relook(events), without(events);
  World w;
  w.x[kAltitudeFt] = 1100.0;
  EXPECT_EQ(StepAt(&with_relook, 0.0, w), Fired{});
  EXPECT_EQ(StepAt(&without, 0.0, w), Fired{});
  w.x[kAltitudeFt] = 900.0;
  with_relook.Relook(0.0, w.look());
  EXPECT_EQ(StepAt(&with_relook, 0.01, w), Fired{});
  EXPECT_EQ(StepAt(&without, 0.01, w), (Fired{0, 1}));
}

TEST(EventSchedulerTest, ManyEventsThatNeverFire) {
  // Followers of an event that never fires and conditions never crossed, around one that fires.
  std::vector<ScenarioEvent> events = {When(EventCondition::kAltitudeAbove, 30000.0)};
  for (int i = 1; i < 5000; ++i) events.push_back(i % 3 == 0 ? When(EventCondition::kAltitudeAbove, 30000.0) : After(0, 0.0, AtTime(2.0)));
  events.push_back(AtTime(3.0));
  EventScheduler s(events);
  World w;
  w.x[kAltitudeFt] = 20000.0;
  for (int k = 0; k <= 500; ++k) {
    const Fired f = StepAt(&s, k * 0.01, w);
    EXPECT_EQ(f, k == 300 ? Fired{5000} : Fired{}) << k;
  }
}

}  // namespace
