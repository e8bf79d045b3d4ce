// SPDX-License-Identifier: MIT
#pragma once

// One campaign run flown and reduced to what the campaign keeps: its draws, its judged outcome,
// the touchdown metrics and criteria, and the largest beam deviations on the approach.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "b720/campaign/campaign.h"
#include "b720/landing/criteria.h"
#include "b720/landing/outcome.h"
#include "b720/landing/rollout_criteria.h"

namespace b720::campaign {

/// runs.csv's touchdown metrics, in column order (NaN where the run had no touchdown). After
/// t_end_s, the run metrics of docs/campaigns.md "Run metrics" (run_metrics.h): the flare, the
/// sink at the gates, the retard, the threshold crossing, the beams below the 1,000 ft gate, the
/// wind, the drift, the landing window's side load, clearances and outboard gear; last the
/// rollout's (empty unless the run flew on past the contact, simulation.stop: stopped or duration).
enum Metric {
  kTouchdownTime, kDistance, kLateral, kSink, kPitch, kBank, kAirspeed, kEquivalentAirspeed, kCrab, kGroundSpeed, kPeakLoadFactor,
  kMaxLocalizerDots, kMaxGlideslopeDots, kMaxLateralDeviation, kMaxVerticalDeviation, kEndTime,
  kFlareEngageHeight, kFlareToContact, kSinkHigh, kSinkMiddle, kSinkLow, kMaxFlareSink, kFlareBalloon, kFlarePitchDown, kFlareCommandPitchDown, kFlareSpeedLoss, kRetardHeight,
  kThresholdHeight, kMaxLocalizerDotsBelowGate, kMaxGlideslopeDotsBelowGate, kHeadwind, kCrosswind, kW20, kDrift, kSideLoadRatio,
  kMinNacelleClearance, kMinWingtipClearance, kMaxOutboardGear,
  kRolloutMaxLateral, kRolloutMaxOutboardGear, kRolloutStopLateral, kRolloutStopDistance, kRolloutTimeToStop, kRolloutMinNacelleClearance,
  kRolloutMinWingtipClearance, kRolloutLeftRunway, kRolloutStoppedOnRunway, kMetrics
};
inline constexpr const char* kMetricNames[kMetrics] = {
    "t_touchdown_s", "distance_past_threshold_ft", "lateral_offset_ft", "sink_rate_fps", "pitch_deg", "bank_deg", "airspeed_kt", "ve_kt",
    "crab_deg", "ground_speed_kt", "peak_vertical_load_factor", "max_localizer_dots", "max_glideslope_dots",
    "max_lateral_deviation_ft", "max_vertical_deviation_ft", "t_end_s",
    "flare_engage_height_ft", "flare_to_contact_s", "sink_100ft_fps", "sink_50ft_fps", "sink_20ft_fps", "max_flare_sink_fps",
    "flare_balloon_ft", "flare_pitch_down_deg", "flare_command_pitch_down_deg", "flare_speed_loss_kt", "throttle_retard_height_ft", "threshold_crossing_height_ft",
    "max_localizer_dots_below_gate", "max_glideslope_dots_below_gate", "headwind_kt", "crosswind_kt", "w20_kt", "drift_deg",
    "side_load_ratio", "min_nacelle_clearance_ft", "min_wingtip_clearance_ft", "max_outboard_gear_from_centreline_ft",
    "rollout_max_lateral_offset_ft", "rollout_max_outboard_gear_from_centreline_ft", "rollout_stop_lateral_offset_ft",
    "rollout_stop_distance_past_threshold_ft", "rollout_time_to_stop_s", "rollout_min_nacelle_clearance_ft", "rollout_min_wingtip_clearance_ft",
    "rollout_left_runway", "rollout_stopped_on_runway"};

/// The outcomes a campaign counts: a run's judged outcome (landing/outcome.h), or that the
/// scenario loader refused run i's draws (a combination no trim can fly, a normal beyond 6 sd).
inline constexpr int kScenarioRefused = static_cast<int>(std::size(landing::kOutcomeNames));
inline constexpr int kCampaignOutcomes = kScenarioRefused + 1;
[[nodiscard]] const char* CampaignOutcomeName(int outcome) noexcept;

struct RunRecord {
  long run = -1;  ///< -1: not flown (interrupted before it finished)
  RunDraws draws;
  int outcome = 0;
  bool touchdown = false, nose_gear_first = false;
  std::array<double, kMetrics> metrics{};
  /// Each criterion's value and pass at touchdown (values NaN without one), the value taken to
  /// the table's limits: a criterion whose limits go with the run (ve_kt's with the weight) is
  /// stored as value x table limit / run's limit, so that one set of limits judges every run.
  std::array<double, landing::kCriteria> criterion_value{};
  std::array<bool, landing::kCriteria> criterion_pass{};
  /// The rollout criteria (landing/rollout_criteria.h), judged on a run that rolled out
  /// (`rollout`), stored as the touchdown's are; they do not move the outcome.
  bool rollout = false;
  std::array<double, landing::kRolloutCriteria> rollout_criterion_value{};
  std::array<bool, landing::kRolloutCriteria> rollout_criterion_pass{};
  std::string message;  ///< what ended it (a crash, the model's domain, the refusal), else empty
};

/// The criteria's names, units and limits (the same for every run).
[[nodiscard]] landing::Criteria CriteriaLimits() noexcept;
/// The rollout criteria's names, units and limits (the scenario's default runway width).
[[nodiscard]] landing::RolloutCriteria RolloutCriteriaLimits() noexcept;

/// Flies run `run`. `stop` (a second interrupt) cuts the run short: its record says interrupted.
[[nodiscard]] RunRecord RunOne(const Campaign& c, const RunBuilder& b, long run, const volatile int* stop = nullptr);

/// A record as bytes and back (the MPI transport): exact, doubles as their bits.
void AppendRecord(const RunRecord& r, std::string* out);
[[nodiscard]] bool ReadRecord(const std::string& in, std::size_t* pos, std::size_t dispersions, RunRecord* r);

}  // namespace b720::campaign
