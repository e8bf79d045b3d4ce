// SPDX-License-Identifier: MIT
#include "b720/campaign/run_metrics.h"

#include <cmath>

#include "b720/autopilot/mode_logic.h"
#include "b720/core/rigid_body.h"
#include "b720/core/units.h"
#include "b720/environment/wind_field.h"
#include "b720/tables/autopilot/ils_constants.h"
#include "b720/tables/environment/wind_constants.h"
#include "b720/tables/ground/gear_constants.h"
#include "b720/tables/ground/landing_constants.h"

namespace b720::campaign {
namespace {

namespace tg = tables::ground;
using namespace b720::eom;

/// Where v0 -> v1 passes `at` as a fraction of the step (0..1), else NaN.
double Crossing(double v0, double v1, double at) noexcept { return v0 != v1 ? (v0 - at) / (v0 - v1) : NAN; }
double Lerp(double a, double b, double f) noexcept { return a + f * (b - a); }
double Mean4(const std::array<double, 4>& v) noexcept { return (v[0] + v[1] + v[2] + v[3]) / 4; }

}  // namespace

RunMetricsWatch::RunMetricsWatch(const sim::Scenario& sc)
    : sc_(sc),
      loc_x_ft_(sc.runway.length_ft + tables::autopilot::kLocalizerBeyondFarEndFt),
      tan_gs_(std::tan(units::DegToRad(tables::autopilot::kGlideslopeAngleDeg + sc.runway.glideslope_angle_error_deg))),
      hdg_rad_(units::DegToRad(sc.runway.heading_deg)),
      cos_hdg_(std::cos(hdg_rad_)),
      sin_hdg_(std::sin(hdg_rad_)),
      sink_{Gate{tg::kSinkGateHighHeightFt}, Gate{tg::kSinkGateMiddleHeightFt}, Gate{tg::kSinkGateLowHeightFt}} {}

void RunMetricsWatch::Row(double t_s, const StateVector& x, const Controls& u, const Outputs& y, const sim::RowExtras& e) {
  // The largest beam deviations while the autopilot tracks each beam, at the output rate: the
  // localizer from its capture to touchdown, the glide slope from its capture down to
  // landing.yaml's monitor floor (or the flare, if that comes first).
  // Linear deviations from the beams too (their angles shrink towards the antennas, feet do
  // not), from landing.yaml's monitor top down: the lateral one from the localizer course (it
  // crosses the threshold localizer_offset_ft right of the centreline and pivots on the antenna),
  // the vertical one from the glide path the beam flies (its angle error included). The dots
  // below the same top ("below the gate") as well.
  const bool below_top = y.h_gear_ft <= tg::kApproachMonitorTopHeightFt;
  if (e.roll_mode == static_cast<int>(autopilot::RollMode::kLocalizer)) {
    loc_ = true;
    max_loc_ = std::fmax(max_loc_, std::fabs(e.ils.loc_dots));
    if (below_top) {
      lat_ = loc_low_ = true;
      const double course_ft = sc_.runway.localizer_offset_ft * (loc_x_ft_ - e.ils.along_ft) / loc_x_ft_;
      max_lat_ft_ = std::fmax(max_lat_ft_, std::fabs(e.ils.cross_ft - course_ft));
      max_loc_low_ = std::fmax(max_loc_low_, std::fabs(e.ils.loc_dots));
    }
  }
  if (e.pitch_mode == static_cast<int>(autopilot::PitchMode::kGlideslope) && y.h_gear_ft >= tg::kGlideslopeMonitorFloorHeightFt) {
    gs_ = true;
    max_gs_ = std::fmax(max_gs_, std::fabs(e.ils.gs_dots));
    if (below_top) {
      vert_ = gs_low_ = true;
      max_vert_ft_ = std::fmax(max_vert_ft_, std::fabs(e.ils.height_ft - e.ils.range_to_gs_ft * tan_gs_));
      max_gs_low_ = std::fmax(max_gs_low_, std::fabs(e.ils.gs_dots));
    }
  }
  if (contact_) return;  // the approach and flare metrics end at the first row on the ground
  const double h = y.h_gear_ft, sink = -y.h_dot_gear_fps, throttle = Mean4(u.throttle);
  // The main wheels' distance past the threshold (the cg's, plus the gear's arm along the runway).
  const double cg_aft_ft = sc_.options.mass.cg_aft_of_reference_ft;
  const Vec3 arm = BodyToNed(x[kPhiRad], x[kThetaRad], x[kPsiRad] - hdg_rad_, Vec3{tg::kMainGearXFt + cg_aft_ft, 0.0, tg::kMainGearZFt});
  const double along = e.ils.along_ft + arm.x;
  if (have_prev_) {
    for (Gate& g : sink_) {
      if (std::isnan(g.value) && h_prev_ > g.h_ft && h <= g.h_ft) g.value = Lerp(sink_prev_, sink, Crossing(h_prev_, h, g.h_ft));
    }
    if (std::isnan(headwind_kt_) && h_prev_ > tg::kSinkGateMiddleHeightFt && h <= tg::kSinkGateMiddleHeightFt) {
      // The mean wind at the aircraft (the air's velocity over the ground): a headwind blows
      // against the runway's direction, a crosswind from the right toward the left.
      const double f = Crossing(h_prev_, h, tg::kSinkGateMiddleHeightFt);
      const double wn = Lerp(wn_prev_, y.wind_north_fps, f), we = Lerp(we_prev_, y.wind_east_fps, f);
      // (+ 0.0: a calm wind is 0, not -0.)
      headwind_kt_ = units::FpsToKt(-(wn * cos_hdg_ + we * sin_hdg_)) + 0.0;
      crosswind_kt_ = units::FpsToKt(-(-wn * sin_hdg_ + we * cos_hdg_)) + 0.0;
    }
    if (std::isnan(w20_kt_) && h_prev_ > tg::kSinkGateLowHeightFt && h <= tg::kSinkGateLowHeightFt) {
      // W20: the mean wind at its reference height above the runway, under the aircraft there.
      const double f = Crossing(h_prev_, h, tg::kSinkGateLowHeightFt);
      const environment::WindSample w =
          environment::MeanWindAt(sc_.env.wind, Lerp(north_prev_, x[kNorthFt], f), Lerp(east_prev_, x[kEastFt], f), tables::environment::kShearReferenceHeightFt);
      w20_kt_ = units::FpsToKt(std::hypot(w.north_fps, w.east_fps));
    }
    if (std::isnan(threshold_h_ft_) && along_prev_ < 0.0 && along >= 0.0) threshold_h_ft_ = Lerp(h_prev_, h, Crossing(along_prev_, along, 0.0));
    // The throttles' last reduction before contact: the first row of the last stretch of rows
    // each lower than the one before (a rise after it undoes it).
    if (throttle < throttle_prev_) {
      if (!throttle_falling_) retard_h_ft_ = h;
      throttle_falling_ = true;
    } else {
      throttle_falling_ = false;
      if (throttle > throttle_prev_) retard_h_ft_ = NAN;
    }
  }
  const bool in_flare = e.pitch_mode == static_cast<int>(autopilot::PitchMode::kFlare);
  if (in_flare && !flare_) {
    flare_ = true;
    flare_t0_ = have_prev_ ? t_prev_ : t_s;
    flare_h0_ = have_prev_ ? h_prev_ : h;
    flare_ve0_ = have_prev_ ? ve_prev_ : y.ve_kt;
    flare_t1_ = t_s, flare_h1_ = h, flare_ve1_ = y.ve_kt;
    flare_min_h_ft_ = h;
    balloon_ft_ = 0.0;
    max_flare_sink_fps_ = sink;
    flare_max_pitch_rad_ = x[kThetaRad];
    pitch_down_rad_ = 0.0;
    flare_max_cmd_deg_ = e.theta_cmd_deg;
    cmd_down_deg_ = 0.0;
  } else if (in_flare) {
    flare_min_h_ft_ = std::fmin(flare_min_h_ft_, h);
    balloon_ft_ = std::fmax(balloon_ft_, h - flare_min_h_ft_);
    max_flare_sink_fps_ = std::fmax(max_flare_sink_fps_, sink);
    // A flare only pitches up (issue 24): any fall of the attitude below its highest since the
    // engagement is the push-over or relapse this measures.
    flare_max_pitch_rad_ = std::fmax(flare_max_pitch_rad_, x[kThetaRad]);
    pitch_down_rad_ = std::fmax(pitch_down_rad_, flare_max_pitch_rad_ - x[kThetaRad]);
    // The law's own fall, without the gusts' wobble of the attitude: the command lowered.
    flare_max_cmd_deg_ = std::fmax(flare_max_cmd_deg_, e.theta_cmd_deg);
    cmd_down_deg_ = std::fmax(cmd_down_deg_, flare_max_cmd_deg_ - e.theta_cmd_deg);
  }
  contact_ = h <= 0.0 || y.weight_on_wheels;
  have_prev_ = true;
  t_prev_ = t_s, h_prev_ = h, sink_prev_ = sink, along_prev_ = along, ve_prev_ = y.ve_kt, throttle_prev_ = throttle;
  wn_prev_ = y.wind_north_fps, we_prev_ = y.wind_east_fps, north_prev_ = x[kNorthFt], east_prev_ = x[kEastFt];
  throttle_last_ = throttle;
}

void RunMetricsWatch::Finish(const sim::RunOutcome& out, std::array<double, kMetrics>* mp) const {
  std::array<double, kMetrics>& m = *mp;
  m[kMaxLocalizerDots] = loc_ ? max_loc_ : NAN;
  m[kMaxGlideslopeDots] = gs_ ? max_gs_ : NAN;
  m[kMaxLateralDeviation] = lat_ ? max_lat_ft_ : NAN;
  m[kMaxVerticalDeviation] = vert_ ? max_vert_ft_ : NAN;
  m[kMaxLocalizerDotsBelowGate] = loc_low_ ? max_loc_low_ : NAN;
  m[kMaxGlideslopeDotsBelowGate] = gs_low_ ? max_gs_low_ : NAN;
  m[kSinkHigh] = sink_[0].value;
  m[kSinkMiddle] = sink_[1].value;
  m[kSinkLow] = sink_[2].value;
  m[kHeadwind] = headwind_kt_;
  m[kCrosswind] = crosswind_kt_;
  m[kW20] = w20_kt_;
  m[kThresholdHeight] = threshold_h_ft_;
  if (!out.touchdown) return;
  const sim::Touchdown& t = *out.touchdown;
  if (flare_ && out.t_flare_s >= 0.0) {
    // The flare engaged between the row before its first row and that row: interpolated in time.
    const double f = flare_t1_ > flare_t0_ ? std::fmin(1.0, std::fmax(0.0, (out.t_flare_s - flare_t0_) / (flare_t1_ - flare_t0_))) : 1.0;
    m[kFlareEngageHeight] = Lerp(flare_h0_, flare_h1_, f);
    m[kFlareToContact] = t.t_s - out.t_flare_s;
    m[kFlareSpeedLoss] = Lerp(flare_ve0_, flare_ve1_, f) - t.ve_kt;
    m[kMaxFlareSink] = std::fmax(max_flare_sink_fps_, t.sink_rate_fps);
    m[kFlareBalloon] = balloon_ft_;
    m[kFlarePitchDown] = units::RadToDeg(pitch_down_rad_);
    m[kFlareCommandPitchDown] = cmd_down_deg_;
  }
  // Idle at contact, reached by a reduction that was not undone: its start is the retard (NaN:
  // not at idle, or idle all along).
  if (throttle_last_ <= 0.0) m[kRetardHeight] = retard_h_ft_;
  m[kDrift] = std::remainder(t.heading_deg - t.crab_deg - sc_.runway.heading_deg, 360.0);
  m[kSideLoadRatio] = t.side_load_ratio;
  m[kMinNacelleClearance] = t.min_nacelle_clearance_ft;
  m[kMinWingtipClearance] = t.min_wingtip_clearance_ft;
  m[kMaxOutboardGear] = t.max_outboard_gear_from_centreline_ft;
}

}  // namespace b720::campaign
