// SPDX-License-Identifier: MIT
#pragma once

// The run at the ground: where the aircraft is against the runway each step, the first load on
// a gear, the main-gear touchdown (interpolated within the step), the landing's load, the
// airframe or a strut striking, and the rollout's record (excursion, stop, the airspeed floor).

#include <string>

#include "b720/model/environment.h"
#include "b720/run/crew.h"
#include "b720/run/run_state.h"
#include "b720/run/runner.h"
#include "b720/scenario/scenario.h"
#include "b720/state/state.h"

namespace b720::sim {

/// Where the aircraft is against the runway after a step.
struct GroundProximity {
  bool near_ground;       ///< an airframe point could reach the runway
  bool gear_down;
  bool wheels_can_touch;  ///< gear down and a wheel within reach (then `y` holds the full outputs)
};

/// The proximity at this step; the full outputs (gear loads and compressions) once a wheel can touch.
[[nodiscard]] GroundProximity Proximity(RunState* rs);

/// Notes the first load on any gear at t1 (and whether it was the nose's alone).
void NoteFirstContact(double t1, const GroundProximity& g, RunState* rs);

/// The main gear reached the runway between the last step and this one (the first time).
[[nodiscard]] bool MainGearTouched(const GroundProximity& g, const RunState& rs, const RunOutcome& out);

/// The touchdown within the step from t to t1: recorded (interpolated to zero gear height);
/// then the run ends there (simulation.stop: touchdown, the landing's load flown on, perhaps a
/// crash) or the crew rolls out.
void RecordTouchdown(double t, double t1, RunState* rs, Crew* crew, RunOutcome* out);

/// The airframe meeting the runway, or a strut driven beyond its stroke, ends the run (also in
/// the step of a touchdown: a tail strike there is a crash, the touchdown still recorded).
void CheckGroundStrike(double t1, const GroundProximity& g, RunState* rs, RunOutcome* out);

/// A rollout step's record: the landing's peak load, the largest offset, an excursion, the stop,
/// and the airspeed floor that ends a run still rolling.
void WatchRollout(double t1, const GroundProximity& g, RunState* rs, Crew* crew, RunOutcome* out);

/// The touchdown record from the state and outputs at the contact instant.
[[nodiscard]] Touchdown MakeTouchdown(const Scenario& sc, double t, const eom::StateVector& x, const eom::Outputs& y);

/// What ends a run in the ground at this state, or empty: an airframe point below the runway,
/// or (once a wheel can touch, `y` holding the full outputs) a strut beyond its stroke.
[[nodiscard]] std::string GroundStrike(const eom::StateVector& x, const eom::Outputs& y, const eom::Environment& env,
                                       const eom::ModelOptions& opt, bool gear_down, bool wheels_can_touch);

/// The total normal load of the three legs.
[[nodiscard]] inline double GearLoadLbf(const eom::Outputs& y) noexcept { return y.gear_load_lbf[0] + y.gear_load_lbf[1] + y.gear_load_lbf[2]; }

/// The landing window's watch beyond the loads, at one state of it (full outputs `y`): the
/// gear's side force and side-load ratio, the nacelles' and wingtips' clearance, the outboard
/// main gear's distance from the centreline (Touchdown's fields of that name).
void WatchLandingWindow(const Scenario& sc, const eom::StateVector& x, const eom::Outputs& y, Touchdown* td);

/// The landing's load found by flying on: the largest n_z (and gear load) over `window_s` from `x` with the
/// controls `u` held, or, given a `crew` (a copy, its rollout begun), with the crew acting on
/// each step from the time `t0_s` and the full outputs `y_now` at `x` as on a rollout (on a copy: the run's own state is untouched), and whether the aircraft
/// crashes within it (then `what` says how, at `x_crash`, `dt_s` after the start). Each state
/// flown is watched into `td` (WatchLandingWindow).
struct LookAhead {
  double peak_n_z;
  double peak_gear_load_lbf = 0.0;  ///< largest total normal load of the legs over the window
  std::string what;
  double dt_s = 0.0;
  eom::StateVector x_crash{};
  eom::Outputs y_crash{};
};
[[nodiscard]] LookAhead FlyOn(const Scenario& sc, const eom::Environment& env, const eom::Controls& u, const eom::StateVector& x,
                              double n_z_now, double window_s, Touchdown* td, Crew* crew = nullptr, const eom::Outputs* y_now = nullptr, double t0_s = 0.0);

}  // namespace b720::sim
