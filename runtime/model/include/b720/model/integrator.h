// SPDX-License-Identifier: MIT
#pragma once

// Fixed-step integrators over the fixed-size state vector: RK4 (default), RK2
// (midpoint) and Euler for comparison. No heap allocation.

#include <cstddef>
#include <string_view>

#include "b720/state/state.h"

namespace b720::sim {

enum class Method { kRk4, kRk2, kEuler };

/// "rk4", "rk2" or "euler"; returns false for anything else.
bool ParseMethod(std::string_view name, Method* m) noexcept;
const char* MethodName(Method m) noexcept;

/// One step of size dt from (t, x). `f(t, x, xdot)` evaluates the derivative.
template <class F>
void Step(Method method, F&& f, double t, double dt, eom::StateVector* x) {
  using eom::StateVector;
  constexpr std::size_t n = eom::kStateCount;
  StateVector k1, k2, k3, k4, tmp;
  f(t, *x, &k1);
  if (method == Method::kEuler) {
    for (std::size_t i = 0; i < n; ++i) (*x)[i] += dt * k1[i];
    return;
  }
  for (std::size_t i = 0; i < n; ++i) tmp[i] = (*x)[i] + 0.5 * dt * k1[i];
  f(t + 0.5 * dt, tmp, &k2);
  if (method == Method::kRk2) {
    for (std::size_t i = 0; i < n; ++i) (*x)[i] += dt * k2[i];
    return;
  }
  for (std::size_t i = 0; i < n; ++i) tmp[i] = (*x)[i] + 0.5 * dt * k2[i];
  f(t + 0.5 * dt, tmp, &k3);
  for (std::size_t i = 0; i < n; ++i) tmp[i] = (*x)[i] + dt * k3[i];
  f(t + dt, tmp, &k4);
  for (std::size_t i = 0; i < n; ++i) (*x)[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

}  // namespace b720::sim
