// SPDX-License-Identifier: MIT
// Dryden turbulence (MIL-F-8785C 3.7): parameters from the generated tables, exact per-step
// discretisation of the shaping filters, deterministic noise. Compiled with -ffp-contract=off
// (runtime/CMakeLists.txt) so no FMA contraction changes the noise bits.
//
// Discretisation, each step of length h with the V and L of that step or of a recent step whose V
// and h are within turbulence_coefficient_tolerance of this one's (the coefficients, the laws'
// sigma and L with them, are worked out again only when V or h has moved further: issue 27; a
// tolerance of 0 redoes them at every new V or h); all filter states are kept at unit stationary
// variance and scaled by sigma at the output, so a change of V, L or sigma never leaves a state
// with the wrong variance:
//
// * First order (u; p): x' = -x/T + sqrt(2/T) eta, eta unit white noise. Sampling this
//   Ornstein-Uhlenbeck process exactly gives x[k+1] = a x[k] + sqrt(1 - a^2) n[k] with
//   a = exp(-h/T), n ~ N(0, 1): the exact variance (1) and autocorrelation a^k at the samples.
//   T = L_u/V for u, T = 4b/(pi V) for p (the pole of Phi_p); 1 - a^2 = -expm1(-2h/T).
//
// * Second order (v, w): H = K (1 + sqrt3 T s) / (1 + T s)^2, lambda = 1/T = V/L. As a cascade of
//   two equal lags, x2' = -lambda x2 + lambda g eta, x1' = -lambda x1 + lambda x2, the output is
//   y = x1 + sqrt3 T x1' = (1 - sqrt3) x1 + sqrt3 x2. With g^2 = T the stationary covariance is
//   P = [[1, 1], [1, 2]] / 4 for every T and var(y) = 1. A = lambda [[-1, 1], [0, -1]] has the
//   closed-form exponential Phi = exp(-lambda h) [[1, lambda h], [0, 1]]. The discrete noise
//   covariance (Van Loan) Q = int_0^h e^{A t} b b^T e^{A^T t} dt with e^{A t} b = lambda g
//   e^{-lambda t} [lambda t, 1] is, with x = 2 lambda h and J_k(x) = int_0^1 s^k e^{-x s} ds,
//     Q11 = (x/2)^3 J_2(x), Q12 = (x/2)^2 J_1(x), Q22 = (x/2) J_0(x)
//   (-> P as h -> infinity). J_k by its power series for x < 1 (no cancellation) and in closed
//   form beyond. The increment is drawn with the Cholesky factor of Q from two normals.
//
// * q and r: the span lag z' = (w - z)/T_q (T_q = 4b/(pi V), T_r = 3b/(pi V)) gives
//   (s/V)/(1 + T s) w = (w - z)/(V T). The lag is integrated exactly for w linear over the step
//   (first-order hold between the sampled w). This is the one step that is not exact for the
//   continuous process: it misses the part of w's path between samples, i.e. content near and
//   above the Nyquist frequency (measured in the tests: within 0.5 % of sigma_q, sigma_r at 100 Hz).
//
// Determinism: the noise (NormalStream) is bit-identical everywhere. The filter coefficients
// use std::exp/expm1/pow/sqrt and so are bit-identical wherever the same libm is used (sqrt is
// correctly rounded everywhere; exp/pow are within an ulp on glibc but not specified by C++).

#include "b720/environment/turbulence.h"

#include <algorithm>
#include <array>
#include <bit>
#include <utility>
#include <cmath>
#include <limits>
#include <numbers>

#include "b720/tables/environment/turbulence.h"
#include "b720/core/units.h"

