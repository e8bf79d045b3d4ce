// SPDX-License-Identifier: MIT
#pragma once

// A person in the loop of a run (b720 fly): a pilot's cockpit controls, the autopilot panel's
// actions and an instructor's weather, handed to the run before each step, and the state handed
// back after it. The run stays the batch run: the same crew, autopilot, events and judgement;
// the link only adds inputs, through the cockpit-controls path (column, wheel and pedals into
// the linkages, tabs and control forces), never straight to the surfaces.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "b720/autopilot/autopilot.h"
#include "b720/environment/turbulence.h"
#include "b720/state/state.h"
#include "b720/run/row.h"
#include "b720/scenario/scenario.h"

namespace b720::sim {

/// What changed since the last step. Empty optionals leave a control where it is. The vectors
/// keep their capacity: clearing them allocates nothing.
struct LiveChanges {
  std::optional<double> column_in, wheel_deg, pedal_in;
  std::optional<std::array<double, 4>> throttle;
  std::optional<double> flaps_deg, gear, airbrake_deg;
  /// The pilot's stabilizer trim switch: -1 nose down, 0 off, +1 nose up (held; elevator.yaml's
  /// trim rate). Not optional: the switch has a position every step.
  int stab_trim = 0;
  /// A trim wheel's position (FlightGear's), the stabilizer command it sets; its moves are logged
  /// at most once a live_log_interval, with how many were not.
  std::optional<double> stabilizer_deg;
  /// Panel and instructor actions (engage, select, go_around, engine_fail...), applied as
  /// scenario events' actions are.
  std::vector<EventAction> actions;
  /// An instructor's new weather: the mean wind at the aircraft and above (its shear profile
  /// kept), the temperature, the turbulence (restarted from its seed).
  struct Weather {
    double wind_from_deg = 0.0, wind_speed_kt = 0.0, isa_deviation_degC = 0.0;
    environment::TurbulenceSpec turbulence;
  };
  std::optional<Weather> weather;
  /// Lines for the run's log (an input gone stale, back again, a refused packet).
  std::vector<std::string> notes;
  void Clear() {
    column_in.reset();
    wheel_deg.reset();
    pedal_in.reset();
    throttle.reset();
    flaps_deg.reset();
    gear.reset();
    airbrake_deg.reset();
    stabilizer_deg.reset();
    actions.clear();
    weather.reset();
    notes.clear();
  }
};

/// What the run says back about the live inputs: each action's refusal ("" when taken), in
/// the order of LiveChanges::actions.
struct LiveReply {
  std::vector<std::string> refusals;
};

class LiveLink {
 public:
  virtual ~LiveLink() = default;
  /// Before the step at t (on the run's thread): fill `c` (cleared by the run first).
  virtual void BeforeStep(double t, LiveChanges* c) = 0;
  /// The refusals of the actions just applied.
  virtual void Replied(const LiveReply& r) = 0;
  /// After the step to t: the new state and its derivative in the run's environment (the link
  /// paces the run and streams it). `log` is the run's event log so far. Returning false ends the
  /// run after this step (reset, quit).
  virtual bool AfterStep(double t, const eom::StateVector& x, const eom::StateVector& xdot, const eom::Controls& u, const eom::Outputs& y,
                         const RowExtras& e, const autopilot::Autopilot& ap, const std::vector<autopilot::ModeEvent>& log) = 0;
};

}  // namespace b720::sim
