// SPDX-License-Identifier: MIT
// Dryden turbulence: intensity and scale-length laws, sample sigmas against the spectra's
// integrals, Welch spectra against the Dryden PSD, the exact discretisation (lag-1
// autocorrelation), the deterministic log and noise streams, and seed reproducibility.

#include "b720/environment/turbulence.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "b720/tables/aircraft/aircraft_constants.h"

namespace {

using b720::environment::DeterministicLog;
using b720::environment::DrydenTurbulence;
using b720::environment::NormalStream;
using b720::environment::TurbulenceSample;
using b720::environment::TurbulenceSpec;

constexpr double kPi = std::numbers::pi;
constexpr double kDt = 0.01;      // 100 Hz
constexpr double kV = 220.0;      // ft/s
constexpr int kSteps = 4000000;   // 40,000 s: about 2,500 correlation times of u at 5000 ft
constexpr double kFpsPerKt = 1852.0 / 3600.0 / 0.3048;
const double kSpan = b720::tables::aircraft::kWingSpanFt;

TurbulenceSpec Moderate(std::uint64_t seed = 1) {
  TurbulenceSpec s;
  s.on = true;
  s.seed = seed;
  return s;
}

std::vector<TurbulenceSample> RunTurbulence(const TurbulenceSpec& spec, double h_ft, double v_fps, int n, double dt = kDt) {
  DrydenTurbulence t(spec, kSpan, dt);
  std::vector<TurbulenceSample> out(static_cast<size_t>(n));
  for (auto& s : out) s = t.Next(h_ft, v_fps);
  return out;
}

std::vector<double> Column(const std::vector<TurbulenceSample>& x, double TurbulenceSample::*m, size_t skip = 0) {
  std::vector<double> c;
  c.reserve(x.size() - skip);
  for (size_t i = skip; i < x.size(); ++i) c.push_back(x[i].*m);
  return c;
}

double Rms(const std::vector<double>& x) {
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double s = 0.0;
  for (double v : x) s += (v - mean) * (v - mean);
  return std::sqrt(s / static_cast<double>(x.size()));
}

double Lag1(const std::vector<double>& x) {
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double c0 = 0.0, c1 = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    c0 += (x[i] - mean) * (x[i] - mean);
    if (i + 1 < x.size()) c1 += (x[i] - mean) * (x[i + 1] - mean);
  }
  return c1 / c0;
}

