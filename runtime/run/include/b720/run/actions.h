// SPDX-License-Identifier: MIT
#pragma once

// What the crew does for one action: a scenario event's (engage, select, flaps, throttle, speed,
// engine_fail, go_around, descent...) and the live link's (b720 fly): the cockpit controls a
// person moves, held to their travel, and the panel's actions, applied as events' are, each
// refusal returned. The names were resolved at load (scenario/event_names.h): nothing here
// looks a name up.

#include <string>

#include "b720/autopilot/autopilot.h"
#include "b720/ils/ils.h"
#include "b720/run/crew_state.h"
#include "b720/run/live_link.h"
#include "b720/run/scenario_pilot.h"
#include "b720/scenario/scenario.h"
#include "b720/state/state.h"

namespace b720::sim {

/// Applies a scenario event's action `a` at the sensed state `s` (state `x`, ILS `il`), logged
/// as the crew's (the autopilot logs its own engagements and selections).
void ApplyAction(const EventAction& a, const autopilot::Sensors& s, const eom::StateVector& x, const ils::IlsSignals& il, CrewState* crew,
                 ScenarioPilot* pilot);

/// A person's cockpit inputs before the step at t (b720 fly): column, wheel, pedals and
/// throttles held to their travel (the throttles taken by hand end the speed hold), flaps,
/// gear, speed brakes, the stabilizer trim switch over dt, and the link's notes.
void ApplyLiveControls(double t, double dt, const LiveChanges& c, CrewState* crew);

/// A panel action at t: "" when taken, else the refusal (also logged as the panel's).
[[nodiscard]] std::string ApplyLiveAction(double t, const EventAction& a, const autopilot::Sensors& s, const eom::StateVector& x,
                                          const ils::IlsSignals& il, CrewState* crew, ScenarioPilot* pilot);

}  // namespace b720::sim
