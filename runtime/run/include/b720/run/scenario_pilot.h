// SPDX-License-Identifier: MIT
#pragma once

// The scenario pilot's standing orders, flown each step before touchdown: the planned descent
// (through the autopilot's pitch command), the decision height (continue or go around), the
// crosswind decrab below its height, and the rudder after an engine failure. The pilot acts on
// the crew's shared state (crew_state.h); every action is logged as the pilot's.

#include <cmath>

#include "b720/autopilot/autopilot.h"
#include "b720/core/rigid_body.h"
#include "b720/ils/ils.h"
#include "b720/run/crew_state.h"
#include "b720/run/pilot_aid.h"
#include "b720/scenario/scenario.h"
#include "b720/state/state.h"

namespace b720::sim {

/// A scenario speed as the pilot flies it at the run's weight (pilot.speeds_at_weight_lbf).
[[nodiscard]] double SpeedFor(const Scenario& sc, double keas) noexcept;

class ScenarioPilot {
 public:
  explicit ScenarioPilot(const Scenario& sc) : sc_(sc) {}

  /// The standing orders at step t: the planned descent, the decision height, the decrab and
  /// the engine-out rudder. `s` is what the autopilot senses, `v_ned` the ground velocity.
  void Fly(double t, double dt, const eom::StateVector& x, const eom::Outputs& y, const ils::IlsSignals& il,
           const autopilot::Sensors& s, const eom::Vec3& v_ned, CrewState* crew);

  /// The go-around: the decrab let go (roll and yaw back to the autopilot), the autopilot's
  /// go-around (which may refuse), then go-around thrust at the pilot's throttle rate.
  void GoAround(double t, const autopilot::Sensors& s, CrewState* crew);
  /// pilot.retard: speed hold off, throttles to idle at the rate that reaches it at the contact.
  void Retard(double t, const autopilot::Sensors& s, CrewState* crew);

  /// An event's planned descent (`a`: down to a.value ft at a.value2 ft from the threshold) from
  /// here (height `h_ft`, `range_ft` to the threshold), ALT HOLD deselected; logged, or the
  /// refusal logged when the pitch channel is not engaged.
  void StartDescent(const EventAction& a, double h_ft, double range_ft, const autopilot::Sensors& s, CrewState* crew);

  /// An engine failed at t_s: with cockpit controls, pilot.engine_out_rudder and the aircraft in
  /// the air, the pilot starts centring the slip after the reaction time. Returns whether.
  bool EngineFailed(double t_s, const eom::Controls& base);

  /// The main gear is on the runway: the rollout crew takes over (descent, engine-out rudder and
  /// decrab end; a decrab's wheel is centred).
  void HandOver(CrewState* crew);

  bool descending() const { return descent_.active(); }
  bool decrabbing() const { return decrabbing_; }
  bool engine_out_active() const { return engine_out_.active(); }
  bool decided() const { return decided_; }

 private:
  const Scenario& sc_;
  PilotDescent descent_;
  PilotEngineOut engine_out_;
  bool on_ground_ = false;
  bool decided_ = false, decrabbing_ = false, decrabbed_ = false, retarded_ = false;
  bool escape_thrust_ = false;  ///< the wind-shear escape's full thrust set
  double decrab_pedal0_in_ = 0.0;
  double h_gear_prev_ = NAN;  ///< radio height (the sensed main-gear height) at the last step (NaN before the first: nothing crossed)
};

}  // namespace b720::sim