// In-place iterative radix-2 FFT (n a power of two).
void Fft(std::vector<std::complex<double>>& a) {
  const size_t n = a.size();
  for (size_t i = 1, j = 0; i < n; ++i) {
    size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  std::vector<std::complex<double>> tw(n / 2);
  for (size_t k = 0; k < n / 2; ++k) tw[k] = std::polar(1.0, -2.0 * kPi * static_cast<double>(k) / static_cast<double>(n));
  for (size_t len = 2; len <= n; len <<= 1) {
    const size_t stride = n / len;
    for (size_t i = 0; i < n; i += len) {
      for (size_t k = 0; k < len / 2; ++k) {
        const auto u = a[i + k], v = a[i + k + len / 2] * tw[k * stride];
        a[i + k] = u + v;
        a[i + k + len / 2] = u - v;
      }
    }
  }
}

// Welch: Hann windows of n points, half overlap, segment mean removed; one-sided PSD per rad/s
// (integrates over omega to the variance). Bin k is at omega = 2 pi k / (n dt).
std::vector<double> Welch(const std::vector<double>& x, size_t n, double dt) {
  std::vector<double> w(n), psd(n / 2 + 1, 0.0);
  double w2 = 0.0;
  for (size_t i = 0; i < n; ++i) {
    w[i] = 0.5 - 0.5 * std::cos(2.0 * kPi * static_cast<double>(i) / static_cast<double>(n));
    w2 += w[i] * w[i];
  }
  std::vector<std::complex<double>> buf(n);
  int segments = 0;
  for (size_t start = 0; start + n <= x.size(); start += n / 2, ++segments) {
    double mean = 0.0;
    for (size_t i = 0; i < n; ++i) mean += x[start + i];
    mean /= static_cast<double>(n);
    for (size_t i = 0; i < n; ++i) buf[i] = (x[start + i] - mean) * w[i];
    Fft(buf);
    for (size_t k = 0; k <= n / 2; ++k) psd[k] += std::norm(buf[k]);
  }
  // |X|^2 dt / (sum w^2) is the two-sided PSD per Hz; x2 one-sided, / 2 pi per rad/s.
  for (double& p : psd) p *= 2.0 * dt / (w2 * segments) / (2.0 * kPi);
  return psd;
}

// MIL-F-8785C Dryden temporal spectra, one-sided per rad/s.
double PhiU(double s, double l, double v, double om) { return s * s * 2.0 * l / (kPi * v) / (1.0 + std::pow(l * om / v, 2)); }
double PhiVW(double s, double l, double v, double om) {
  const double x = std::pow(l * om / v, 2);
  return s * s * l / (kPi * v) * (1.0 + 3.0 * x) / ((1.0 + x) * (1.0 + x));
}

// int_0^inf f(omega) d omega by Simpson in log omega over 1e-8..1e8 rad/s.
double Integrate(const std::function<double(double)>& f) {
  const double a = std::log(1e-8), b = std::log(1e8);
  const int n = 200000;
  const double h = (b - a) / n;
  double s = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double t = a + h * i, om = std::exp(t);
    const double c = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    s += c * f(om) * om;
  }
  return s * h / 3.0;
}

// Worst band error in dB of a Welch spectrum against theory over 0.01..10 rad/s, bands of a
// third of a decade, each band's mean against the theory's mean over the same bins.
double WorstBandDb(const std::vector<double>& psd, size_t n, double dt, const std::function<double(double)>& phi) {
  const double dom = 2.0 * kPi / (static_cast<double>(n) * dt);
  double worst = 0.0;
  for (int b = 0; b < 9; ++b) {
    const double lo = 0.01 * std::pow(10.0, b / 3.0), hi = 0.01 * std::pow(10.0, (b + 1) / 3.0);
    double m = 0.0, t = 0.0;
    int count = 0;
    for (size_t k = 1; k < psd.size(); ++k) {
      const double om = dom * static_cast<double>(k);
      if (om < lo || om >= hi) continue;
      m += psd[k];
      t += phi(om);
      ++count;
    }
    EXPECT_GT(count, 0) << "band " << lo << ".." << hi;
    const double db = 10.0 * std::log10(m / t);
    std::printf("  band %.4f..%.4f rad/s (%d bins): %+.3f dB\n", lo, hi, count, db);
    worst = std::max(worst, std::fabs(db));
  }
  return worst;
}

// Long runs shared by the statistical tests (computed once).
struct LongRun {
  double h_ft;
  std::vector<TurbulenceSample> x;
};
const LongRun& RunAt(double h_ft) {
  static LongRun low{500.0, RunTurbulence(Moderate(7), 500.0, kV, kSteps)};
  static LongRun high{5000.0, RunTurbulence(Moderate(8), 5000.0, kV, kSteps)};
  return h_ft < 1000.0 ? low : high;
}

class DrydenStatsTest : public ::testing::TestWithParam<double> {};