namespace b720::environment {
namespace {

namespace tt = b720::tables::environment;

constexpr std::uint64_t kGamma = 0x9E3779B97F4A7C15ULL;  // SplitMix64's Weyl increment (2^64 / golden ratio)

constexpr std::uint64_t Mix64(std::uint64_t z) noexcept {
  // SplitMix64 finaliser (Steele, Lea, Flood 2014; the constants of Java's SplittableRandom).
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// Stream indices: one independent stream per component.
enum Stream : std::uint64_t { kStreamU = 1, kStreamV = 2, kStreamW = 3, kStreamP = 4 };

// J_k(x) = int_0^1 s^k e^{-x s} ds for k = 0, 1, 2 and x >= 0.
struct Moments {
  double j0, j1, j2;
};

using SecondOrderStep = DrydenSecondOrderStep;

Moments ExpMoments(double x) noexcept {
  if (x < 1.0) {
    // sum_n (-x)^n / (n! (n + k + 1)): alternating, |terms| below 1/20! < 2^-61 by n = 20.
    constexpr int kTerms = 21;
    constexpr auto kRecip = [] {
      std::array<double, kTerms + 2> r{};
      for (int i = 0; i < kTerms + 2; ++i) r[i] = 1.0 / (i + 1);
      return r;
    }();
    // The loop stops once a term leaves all three sums as they are whether added or subtracted:
    // every later term is no larger (x < 1, and the rounded products can only shrink), and
    // rounding is monotonic, so adding them would change no bit. At 100 Hz x is about 0.005
    // near the ground: some 7 terms, not 21.
    double term = 1.0, j0 = 0.0, j1 = 0.0, j2 = 0.0;
    for (int n = 0; n < kTerms; ++n) {
      const double t0 = term * kRecip[n], t1 = term * kRecip[n + 1], t2 = term * kRecip[n + 2];
      const double a0 = std::fabs(t0), a1 = std::fabs(t1), a2 = std::fabs(t2);
      if (j0 + a0 == j0 && j0 - a0 == j0 && j1 + a1 == j1 && j1 - a1 == j1 && j2 + a2 == j2 && j2 - a2 == j2) break;
      j0 += t0;
      j1 += t1;
      j2 += t2;
      term *= -x * kRecip[n];
    }
    return {j0, j1, j2};
  }
  const double e = std::exp(-x);
  return {-std::expm1(-x) / x, (1.0 - e * (1.0 + x)) / (x * x), (2.0 - e * (2.0 + x * (2.0 + x))) / (x * x * x)};
}

// Output of a unit-variance second-order Dryden state.
double DrydenOutput(double x1, double x2) noexcept {
  return (1.0 - std::numbers::sqrt3) * x1 + std::numbers::sqrt3 * x2;
}

// One step's coefficients of a unit-variance second-order Dryden filter, lh = lambda h = V h/L:
// the transition exp(-lh) [[1, lh], [0, 1]] and the Cholesky factor of the noise covariance Q.
SecondOrderStep SecondOrderStepFor(double lh) noexcept {
  const Moments j = ExpMoments(2.0 * lh);
  const double q11 = lh * lh * lh * j.j2, q12 = lh * lh * j.j1, q22 = lh * j.j0;
  SecondOrderStep c;
  c.lh = lh;
  c.l11 = std::sqrt(q11);
  c.l21 = c.l11 > 0.0 ? q12 / c.l11 : 0.0;
  c.l22 = std::sqrt(std::max(q22 - c.l21 * c.l21, 0.0));
  c.e = std::exp(-lh);
  return c;
}

double PoeExponent(TurbulenceSpec::Intensity i) noexcept {
  switch (i) {
    case TurbulenceSpec::Intensity::kLight: return tt::kTurbulencePoeExponentLight;
    case TurbulenceSpec::Intensity::kSevere: return tt::kTurbulencePoeExponentSevere;
    case TurbulenceSpec::Intensity::kModerate: break;
  }
  return tt::kTurbulencePoeExponentModerate;
}

double W20Kt(TurbulenceSpec::Intensity i) noexcept {
  switch (i) {
    case TurbulenceSpec::Intensity::kLight: return tt::kTurbulenceW20LightKt;
    case TurbulenceSpec::Intensity::kSevere: return tt::kTurbulenceW20SevereKt;
    case TurbulenceSpec::Intensity::kModerate: break;
  }
  return tt::kTurbulenceW20ModerateKt;
}

}  // namespace

double DeterministicLog(double x) noexcept {
  if (!(x > 0.0)) return x == 0.0 ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::quiet_NaN();
  if (x == std::numeric_limits<double>::infinity()) return x;
  // x = m 2^e, m in [sqrt(1/2), sqrt(2)); frexp/ldexp are exact.
  int e = 0;
  double m = 0.0;  // [0.5, 1)
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
  const int biased = static_cast<int>(bits >> 52);  // x > 0: no sign bit
  if (biased != 0) {
    // A normal number: frexp's result read off the bits (the same exact split, no libm call).
    constexpr std::uint64_t kMantissa = (std::uint64_t{1} << 52) - 1;
    constexpr std::uint64_t kHalfExponent = std::bit_cast<std::uint64_t>(0.5);
    m = std::bit_cast<double>((bits & kMantissa) | kHalfExponent);
    e = biased - (static_cast<int>(kHalfExponent >> 52));
  } else {
    m = std::frexp(x, &e);  // subnormal
  }
  if (m < std::numbers::sqrt2 / 2.0) {
    m = m * 2.0;  // exact
    --e;
  }
  // With f = m - 1 (exact, Sterbenz) and s = f/(2 + f), log m = 2 atanh(s) = 2s + s R with
  // R = 2 s^2/3 + 2 s^4/5 + ... ; written as f - (f^2/2 - s (f^2/2 + R)) (fdlibm's arrangement) so
  // the exact f carries the result and the rounded terms only correct it. |s| <= 0.1716,
  // z = s^2 <= 0.0295: the series to z^12 leaves a remainder below 2^-60 of the result.
  const double f = m - 1.0;
  const double s = f / (2.0 + f);
  const double z = s * s;
  double poly = 2.0 / 25.0;
  for (int k = 11; k >= 1; --k) poly = 2.0 / (2 * k + 1) + z * poly;
  const double r = z * poly;
  const double hfsq = 0.5 * f * f;
  const double log_m = f - (hfsq - s * (hfsq + r));
  // ln 2 split so that e * kLn2Hi is exact for |e| < 2^11 (fdlibm's constants).
  constexpr double kLn2Hi = 6.93147180369123816490e-01;  // 0x3FE62E42FEE00000
  constexpr double kLn2Lo = 1.90821492927058770002e-10;  // 0x3DEA39EF35793C76
  const double de = static_cast<double>(e);
  return de * kLn2Hi + (de * kLn2Lo + log_m);
}

NormalStream::NormalStream(std::uint64_t seed, std::uint64_t stream) noexcept
    : key_(Mix64(Mix64(seed) ^ Mix64(stream * kGamma + 0x2545F4914F6CDD1DULL))) {}

std::uint64_t NormalStream::NextBits() noexcept {
  ++counter_;
  return Mix64(key_ + counter_ * kGamma);
}

double NormalStream::Next() noexcept {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  constexpr double kGrid = 0x1.0p-52;  // uniforms on k 2^-52 - 1, k in [0, 2^53): exact in a double
  for (;;) {
    const double a = static_cast<double>(NextBits() >> 11) * kGrid - 1.0;
    const double b = static_cast<double>(NextBits() >> 11) * kGrid - 1.0;
    const double s = a * a + b * b;
    if (s >= 1.0 || s == 0.0) continue;
    const double factor = std::sqrt(-2.0 * DeterministicLog(s) / s);
    spare_ = b * factor;
    has_spare_ = true;
    return a * factor;
  }
}

DrydenTurbulence::DrydenTurbulence(const TurbulenceSpec& spec, double wing_span_ft, double dt_s)
    : spec_(spec),
      wing_span_ft_(wing_span_ft),
      dt_s_(dt_s),
      w20_kt_(spec.w20_kt.value_or(W20Kt(spec.intensity))),
      poe_exponent_(PoeExponent(spec.intensity)),
      noise_u_(spec.seed, kStreamU),
      noise_v_(spec.seed, kStreamV),
      noise_w_(spec.seed, kStreamW),
      noise_p_(spec.seed, kStreamP),
      low_end_(LowAt(tt::kTurbulenceLowAltitudeCeilingFt)),
      high_end_(HighAt(tt::kTurbulenceMediumAltitudeFloorFt)) {}

// MIL-F-8785C 3.7.3.1: boundary-layer laws from W20 and the height.
TurbulenceParameters DrydenTurbulence::LowAt(double h_ft) const noexcept {
  const double sigma_w_fps = spec_.sigma_fps ? *spec_.sigma_fps : tt::kTurbulenceSigmaWPerW20 * units::KtToFps(w20_kt_);
  const double ratio = spec_.sigma_fps ? 1.0 : tt::TurbulenceLowIntensityRatioUv(h_ft);
  const double l_uv_ft = tt::TurbulenceLowScaleLengthUv(h_ft);
  return TurbulenceParameters{ratio * sigma_w_fps, ratio * sigma_w_fps, sigma_w_fps, l_uv_ft, l_uv_ft, h_ft};
}

// MIL-F-8785C 3.7.2.1: isotropic, L = 1750 ft, sigma from the exceedance chart (Figure 7).
TurbulenceParameters DrydenTurbulence::HighAt(double h_ft) const noexcept {
  const double s_fps = spec_.sigma_fps ? *spec_.sigma_fps : tt::TurbulenceSigmaPoe(poe_exponent_, h_ft);
  const double l_ft = tt::kTurbulenceHighScaleLengthFt;
  return TurbulenceParameters{s_fps, s_fps, s_fps, l_ft, l_ft, l_ft};
}

TurbulenceParameters DrydenTurbulence::ParametersAt(double h_agl_ft) const noexcept {
  const double h_ft = std::max(h_agl_ft, tt::kTurbulenceMinimumHeightFt);
  const double lo_ft = tt::kTurbulenceLowAltitudeCeilingFt, hi_ft = tt::kTurbulenceMediumAltitudeFloorFt;
  if (h_ft <= lo_ft) return LowAt(h_ft);
  if (h_ft >= hi_ft) return HighAt(h_ft);
  // Between 1000 and 2000 ft: linear in height between the two models' end values (worked out
  // once, at construction: the same calls on the same heights, so the same bits).
  const double f = (h_ft - lo_ft) / (hi_ft - lo_ft);
  const TurbulenceParameters& a = low_end_;
  const TurbulenceParameters& b = high_end_;
  const auto mix = [f](double x, double y) { return x * (1.0 - f) + y * f; };
  return {mix(a.sigma_u_fps, b.sigma_u_fps), mix(a.sigma_v_fps, b.sigma_v_fps), mix(a.sigma_w_fps, b.sigma_w_fps),
          mix(a.l_u_ft, b.l_u_ft),           mix(a.l_v_ft, b.l_v_ft),           mix(a.l_w_ft, b.l_w_ft)};
}

double DrydenTurbulence::SigmaPRadpsAt(double h_agl_ft) const noexcept { return SigmaP(ParametersAt(h_agl_ft)); }

double DrydenTurbulence::SigmaPPerSigmaW(double l_w_ft) const noexcept {
  // int_0^inf Phi_p d omega with the lag pole T_p = k b/(pi V): pi/(2 T_p) cancels the 1/V.
  const double k = tt::kTurbulencePitchLagSpanFactor, b_ft = wing_span_ft_;
  const double shape = std::pow(std::numbers::pi * l_w_ft / (k * b_ft), tt::kTurbulenceRollSpectrumExponent);
  return std::sqrt(tt::kTurbulenceRollSpectrumFactor * shape * std::numbers::pi * std::numbers::pi / (2.0 * k * b_ft * l_w_ft));
}

double DrydenTurbulence::SigmaP(const TurbulenceParameters& prm) const noexcept {
  return prm.sigma_w_fps * SigmaPPerSigmaW(prm.l_w_ft);
}

void DrydenTurbulence::Start() noexcept {
  // Stationary start: unit normal for first-order states; Cholesky of P = [[1,1],[1,2]]/4 is
  // [[1/2, 0], [1/2, 1/2]] for the second-order ones.
  x_u_ = noise_u_.Next();
  x_p_ = noise_p_.Next();
  for (auto [x, n] : {std::pair{&x_v_, &noise_v_}, std::pair{&x_w_, &noise_w_}}) {
    const double n1 = n->Next(), n2 = n->Next();
    x->x1 = 0.5 * n1;
    x->x2 = 0.5 * n1 + 0.5 * n2;
  }
  started_ = true;
}

DrydenTurbulence::Coefficients DrydenTurbulence::CoefficientsAt(double h_ft, double v_fps) const noexcept {
  Coefficients c;
  c.h_ft = h_ft;
  c.v_fps = v_fps;
  c.prm = ParametersAt(h_ft);
  const TurbulenceParameters& prm = c.prm;
  const double h_s = dt_s_;
  const double b_ft = wing_span_ft_;
  const double t_p_s = tt::kTurbulencePitchLagSpanFactor * b_ft / (std::numbers::pi * v_fps);
  const double t_r_s = tt::kTurbulenceYawLagSpanFactor * b_ft / (std::numbers::pi * v_fps);
  // The v and w filters share their coefficients where the scale lengths are the same bits
  // (above 2000 ft), and u takes exp(-V h/L) from v (L_u = L_v at every height).
  c.v = SecondOrderStepFor(v_fps * h_s / prm.l_v_ft);
  c.w = prm.l_w_ft == prm.l_v_ft ? c.v : SecondOrderStepFor(v_fps * h_s / prm.l_w_ft);
  const double r_u = v_fps * h_s / prm.l_u_ft;
  c.a_u = prm.l_u_ft == prm.l_v_ft ? c.v.e : std::exp(-r_u);
  c.b_u = std::sqrt(-std::expm1(-2.0 * r_u));
  const double r_p = h_s / t_p_s;
  c.a_p = std::exp(-r_p);
  c.b_p = std::sqrt(-std::expm1(-2.0 * r_p));
  // The span lags (q with the pitch lag's T, r with the yaw lag's): 1 - e^-r and 1 - (1 - e^-r)/r.
  const double r_q = r_p, r_r = h_s / t_r_s;
  c.lag_q_one_minus_e = -std::expm1(-r_q);
  c.lag_q_ramp = 1.0 - c.lag_q_one_minus_e / r_q;
  c.lag_r_one_minus_e = -std::expm1(-r_r);
  c.lag_r_ramp = 1.0 - c.lag_r_one_minus_e / r_r;
  c.v_t_q_ft = v_fps * t_p_s;
  c.v_t_r_ft = v_fps * t_r_s;
  c.sigma_p_per_sigma_w = SigmaPPerSigmaW(prm.l_w_ft);
  return c;
}

TurbulenceSample DrydenTurbulence::Next(double h_agl_ft, double v_fps) noexcept {
  if (!spec_.on) return {};
  const double h_ft = std::max(h_agl_ft, tt::kTurbulenceMinimumHeightFt);
  const double v = std::max(v_fps, tt::kTurbulenceMinimumAirspeedFps);
  // The coefficients are the exact step at the V and h they were worked out at, kept while this
  // step's are within the tolerance of those (turbulence_coefficient_tolerance): the states keep
  // unit variance, the correlation times and intensities move by at most about the tolerance.
  const double tol = tt::kTurbulenceCoefficientTolerance;
  if (!(std::fabs(v - held_.v_fps) <= tol * held_.v_fps && std::fabs(h_ft - held_.h_ft) <= tol * held_.h_ft)) {
    held_ = CoefficientsAt(h_ft, v);
  }
  const Coefficients& c = held_;
  const TurbulenceParameters& prm = c.prm;
  const bool first = !started_;
  if (first) {
    Start();
  } else {
    x_u_ = c.a_u * x_u_ + c.b_u * noise_u_.Next();
    x_p_ = c.a_p * x_p_ + c.b_p * noise_p_.Next();
    const auto step2 = [](SecondOrder& s, const SecondOrderStep& k, NormalStream& noise) {
      const double n1 = noise.Next(), n2 = noise.Next();
      const double x1 = k.e * (s.x1 + k.lh * s.x2) + k.l11 * n1;
      const double x2 = k.e * s.x2 + k.l21 * n1 + k.l22 * n2;
      s.x1 = x1;
      s.x2 = x2;
    };
    step2(x_v_, c.v, noise_v_);
    step2(x_w_, c.w, noise_w_);
  }
  TurbulenceSample out;
  out.u_fps = prm.sigma_u_fps * x_u_;
  out.v_fps = prm.sigma_v_fps * DrydenOutput(x_v_.x1, x_v_.x2);
  out.w_fps = prm.sigma_w_fps * DrydenOutput(x_w_.x1, x_w_.x2);
  out.p_radps = prm.sigma_w_fps * c.sigma_p_per_sigma_w * x_p_;
  if (first) {
    z_q_fps_ = out.w_fps;
    z_r_fps_ = out.v_fps;
  } else {
    // Exact first-order-hold steps of the span lags z' = (w - z)/T (w from the last sample to this one).
    z_q_fps_ = (1.0 - c.lag_q_one_minus_e) * z_q_fps_ + c.lag_q_one_minus_e * w_prev_fps_ + (out.w_fps - w_prev_fps_) * c.lag_q_ramp;
    z_r_fps_ = (1.0 - c.lag_r_one_minus_e) * z_r_fps_ + c.lag_r_one_minus_e * v_prev_fps_ + (out.v_fps - v_prev_fps_) * c.lag_r_ramp;
  }
  // The air's rotation (turbulence.h): q_g = -dw_g/dx, r_g = +dv_g/dx, d/dx = (1/V) d/dt,
  // (s/V)/(1 + T s) = (1 - lag)/(V T).
  out.q_radps = -(out.w_fps - z_q_fps_) / c.v_t_q_ft;
  out.r_radps = (out.v_fps - z_r_fps_) / c.v_t_r_ft;
  w_prev_fps_ = out.w_fps;
  v_prev_fps_ = out.v_fps;
  return out;
}

}  // namespace b720::environment
