// SPDX-License-Identifier: MIT
// The troposphere's pressure is emitted as the generator's polynomial in h (atmosphere.yaml's
// `polynomial` on that branch, issue 27). Here it is held to the power law it replaces: to the
// exact law (long double) and to the std::pow form the generator emitted before, in ulps, over the
// whole layer; and to the stratosphere's branch at the tropopause.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "b720/tables/atmosphere/atmosphere.h"

namespace {

namespace t = b720::tables::atmosphere;

constexpr double kExponent = t::kStandardGravityFps2 / (t::kGasConstantFt2PerS2DegR * t::kLapseRateDegRPerFt);

// The formula as written (the emitted code before the polynomial).
double PowForm(double h_ft) {
  return t::kSeaLevelPressurePsf * std::pow(1.0 - t::kLapseRateDegRPerFt * h_ft / t::kSeaLevelTemperatureDegR, kExponent);
}

// The law in long double from the same double constants (64-bit significand: 11 bits beyond double).
long double ExactLaw(double h_ft) {
  const long double th = 1.0L - static_cast<long double>(t::kLapseRateDegRPerFt) * h_ft / static_cast<long double>(t::kSeaLevelTemperatureDegR);
  const long double n = static_cast<long double>(t::kStandardGravityFps2) /
                        (static_cast<long double>(t::kGasConstantFt2PerS2DegR) * static_cast<long double>(t::kLapseRateDegRPerFt));
  return static_cast<long double>(t::kSeaLevelPressurePsf) * std::pow(th, n);
}

// |got - want| in units in the last place of the double nearest want.
double Ulps(long double got, long double want) {
  const double w = static_cast<double>(want);
  return static_cast<double>(std::fabs(got - want) / (std::nextafter(w, INFINITY) - w));
}

struct Errors { double vs_exact = 0, vs_pow = 0, pow_vs_exact = 0; };

Errors Sweep(double lo_ft, double hi_ft) {
  Errors e;
  auto one = [&](double h) {
    const double p = t::AtmospherePressure(h);
    e.vs_exact = std::fmax(e.vs_exact, Ulps(p, ExactLaw(h)));
    e.vs_pow = std::fmax(e.vs_pow, Ulps(p, PowForm(h)));
    e.pow_vs_exact = std::fmax(e.pow_vs_exact, Ulps(PowForm(h), ExactLaw(h)));
  };
  for (double h = lo_ft; h < hi_ft; h += 0.37) one(h);
  std::mt19937_64 rng(27);
  std::uniform_real_distribution<double> u(lo_ft, hi_ft);
  for (int i = 0; i < 200000; ++i) one(u(rng));
  return e;
}

TEST(AtmospherePressureTest, PolynomialWithinAFewUlpsOfThePowerLaw) {
  // The polynomial's whole layer (above it the stratosphere's exp is as before).
  const Errors e = Sweep(-2000.0, 36089.24);
  EXPECT_LE(e.vs_exact, 5.0);
  EXPECT_LE(e.vs_pow, 12.0);
  std::printf("max |polynomial - law| %.2f ulp, |polynomial - std::pow form| %.2f ulp, |std::pow form - law| %.2f ulp\n",
              e.vs_exact, e.vs_pow, e.pow_vs_exact);
}

TEST(AtmospherePressureTest, ApproachHeightsCloser) {
  const Errors e = Sweep(-2000.0, 10000.0);
  EXPECT_LE(e.vs_exact, 3.0);
  std::printf("below 10,000 ft: %.2f ulp from the law, %.2f from the std::pow form (which is %.2f from the law)\n", e.vs_exact,
              e.vs_pow, e.pow_vs_exact);
}

TEST(AtmospherePressureTest, EndsOfTheLayerAsThePowerLaw) {
  // At the tropopause the branches step by the constants' 4e-6 (tropopause_pressure is rounded
  // to seven figures); the polynomial keeps the power law's side of that step.
  for (const double h : {-2000.0, std::nextafter(36089.24, 0.0)}) EXPECT_LE(Ulps(t::AtmospherePressure(h), PowForm(h)), 12.0) << h;
}

TEST(AtmospherePressureTest, FallsWithHeight) {
  // Strictly decreasing on a 1-ft grid: the fit's wiggles are far below the law's slope there.
  double prev = t::AtmospherePressure(-2000.0);
  for (double h = -1999.0; h < 36089.0; h += 1.0) {
    const double p = t::AtmospherePressure(h);
    ASSERT_LT(p, prev) << h;
    prev = p;
  }
}

}  // namespace
