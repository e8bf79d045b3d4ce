// SPDX-License-Identifier: MIT
#pragma once

// A campaign run's metrics from its output rows (docs/campaigns.md "Run metrics"): the largest
// beam deviations, the flare (engage height, time to contact, largest sink, balloon, pitch-down,
// speed loss), the sink at landing.yaml's gates, the throttle retard, the threshold crossing, the
// wind along and across the runway, and from the touchdown record the drift and the landing
// window's side load, clearances and outboard gear. Fed every output row, so it costs a few
// comparisons a row; nothing is stored per row.

#include <array>

#include "b720/campaign/run_record.h"
#include "b720/run/runner.h"
#include "b720/scenario/scenario.h"

namespace b720::campaign {

class RunMetricsWatch {
 public:
  explicit RunMetricsWatch(const sim::Scenario& sc);
  /// One output row (the runner's RowSink), in time order. Reads of `y` only what the sensed
  /// outputs hold and weight_on_wheels: RunOne flies with sim::RowOutputs::kSensed, so any other
  /// output read here would be stale.
  void Row(double t_s, const eom::StateVector& x, const eom::Controls& u, const eom::Outputs& y, const sim::RowExtras& e);
  /// The metrics from the rows seen and the run's outcome; those of no touchdown are left NaN.
  void Finish(const sim::RunOutcome& out, std::array<double, kMetrics>* m) const;

 private:
  struct Gate {
    double h_ft;
    double value = NAN;
  };
  const sim::Scenario& sc_;
  double loc_x_ft_, tan_gs_, hdg_rad_, cos_hdg_, sin_hdg_;
  // Beam deviations (from capture; the linear ones and the below-gate dots from the 1,000 ft gate).
  double max_loc_ = 0.0, max_gs_ = 0.0, max_lat_ft_ = 0.0, max_vert_ft_ = 0.0, max_loc_low_ = 0.0, max_gs_low_ = 0.0;
  bool loc_ = false, gs_ = false, lat_ = false, vert_ = false, loc_low_ = false, gs_low_ = false;
  // The previous row (the crossings interpolate between two rows).
  bool have_prev_ = false, contact_ = false;
  double t_prev_ = NAN, h_prev_ = NAN, sink_prev_ = NAN, along_prev_ = NAN, ve_prev_ = NAN, throttle_prev_ = NAN;
  double wn_prev_ = NAN, we_prev_ = NAN, north_prev_ = NAN, east_prev_ = NAN;
  // The sink gates; the wind at the middle gate; w20 at the low gate; the threshold.
  std::array<Gate, 3> sink_;
  double headwind_kt_ = NAN, crosswind_kt_ = NAN, w20_kt_ = NAN, threshold_h_ft_ = NAN;
  // The flare: the rows either side of its engagement, its lowest gear height so far, its balloon and
  // sink, its highest pitch attitude so far and the largest fall below it, the same of the
  // autopilot's pitch command.
  bool flare_ = false;
  double flare_t0_ = NAN, flare_h0_ = NAN, flare_ve0_ = NAN, flare_t1_ = NAN, flare_h1_ = NAN, flare_ve1_ = NAN;
  double flare_min_h_ft_ = NAN, balloon_ft_ = NAN, max_flare_sink_fps_ = NAN;
  double flare_max_pitch_rad_ = NAN, pitch_down_rad_ = NAN;
  double flare_max_cmd_deg_ = NAN, cmd_down_deg_ = NAN;
  // The throttles' last reduction: where its stretch of falling rows began, whether one is going on.
  bool throttle_falling_ = false;
  double retard_h_ft_ = NAN, throttle_last_ = NAN;
};

}  // namespace b720::campaign