TEST_P(DrydenStatsTest, LinearSigmasWithinFivePercent) {
  const LongRun& r = RunAt(GetParam());
  const auto prm = DrydenTurbulence(Moderate(), kSpan, kDt).ParametersAt(r.h_ft);
  const double su = Rms(Column(r.x, &TurbulenceSample::u_fps));
  const double sv = Rms(Column(r.x, &TurbulenceSample::v_fps));
  const double sw = Rms(Column(r.x, &TurbulenceSample::w_fps));
  EXPECT_NEAR(su / prm.sigma_u_fps, 1.0, 0.05) << "sigma_u " << su << " vs " << prm.sigma_u_fps;
  EXPECT_NEAR(sv / prm.sigma_v_fps, 1.0, 0.05) << "sigma_v " << sv << " vs " << prm.sigma_v_fps;
  EXPECT_NEAR(sw / prm.sigma_w_fps, 1.0, 0.05) << "sigma_w " << sw << " vs " << prm.sigma_w_fps;
  std::printf("h %.0f ft: sigma u %.4f/%.4f v %.4f/%.4f w %.4f/%.4f ft/s\n", r.h_ft, su, prm.sigma_u_fps, sv,
              prm.sigma_v_fps, sw, prm.sigma_w_fps);
}

TEST_P(DrydenStatsTest, RotationalSigmasMatchTheSpectraIntegrals) {
  const LongRun& r = RunAt(GetParam());
  const DrydenTurbulence t(Moderate(), kSpan, kDt);
  const auto prm = t.ParametersAt(r.h_ft);
  const double b = kSpan, v = kV;
  // Phi_p, and Phi_q, Phi_r as |span lag|^2 (omega/V)^2 times Phi_w, Phi_v (MIL-F-8785C 3.7.1.1).
  const double sp2 = Integrate([&](double om) {
    return prm.sigma_w_fps * prm.sigma_w_fps / (v * prm.l_w_ft) * 0.8 * std::cbrt(kPi * prm.l_w_ft / (4.0 * b)) /
           (1.0 + std::pow(4.0 * b * om / (kPi * v), 2));
  });
  const double sq2 = Integrate([&](double om) {
    return std::pow(om / v, 2) / (1.0 + std::pow(4.0 * b * om / (kPi * v), 2)) * PhiVW(prm.sigma_w_fps, prm.l_w_ft, v, om);
  });
  const double sr2 = Integrate([&](double om) {
    return std::pow(om / v, 2) / (1.0 + std::pow(3.0 * b * om / (kPi * v), 2)) * PhiVW(prm.sigma_v_fps, prm.l_v_ft, v, om);
  });
  EXPECT_NEAR(t.SigmaPRadpsAt(r.h_ft) / std::sqrt(sp2), 1.0, 1e-6) << "closed-form sigma_p vs the PSD integral";
  // Skip the q, r start (they begin at zero): 6000 steps = 60 s, many 4b/(pi V) = 0.76 s.
  const double sp = Rms(Column(r.x, &TurbulenceSample::p_radps));
  const double sq = Rms(Column(r.x, &TurbulenceSample::q_radps, 6000));
  const double sr = Rms(Column(r.x, &TurbulenceSample::r_radps, 6000));
  EXPECT_NEAR(sp / std::sqrt(sp2), 1.0, 0.05);
  EXPECT_NEAR(sq / std::sqrt(sq2), 1.0, 0.05);
  EXPECT_NEAR(sr / std::sqrt(sr2), 1.0, 0.05);
  std::printf("h %.0f ft: sigma p %.6f/%.6f q %.6f/%.6f r %.6f/%.6f rad/s\n", r.h_ft, sp, std::sqrt(sp2), sq,
              std::sqrt(sq2), sr, std::sqrt(sr2));
}

