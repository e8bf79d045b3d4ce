// SPDX-License-Identifier: MIT
#pragma once

// The scenario's event scheduler: which events fire at each step, at O(events that can fire
// now). Timed events wait on a time-ordered queue; only the armed, unfired conditions are looked
// at. It decides, the crew acts (crew.h applies a fired event's actions between two calls of
// Next, so a later event of the same step sees what an earlier one did to the autopilot).

#include <functional>
#include <queue>
#include <vector>

#include "b720/autopilot/autopilot.h"
#include "b720/ils/ils.h"
#include "b720/scenario/scenario.h"
#include "b720/state/state.h"

namespace b720::sim {

class EventScheduler {
 public:
  /// Arms the events that follow none at t = 0; the others wait for the one they follow.
  explicit EventScheduler(const std::vector<ScenarioEvent>& events);

  /// What a condition looks at: the state, the ILS signals, the autopilot's modes (read live:
  /// an action fired earlier in the step has changed them) and the main gear's true height above
  /// the runway (height_below_ft; not the radio altimeter's reading).
  struct Look {
    const eom::StateVector& x;
    const ils::IlsSignals& il;
    const autopilot::Autopilot& ap;
    double h_gear_ft;
  };

  /// Starts the events of step t: the timed ones due by t and the conditions armed by t join the
  /// watched conditions as this step's candidates.
  void Begin(double t);
  /// The next event of the step (in the scenario's order, the order its actions apply in) that
  /// fires, or -1 when none is left. Each fires as the scenario reference says: a time when
  /// t >= t_s, a condition on crossing (seen false, then true, once armed), an `after` event
  /// armed when the one it follows fires (plus delay_s; with no `when` it fires at arming,
  /// within the same step when that is now).
  [[nodiscard]] int Next(const Look& look);

  /// After initial.disturbance moved the aircraft at t = 0: the crossing conditions' first look
  /// is taken again at the state the run flies from.
  void Relook(double t, const Look& look);

  [[nodiscard]] bool fired(int i) const { return fired_[i]; }
  /// Whether condition `c` holds at step t.
  [[nodiscard]] static bool Holds(const EventCondition& c, double t, const Look& look) noexcept;

 private:
  static bool Timed(const ScenarioEvent& ev) { return !ev.has_when || ev.when.kind == EventCondition::kTime; }
  /// Arms event i from t_armed_s: a timed one (t_s, or none: at arming) is due at the later of
  /// its time and its arming; a condition is watched from its arming. When that is already the
  /// step `t_now` (>= 0), it joins this step's candidates instead of a queue.
  void Arm(int i, double t_armed_s, double t_now);
  void Watch(int i);

  const std::vector<ScenarioEvent>& events_;
  std::vector<bool> fired_;
  std::vector<int> was_;  ///< the condition at the last look: -1 not yet looked at, 0 false, 1 true
  std::vector<std::vector<int>> followers_;  ///< the `after` events of each event
  struct At {
    double t_s;
    int index;
    bool operator>(const At& o) const { return t_s != o.t_s ? t_s > o.t_s : index > o.index; }
  };
  std::priority_queue<At, std::vector<At>, std::greater<At>> due_;     ///< armed timed events, by due time
  std::priority_queue<At, std::vector<At>, std::greater<At>> arming_;  ///< conditions armed later, by arming time
  std::vector<int> watched_;                                           ///< armed, unfired conditions, in scenario order
  std::priority_queue<int, std::vector<int>, std::greater<int>> candidates_;  ///< this step's, in scenario order
  double t_ = 0.0;               ///< the step Begin started
  bool watched_fired_ = false;  ///< a watched condition fired this step (watched_ loses it at the end)
};

}  // namespace b720::sim
