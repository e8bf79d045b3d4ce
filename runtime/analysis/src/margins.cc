// SPDX-License-Identifier: MIT
#include "b720/analysis/margins.h"

#include <cmath>
#include <complex>
#include <limits>

#include "b720/state/state.h"
#include "b720/tables/autopilot/autopilot.h"
#include "b720/tables/autopilot/align_constants.h"
#include "b720/tables/autopilot/autopilot_constants.h"
#include "b720/tables/autopilot/ils_constants.h"
#include "b720/tables/common/scenario_limits_constants.h"
#include "b720/tables/controls/aileron_constants.h"
#include "b720/tables/controls/elevator_constants.h"
#include "b720/tables/controls/rudder_constants.h"
#include "b720/core/units.h"

namespace b720::sim {
namespace {

using namespace b720::eom;
namespace t = b720::tables::autopilot;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;
constexpr double kD = units::kDegPerRad;
constexpr double kInf = std::numeric_limits<double>::infinity();

/// A single-input loop: x' = A x + B c_in, c_out = C x + D c_in (c in servo degrees).
struct Loop {
  std::string name;
  MatrixXd a;
  VectorXd b;
  Eigen::RowVectorXd c;
  double d = 0.0;
};

/// Builds the augmented open loop: plant (16) + servo lag + extra controller states.
class Builder {
 public:
  /// `axis` picks the plant states of one axis (the symmetric trim decouples them), so the
  /// closed-loop damping speaks of that axis' modes only.
  Builder(const Linearization& lin, int surface_input, double gearing, int extra_states, std::vector<int> axis)
      : idx_(std::move(axis)), n_(static_cast<int>(idx_.size())), m_(n_ + 1 + extra_states) {
    a_ = MatrixXd::Zero(m_, m_);
    for (int i = 0; i < n_; ++i) {
      for (int j = 0; j < n_; ++j) a_(i, j) = lin.a(idx_[i], idx_[j]);
      // Surface = gearing x servo position (the servo state sits at index n_).
      a_(i, n_) = lin.b(idx_[i], surface_input) * gearing;
    }
    a_(n_, n_) = -1.0 / t::kServoTimeConstantS;
    b_ = VectorXd::Zero(m_);
    b_(n_) = 1.0 / t::kServoTimeConstantS;
    c_ = Eigen::RowVectorXd::Zero(m_);
  }
  int extra(int k) const { return n_ + 1 + k; }
  /// Position of plant state `s` (a StateIndex) in this axis' reduced state.
  int at(int s) const {
    for (int i = 0; i < n_; ++i) {
      if (idx_[i] == s) return i;
    }
    return -1;
  }
  MatrixXd& a() { return a_; }
  Eigen::RowVectorXd& c() { return c_; }
  /// A first-order low-pass of plant state `i` (deg) into extra state k with time constant tau.
  void LowPass(int k, int i, double tau) {
    a_(extra(k), at(i)) = kD / tau;
    a_(extra(k), extra(k)) = -1.0 / tau;
  }
  Loop Done(std::string name) const { return Loop{std::move(name), a_, b_, c_, 0.0}; }