TEST_P(DrydenStatsTest, WelchSpectraWithinOneAndAHalfDbOfDryden) {
  // Band 0.01..10 rad/s. Nyquist is 314 rad/s; the sampled (exact) process carries the
  // continuous spectrum folded about it, which adds less than 0.01 dB below 10 rad/s (the
  // Dryden PSDs fall as omega^-2) but grows towards Nyquist, so the band stops a decade and a
  // half short of it. 2^16-point segments (655 s) resolve 0.0096 rad/s.
  const LongRun& r = RunAt(GetParam());
  const auto prm = DrydenTurbulence(Moderate(), kSpan, kDt).ParametersAt(r.h_ft);
  const size_t n = size_t{1} << 16;
  const double du = WorstBandDb(Welch(Column(r.x, &TurbulenceSample::u_fps), n, kDt), n, kDt,
                                [&](double om) { return PhiU(prm.sigma_u_fps, prm.l_u_ft, kV, om); });
  const double dv = WorstBandDb(Welch(Column(r.x, &TurbulenceSample::v_fps), n, kDt), n, kDt,
                                [&](double om) { return PhiVW(prm.sigma_v_fps, prm.l_v_ft, kV, om); });
  const double dw = WorstBandDb(Welch(Column(r.x, &TurbulenceSample::w_fps), n, kDt), n, kDt,
                                [&](double om) { return PhiVW(prm.sigma_w_fps, prm.l_w_ft, kV, om); });
  EXPECT_LT(du, 1.5);
  EXPECT_LT(dv, 1.5);
  EXPECT_LT(dw, 1.5);
  std::printf("h %.0f ft: worst band error u %.3f v %.3f w %.3f dB\n", r.h_ft, du, dv, dw);
}

INSTANTIATE_TEST_SUITE_P(Heights, DrydenStatsTest, ::testing::Values(500.0, 5000.0));

TEST(DrydenDiscretisationTest, LagOneAutocorrelationIsExactAtFineAndCoarseSteps) {
  // u: exp(-V dt/L); w: the Dryden correlation (1 - r/2) e^{-r}, r = V dt/L, sampled exactly.
  // The coarse step (1 s, r = 0.23 for u, 0.44 for w) tells an exact scheme from an Euler one:
  // 1 - r differs from e^{-r} by 0.025 for u, ten times the tolerance.
  for (const double dt : {kDt, 1.0}) {
    const int n = dt == kDt ? kSteps : 1000000;
    std::vector<TurbulenceSample> coarse;
    if (dt != kDt) coarse = RunTurbulence(Moderate(3), 500.0, kV, n, dt);
    const auto& x = dt == kDt ? RunAt(500.0).x : coarse;
    const auto prm = DrydenTurbulence(Moderate(), kSpan, dt).ParametersAt(500.0);
    const double ru = kV * dt / prm.l_u_ft, rw = kV * dt / prm.l_w_ft;
    const double au = std::exp(-ru), aw = (1.0 - rw / 2.0) * std::exp(-rw);
    // Standard error of a lag-1 sample autocorrelation of an AR(1)-like series: sqrt((1-a^2)/n).
    const double tol_u = 4.0 * std::sqrt((1.0 - au * au) / n), tol_w = 4.0 * std::sqrt((1.0 - aw * aw) / n);
    const double gu = Lag1(Column(x, &TurbulenceSample::u_fps)), gw = Lag1(Column(x, &TurbulenceSample::w_fps));
    EXPECT_NEAR(gu, au, tol_u) << "dt " << dt;
    EXPECT_NEAR(gw, aw, tol_w) << "dt " << dt;
    std::printf("dt %.2f s: lag-1 u %.6f (exact %.6f, tol %.1e)  w %.6f (exact %.6f, tol %.1e)\n", dt, gu, au, tol_u, gw,
                aw, tol_w);
  }
}

TEST(DrydenDiscretisationTest, CoarseStepKeepsTheVariance) {
  const auto x = RunTurbulence(Moderate(5), 500.0, kV, 1000000, 1.0);
  const auto prm = DrydenTurbulence(Moderate(), kSpan, 1.0).ParametersAt(500.0);
  EXPECT_NEAR(Rms(Column(x, &TurbulenceSample::u_fps)) / prm.sigma_u_fps, 1.0, 0.03);
  EXPECT_NEAR(Rms(Column(x, &TurbulenceSample::w_fps)) / prm.sigma_w_fps, 1.0, 0.03);
}

