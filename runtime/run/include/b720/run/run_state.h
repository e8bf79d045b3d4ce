// SPDX-License-Identifier: MIT
#pragma once

// What a run carries from step to step, in one struct (RunState), and the phases of a step
// that read and write it: the disturbance held over the step, the integration, the samples
// (the sensed outputs every step; the full outputs, a fifth model evaluation, only where a phase
// needs them), the non-finite guard, the envelope and the model's domain, a row's extras.
// contact.h holds the phases at the ground, live_exchange.h the live link's; runner.cc's
// Simulate is the loop that calls them in order.

#include <array>
#include <cmath>

#include "b720/environment/gust.h"
#include "b720/environment/turbulence.h"
#include "b720/ils/ils.h"
#include "b720/model/environment.h"
#include "b720/run/crew.h"
#include "b720/run/envelope.h"
#include "b720/run/row.h"
#include "b720/run/stall_warning.h"
#include "b720/run/runner.h"
#include "b720/scenario/scenario.h"
#include "b720/state/state.h"

namespace b720::sim {

/// Turbulence and discrete gusts for the step about to be flown, held over it (the
/// integrator's stages see one value: the discrete noise is white at the step).
class StepDisturbance {
 public:
  StepDisturbance(const Scenario& sc, double dt_s);
  /// This step's disturbance from (t, x) into env->disturbance (nothing when there is none).
  void Update(double t, const eom::StateVector& x, eom::Environment* env);
  /// An instructor's new turbulence: the filters restart from its seed.
  void Restart(const environment::TurbulenceSpec& spec);
  /// Flown through the air over a step (a gust's penetration).
  void Advance(double ft) { air_distance_ft_ += ft; }

  const environment::TurbulenceSpec& spec() const { return spec_; }
  const std::array<double, 6>& turbulence() const { return turb_; }  ///< u, v, w ft/s; p, q, r rad/s
  const std::array<double, 3>& gust() const { return gust_; }        ///< u, v, w ft/s

 private:
  double dt_s_;
  environment::GustSet gusts_;
  environment::TurbulenceSpec spec_;  ///< an instructor may change it in flight
  environment::DrydenTurbulence dryden_;
  double air_distance_ft_ = 0.0;  ///< flown through the air since t = 0
  std::array<double, 6> turb_{};
  std::array<double, 3> gust_{};
};

/// Where the contact bookkeeping stands: the first load on any gear, before the touchdown.
struct ContactState {
  double t_first_contact_s = NAN;
  bool nose_first = false;  ///< the first load was the nose gear's alone
};

struct RunState {
  explicit RunState(const Scenario& scenario);

  const Scenario& sc;
  double dt_s;
  long n_steps, out_every;
  /// The load factor needs the aerodynamic forces: the domain checks it every
  /// domain_load_check_interval (and whenever the full outputs exist anyway), on the same
  /// steps whether or not a CSV is written.
  long load_every;
  /// Within this reach of the runway (squared, from the geometry) a wheel or the airframe can touch it.
  double near_ground_reach2_ft2;
  /// Without timed inputs the controls are constant over a step: worked out once per step
  /// (u_step) rather than at each of the integrator's stages.
  bool timed_inputs;
  eom::Environment env;  ///< the scenario's, with each step's disturbance and a live weather change
  StepDisturbance disturbance;
  eom::StateVector x, x_prev;  ///< now, and at the last step
  eom::Controls u{}, u_step{};
  eom::Outputs y{};
  eom::StateVector xdot{};  ///< the derivative the full outputs `y` came with (the live link's FDM)
  ils::IlsSignals il{};
  long step = 0;           ///< the step the state is at (k + 1 after step k)
  long full_at_step = -1;  ///< the step whose full outputs `y` holds
  /// The last step's gear height and its rate: the touchdown's interpolation reads only these of
  /// its outputs (a whole `Outputs` copied each step cost about 60 instructions; issue 27).
  double h_gear_prev_ft = 0.0, h_dot_gear_prev_fps = 0.0;
  ContactState contact;
  StallWarning stall_warning;  ///< the stick shaker, sampled every step
};

/// The sensed outputs (no aerodynamics: bit for bit the full set's values) and the ILS at `t`,
/// with the controls `base` plus the scheduled inputs.
void Sample(double t, const eom::Controls& base, RunState* rs);
/// The same with the controls already worked out (`u`: what ControlsAt gives at `t`).
void SampleWith(const eom::Controls& u, RunState* rs);
/// The full outputs (a CSV row, the summary, the ground's and domain's checks) at this step.
void FullOutputs(RunState* rs);
/// The same, unless `y` holds them already.
void EnsureFullOutputs(RunState* rs);
/// One integration step from t with the crew's controls `base`; the air distance flown.
void Integrate(double t, const eom::Controls& base, RunState* rs);
/// False (the run diverged, the last good state kept) when the step to t1 made a state non-finite.
[[nodiscard]] bool StateFinite(double t, double t1, RunState* rs, RunOutcome* out);
/// The stall warning at t1 from the state (alpha, flaps).
void CheckStallWarning(double t1, RunState* rs);
/// The model envelope at t1 (monitor; envelope: error ends the run).
void CheckEnvelope(double t1, const RunState& rs, EnvelopeMonitor* monitor, RunOutcome* out);
/// Airborne, the state must stay where the model makes physical sense (aircraft/model_domain.h).
void CheckDomain(double t1, RunState* rs, RunOutcome* out);
/// A row's extras: ILS, the autopilot's modes and commands, the pilot's speed, the disturbance.
[[nodiscard]] RowExtras Extras(const RunState& rs, const Crew& crew);
/// The step to t1 is over: the state and outputs become the last step's.
void EndStep(RunState* rs);

}  // namespace b720::sim
