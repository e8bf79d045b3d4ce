// SPDX-License-Identifier: MIT
#pragma once

// What the crew's parts share during a run: the base controls (the initial settings as events,
// the pilot and the rollout crew change them), the autopilot, the scenario pilot's speed hold
// and throttle ramp, and the log of what the crew did. Each part (events.h, scenario_pilot.h,
// rollout_crew.h, actions.h) reads and writes it explicitly; crew.h composes them.

#include <string>
#include <utility>
#include <vector>

#include "b720/autopilot/autopilot.h"
#include "b720/core/rigid_body.h"
#include "b720/ils/ils.h"
#include "b720/run/pilot_aid.h"
#include "b720/scenario/scenario.h"
#include "b720/state/state.h"

namespace b720::sim {

struct CrewState {
  explicit CrewState(const Scenario& scenario) : sc(scenario), base(scenario.u0) {}

  const Scenario& sc;
  eom::Controls base;            ///< the controls before the scheduled inputs are added
  autopilot::Autopilot ap;
  PilotSpeedHold speed_hold;     ///< the scenario pilot on the throttles
  double throttle_target = -1.0;  ///< throttles moving there at the pilot's rate (go-around), or < 0
  double throttle_rate_per_s = -1.0;  ///< the rate they move there at (the retard's), or < 0: the pilot's fastest
  std::vector<autopilot::ModeEvent> log;  ///< what the crew did (the autopilot keeps its own)
  double trim_wheel_note_t_s = -1e300;    ///< when a live trim wheel's move was last logged
  long trim_wheel_moves_unlogged = 0;      ///< its moves since, not logged

  void Note(double t_s, std::string what) { log.push_back(autopilot::ModeEvent{t_s, std::move(what)}); }
  bool any_channel_engaged() const { return ap.pitch_engaged() || ap.roll_engaged() || ap.yaw_engaged(); }
};

/// Velocity over the ground, north-east-down: the air-relative velocity plus the mean wind.
[[nodiscard]] eom::Vec3 GroundVelocity(const eom::StateVector& x, const eom::Outputs& y) noexcept;

/// What the autopilot senses at state `x` (outputs `y`, ILS `il` and radio height `h_radio_ft` as
/// the receivers give them, ground velocity `v_ned`), the track error against the runway's heading.
[[nodiscard]] autopilot::Sensors Sense(const ils::Runway& runway, double t_s, const eom::StateVector& x, const eom::Outputs& y,
                                       const ils::IlsSignals& il, double h_radio_ft, const eom::Vec3& v_ned) noexcept;

}  // namespace b720::sim