TEST(DrydenLawsTest, LowAltitudeLawsAtThreeHeights) {
  const DrydenTurbulence t(Moderate(), kSpan, kDt);
  const double sigma_w = 0.1 * 30.0 * kFpsPerKt;
  for (const double h : {20.0, 100.0, 500.0}) {
    const double base = 0.177 + 0.000823 * h;
    const auto p = t.ParametersAt(h);
    EXPECT_NEAR(p.l_w_ft, h, 1e-12);
    EXPECT_NEAR(p.l_u_ft, h / std::pow(base, 1.2), 1e-9 * h);
    EXPECT_DOUBLE_EQ(p.l_v_ft, p.l_u_ft);
    EXPECT_NEAR(p.sigma_w_fps, sigma_w, 1e-12);
    EXPECT_NEAR(p.sigma_u_fps, sigma_w / std::pow(base, 0.4), 1e-12);
    EXPECT_DOUBLE_EQ(p.sigma_v_fps, p.sigma_u_fps);
  }
  // Below the 10 ft floor the 10 ft values hold.
  const auto floor = t.ParametersAt(10.0), below = t.ParametersAt(2.0);
  EXPECT_EQ(below.l_w_ft, floor.l_w_ft);
  EXPECT_EQ(below.sigma_u_fps, floor.sigma_u_fps);
}

TEST(DrydenLawsTest, IntensitiesSelectW20AndExceedanceRows) {
  // W20 15 / 30 / 45 kt at 100 ft; POE rows 1e-2 / 1e-3 / 1e-5 at 5000 ft (between the 3750 and
  // 7500 ft columns: 7.4 -> 6.7, 10.6 -> 10.1, 23.0 -> 23.6 ft/s, one third of the way).
  const struct {
    TurbulenceSpec::Intensity i;
    double w20_kt, sigma_5000_fps;
  } cases[] = {{TurbulenceSpec::Intensity::kLight, 15.0, 7.4 - 0.7 / 3.0},
               {TurbulenceSpec::Intensity::kModerate, 30.0, 10.6 - 0.5 / 3.0},
               {TurbulenceSpec::Intensity::kSevere, 45.0, 23.0 + 0.6 / 3.0}};
  for (const auto& c : cases) {
    TurbulenceSpec s = Moderate();
    s.intensity = c.i;
    const DrydenTurbulence t(s, kSpan, kDt);
    EXPECT_NEAR(t.ParametersAt(100.0).sigma_w_fps, 0.1 * c.w20_kt * kFpsPerKt, 1e-12);
    const auto hi = t.ParametersAt(5000.0);
    EXPECT_NEAR(hi.sigma_u_fps, c.sigma_5000_fps, 1e-12);
    EXPECT_EQ(hi.sigma_v_fps, hi.sigma_u_fps);
    EXPECT_EQ(hi.sigma_w_fps, hi.sigma_u_fps);
    EXPECT_EQ(hi.l_u_ft, 1750.0);
    EXPECT_EQ(hi.l_w_ft, 1750.0);
  }
}

TEST(DrydenLawsTest, TransitionInterpolatesBetweenOneAndTwoThousandFeet) {
  const DrydenTurbulence t(Moderate(), kSpan, kDt);
  // At 1000 ft the low-altitude laws are isotropic (base = 1): L = 1000 ft, sigma = 0.1 W20.
  // At 2000 ft the moderate row gives 9.6 + (10.6 - 9.6) 250/2000 = 9.725 ft/s, L = 1750 ft.
  const double s1000 = 0.1 * 30.0 * kFpsPerKt, s2000 = 9.725;
  const auto mid = t.ParametersAt(1500.0);
  EXPECT_NEAR(mid.sigma_u_fps, 0.5 * (s1000 + s2000), 1e-9);
  EXPECT_NEAR(mid.sigma_w_fps, 0.5 * (s1000 + s2000), 1e-9);
  EXPECT_NEAR(mid.l_u_ft, 1375.0, 1e-9);
  EXPECT_NEAR(mid.l_w_ft, 1375.0, 1e-9);
  EXPECT_NEAR(t.ParametersAt(1000.0).l_u_ft, 1000.0, 1e-9);
  EXPECT_NEAR(t.ParametersAt(2000.0).sigma_w_fps, s2000, 1e-12);
}

