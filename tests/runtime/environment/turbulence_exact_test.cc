// SPDX-License-Identifier: MIT
// Issue 27: the Dryden step's savings (the series stopped once its terms change no bit, the
// coefficients shared between filters of equal scale length, sigma_p kept while L_w is the same)
// must leave every sample bit for bit what the straightforward step gives. The reference below
// is that step as it was written before: every coefficient worked out afresh, all 21 terms.
// Compiled with -ffp-contract=off like turbulence.cc (tests/CMakeLists.txt).

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <limits>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "b720/environment/turbulence.h"
#include "b720/tables/aircraft/aircraft_constants.h"
#include "b720/tables/environment/turbulence.h"

namespace {

namespace env = b720::environment;
namespace tt = b720::tables::environment;

struct Moments {
  double j0, j1, j2;
};

Moments FullSeriesMoments(double x) {
  if (x < 1.0) {
    std::array<double, 23> r{};
    for (int i = 0; i < 23; ++i) r[i] = 1.0 / (i + 1);
    double term = 1.0, j0 = 0.0, j1 = 0.0, j2 = 0.0;
    for (int n = 0; n < 21; ++n) {
      j0 += term * r[n];
      j1 += term * r[n + 1];
      j2 += term * r[n + 2];
      term *= -x * r[n];
    }
    return {j0, j1, j2};
  }
  const double e = std::exp(-x);
  return {-std::expm1(-x) / x, (1.0 - e * (1.0 + x)) / (x * x), (2.0 - e * (2.0 + x * (2.0 + x))) / (x * x * x)};
}

/// The step before issue 27, on the public parameters and the same four noise streams.
class ReferenceDryden {
 public:
  ReferenceDryden(const env::TurbulenceSpec& spec, double b_ft, double dt_s)
      : law_(spec, b_ft, dt_s), b_ft_(b_ft), dt_s_(dt_s), nu_(spec.seed, 1), nv_(spec.seed, 2), nw_(spec.seed, 3), np_(spec.seed, 4) {}

  env::TurbulenceSample Next(double h_agl_ft, double v_fps) {
    const env::TurbulenceParameters prm = law_.ParametersAt(h_agl_ft);
    const double v = std::max(v_fps, tt::kTurbulenceMinimumAirspeedFps), h_s = dt_s_;
    const double t_p_s = tt::kTurbulencePitchLagSpanFactor * b_ft_ / (std::numbers::pi * v);
    const double t_r_s = tt::kTurbulenceYawLagSpanFactor * b_ft_ / (std::numbers::pi * v);
    const bool first = !started_;
    if (first) {
      xu_ = nu_.Next();
      xp_ = np_.Next();
      for (auto [x, n] : {std::pair{&xv_, &nv_}, std::pair{&xw_, &nw_}}) {
        const double n1 = n->Next(), n2 = n->Next();
        (*x)[0] = 0.5 * n1;
        (*x)[1] = 0.5 * n1 + 0.5 * n2;
      }
      started_ = true;
    } else {
      const auto first_order = [](double x, double r, double n) { return std::exp(-r) * x + std::sqrt(-std::expm1(-2.0 * r)) * n; };
      xu_ = first_order(xu_, v * h_s / prm.l_u_ft, nu_.Next());
      xp_ = first_order(xp_, h_s / t_p_s, np_.Next());
      const auto step2 = [h_s, v](std::array<double, 2>& s, double l_ft, env::NormalStream& noise) {
        const double lh = v * h_s / l_ft;
        const Moments j = FullSeriesMoments(2.0 * lh);
        const double q11 = lh * lh * lh * j.j2, q12 = lh * lh * j.j1, q22 = lh * j.j0;
        const double l11 = std::sqrt(q11);
        const double l21 = l11 > 0.0 ? q12 / l11 : 0.0;
        const double l22 = std::sqrt(std::max(q22 - l21 * l21, 0.0));
        const double n1 = noise.Next(), n2 = noise.Next();
        const double e = std::exp(-lh);
        const double x1 = e * (s[0] + lh * s[1]) + l11 * n1;
        const double x2 = e * s[1] + l21 * n1 + l22 * n2;
        s = {x1, x2};
      };
      step2(xv_, prm.l_v_ft, nv_);
      step2(xw_, prm.l_w_ft, nw_);
    }
    const auto out2 = [](const std::array<double, 2>& s) { return (1.0 - std::numbers::sqrt3) * s[0] + std::numbers::sqrt3 * s[1]; };
    env::TurbulenceSample out;
    out.u_fps = prm.sigma_u_fps * xu_;
    out.v_fps = prm.sigma_v_fps * out2(xv_);
    out.w_fps = prm.sigma_w_fps * out2(xw_);
    out.p_radps = law_.SigmaPRadpsAt(h_agl_ft) * xp_;
    const auto lag = [](double z, double w0, double w1, double r) {
      const double ome = -std::expm1(-r);
      return (1.0 - ome) * z + ome * w0 + (w1 - w0) * (1.0 - ome / r);
    };
    if (first) {
      zq_ = out.w_fps;
      zr_ = out.v_fps;
    } else {
      zq_ = lag(zq_, wp_, out.w_fps, h_s / t_p_s);
      zr_ = lag(zr_, vp_, out.v_fps, h_s / t_r_s);
    }
    out.q_radps = -(out.w_fps - zq_) / (v * t_p_s);
    out.r_radps = (out.v_fps - zr_) / (v * t_r_s);
    wp_ = out.w_fps;
    vp_ = out.v_fps;
    return out;
  }

