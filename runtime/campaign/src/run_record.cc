// SPDX-License-Identifier: MIT
#include "b720/campaign/run_record.h"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "b720/campaign/run_metrics.h"
#include "b720/run/runner.h"
#include "b720/tables/ground/landing_constants.h"
#include "b720/core/units.h"

namespace b720::campaign {

const char* CampaignOutcomeName(int outcome) noexcept {
  return outcome == kScenarioRefused ? "scenario_refused" : landing::OutcomeName(static_cast<landing::Outcome>(outcome));
}

landing::Criteria CriteriaLimits() noexcept { return landing::Judge(landing::TouchdownMeasures{NAN, NAN, NAN, NAN, NAN, NAN, NAN}); }

landing::RolloutCriteria RolloutCriteriaLimits() noexcept { return landing::JudgeRollout(landing::RolloutMeasures{}); }

namespace {

/// A criterion's value taken to the table's limits (a limit at 0 cannot scale; a limit equal to
/// the table's needs none).
template <typename C>
double ToTableLimits(const C& c, const C& table) noexcept {
  double scale = 1.0;
  if (!std::isnan(c.max) && c.max != 0.0) {
    scale = table.max / c.max;
  } else if (std::isnan(c.max) && !std::isnan(c.min) && c.min != 0.0) {
    scale = table.min / c.min;
  }
  return c.value * scale;
}

/// The rollout's metrics and criteria from its record (run `sc`, touchdown `t`).
void RecordRollout(const sim::Scenario& sc, const sim::Touchdown& t, const sim::Rollout& ro, bool crashed, RunRecord* r) {
  std::array<double, kMetrics>& m = r->metrics;
  // A run that ended in the contact's step watched no rollout step: its offsets, clearances and
  // excursion were not measured (NaN, not 0).
  const bool watched = ro.watched;
  const double left = !watched ? NAN : std::isnan(ro.t_excursion_s) ? 0.0 : 1.0;
  m[kRolloutMaxLateral] = watched ? ro.max_lateral_offset_ft : NAN;
  m[kRolloutMaxOutboardGear] = watched ? ro.max_outboard_gear_from_centreline_ft : NAN;
  m[kRolloutStopLateral] = ro.stop_lateral_offset_ft;
  m[kRolloutStopDistance] = ro.stop_distance_past_threshold_ft;
  m[kRolloutTimeToStop] = ro.stopped ? ro.t_stop_s - t.t_s : NAN;
  m[kRolloutMinNacelleClearance] = watched ? ro.min_nacelle_clearance_ft : NAN;
  m[kRolloutMinWingtipClearance] = watched ? ro.min_wingtip_clearance_ft : NAN;
  m[kRolloutLeftRunway] = left;
  // A strike ends the run as crashed whenever it comes (a stop: duration run rolls on after its
  // stop): only a stop on the runway with no strike passes.
  m[kRolloutStoppedOnRunway] = ro.stopped_on_runway && !crashed ? 1.0 : 0.0;
  landing::RolloutMeasures rm;
  rm.max_lateral_offset_ft = m[kRolloutMaxLateral];
  rm.outboard_gear_from_centreline_ft = m[kRolloutMaxOutboardGear];
  rm.nacelle_clearance_ft = m[kRolloutMinNacelleClearance];
  rm.wingtip_clearance_ft = m[kRolloutMinWingtipClearance];
  rm.left_runway = left;
  rm.stopped_on_runway = m[kRolloutStoppedOnRunway];
  rm.runway_width_ft = sc.runway.width_ft;
  const landing::RolloutCriteria judged = landing::JudgeRollout(rm), table = RolloutCriteriaLimits();
  r->rollout = true;
  for (int k = 0; k < landing::kRolloutCriteria; ++k) {
    r->rollout_criterion_value[k] = ToTableLimits(judged[k], table[k]);
    r->rollout_criterion_pass[k] = judged[k].pass;
  }
}

}  // namespace

RunRecord RunOne(const Campaign& c, const RunBuilder& b, long run, const volatile int* stop) {
  RunRecord r;
  r.run = run;
  r.draws = DrawRun(c, run);
  r.metrics.fill(NAN);
  r.criterion_value.fill(NAN);
  r.rollout_criterion_value.fill(NAN);
  sim::ScenarioError se;
  const std::optional<sim::Scenario> sc = b.Build(r.draws, &se);
  if (!sc) {
    r.outcome = kScenarioRefused;
    r.message = (se.key.empty() ? "" : se.key + ": ") + se.message;
    return r;
  }
  RunMetricsWatch watch(*sc);
  const auto sink = [&](double t, const eom::StateVector& x, const eom::Controls& u, const eom::Outputs& y, const sim::RowExtras& e) {
    watch.Row(t, x, u, y, e);
  };
  // The watch reads only sensed outputs and weight_on_wheels (RunMetricsWatch::Row).
  const sim::RunOutcome out = sim::Simulate(*sc, sink, stop, nullptr, sim::RowOutputs::kSensed);
  r.outcome = static_cast<int>(out.outcome);
  watch.Finish(out, &r.metrics);
  r.metrics[kEndTime] = out.t_end_s;
  if (out.touchdown) {
    const sim::Touchdown& t = *out.touchdown;
    r.touchdown = true;
    r.nose_gear_first = t.nose_gear_first;
    r.metrics[kTouchdownTime] = t.t_s;
    r.metrics[kDistance] = t.distance_past_threshold_ft;
    r.metrics[kLateral] = t.lateral_offset_ft;
    r.metrics[kSink] = t.sink_rate_fps;
    r.metrics[kPitch] = t.pitch_deg;
    r.metrics[kBank] = t.bank_deg;
    r.metrics[kAirspeed] = t.airspeed_kt;
    r.metrics[kEquivalentAirspeed] = t.ve_kt;
    r.metrics[kCrab] = t.crab_deg;
    r.metrics[kGroundSpeed] = t.ground_speed_kt;
    r.metrics[kPeakLoadFactor] = t.peak_vertical_load_factor;
  }
  if (out.criteria) {
    const landing::Criteria table = CriteriaLimits();
    for (int k = 0; k < landing::kCriteria; ++k) {
      const landing::Criterion& c = (*out.criteria)[k];
      r.criterion_value[k] = ToTableLimits(c, table[k]);
      r.criterion_pass[k] = c.pass;
    }
  }
  if (out.touchdown && out.rollout) RecordRollout(*sc, *out.touchdown, *out.rollout, out.crash.has_value(), &r);
  if (out.crash) {
    r.message = out.crash->what;
  } else if (out.outcome == landing::Outcome::kCrashed && out.touchdown) {
    // Judged a crash at the contact: say which limit, with the numbers.
    const sim::Touchdown& t = *out.touchdown;
    char why[200];
    if (!t.on_runway) {
      std::snprintf(why, sizeof why, "%s: %.0f ft past the threshold, %.1f ft off the centreline", out.message.c_str(), t.distance_past_threshold_ft,
                    t.lateral_offset_ft);
    } else {
      std::snprintf(why, sizeof why, "%s: sink %.2f ft/s beyond the gear's %.0f ft/s (landing.yaml touchdown_sink_structural)", out.message.c_str(),
                    t.sink_rate_fps, tables::ground::kTouchdownSinkStructuralFps);
    }
    r.message = why;
  }
  else if (out.outcome != landing::Outcome::kLanded && out.outcome != landing::Outcome::kLandedOutsideCriteria) r.message = out.message;
  // A go-around is counted with its reason (a guard's, or commanded): the outcome stays what the
  // flight came to (no touchdown, or the touchdown it could not avoid, judged as any other).
  if (out.t_go_around_s >= 0.0) {
    char when[48];
    std::snprintf(when, sizeof when, "go-around at %.1f s (", out.t_go_around_s);
    r.message = (r.message.empty() ? "" : r.message + "; ") + when + out.go_around_reason + ")";
  }
  return r;
}

namespace {

template <typename T>
void Put(std::string* out, const T& v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out->append(b, sizeof(T));
}
template <typename T>
bool Get(const std::string& in, std::size_t* pos, T* v) {
  if (in.size() - *pos < sizeof(T)) return false;
  std::memcpy(v, in.data() + *pos, sizeof(T));
  *pos += sizeof(T);
  return true;
}
void PutText(std::string* out, const std::string& s) {
  Put(out, static_cast<std::uint64_t>(s.size()));
  out->append(s);
}
bool GetText(const std::string& in, std::size_t* pos, std::string* s) {
  std::uint64_t n = 0;
  if (!Get(in, pos, &n) || in.size() - *pos < n) return false;
  s->assign(in, *pos, n);
  *pos += n;
  return true;
}

}  // namespace

// Ranks run the same binary on the same kind of machine (one build): native byte order.
void AppendRecord(const RunRecord& r, std::string* out) {
  Put(out, static_cast<std::int64_t>(r.run));
  Put(out, r.draws.turbulence_seed);
  Put(out, r.draws.wind_redraw);
  for (const Draw& d : r.draws.values) {
    PutText(out, d.text);
    Put(out, d.number);
    Put(out, static_cast<std::int32_t>(d.choice));
  }
  Put(out, static_cast<std::int32_t>(r.outcome));
  Put(out, static_cast<std::uint8_t>((r.touchdown ? 1 : 0) | (r.nose_gear_first ? 2 : 0)));
  for (const double m : r.metrics) Put(out, m);
  for (const double v : r.criterion_value) Put(out, v);
  for (const bool p : r.criterion_pass) Put(out, static_cast<std::uint8_t>(p));
  Put(out, static_cast<std::uint8_t>(r.rollout));
  for (const double v : r.rollout_criterion_value) Put(out, v);
  for (const bool p : r.rollout_criterion_pass) Put(out, static_cast<std::uint8_t>(p));
  PutText(out, r.message);
}

bool ReadRecord(const std::string& in, std::size_t* pos, std::size_t dispersions, RunRecord* r) {
  std::int64_t run = 0;
  if (!Get(in, pos, &run) || !Get(in, pos, &r->draws.turbulence_seed) || !Get(in, pos, &r->draws.wind_redraw)) return false;
  r->run = static_cast<long>(run);
  r->draws.run = r->run;
  r->draws.values.assign(dispersions, Draw{});
  for (Draw& d : r->draws.values) {
    std::int32_t choice = 0;
    if (!GetText(in, pos, &d.text) || !Get(in, pos, &d.number) || !Get(in, pos, &choice)) return false;
    d.choice = choice;
  }
  std::int32_t outcome = 0;
  std::uint8_t flags = 0;
  if (!Get(in, pos, &outcome) || !Get(in, pos, &flags)) return false;
  r->outcome = outcome;
  r->touchdown = flags & 1;
  r->nose_gear_first = flags & 2;
  for (double& m : r->metrics) {
    if (!Get(in, pos, &m)) return false;
  }
  for (double& v : r->criterion_value) {
    if (!Get(in, pos, &v)) return false;
  }
  for (std::size_t k = 0; k < r->criterion_pass.size(); ++k) {
    std::uint8_t p = 0;
    if (!Get(in, pos, &p)) return false;
    r->criterion_pass[k] = p != 0;
  }
  std::uint8_t rolled = 0;
  if (!Get(in, pos, &rolled)) return false;
  r->rollout = rolled != 0;
  for (double& v : r->rollout_criterion_value) {
    if (!Get(in, pos, &v)) return false;
  }
  for (std::size_t k = 0; k < r->rollout_criterion_pass.size(); ++k) {
    std::uint8_t p = 0;
    if (!Get(in, pos, &p)) return false;
    r->rollout_criterion_pass[k] = p != 0;
  }
  return GetText(in, pos, &r->message);
}

}  // namespace b720::campaign