TEST(DrydenLawsTest, ExplicitSigmaAndW20Override) {
  TurbulenceSpec s = Moderate();
  s.sigma_fps = 4.0;
  const DrydenTurbulence a(s, kSpan, kDt);
  for (const double h : {50.0, 1500.0, 9000.0}) {
    const auto p = a.ParametersAt(h);
    EXPECT_EQ(p.sigma_u_fps, 4.0);
    EXPECT_EQ(p.sigma_v_fps, 4.0);
    EXPECT_EQ(p.sigma_w_fps, 4.0);
  }
  EXPECT_NEAR(a.ParametersAt(50.0).l_w_ft, 50.0, 1e-12);
  TurbulenceSpec w = Moderate();
  w.w20_kt = 20.0;
  EXPECT_NEAR(DrydenTurbulence(w, kSpan, kDt).ParametersAt(100.0).sigma_w_fps, 2.0 * kFpsPerKt, 1e-12);
}

TEST(DrydenTurbulenceTest, OffGivesZeros) {
  TurbulenceSpec s;
  DrydenTurbulence t(s, kSpan, kDt);
  const TurbulenceSample x = t.Next(500.0, kV);
  EXPECT_EQ(x.u_fps, 0.0);
  EXPECT_EQ(x.w_fps, 0.0);
  EXPECT_EQ(x.q_radps, 0.0);
}

// The rotational components are signed as the air's rotation (turbulence.h): in a frozen field
// q_g = -dw_g/dx and r_g = +dv_g/dx, with d/dx = (1/V) d/dt. Below the span lags' corner
// (4b/(pi V) = 0.76 s at 220 ft/s) q_g follows -(1/V) dw_g/dt and r_g +(1/V) dv_g/dt.
TEST(DrydenTurbulenceTest, RotationalComponentsAreTheAirsRotationInAFrozenField) {
  DrydenTurbulence t(Moderate(9), kSpan, kDt);
  const int n = 200000;
  double sqw = 0.0, sq2 = 0.0, sw2 = 0.0, srv = 0.0, sr2 = 0.0, sv2 = 0.0;
  TurbulenceSample prev = t.Next(500.0, kV);
  for (int i = 0; i < n; ++i) {
    const TurbulenceSample x = t.Next(500.0, kV);
    // The gradients along the flight path, from the samples one step apart.
    const double dwdx = (x.w_fps - prev.w_fps) / (kV * kDt), dvdx = (x.v_fps - prev.v_fps) / (kV * kDt);
    sqw += x.q_radps * dwdx;
    sq2 += x.q_radps * x.q_radps;
    sw2 += dwdx * dwdx;
    srv += x.r_radps * dvdx;
    sr2 += x.r_radps * x.r_radps;
    sv2 += dvdx * dvdx;
    prev = x;
  }
  // Correlation coefficients: the lags and the white part of dw/dx keep them well below 1 in size,
  // but the signs are what the coupling with w and v in the equations of motion rests on.
  EXPECT_LT(sqw / std::sqrt(sq2 * sw2), -0.05);
  EXPECT_GT(srv / std::sqrt(sr2 * sv2), 0.05);
}

// A varying flight: climb through all three regimes with changing airspeed.
std::vector<TurbulenceSample> Flight(std::uint64_t seed) {
  DrydenTurbulence t(Moderate(seed), kSpan, kDt);
  std::vector<TurbulenceSample> out(20000);
  for (size_t i = 0; i < out.size(); ++i) out[i] = t.Next(5.0 + 0.25 * static_cast<double>(i), 150.0 + 0.01 * static_cast<double>(i));
  return out;
}

