// SPDX-License-Identifier: MIT
#include "b720/run/live_exchange.h"

#include <cmath>

#include "b720/core/format.h"
#include "b720/core/units.h"

namespace b720::sim {

LiveExchange::LiveExchange() {
  changes_.actions.reserve(16);
  reply_.refusals.reserve(16);
}

void LiveExchange::Before(double t, LiveLink* live, RunState* rs, Crew* crew) {
  // A person's inputs for this step, before the crew acts on it.
  changes_.Clear();
  live->BeforeStep(t, &changes_);
  if (changes_.weather) {
    const LiveChanges::Weather& w = *changes_.weather;
    const environment::SteadyWind wind = environment::SteadyWindFrom(w.wind_from_deg, w.wind_speed_kt);
    rs->env.wind.steady_north_fps = wind.north_fps;
    rs->env.wind.steady_east_fps = wind.east_fps;
    rs->env.delta_t_degR = units::DegCToDegR(w.isa_deviation_degC);
    rs->disturbance.Restart(w.turbulence);
    crew->Note(t, "instructor: wind " + core::FormatNumber(w.wind_from_deg) + "/" + core::FormatNumber(w.wind_speed_kt) + " kt, ISA " +
                      core::FormatNumber(w.isa_deviation_degC) + " degC, turbulence " + (rs->disturbance.spec().on ? "on" : "off"));
  }
  crew->ApplyLive(t, rs->dt_s, changes_, rs->x, rs->y, rs->il, &reply_);
  live->Replied(reply_);
}

void LiveExchange::After(double t1, const volatile int* stop, LiveLink* live, RunState* rs, Crew* crew, RunOutcome* out) {
  EnsureFullOutputs(rs);  // the panel reads forces and thrusts every step
  if (!live->AfterStep(t1, rs->x, rs->xdot, rs->u, rs->y, Extras(*rs, *crew), crew->ap(), crew->log()) && out->status == RunStatus::kCompleted) {
    out->status = RunStatus::kInterrupted;
    // The live link ends the run on the stop signal too (a Ctrl-C while frozen, or between
    // two steps): that is not the panel's doing.
    out->message = (stop != nullptr && *stop != 0 ? "interrupted by a signal at t = " : "ended from the panel at t = ") + core::FormatNumber(t1) + " s";
  }
}

}  // namespace b720::sim
