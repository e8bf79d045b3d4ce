// SPDX-License-Identifier: MIT
#include "b720/output/csv_row.h"

#include <charconv>
#include <cmath>
#include <cstring>

#include "b720/core/units.h"
#include "b720/core/wrap_deg.h"

namespace b720::sim {
namespace {

using namespace b720::eom;
using units::RadToDeg;

}  // namespace

std::array<double, kCsvColumns> CsvRowValues(double t, const StateVector& x, const Controls& u, const Outputs& y, const RowExtras& e) {
  return {t, x[kNorthFt], x[kEastFt], x[kAltitudeFt], x[kTrueAirspeedFps], RadToDeg(x[kAlphaRad]), RadToDeg(x[kBetaRad]), RadToDeg(x[kPRadps]),
                         RadToDeg(x[kQRadps]), RadToDeg(x[kRRadps]), RadToDeg(x[kPhiRad]), RadToDeg(x[kThetaRad]), RadToDeg(x[kPsiRad]),
                         y.u_fps, y.v_fps, y.w_fps, y.qbar_psf, y.mach, y.ve_kt, y.c_l, y.c_d, y.c_y, y.c_roll, y.c_m, y.c_n,
                         x[kThrust1Lbf], x[kThrust2Lbf], x[kThrust3Lbf], x[kThrust4Lbf], u.throttle[0], u.throttle[1], u.throttle[2], u.throttle[3],
                         y.elevator_deg, x[kStabilizerDeg], y.aileron_deg, y.aileron_outboard_deg, y.rudder_deg, u.spoiler_deg,
                         x[kAirbrakeDeg], x[kFlapDeg], x[kLeFlap], x[kGear], y.w_dot_fps2, y.a_n_fps2, y.n_z, y.n_y, y.h_dot_fps,
                         RadToDeg(y.gamma_rad), y.h_gear_ft, y.k_ground,
                         u.column_in, u.wheel_deg, u.pedal_in, x[kServoElevatorDeg], x[kServoAileronDeg], x[kServoRudderDeg],
                         y.spoiler_left_deg, y.spoiler_right_deg, y.elevator_tab_deg, y.aileron_tab_deg, y.rudder_tab_deg,
                         y.stick_force_lbf, y.wheel_force_lbf, y.pedal_force_lbf,
                         e.ils.along_ft, e.ils.cross_ft, e.ils.loc_error_deg, e.ils.gs_error_deg, e.ils.loc_dots, e.ils.gs_dots,
                         static_cast<double>(e.ils.last_marker_passed), static_cast<double>(e.roll_mode),
                         static_cast<double>(e.pitch_mode), e.theta_cmd_deg, e.phi_cmd_deg, e.pilot_speed_cmd_kt,
                         y.airspeed_fps, y.wind_north_fps, y.wind_east_fps, y.wind_down_fps,
                         e.turbulence[0], e.turbulence[1], e.turbulence[2], RadToDeg(e.turbulence[3]), RadToDeg(e.turbulence[4]),
                         RadToDeg(e.turbulence[5]), e.gust[0], e.gust[1], e.gust[2], e.weight_lbf, e.cg_mac,
                         u.engine_failed[0] ? 1.0 : 0.0, u.engine_failed[1] ? 1.0 : 0.0, u.engine_failed[2] ? 1.0 : 0.0,
                         u.engine_failed[3] ? 1.0 : 0.0, y.gear_load_lbf[0], y.gear_load_lbf[1], y.gear_load_lbf[2],
                         y.weight_on_wheels ? 1.0 : 0.0, units::FpsToKt(y.ground_speed_fps), RadToDeg(y.track_rad),
                         core::WrapDeg180(RadToDeg(x[kPsiRad] - y.track_rad)), e.stall_warning ? 1.0 : 0.0};
}

std::string CsvHeader() {
  return "t_s,north_ft,east_ft,h_ft,V_fps,alpha_deg,beta_deg,p_degps,q_degps,r_degps,phi_deg,theta_deg,psi_deg,"
         "u_fps,v_fps,w_fps,qbar_psf,mach,ve_kt,c_l,c_d,c_y,c_roll,c_m,c_n,"
         "thrust1_lbf,thrust2_lbf,thrust3_lbf,thrust4_lbf,throttle1,throttle2,throttle3,throttle4,"
         "elevator_deg,stabilizer_deg,aileron_deg,aileron_outboard_deg,rudder_deg,spoiler_deg,airbrake_deg,flap_deg,le_flap,gear,"
         "w_dot_fps2,a_n_fps2,n_z,n_y,h_dot_fps,gamma_deg,h_gear_ft,k_ground,"
         "column_in,wheel_deg,pedal_in,servo_elevator_deg,servo_aileron_deg,servo_rudder_deg,spoiler_left_deg,spoiler_right_deg,"
         "elevator_tab_deg,aileron_tab_deg,rudder_tab_deg,stick_force_lbf,wheel_force_lbf,pedal_force_lbf,"
         "along_runway_ft,cross_runway_ft,loc_error_deg,gs_error_deg,loc_dots,gs_dots,marker,"
         "ap_roll_mode,ap_pitch_mode,ap_theta_cmd_deg,ap_phi_cmd_deg,pilot_speed_cmd_kt,"
         "V_aero_fps,wind_north_fps,wind_east_fps,wind_down_fps,"
         "turb_u_fps,turb_v_fps,turb_w_fps,turb_p_degps,turb_q_degps,turb_r_degps,gust_u_fps,gust_v_fps,gust_w_fps,"
         "weight_lbf,cg_mac,engine1_failed,engine2_failed,engine3_failed,engine4_failed,"
         "gear_nose_lbf,gear_left_lbf,gear_right_lbf,weight_on_wheels,ground_speed_kt,track_deg,crab_deg,stall_warning\n";
}

void AppendCsvRow(std::string* o, double t, const StateVector& x, const Controls& u, const Outputs& y, const RowExtras& e) {
  const auto vals = CsvRowValues(t, x, u, y, e);
  char buf[32];
  for (int c = 0; c < kCsvColumns; ++c) {
    if (c > 0) o->push_back(',');
    // An empty field for "not applicable" (e.g. no speed target), never the text "nan".
    if (std::isfinite(vals[c])) o->append(buf, std::to_chars(buf, buf + sizeof buf, vals[c]).ptr);
  }
  o->push_back('\n');
}

void CsvRowFormatter::Append(std::string* o, double t, const StateVector& x, const Controls& u, const Outputs& y, const RowExtras& e) {
  const auto vals = CsvRowValues(t, x, u, y, e);
  // A shortest double is at most 24 characters: the row fits a fixed buffer, appended once.
  char row[kCsvColumns * (sizeof(Cell::text) + 1) + 1];
  char* p = row;
  for (int c = 0; c < kCsvColumns; ++c) {
    if (c > 0) *p++ = ',';
    const double v = vals[c];
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    Cell& cell = cells_[c];
    if (!(cell.valid && cell.bits == bits)) {
      char* q = cell.text;
      if (!std::isfinite(v)) {
        // empty field
      } else if (v > -1e4 && v < 1e4 && static_cast<double>(static_cast<int>(v)) == v && !(v == 0.0 && std::signbit(v))) {
        // Below 10^4 the plain integer is shorter than any exponent form (1e+04 has 5
        // characters), so it is what the shortest round-trip search would give.
        q = std::to_chars(q, cell.text + sizeof cell.text, static_cast<int>(v)).ptr;
      } else {
        q = std::to_chars(q, cell.text + sizeof cell.text, v).ptr;
      }
      cell.len = static_cast<std::uint8_t>(q - cell.text);
      cell.bits = bits;
      cell.valid = true;
    }
    std::memcpy(p, cell.text, cell.len);
    p += cell.len;
  }
  *p++ = '\n';
  o->append(row, p);
}

}  // namespace b720::sim