TEST(DrydenDeterminismTest, SameSeedSameBytesOtherSeedDifferent) {
  const auto a = Flight(42), b = Flight(42), c = Flight(43);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(TurbulenceSample)), 0);
  size_t same = 0;
  for (size_t i = 0; i < a.size(); ++i) same += a[i].u_fps == c[i].u_fps;
  EXPECT_EQ(same, 0u);
  for (const auto& s : a) ASSERT_TRUE(std::isfinite(s.u_fps + s.v_fps + s.w_fps + s.p_radps + s.q_radps + s.r_radps));
}

TEST(NormalStreamTest, RawBitsAreSplitMix64) {
  // Expected values computed independently (Python, arbitrary-precision integers) from
  // key = mix(mix(seed) ^ mix(stream gamma + 0x2545F4914F6CDD1D)), bits k = mix(key + k gamma).
  NormalStream s(1, 1);
  EXPECT_EQ(s.NextBits(), 0xce41398b748aed08ULL);
  EXPECT_EQ(s.NextBits(), 0x668f26d817803a58ULL);
  EXPECT_EQ(s.NextBits(), 0x6373dd57fdf7928fULL);
  EXPECT_EQ(s.NextBits(), 0x104bd78d436e7c4aULL);
}

TEST(NormalStreamTest, PolarDeviatesMatchAnIndependentRecomputationAndAreStandard) {
  NormalStream s(9, 2), bits(9, 2);
  for (int i = 0; i < 1000; ++i) {
    double a, b, q;
    do {
      a = static_cast<double>(bits.NextBits() >> 11) * 0x1.0p-52 - 1.0;
      b = static_cast<double>(bits.NextBits() >> 11) * 0x1.0p-52 - 1.0;
      q = a * a + b * b;
    } while (q >= 1.0 || q == 0.0);
    const double f = std::sqrt(-2.0 * std::log(q) / q);
    const double n1 = s.Next(), n2 = s.Next();
    EXPECT_NEAR(n1, a * f, 4e-16 * std::fabs(a * f) + 1e-300);
    EXPECT_NEAR(n2, b * f, 4e-16 * std::fabs(b * f) + 1e-300);
  }
  NormalStream z(11, 3);
  double m1 = 0.0, m2 = 0.0, m4 = 0.0;
  const int n = 1000000;
  for (int i = 0; i < n; ++i) {
    const double x = z.Next();
    m1 += x;
    m2 += x * x;
    m4 += x * x * x * x;
  }
  EXPECT_NEAR(m1 / n, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(m2 / n, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(m4 / n, 3.0, 5.0 * std::sqrt(96.0 / n));
}

TEST(DeterministicLogTest, WithinAboutOneUlpOfLongDoubleLog) {
  // The exact f carries log m; the two final additions (e ln2_hi + (e ln2_lo + log m)) each
  // round, so the bound is 1.5 ulp rather than 1.
  double worst = 0.0;
  NormalStream bits(5, 5);
  for (int i = 0; i < 1000000; ++i) {
    // Half uniform on (0, 1) as the polar method uses it, half spread over the whole range.
    const std::uint64_t r = bits.NextBits();
    const double x = i % 2 ? static_cast<double>(r >> 11) * 0x1.0p-53 + 0x1.0p-60
                           : std::ldexp(1.0 + static_cast<double>(r >> 12) * 0x1.0p-52, static_cast<int>(r % 2000) - 1000);
    const long double want = std::log(static_cast<long double>(x));
    const double w = static_cast<double>(want);
    if (w == 0.0) continue;
    const double ulp = std::nextafter(std::fabs(w), std::numeric_limits<double>::infinity()) - std::fabs(w);
    worst = std::max(worst, static_cast<double>(std::fabs(static_cast<long double>(DeterministicLog(x)) - want) / ulp));
  }
  EXPECT_LE(worst, 1.5);
  std::printf("DeterministicLog worst error %.3f ulp\n", worst);
  EXPECT_EQ(DeterministicLog(1.0), 0.0);
  EXPECT_EQ(DeterministicLog(0.5), -std::numbers::ln2);
  EXPECT_TRUE(std::isnan(DeterministicLog(-1.0)));
}

}  // namespace