 private:
  std::vector<int> idx_;
  int n_, m_;
  MatrixXd a_;
  VectorXd b_;
  Eigen::RowVectorXd c_;
};

std::complex<double> Response(const Loop& l, double w) {
  const int m = static_cast<int>(l.a.rows());
  const MatrixXcd jw = std::complex<double>(0.0, w) * MatrixXcd::Identity(m, m) - l.a.cast<std::complex<double>>();
  const VectorXcd x = jw.partialPivLu().solve(l.b.cast<std::complex<double>>());
  return (l.c.cast<std::complex<double>>() * x)(0) + l.d;
}

LoopMargins Analyse(const Loop& l) {
  LoopMargins m{l.name, kInf, NAN, kInf, NAN, 1.0, -kInf, kInf};
  // Closing the loop: c_in = c_out (the controller as implemented), L = -T.
  double prev_mag = NAN, prev_ph = NAN, prev_w = NAN;
  for (int i = 0; i <= 3000; ++i) {
    const double w = std::pow(10.0, -3.0 + 5.0 * i / 3000.0);
    const std::complex<double> lw = -Response(l, w);
    const double mag = std::abs(lw);
    double ph = std::arg(lw) * kD;
    if (i > 0) {
      while (ph - prev_ph > 180.0) ph -= 360.0;
      while (ph - prev_ph < -180.0) ph += 360.0;
    }
    if (i > 0) {
      if ((prev_mag - 1.0) * (mag - 1.0) <= 0.0 && std::isnan(m.gain_crossover_radps)) {
        const double f = (1.0 - prev_mag) / (mag - prev_mag);
        m.gain_crossover_radps = prev_w + f * (w - prev_w);
        const double p = prev_ph + f * (ph - prev_ph);
        // Distance of the loop phase from -180 deg, whichever way round.
        m.phase_margin_deg = 180.0 - std::fabs(std::remainder(p, 360.0));
      }
      const double k0 = std::floor((prev_ph + 180.0) / 360.0), k1 = std::floor((ph + 180.0) / 360.0);
      if (k0 != k1) {
        const double target = 360.0 * std::max(k0, k1) - 180.0;
        const double f = (target - prev_ph) / (ph - prev_ph);
        const double gmag = prev_mag + f * (mag - prev_mag);
        const double db = 20.0 * std::log10(gmag);
        // |L| < 1 at -180 deg: the gain may rise by -db. |L| > 1 (a low-frequency crossing of a
        // loop with integrators): the gain may fall by db before the loop goes unstable.
        if (db < 0.0 && -db < m.gain_margin_db) {
          m.gain_margin_db = -db;
          m.phase_crossover_radps = prev_w + f * (w - prev_w);
        } else if (db >= 0.0 && db < m.gain_reduction_margin_db) {
          m.gain_reduction_margin_db = db;
        }
      }
    }
    prev_mag = mag;
    prev_ph = ph;
    prev_w = w;
  }
  const MatrixXd acl = l.a + l.b * l.c / (1.0 - l.d);
  Eigen::EigenSolver<MatrixXd> es(acl);
  for (int i = 0; i < es.eigenvalues().size(); ++i) {
    const auto e = es.eigenvalues()(i);
    // Ignore the neutrally stable kinematic states (position, heading when not controlled).
    if (std::abs(e) < 1e-7) continue;
    m.max_closed_loop_re = std::fmax(m.max_closed_loop_re, e.real());
    if (std::fabs(e.imag()) > 1e-6) m.min_closed_loop_zeta = std::fmin(m.min_closed_loop_zeta, -e.real() / std::abs(e));
  }
  return m;
}

}  // namespace

std::vector<LoopMargins> AutopilotMargins(const Linearization& lin) {
  namespace tc = b720::tables::controls;
  const double ge = tc::kElevatorPerServoDegPerDeg, ga = tc::kAileronPerServoDegPerDeg, gr = tc::kRudderPerServoDegPerDeg;
  std::vector<LoopMargins> out;
  const std::vector<int> kLon = {kTrueAirspeedFps, kAlphaRad, kQRadps, kThetaRad, kAltitudeFt, kThrust1Lbf, kThrust2Lbf, kThrust3Lbf, kThrust4Lbf};
  const std::vector<int> kLat = {kBetaRad, kPRadps, kRRadps, kPhiRad, kPsiRad};
  // Pitch attitude hold: c = K_theta theta + K_q (q - lowpass(q)).
  {
    Builder b(lin, 0, ge, 1, kLon);
    b.LowPass(0, kQRadps, t::kPitchRateWashoutS);
    b.c()(b.at(kThetaRad)) = t::kPitchAttitudeGainDegPerDeg * kD;
    b.c()(b.at(kQRadps)) = t::kPitchRateGainDegPerDegps * kD;
    b.c()(b.extra(0)) = -t::kPitchRateGainDegPerDegps;
    out.push_back(Analyse(b.Done("pitch attitude hold (elevator servo)")));
  }
  // ALT HOLD around the closed pitch loop, broken at the same servo: theta_cmd = K_h (-dh) + I.
  {
    Builder b(lin, 0, ge, 2, kLon);
    b.LowPass(0, kQRadps, t::kPitchRateWashoutS);
    b.a()(b.extra(1), b.at(kAltitudeFt)) = -t::kAltitudeIntegratorGainDegPerFtS;  // I' = K_i (-dh)
    b.c()(b.at(kThetaRad)) = t::kPitchAttitudeGainDegPerDeg * kD;
    b.c()(b.at(kQRadps)) = t::kPitchRateGainDegPerDegps * kD;
    b.c()(b.extra(0)) = -t::kPitchRateGainDegPerDegps;
    b.c()(b.at(kAltitudeFt)) = t::kPitchAttitudeGainDegPerDeg * t::kAltitudeGainDegPerFt;
    b.c()(b.extra(1)) = -t::kPitchAttitudeGainDegPerDeg;
    out.push_back(Analyse(b.Done("altitude hold (with pitch loop)")));
  }
  // Roll attitude hold: c = -K_phi phi - K_p p.
  {
    Builder b(lin, 1, ga, 0, kLat);
    b.c()(b.at(kPhiRad)) = -t::kRollAttitudeGainDegPerDeg * kD;
    b.c()(b.at(kPRadps)) = -t::kRollRateGainDegPerDegps * kD;
    out.push_back(Analyse(b.Done("roll attitude hold (aileron servo)")));
  }
  // Heading hold around the roll loop: phi_cmd = K_psi (-dpsi) + I.
  {
    Builder b(lin, 1, ga, 1, kLat);
    b.a()(b.extra(0), b.at(kPsiRad)) = -t::kHeadingIntegratorGainDegPerDegS * kD;
    b.c()(b.at(kPhiRad)) = -t::kRollAttitudeGainDegPerDeg * kD;
    b.c()(b.at(kPRadps)) = -t::kRollRateGainDegPerDegps * kD;
    b.c()(b.at(kPsiRad)) = -t::kRollAttitudeGainDegPerDeg * t::kHeadingGainDegPerDeg * kD;
    b.c()(b.extra(0)) = t::kRollAttitudeGainDegPerDeg;
    out.push_back(Analyse(b.Done("heading hold (with roll loop)")));
  }
  // Yaw damper: c = K_r (r - lowpass(r)).
  {
    Builder b(lin, 2, gr, 1, kLat);
    b.LowPass(0, kRRadps, t::kYawRateWashoutS);
    b.c()(b.at(kRRadps)) = t::kYawDamperGainDegPerDegps * kD;
    b.c()(b.extra(0)) = -t::kYawDamperGainDegPerDegps;
    out.push_back(Analyse(b.Done("yaw damper (rudder servo)")));
  }
  return out;
}

namespace {

/// The LOCALIZER law around a roll loop of gains k_phi / k_p, broken at the aileron servo;
/// k_beta and k_r add the align's sideslip and yaw-rate feed-forward (0 elsewhere); align_rudder
/// closes the align's rudder law around it (the heading held to a fixed command: align.cc
/// RudderServoDeg inside the bank limit, its decrab's rate-limited command an input, not fed back).
LoopMargins LocalizerLoop(const Linearization& lin, double h_ft, double ground_speed_fps, double k_phi, double k_p, double k_beta, double k_r, bool align_rudder,
                          const char* name) {
  namespace tc = b720::tables::controls;
  namespace tcom = b720::tables::common;
  // The LOCALIZER law (autopilot.cc): phi_cmd = -K_loc D(h) e - I - K_track chi, e = the
  // offset's angle at the localizer (the blend equals the beam's error when the beam and the
  // inertial speed agree, as they do here), chi = the ground track's error.
  const std::vector<int> kLatTrack = {kBetaRad, kPRadps, kRRadps, kPhiRad, kPsiRad, kEastFt};
  Builder b(lin, 1, tc::kAileronPerServoDegPerDeg, align_rudder ? 2 : 1, kLatTrack);
  // Range to the localizer on the 3 deg path at this height, the default runway (ils.cc).
  const double range_ft = tcom::kScenarioRunwayLengthDefaultFt + t::kLocalizerBeyondFarEndFt - t::kGlideslopeAntennaPastThresholdFt +
                          h_ft / std::tan(t::kGlideslopeAngleDeg / kD);
  const double e_per_ft = kD / range_ft * t::LocDesensitization(h_ft);  // deg of law error per ft off
  const int east = b.at(kEastFt);
  b.a()(b.extra(0), east) = t::kLocIntegratorGainDegPerDegS * e_per_ft;  // I' = K_i D e
  b.c()(b.at(kPhiRad)) = -k_phi * kD;
  b.c()(b.at(kPRadps)) = -k_p * kD;
  b.c()(east) = -k_phi * t::kLocGainDegPerDeg * e_per_ft;
  b.c()(b.extra(0)) = -k_phi;
  // chi [deg] = cross-track speed / ground speed; the cross-track speed is the east row of A.
  for (int j = 0; j < static_cast<int>(kLatTrack.size()); ++j) {
    b.c()(j) += -k_phi * t::kLocPathDampingGainDegPerDeg * kD / ground_speed_fps * lin.a(kEastFt, kLatTrack[j]);
  }
  // The align's feed-forward: + sideslip asks for right aileron, + yaw rate for left.
  b.c()(b.at(kBetaRad)) += k_beta * kD;
  b.c()(b.at(kRRadps)) += -k_r * kD;
  if (align_rudder) {
    // The rudder servo (extra state 1, the same servo lag) driven by the align's law:
    // servo = K_psi (psi - cmd) + K_r r, nose right (+ psi) asking for nose-left (+) rudder.
    namespace ta = b720::tables::autopilot;
    const int servo = b.extra(1);
    for (int i = 0; i < static_cast<int>(kLatTrack.size()); ++i) {
      b.a()(i, servo) = lin.b(kLatTrack[i], 2) * tc::kRudderPerServoDegPerDeg;
    }
    b.a()(servo, servo) = -1.0 / t::kServoTimeConstantS;
    b.a()(servo, b.at(kPsiRad)) = ta::kAlignHeadingGainDegPerDeg * kD / t::kServoTimeConstantS;
    b.a()(servo, b.at(kRRadps)) = ta::kAlignYawRateGainDegPerDegps * kD / t::kServoTimeConstantS;
  }
  return Analyse(b.Done(name));
}

}  // namespace

LoopMargins LocalizerTrackMargins(const Linearization& lin, double h_ft, double ground_speed_fps) {
  return LocalizerLoop(lin, h_ft, ground_speed_fps, t::kRollAttitudeGainLocalizerDegPerDeg, t::kRollRateGainLocalizerDegPerDegps, 0.0, 0.0, false,
                       "localizer track (with roll loop)");
}

std::vector<LoopMargins> FlareLocalizerMargins(const Linearization& lin, double h_ft, double ground_speed_fps) {
  namespace ta = b720::tables::autopilot;
  // Below the flare's engagement the roll loop is the align's 20 / 30 (autopilot.cc `stiff`);
  // at and below the align's height the sideslip and yaw-rate feed-forward join it (align.yaml)
  // with the align's rudder law closed: the row only where the align flies.
  std::vector<LoopMargins> out{LocalizerLoop(lin, h_ft, ground_speed_fps, ta::kAlignRollGainDegPerDeg, ta::kAlignRollRateGainDegPerDegps, 0.0, 0.0, false,
                                             "localizer track, flare (roll 20 / 30)")};
  if (h_ft <= ta::kAlignHeightFt) {
    out.push_back(LocalizerLoop(lin, h_ft, ground_speed_fps, ta::kAlignRollGainDegPerDeg, ta::kAlignRollRateGainDegPerDegps, ta::kAlignSideslipAileronGainDegPerDeg,
                                ta::kAlignYawRateAileronGainDegPerDegps, true, "localizer track, align (+ beta, r, rudder law)"));
  }
  return out;
}

}  // namespace b720::sim