 private:
  env::DrydenTurbulence law_;  // its ParametersAt and SigmaPRadpsAt only
  double b_ft_, dt_s_;
  env::NormalStream nu_, nv_, nw_, np_;
  bool started_ = false;
  double xu_ = 0.0, xp_ = 0.0, zq_ = 0.0, zr_ = 0.0, wp_ = 0.0, vp_ = 0.0;
  std::array<double, 2> xv_{}, xw_{};
};

// A descent from 3,000 ft to the runway at a varying airspeed (every band of the laws, and the
// held L above 2,000 ft), then a hold at 2,500 ft and one at 10 ft; dt 0.01 s and 0.2 s (x past 1
// takes the closed form). Every output compared as bits.
void ExpectSameBits(const env::TurbulenceSpec& spec, double dt_s) {
  const double b_ft = b720::tables::aircraft::kWingSpanFt;
  env::DrydenTurbulence fast(spec, b_ft, dt_s);
  ReferenceDryden ref(spec, b_ft, dt_s);
  const int n = 6000;
  double h_key = -1.0, v_key = -1.0;
  int recomputed = 0;
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / n;
    const double h_ft = i < 4000 ? 3000.0 * (1.0 - s * 1.5) : (i < 5000 ? 2500.0 : 10.0);
    const double v_fps = 230.0 + 25.0 * std::sin(0.01 * i);
    // The generator keeps its coefficients while V and h (after their floors) stay within
    // turbulence_coefficient_tolerance of the step that worked them out: the reference is the
    // full step at that step's V and h.
    const double h_c = std::max(h_ft, tt::kTurbulenceMinimumHeightFt), v_c = std::max(v_fps, tt::kTurbulenceMinimumAirspeedFps);
    const double tol = tt::kTurbulenceCoefficientTolerance;
    if (!(std::fabs(v_c - v_key) <= tol * v_key && std::fabs(h_c - h_key) <= tol * h_key)) {
      h_key = h_c;
      v_key = v_c;
      ++recomputed;
    }
    const env::TurbulenceSample a = fast.Next(h_ft, v_fps), b = ref.Next(h_key, v_key);
    ASSERT_EQ(a.u_fps, b.u_fps) << "step " << i;
    ASSERT_EQ(a.v_fps, b.v_fps) << "step " << i;
    ASSERT_EQ(a.w_fps, b.w_fps) << "step " << i;
    ASSERT_EQ(a.p_radps, b.p_radps) << "step " << i;
    ASSERT_EQ(a.q_radps, b.q_radps) << "step " << i;
    ASSERT_EQ(a.r_radps, b.r_radps) << "step " << i;
  }
  // Both cases occur: steps that keep the coefficients (the holds) and steps that redo them.
  EXPECT_GT(recomputed, 50);
  EXPECT_LT(recomputed, n - 100);
}

TEST(DrydenExactStepTest, SameBitsAsTheFullStepAtEveryHeight) {
  env::TurbulenceSpec spec;
  spec.on = true;
  spec.seed = 27;
  ExpectSameBits(spec, 0.01);
  spec.intensity = env::TurbulenceSpec::Intensity::kSevere;
  ExpectSameBits(spec, 0.2);
}

TEST(DrydenExactStepTest, SameBitsWithAnExplicitSigma) {
  env::TurbulenceSpec spec;
  spec.on = true;
  spec.seed = 5;
  spec.sigma_fps = 6.0;
  ExpectSameBits(spec, 0.01);
}

// DeterministicLog as written before issue 27 (std::frexp for the split); the split now read off
// the bits for normal numbers must give the same result everywhere.
double FrexpLog(double x) {
  int e = 0;
  double m = std::frexp(x, &e);
  if (m < std::numbers::sqrt2 / 2.0) {
    m = m * 2.0;
    --e;
  }
  const double f = m - 1.0;
  const double s = f / (2.0 + f);
  const double z = s * s;
  double poly = 2.0 / 25.0;
  for (int k = 11; k >= 1; --k) poly = 2.0 / (2 * k + 1) + z * poly;
  const double r = z * poly;
  const double hfsq = 0.5 * f * f;
  const double log_m = f - (hfsq - s * (hfsq + r));
  constexpr double kLn2Hi = 6.93147180369123816490e-01;
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  const double de = static_cast<double>(e);
  return de * kLn2Hi + (de * kLn2Lo + log_m);
}

TEST(DrydenExactStepTest, DeterministicLogSplitsAsFrexpDid) {
  for (double x = std::numeric_limits<double>::denorm_min(); x < 1e300; x = std::max(x * 1.0137, std::nextafter(x, 1e300))) {
    for (double y : {x, std::nextafter(x, 0.0), x * 0.70710678118654757}) {
      if (!(y > 0.0)) continue;  // DeterministicLog gives -inf and NaN there, as it did
      ASSERT_EQ(std::bit_cast<std::uint64_t>(b720::environment::DeterministicLog(y)), std::bit_cast<std::uint64_t>(FrexpLog(y))) << y;
    }
  }
}

}  // namespace
