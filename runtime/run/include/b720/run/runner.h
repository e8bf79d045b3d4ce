// SPDX-License-Identifier: MIT
#pragma once

// Runs a scenario: fixed-step integration, output sampling, NaN guard, touchdown
// detection on the main-gear height, envelope monitor. What a run writes (the CSV as it goes,
// the summary at the end) is output/run_files.h's.

#include <cmath>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "b720/autopilot/autopilot.h"
#include "b720/state/state.h"
#include "b720/ils/ils.h"
#include "b720/landing/criteria.h"
#include "b720/landing/outcome.h"
#include "b720/run/row.h"
#include "b720/tables/common/run_limits_constants.h"
#include "b720/run/envelope.h"
#include "b720/run/live_link.h"
#include "b720/scenario/scenario.h"

namespace b720::sim {

// The judgement is landing/outcome.h's; runs, the CLI and the tests name it from here.
using landing::kOutcomeNames;
using landing::Outcome;
using landing::OutcomeFromName;
using landing::OutcomeName;

struct Touchdown {
  double t_s;
  double distance_past_threshold_ft, lateral_offset_ft;
  double sink_rate_fps, pitch_deg, bank_deg, airspeed_kt, ve_kt;
  double north_ft, east_ft;
  double heading_deg, crab_deg;  ///< crab: heading minus ground track, + nose right of the track
  double ground_speed_kt;
  double vertical_load_factor;   ///< n_z at the contact instant (the struts not yet loaded)
  /// Largest n_z within rollout.yaml's landing_load_window after contact: the landing's load.
  double peak_vertical_load_factor;
  /// Largest total normal load of the three legs (the oleos' and tyres', ground/oleo.h) over the
  /// same window, and that over the weight: the gear's share of the landing's load factor.
  double peak_gear_load_lbf = 0.0;
  double peak_gear_load_factor = 0.0;
  /// Over the same window, from the contact state on (WatchLandingWindow, run/contact.h): the
  /// largest |lateral ground force| of the legs (body y), it over peak_gear_load_lbf (the
  /// side-load ratio), the lowest nacelle's and wingtip's least height above the runway, and
  /// the outboard main gear's largest distance from the centreline (either side).
  double peak_gear_side_force_lbf = 0.0;
  double side_load_ratio = NAN;
  double min_nacelle_clearance_ft = INFINITY, min_wingtip_clearance_ft = INFINITY;
  double max_outboard_gear_from_centreline_ft = 0.0;
  bool on_runway;                ///< inside the paved length and width
  bool nose_gear_first;          ///< the nose gear touched before the mains
  double t_first_contact_s;      ///< first load on any gear (the nose's when nose_gear_first)
};

/// How a run ended in the ground: an airframe point other than the wheels met the runway, or a
/// strut went beyond its stroke.
struct Crash {
  double t_s;
  std::string what;  ///< "left wingtip", "main gear bottomed", ...
  double distance_past_threshold_ft, lateral_offset_ft;
  double sink_rate_fps, pitch_deg, bank_deg, ground_speed_kt;
};

/// What happened after touchdown when the run went on (simulation.stop: stopped or duration).
struct Rollout {
  double t_nose_gear_s = NAN;            ///< first nose-gear contact
  double max_lateral_offset_ft = 0;      ///< largest |distance from the centreline| on the ground
  bool stopped = false;
  double t_stop_s = NAN;
  double stop_distance_past_threshold_ft = NAN, stop_lateral_offset_ft = NAN;
  bool stopped_on_runway = false;
  double t_excursion_s = NAN;  ///< first moment on the ground outside the paved runway
  double excursion_distance_past_threshold_ft = NAN, excursion_lateral_offset_ft = NAN;
  /// From the contact to the run's end, every step (the campaign's rollout metrics): the outboard
  /// main wheel's largest distance from the centreline, the lowest nacelle's and the lower
  /// wingtip's least height above the runway.
  double max_outboard_gear_from_centreline_ft = 0.0;
  double min_nacelle_clearance_ft = INFINITY, min_wingtip_clearance_ft = INFINITY;
  /// A rollout step was watched (false when the run ended in the contact's own step: then the
  /// offsets, clearances and the excursion were not measured).
  bool watched = false;
};

/// kStopped: came to rest (simulation.stop: stopped). kCrashed: airframe strike or a strut beyond
/// its stroke. kLowAirspeed: on the ground the airspeed fell below the model's floor (its
/// air-relative states are singular at zero airspeed) before the run could end as asked.
/// kLeftModel: the airborne state left the model's physical domain (aircraft/model_domain.h).
enum class RunStatus { kCompleted, kTouchdown, kDiverged, kEnvelopeError, kInterrupted, kStopped, kCrashed, kLowAirspeed, kLeftModel };

struct RunOutcome {
  RunStatus status = RunStatus::kCompleted;
  std::string message;
  double t_end_s = 0.0;
  eom::StateVector x_end{};
  eom::Controls u_end{};
  eom::Outputs y_end{};
  std::vector<EnvelopeEvent> envelope_events;
  std::optional<Touchdown> touchdown;
  std::optional<Rollout> rollout;
  std::optional<Crash> crash;
  long steps = 0;
  std::vector<autopilot::ModeEvent> mode_events;  ///< autopilot and scenario-event log
  double t_localizer_s = -1.0, t_glideslope_s = -1.0, t_flare_s = -1.0, t_go_around_s = -1.0;
  std::string go_around_reason;                     ///< "commanded", a guard's reason, "" without one
  std::vector<autopilot::Alert> alerts;             ///< the approach guards' alerts (autopilot/approach_guard.h)
  Outcome outcome = Outcome::kNoTouchdown;          ///< the judgement (landing/outcome.h)
  std::optional<landing::Criteria> criteria;        ///< with a touchdown
};

/// One output sample: the CSV row's content.
using RowSink = std::function<void(double t_s, const eom::StateVector& x, const eom::Controls& u, const eom::Outputs& y,
                                   const RowExtras& e)>;

/// What a row sink reads of the outputs. kFull: everything (a CSV row). kSensed: only what
/// SensorOutputs sets (air data, velocities, heights, wind, surfaces) and weight_on_wheels, as a
/// campaign run's metrics do: a row step then takes no full evaluation it would not take anyway
/// (the full outputs are there every step once a wheel can touch; short of that a full
/// evaluation's weight_on_wheels is false, and the sink is given that). The run flies the same
/// either way: nothing else reads a row's full outputs.
enum class RowOutputs { kFull, kSensed };

/// Integrates the scenario, calling `sink` at the output rate (first row at t = 0). When
/// `stop` becomes non-zero (a signal handler sets it) the run ends after the current step.
/// `live`: a person in the loop (b720 fly), asked before and told after every step.
RunOutcome Simulate(const Scenario& sc, const RowSink& sink, const volatile int* stop = nullptr, LiveLink* live = nullptr,
                    RowOutputs rows = RowOutputs::kFull);

}  // namespace b720::sim
