// SPDX-License-Identifier: MIT
#include "b720/run/events.h"

#include <algorithm>
#include <cmath>

namespace b720::sim {

using namespace b720::eom;

EventScheduler::EventScheduler(const std::vector<ScenarioEvent>& events)
    : events_(events), fired_(events.size(), false), was_(events.size(), -1), followers_(events.size()) {
  for (std::size_t i = 0; i < events.size(); ++i) {
    const bool armed = events[i].after < 0;
    // No mode is engaged before the run starts: one that engages at t = 0 has crossed.
    if (armed && events[i].has_when && events[i].when.kind == EventCondition::kModeEngaged) was_[i] = 0;
    if (armed) Arm(static_cast<int>(i), 0.0, -1.0);
    else followers_[events[i].after].push_back(static_cast<int>(i));
  }
}

void EventScheduler::Arm(int i, double t_armed_s, double t_now) {
  const ScenarioEvent& ev = events_[i];
  const bool timed = Timed(ev);
  const double at = timed && ev.has_when ? std::fmax(t_armed_s, ev.when.value) : t_armed_s;
  if (t_now >= 0.0 && t_now >= at - 1e-9) {
    if (!timed) Watch(i);
    candidates_.push(i);
  } else if (timed) {
    due_.push({at, i});
  } else if (t_armed_s <= 0.0) {
    Watch(i);  // armed at the start: watched from the first step
  } else {
    arming_.push({at, i});
  }
}

void EventScheduler::Watch(int i) { watched_.insert(std::lower_bound(watched_.begin(), watched_.end(), i), i); }

void EventScheduler::Begin(double t) {
  t_ = t;
  while (!due_.empty() && t >= due_.top().t_s - 1e-9) {
    candidates_.push(due_.top().index);
    due_.pop();
  }
  while (!arming_.empty() && t >= arming_.top().t_s - 1e-9) {
    Watch(arming_.top().index);
    arming_.pop();
  }
  for (const int i : watched_) candidates_.push(i);
  watched_fired_ = false;
}

int EventScheduler::Next(const Look& look) {
  while (!candidates_.empty()) {
    const int i = candidates_.top();
    candidates_.pop();
    const ScenarioEvent& ev = events_[i];
    if (!Timed(ev)) {
      // On crossing: true now, and seen false since the event was armed.
      const bool now = Holds(ev.when, t_, look);
      const bool fire = now && was_[i] == 0;
      was_[i] = now ? 1 : 0;
      if (!fire) continue;
      watched_fired_ = true;
    }
    fired_[i] = true;
    // Arming reads no state: the followers join the queues before i's actions apply, and are
    // looked at (when due now) only after them, as candidates after i.
    for (const int j : followers_[i]) Arm(j, t_ + events_[j].after_delay_s, t_);
    return i;
  }
  if (watched_fired_) std::erase_if(watched_, [&](int i) { return fired_[i]; });
  watched_fired_ = false;
  return -1;
}

void EventScheduler::Relook(double t, const Look& look) {
  for (const int i : watched_) {  // the armed, unfired conditions (a later-armed one has had no look yet)
    const ScenarioEvent& ev = events_[i];
    if (ev.when.kind == EventCondition::kModeEngaged) continue;
    if (was_[i] != -1) was_[i] = Holds(ev.when, t, look) ? 1 : 0;
  }
}

bool EventScheduler::Holds(const EventCondition& c, double t, const Look& look) noexcept {
  const StateVector& x = look.x;
  switch (c.kind) {
    case EventCondition::kTime: return t >= c.value - 1e-9;
    case EventCondition::kAltitudeBelow: return x[kAltitudeFt] < c.value;
    case EventCondition::kAltitudeAbove: return x[kAltitudeFt] > c.value;
    case EventCondition::kHeightBelow: return look.h_gear_ft < c.value;
    case EventCondition::kRangeBelow: return -look.il.along_ft < c.value;
    case EventCondition::kMarker: return static_cast<int>(look.il.last_marker_passed) >= static_cast<int>(c.marker);
    case EventCondition::kModeEngaged:
      switch (c.mode) {
        case EngagedMode::kLocalizer: return look.ap.roll_mode() == autopilot::RollMode::kLocalizer;
        case EngagedMode::kAltitudeHold: return look.ap.pitch_mode() == autopilot::PitchMode::kAltitudeHold;
        case EngagedMode::kGlideslope: return look.ap.pitch_mode() == autopilot::PitchMode::kGlideslope;
        case EngagedMode::kFlare: return look.ap.pitch_mode() == autopilot::PitchMode::kFlare;
        case EngagedMode::kGoAround: return look.ap.pitch_mode() == autopilot::PitchMode::kGoAround;
      }
      return false;
  }
  return false;
}

}  // namespace b720::sim
