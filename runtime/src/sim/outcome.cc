// SPDX-License-Identifier: MIT
#include "b720/sim/outcome.h"

#include <cmath>
#include <cstdio>

#include "b720/sim/runner.h"
#include "b720/units.h"

namespace b720::sim {

std::optional<Outcome> OutcomeFromName(const std::string& name) noexcept {
  for (int i = 0; i < static_cast<int>(std::size(kOutcomeNames)); ++i) {
    if (name == kOutcomeNames[i]) return static_cast<Outcome>(i);
  }
  return std::nullopt;
}

void JudgeOutcome(RunOutcome* out) {
  RunOutcome& o = *out;
  if (o.touchdown) {
    const Touchdown& t = *o.touchdown;
    o.criteria = landing::Judge(landing::TouchdownMeasures{t.distance_past_threshold_ft, t.lateral_offset_ft, t.sink_rate_fps,
                                                           t.bank_deg, t.pitch_deg, t.ve_kt});
  }
  switch (o.status) {
    case RunStatus::kInterrupted: o.outcome = Outcome::kInterrupted; return;
    case RunStatus::kDiverged: o.outcome = Outcome::kDiverged; return;
    case RunStatus::kLeftModel:
    case RunStatus::kEnvelopeError: o.outcome = Outcome::kLeftModel; return;
    case RunStatus::kCrashed: o.outcome = Outcome::kCrashed; return;
    default: break;
  }
  if (!o.touchdown) {
    o.outcome = Outcome::kNoTouchdown;
    return;
  }
  // A contact off the paved runway, or faster than the gear survives, is a crash however the
  // struts then behave.
  if (!o.touchdown->on_runway || landing::BeyondStructuralSink(o.touchdown->sink_rate_fps)) {
    o.outcome = Outcome::kCrashed;
    return;
  }
  o.outcome = landing::AllPass(*o.criteria) ? Outcome::kLanded : Outcome::kLandedOutsideCriteria;
}

std::string ConditionsText(const Scenario& sc) {
  std::string s;
  char b[160];
  auto add = [&](const char* text) { s += (s.empty() ? "" : ", ") + std::string(text); };
  const environment::WindField& w = sc.env.wind;
  const double speed_kt = units::FpsToKt(std::hypot(w.steady_north_fps, w.steady_east_fps));
  if (speed_kt > 0.0) {
    // The wind blows from the direction opposite its velocity.
    const double from_deg = std::fmod(units::RadToDeg(std::atan2(-w.steady_east_fps, -w.steady_north_fps)) + 360.0, 360.0);
    std::snprintf(b, sizeof(b), "wind %03.0f/%.0f kt", from_deg, speed_kt);
    add(b);
    if (w.shear.model != environment::WindShear::Model::kNone) add(w.shear.model == environment::WindShear::Model::kLog ? "log shear" : "power-law shear");
  } else {
    add("calm");
  }
  if (w.steady_down_fps != 0.0) {
    std::snprintf(b, sizeof(b), "vertical wind %+.1f ft/s", -w.steady_down_fps);
    add(b);
  }
  if (w.microburst.on) {
    std::snprintf(b, sizeof(b), "microburst %.0f kt", w.microburst.max_outflow_kt);
    add(b);
  }
  if (sc.turbulence.on) {
    static const char* const kIntensity[] = {"light", "moderate", "severe"};
    if (sc.turbulence.sigma_fps) std::snprintf(b, sizeof(b), "turbulence sigma %.1f ft/s (seed %llu)", *sc.turbulence.sigma_fps, static_cast<unsigned long long>(sc.turbulence.seed));
    else if (sc.turbulence.w20_kt) std::snprintf(b, sizeof(b), "turbulence W20 %.0f kt (seed %llu)", *sc.turbulence.w20_kt, static_cast<unsigned long long>(sc.turbulence.seed));
    else std::snprintf(b, sizeof(b), "%s turbulence (seed %llu)", kIntensity[static_cast<int>(sc.turbulence.intensity)], static_cast<unsigned long long>(sc.turbulence.seed));
    add(b);
  }
  if (!sc.gusts.empty()) {
    std::snprintf(b, sizeof(b), "%zu discrete gust%s", sc.gusts.size(), sc.gusts.size() == 1 ? "" : "s");
    add(b);
  }
  std::snprintf(b, sizeof(b), "ISA %+.0f degC", units::DegRToDegC(sc.env.delta_t_degR));
  add(b);
  std::snprintf(b, sizeof(b), "%.0f lbf, cg %.3g MAC", sc.options.mass.weight_lbf, sc.options.mass.cg_mac);
  add(b);
  for (int i = 0; i < 4; ++i) {
    if (sc.u0.engine_failed[i]) {
      std::snprintf(b, sizeof(b), "engine %d failed", i + 1);
      add(b);
    }
  }
  for (const ScenarioEvent& e : sc.events) {
    for (const EventAction& a : e.actions) {
      if (a.kind == EventAction::kEngineFail) {
        std::snprintf(b, sizeof(b), "engine %.0f fails (event, line %d)", a.value, e.line);
        add(b);
      } else if (a.kind == EventAction::kGoAround) {
        std::snprintf(b, sizeof(b), "go-around (event, line %d)", e.line);
        add(b);
      }
    }
  }
  if (sc.pilot.decision_height.on) {
    std::snprintf(b, sizeof(b), "decision height %.0f ft", sc.pilot.decision_height.height_ft);
    add(b);
  }
  if (sc.pilot.decrab.on) {
    std::snprintf(b, sizeof(b), "decrab at %.0f ft", sc.pilot.decrab.height_ft);
    add(b);
  }
  return s;
}

}  // namespace b720::sim
