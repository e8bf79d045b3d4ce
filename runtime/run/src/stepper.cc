// SPDX-License-Identifier: MIT
#include "b720/run/stepper.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "b720/core/format.h"
#include "b720/run/contact.h"

namespace b720::sim {
namespace {

using namespace b720::eom;

/// The run at t = 0: the first events act, initial.disturbance moves the aircraft, the crossing
/// conditions take their first look again, the first row, the envelope at the start.
void Start(RunState* rs, Crew* crew, const RowSink& sink, EnvelopeMonitor* monitor, RunOutcome* out) {
  rs->disturbance.Update(0.0, rs->x, &rs->env);
  Sample(0.0, crew->base(), rs);
  crew->Act(0.0, rs->dt_s, rs->x, rs->y, rs->il);
  ApplyDisturbance(rs->sc.disturbance, &rs->x);
  Sample(0.0, crew->base(), rs);
  crew->Relook(0.0, rs->x, rs->y, rs->il);
  FullOutputs(rs);
  CheckStallWarning(0.0, rs);
  if (sink) sink(0.0, rs->x, rs->u, rs->y, Extras(*rs, *crew));
  const bool out_at_start = monitor->Check(0.0, rs->x, rs->y);
  rs->h_gear_prev_ft = rs->y.h_gear_ft;
  rs->x_prev = rs->x;
  rs->h_dot_gear_prev_fps = rs->y.h_dot_gear_fps;
  out->status = RunStatus::kCompleted;
  if (out_at_start && rs->sc.envelope_is_error) {
    out->status = RunStatus::kEnvelopeError;
    out->message = "initial state is outside the model envelope";
  }
}

/// The run's outcome and touchdown criteria (landing/outcome.h) from how it ended.
void Judge(RunOutcome* out, double weight_lbf, double runway_width_ft) {
  RunOutcome& o = *out;
  landing::RunEnd end = landing::RunEnd::kFlown;
  switch (o.status) {
    case RunStatus::kInterrupted: end = landing::RunEnd::kInterrupted; break;
    case RunStatus::kDiverged: end = landing::RunEnd::kDiverged; break;
    // envelope: error is the domain the scenario asked the run to keep to (README).
    case RunStatus::kLeftModel:
    case RunStatus::kEnvelopeError: end = landing::RunEnd::kLeftModel; break;
    case RunStatus::kCrashed: end = landing::RunEnd::kCrashed; break;
    default: break;
  }
  std::optional<landing::Contact> contact;
  if (o.touchdown) {
    const Touchdown& t = *o.touchdown;
    landing::TouchdownMeasures m{t.distance_past_threshold_ft, t.lateral_offset_ft, t.sink_rate_fps, t.bank_deg, t.pitch_deg, t.ve_kt, weight_lbf};
    m.peak_load_factor = t.peak_vertical_load_factor;
    m.side_load_ratio = t.side_load_ratio;
    m.nose_gear_first = t.nose_gear_first ? 1.0 : 0.0;
    m.outboard_gear_from_centreline_ft = t.max_outboard_gear_from_centreline_ft;
    m.nacelle_clearance_ft = t.min_nacelle_clearance_ft;
    m.wingtip_clearance_ft = t.min_wingtip_clearance_ft;
    m.runway_width_ft = runway_width_ft;
    contact = landing::Contact{m, t.on_runway};
  }
  const landing::Judgement j = landing::Judge(end, contact);
  o.outcome = j.outcome;
  o.criteria = j.criteria;
}

/// The run after its last step (`steps` flown): the events due at the final time when it flew
/// its whole duration, the end state with its full outputs, one log in time order (scenario
/// actions and the autopilot's own events), the modes' times, the judgement.
void Finish(long steps, RunState* rs, Crew* crew, const EnvelopeMonitor& monitor, RunOutcome* out) {
  if (out->status == RunStatus::kCompleted && steps == rs->n_steps) crew->FinalEvents(out->t_end_s, rs->x, rs->y, rs->il);
  out->steps = steps;
  out->x_end = rs->x;
  out->u_end = rs->u;
  FullOutputs(rs);
  out->y_end = rs->y;
  out->envelope_events = monitor.events();
  out->mode_events = crew->log();
  for (const auto& e : crew->ap().events()) out->mode_events.push_back(e);
  for (const auto& e : rs->stall_warning.events()) out->mode_events.push_back(e);
  std::stable_sort(out->mode_events.begin(), out->mode_events.end(), [](const auto& a, const auto& b) { return a.t_s < b.t_s; });
  out->t_localizer_s = crew->ap().loc_engaged_t();
  out->t_glideslope_s = crew->ap().gs_engaged_t();
  out->t_flare_s = crew->ap().flare_engaged_t();
  out->t_go_around_s = crew->ap().go_around_t();
  out->go_around_reason = crew->ap().go_around_reason();
  out->alerts = crew->ap().alerts();
  if (out->rollout) out->rollout->t_nose_gear_s = crew->t_nose_gear_s();
  Judge(out, rs->sc.options.mass.weight_lbf, rs->sc.runway.width_ft);
}

}  // namespace

Stepper::Stepper(const Scenario& sc, RowSink sink, RowOutputs rows) : sc_(sc), sink_(std::move(sink)), rows_(rows), crew_(sc), rs_(sc) {
  Start(&rs_, &crew_, sink_, &monitor_, &out_);
}

bool Stepper::Step(const volatile int* stop, LiveLink* live) {
  if (ended_ || !(k_ < rs_.n_steps && out_.status == RunStatus::kCompleted)) {
    ended_ = true;
    return false;
  }
  RunState& rs = rs_;
  Crew& crew = crew_;
  RunOutcome& out = out_;
  const Scenario& sc = sc_;
  const long k = k_;
  const double t = k * rs.dt_s;
  if (stop != nullptr && *stop != 0) {
    out.status = RunStatus::kInterrupted;
    out.message = "interrupted by a signal at t = " + core::FormatNumber(t) + " s";
    ended_ = true;
    return false;
  }
  if (live) exchange_.Before(t, live, &rs, &crew);
  // The crew acts (t = 0's acted in Start), the controls and the disturbance are held over
  // the step, and the model is integrated to t1.
  if (k > 0) crew.Act(t, rs.dt_s, rs.x, rs.y, rs.il);
  if (!rs.timed_inputs) ControlsAt(sc, crew.base(), t, &rs.u_step);
  if (k > 0) rs.disturbance.Update(t, rs.x, &rs.env);
  Integrate(t, crew.base(), &rs);
  const double t1 = (k + 1) * rs.dt_s;
  rs.step = k + 1;
  if (!StateFinite(t, t1, &rs, &out)) {
    ended_ = true;  // the step is not counted: the last good state stays
    return false;
  }
  // Every step the crew, the envelope monitor and the touchdown detector read only the
  // sensed outputs; the full set is made where a phase needs it.
  // Without timed inputs the controls do not depend on the time, and the crew has not acted
  // since u_step was worked out from the same base: they are u_step, without a second ControlsAt.
  if (rs.timed_inputs) Sample(t1, crew.base(), &rs);
  else SampleWith(rs.u_step, &rs);
  CheckStallWarning(t1, &rs);
  CheckEnvelope(t1, rs, &monitor_, &out);
  const GroundProximity ground = Proximity(&rs);
  NoteFirstContact(t1, ground, &rs);
  if (MainGearTouched(ground, rs, out)) RecordTouchdown(t, t1, &rs, &crew, &out);
  CheckGroundStrike(t1, ground, &rs, &out);
  if (out.rollout && out.status == RunStatus::kCompleted) WatchRollout(t1, ground, &rs, &crew, &out);
  if (out.status == RunStatus::kCompleted && !out.touchdown) CheckDomain(t1, &rs, &out);
  if (sink_ && (((k + 1) % rs.out_every) == 0 || out.status != RunStatus::kCompleted)) {
    if (rows_ == RowOutputs::kFull || rs.full_at_step == rs.step) {
      EnsureFullOutputs(&rs);
      sink_(t1, rs.x, rs.u, rs.y, Extras(rs, crew));
    } else {
      // Without full outputs no wheel can touch (Proximity), where a full evaluation gives
      // weight_on_wheels false; the held y keeps the last full evaluation's, so the sink gets a copy.
      eom::Outputs y = rs.y;
      y.weight_on_wheels = false;
      sink_(t1, rs.x, rs.u, y, Extras(rs, crew));
    }
  }
  if (live) exchange_.After(t1, stop, live, &rs, &crew, &out);
  EndStep(&rs);
  out.t_end_s = t1;
  k_ = k + 1;
  return true;
}

RunOutcome Stepper::Finish() {
  ended_ = true;
  ::b720::sim::Finish(k_, &rs_, &crew_, monitor_, &out_);
  return out_;
}

}  // namespace b720::sim
