// SPDX-License-Identifier: MIT
#include "b720/analysis/linearize.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "b720/model/aircraft_model.h"

namespace b720::sim {
namespace {

using namespace b720::eom;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kNx = kDynamicStateCount;
constexpr int kNu = 5;
constexpr int kNy = kNx + 3;

const char* const kStateNames[kNx] = {"V_fps", "alpha_rad", "beta_rad", "p_radps", "q_radps", "r_radps",
                                      "phi_rad", "theta_rad", "psi_rad", "north_ft", "east_ft", "h_ft",
                                      "thrust1_lbf", "thrust2_lbf", "thrust3_lbf", "thrust4_lbf"};
const char* const kInputNames[kNu] = {"elevator_deg", "aileron_deg", "rudder_deg", "spoiler_deg", "throttle"};

void Apply(Controls* u, int k, double delta) {
  switch (k) {
    case 0: u->elevator_deg += delta; break;
    case 1: u->aileron_deg += delta; break;
    case 2: u->rudder_deg += delta; break;
    case 3: u->spoiler_deg += delta; break;
    default: for (double& t : u->throttle) t += delta; break;
  }
}

void Eval(const StateVector& x, const Controls& u, const Environment& env, const ModelOptions& opt, Eigen::VectorXd* f,
          Eigen::VectorXd* y) {
  StateVector d;
  Outputs o;
  Derivatives(x, u, env, opt, &d, &o);
  f->resize(kNx);
  y->resize(kNy);
  for (std::size_t i = 0; i < kNx; ++i) {
    (*f)[i] = d[i];
    (*y)[i] = x[i];
  }
  (*y)[kNx] = o.n_z;
  (*y)[kNx + 1] = o.n_y;
  (*y)[kNx + 2] = o.h_dot_fps;
}

Mode MakeMode(std::string name, std::complex<double> l) {
  Mode m{std::move(name), l.real(), std::fabs(l.imag()), std::abs(l), 0.0, kNan, kNan};
  m.zeta = m.wn_radps > 0.0 ? -l.real() / m.wn_radps : 0.0;
  if (l.real() < 0.0) m.t_half_s = std::log(2.0) / -l.real();
  if (l.real() > 0.0) m.t_double_s = std::log(2.0) / l.real();
  return m;
}

}  // namespace

Linearization Linearize(const StateVector& x0, const Controls& u0, const Environment& env, const ModelOptions& opt) {
  Linearization lin;
  for (const char* s : kStateNames) lin.states.emplace_back(s);
  for (const char* s : kInputNames) lin.inputs.emplace_back(s);
  for (const char* s : kStateNames) lin.outputs.emplace_back(s);
  lin.outputs.insert(lin.outputs.end(), {"n_z", "n_y", "h_dot_fps"});
  lin.a.resize(kNx, kNx);
  lin.b.resize(kNx, kNu);
  lin.c.resize(kNy, kNx);
  lin.d.resize(kNy, kNu);
  Eigen::VectorXd fp, fm, yp, ym;
  for (std::size_t k = 0; k < kNx; ++k) {
    const double h = (k == kTrueAirspeedFps || k >= kNorthFt) ? 1e-3 : 1e-6;
    StateVector xp = x0, xm = x0;
    xp[k] += h;
    xm[k] -= h;
    Eval(xp, u0, env, opt, &fp, &yp);
    Eval(xm, u0, env, opt, &fm, &ym);
    lin.a.col(k) = (fp - fm) / (2.0 * h);
    lin.c.col(k) = (yp - ym) / (2.0 * h);
  }
  for (int k = 0; k < kNu; ++k) {
    const double h = k == 4 ? 1e-5 : 1e-4;
    Controls up = u0, um = u0;
    Apply(&up, k, h);
    Apply(&um, k, -h);
    Eval(x0, up, env, opt, &fp, &yp);
    Eval(x0, um, env, opt, &fm, &ym);
    lin.b.col(k) = (fp - fm) / (2.0 * h);
    lin.d.col(k) = (yp - ym) / (2.0 * h);
  }
  lin.modes = IdentifyModes(lin.a);
  return lin;
}

std::vector<Mode> IdentifyModes(const Eigen::MatrixXd& a) {
  std::vector<Mode> modes;
  auto block = [&](std::initializer_list<std::size_t> idx) {
    Eigen::MatrixXd m(idx.size(), idx.size());
    int i = 0;
    for (auto r : idx) {
      int j = 0;
      for (auto c : idx) m(i, j++) = a(r, c);
      ++i;
    }
    Eigen::EigenSolver<Eigen::MatrixXd> es(m);
    std::vector<std::complex<double>> ev(es.eigenvalues().begin(), es.eigenvalues().end());
    return ev;
  };
  // Longitudinal: two oscillatory pairs; the faster is the short period.
  auto lon = block({kTrueAirspeedFps, kAlphaRad, kQRadps, kThetaRad});
  std::vector<std::complex<double>> pairs, reals;
  for (auto l : lon) (l.imag() > 1e-9 ? pairs : (std::fabs(l.imag()) <= 1e-9 ? reals : pairs)).push_back(l);
  std::vector<std::complex<double>> up;
  for (auto l : pairs) if (l.imag() > 0) up.push_back(l);
  std::sort(up.begin(), up.end(), [](auto p, auto q) { return std::abs(p) > std::abs(q); });
  if (up.size() == 2) {
    modes.push_back(MakeMode("short period", up[0]));
    modes.push_back(MakeMode("phugoid", up[1]));
  } else {
    // A split short period or phugoid shows as real roots: fastest real ones are short period.
    std::sort(reals.begin(), reals.end(), [](auto p, auto q) { return std::abs(p) > std::abs(q); });
    if (up.size() == 1) {
      const bool fast = reals.empty() || std::abs(up[0]) > std::abs(reals[0]);
      modes.push_back(MakeMode(fast ? "short period" : "phugoid", up[0]));
      for (auto l : reals) modes.push_back(MakeMode(fast ? "phugoid (real root)" : "short period (real root)", l));
    } else {
      for (std::size_t i = 0; i < reals.size(); ++i) modes.push_back(MakeMode(i < 2 ? "short period (real root)" : "phugoid (real root)", reals[i]));
    }
  }
  // Lateral-directional: one pair (Dutch roll), fast real root (roll), slow real root (spiral).
  auto lat = block({kBetaRad, kPRadps, kRRadps, kPhiRad});
  std::vector<std::complex<double>> lreal;
  for (auto l : lat) {
    if (l.imag() > 1e-9) modes.push_back(MakeMode("Dutch roll", l));
    else if (std::fabs(l.imag()) <= 1e-9) lreal.push_back(l);
  }
  std::sort(lreal.begin(), lreal.end(), [](auto p, auto q) { return std::abs(p) > std::abs(q); });
  for (std::size_t i = 0; i < lreal.size(); ++i) {
    const char* n = i == 0 ? "roll subsidence" : (i == lreal.size() - 1 ? "spiral" : "other");
    modes.push_back(MakeMode(n, lreal[i]));
  }
  return modes;
}

}  // namespace b720::sim
