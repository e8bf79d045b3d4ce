// SPDX-License-Identifier: MIT
// The session's published state (GET /api/state, the panel's stream) and its limits: the JSON the
// page reads, built with the writer.
#include "b720/realtime/session.h"

#include <algorithm>
#include <cmath>

#include "b720/autopilot/mode_logic.h"
#include "b720/core/format.h"
#include "b720/core/units.h"
#include "b720/output/json.h"
#include "b720/tables/autopilot/approach_guard_constants.h"
#include "b720/tables/autopilot/ils_constants.h"
#include "b720/tables/common/realtime_constants.h"

namespace b720::realtime {
namespace {

using core::FormatNumber;
using sim::JsonWriter;

const char* RollModeKey(autopilot::RollMode m) {
  switch (m) {
    case autopilot::RollMode::kAttitude: return "attitude";
    case autopilot::RollMode::kHeading: return "heading";
    case autopilot::RollMode::kLocalizerArmed: return "localizer_armed";
    case autopilot::RollMode::kLocalizer: return "localizer";
  }
  return "attitude";
}

const char* PitchModeKey(autopilot::PitchMode m) {
  switch (m) {
    case autopilot::PitchMode::kAttitude: return "attitude";
    case autopilot::PitchMode::kAltitudeHold: return "altitude_hold";
    case autopilot::PitchMode::kGlideslope: return "glideslope";
    case autopilot::PitchMode::kFlare: return "flare";
    case autopilot::PitchMode::kGoAround: return "go_around";
  }
  return "attitude";
}

}  // namespace

ApView ViewOf(const autopilot::Autopilot& ap) {
  return ApView{ap.pitch_engaged(), ap.roll_engaged(), ap.yaw_engaged(), ap.roll_mode(), ap.pitch_mode(), ap.selection(), &ap.events(), &ap.alerts()};
}

std::string Session::StateWithOutcome() const {
  sim::JsonWriter w = state_head_;
  if (outcome_.empty()) w.Key("outcome").Null();
  else w.Key("outcome").Value(outcome_);
  w.EndObject();
  return w.str();
}

std::string Session::State(std::uint64_t* version) const {
  const std::lock_guard<std::mutex> lock(m_);
  if (version) *version = state_version_;
  return state_;
}

bool Session::WaitForState(std::uint64_t version, std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(m_);
  return state_cv_.wait_for(lock, timeout, [&] { return state_version_ > version || quit_; }) && !quit_;
}

std::string Session::LimitsJson() const {
  JsonWriter w;
  auto range = [&](const char* k, sim::Channel c) {
    const sim::Travel t = sim::TravelOf(c);
    w.Key(k).BeginArray().Value(t.lo).Value(t.hi).EndArray();
  };
  w.BeginObject();
  range("column_in", sim::Channel::kColumn);
  range("wheel_deg", sim::Channel::kWheel);
  range("pedal_in", sim::Channel::kPedal);
  range("flaps_deg", sim::Channel::kFlaps);
  range("speed_brake_deg", sim::Channel::kAirbrake);
  range("throttle", sim::Channel::kThrottle);
  w.EndObject();
  return w.str();
}

void Session::Publish(double t, const eom::StateVector& x, const eom::Controls& u, const eom::Outputs& y, const sim::RowExtras& e, const ApView& ap,
                      const std::vector<autopilot::ModeEvent>& log) {
  using namespace eom;
  using units::RadToDeg;
  namespace ti = tables::autopilot;
  const PacingStats ps = pacer_ ? pacer_->Stats() : PacingStats{};
  JsonWriter w;
  w.BeginObject();
  bool frozen = false;
  double scale = 1.0;
  {
    const std::lock_guard<std::mutex> lock(m_);
    frozen = frozen_;
    scale = opt_.time_scale;
  }
  w.Key("t_s").Value(t).Key("frozen").Value(frozen).Key("time_scale").Value(scale).Key("scenario").Value(sc_->name);
  // b720 has no pitot-static model: the indicated airspeed shown is the equivalent airspeed
  // (within about 1 kt of calibrated below 10,000 ft at these speeds).
  w.Key("ias_kt").Value(y.ve_kt).Key("ve_kt").Value(y.ve_kt).Key("tas_kt").Value(units::FpsToKt(x[kTrueAirspeedFps])).Key("mach").Value(y.mach);
  w.Key("alt_ft").Value(x[kAltitudeFt]).Key("h_gear_ft").Value(y.h_gear_ft).Key("vs_fpm").Value(y.h_dot_fps * 60.0);
  w.Key("pitch_deg").Value(RadToDeg(x[kThetaRad])).Key("bank_deg").Value(RadToDeg(x[kPhiRad]));
  w.Key("heading_deg").Value(std::fmod(RadToDeg(x[kPsiRad]) + 720.0, 360.0)).Key("track_deg").Value(std::fmod(RadToDeg(y.track_rad) + 720.0, 360.0));
  w.Key("alpha_deg").Value(RadToDeg(x[kAlphaRad])).Key("beta_deg").Value(RadToDeg(x[kBetaRad])).Key("gamma_deg").Value(RadToDeg(y.gamma_rad));
  w.Key("stall_warning").Value(e.stall_warning);
  w.Key("n_z").Value(y.n_z).Key("ground_speed_kt").Value(units::FpsToKt(y.ground_speed_fps));
  {
    const ils::IlsSignals& il = e.ils;
    static const char* const kMarker[] = {"none", "outer", "middle", "inner"};
    const double to_go = -il.along_ft, lit = tables::common::kMarkerLitHalfLengthFt;
    const bool active = std::fabs(to_go - ti::kOuterMarkerDistanceFt) < lit || std::fabs(to_go - ti::kMiddleMarkerDistanceFt) < lit ||
                        std::fabs(to_go - ti::kInnerMarkerDistanceFt) < lit;
    const char* over = std::fabs(to_go - ti::kOuterMarkerDistanceFt) < lit    ? "outer"
                       : std::fabs(to_go - ti::kMiddleMarkerDistanceFt) < lit ? "middle"
                       : std::fabs(to_go - ti::kInnerMarkerDistanceFt) < lit  ? "inner"
                                                                              : kMarker[static_cast<int>(il.last_marker_passed)];
    w.Key("ils").BeginObject().Key("loc_dots").Value(il.loc_dots).Key("gs_dots").Value(il.gs_dots).Key("along_ft").Value(il.along_ft);
    w.Key("cross_ft").Value(il.cross_ft).Key("height_ft").Value(il.height_ft).Key("marker").Value(over).Key("marker_active").Value(active);
    w.Key("glideslope_angle_deg").Value(ti::kGlideslopeAngleDeg + sc_->runway.glideslope_angle_error_deg).EndObject();
  }
  {
    const autopilot::Selection& s = ap.selection;
    w.Key("ap").BeginObject().Key("pitch_engaged").Value(ap.pitch_engaged).Key("roll_engaged").Value(ap.roll_engaged);
    w.Key("yaw_engaged").Value(ap.yaw_engaged).Key("roll_mode").Value(RollModeKey(ap.roll_mode)).Key("pitch_mode").Value(PitchModeKey(ap.pitch_mode));
    w.Key("selectors").BeginObject().Key("manual").Value(s.manual).Key("localizer").Value(s.localizer).Key("alt_hold").Value(s.alt_hold);
    w.Key("gs_auto").Value(s.gs_auto).Key("gs_man").Value(s.gs_man).EndObject();
    w.Key("theta_cmd_deg").Value(e.theta_cmd_deg).Key("phi_cmd_deg").Value(e.phi_cmd_deg).Key("speed_target_kt").Value(e.pilot_speed_cmd_kt);
    w.EndObject();
  }
  w.Key("engines").BeginArray();
  for (int k = 0; k < 4; ++k) {
    w.BeginObject().Key("throttle").Value(u.throttle[k]).Key("thrust_lbf").Value(x[kThrust1Lbf + k]).Key("failed").Value(u.engine_failed[k]).EndObject();
  }
  w.EndArray();
  w.Key("config").BeginObject().Key("flaps_deg").Value(x[kFlapDeg]).Key("flap_cmd_deg").Value(u.flap_cmd_deg).Key("gear").Value(x[kGear]);
  w.Key("gear_cmd").Value(u.gear_cmd).Key("speed_brake_deg").Value(x[kAirbrakeDeg]).Key("stabilizer_deg").Value(x[kStabilizerDeg]).EndObject();
  w.Key("controls").BeginObject().Key("column_in").Value(u.column_in).Key("wheel_deg").Value(u.wheel_deg).Key("pedal_in").Value(u.pedal_in);
  w.Key("elevator_deg").Value(y.elevator_deg).Key("aileron_deg").Value(y.aileron_deg).Key("rudder_deg").Value(y.rudder_deg);
  w.Key("stick_force_lbf").Value(y.stick_force_lbf).Key("wheel_force_lbf").Value(y.wheel_force_lbf).Key("pedal_force_lbf").Value(y.pedal_force_lbf);
  w.EndObject();
  w.Key("position").BeginObject().Key("north_ft").Value(x[kNorthFt]).Key("east_ft").Value(x[kEastFt]).EndObject();
  const ils::Runway& r = sc_->runway;
  w.Key("runway").BeginObject().Key("heading_deg").Value(r.heading_deg).Key("length_ft").Value(r.length_ft).Key("width_ft").Value(r.width_ft);
  w.Key("threshold_north_ft").Value(r.threshold_north_ft).Key("threshold_east_ft").Value(r.threshold_east_ft).Key("elevation_ft").Value(r.elevation_ft);
  w.EndObject();
  {
    // The weather in force (what the instructor changes from).
    const sim::LiveChanges::Weather wx = CurrentWeather();
    static const char* const kIntensity[] = {"light", "moderate", "severe"};
    w.Key("weather").BeginObject().Key("wind_from_deg").Value(wx.wind_from_deg).Key("wind_speed_kt").Value(wx.wind_speed_kt);
    w.Key("isa_deviation_degC").Value(wx.isa_deviation_degC).Key("turbulence");
    if (!wx.turbulence.on) w.Value("off");
    else if (wx.turbulence.w20_kt || wx.turbulence.sigma_fps) w.Value("scenario");
    else w.Value(kIntensity[static_cast<int>(wx.turbulence.intensity)]);
    w.EndObject();
  }
  w.Key("alerts").BeginArray();
  for (const Source& s : sources_) {
    if (s.stale) w.Value("stale input: " + std::string(s.name) + ", no packet for more than " + FormatNumber(opt_.stale_timeout_s) + " s");
  }
  if (fdm_errors_ > 0) w.Value("FlightGear FDM output: " + std::to_string(fdm_errors_) + " packets not sent");
  if (ap.alerts != nullptr) {
    // The approach guards' latest alerts (bounded: tables/autopilot/approach_guard.yaml panel_alerts_max).
    const std::size_t n = ap.alerts->size(), keep = static_cast<std::size_t>(ti::kPanelAlertsMax);
    for (std::size_t i = n > keep ? n - keep : 0; i < n; ++i) {
      const autopilot::Alert& a = (*ap.alerts)[i];
      w.Value(FormatNumber(std::round(a.t_s)) + " s " + a.what + ": " + a.why);
    }
  }
  w.EndArray();
  // The last 14 lines of the log (what the panel has room for): scenario, pilot, panel and
  // autopilot events, in time order.
  {
    std::vector<const autopilot::ModeEvent*> last;
    static const std::vector<autopilot::ModeEvent> kNone;
    const auto& ae = ap.events ? *ap.events : kNone;
    for (std::size_t i = log.size() > 14 ? log.size() - 14 : 0; i < log.size(); ++i) last.push_back(&log[i]);
    for (std::size_t i = ae.size() > 14 ? ae.size() - 14 : 0; i < ae.size(); ++i) last.push_back(&ae[i]);
    std::stable_sort(last.begin(), last.end(), [](const auto* a, const auto* b) { return a->t_s < b->t_s; });
    w.Key("log").BeginArray();
    for (std::size_t i = last.size() > 14 ? last.size() - 14 : 0; i < last.size(); ++i) {
      w.BeginObject().Key("t_s").Value(last[i]->t_s).Key("what").Value(last[i]->what).EndObject();
    }
    w.EndArray();
  }
  w.Key("realtime").BeginObject().Key("frames").Value(ps.frames).Key("overruns").Value(ps.overruns).Key("slips").Value(ps.slips);
  w.Key("max_late_ms").Value(ps.max_late_ms).EndObject();
  {
    // The state without its outcome is kept as a writer, so that Hold can give the last state its
    // outcome by writing the value, not by editing the text.
    const std::lock_guard<std::mutex> lock(m_);
    state_head_ = std::move(w);
    state_head_fresh_ = true;
    state_ = StateWithOutcome();
    ++state_version_;
  }
  state_cv_.notify_all();
}

}  // namespace b720::realtime
