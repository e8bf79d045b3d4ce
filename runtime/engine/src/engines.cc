// SPDX-License-Identifier: MIT
#include "b720/engine/engines.h"

#include "b720/tables/common/axes.h"
#include "b720/tables/engine/engine.h"

namespace b720::engine {

namespace t = b720::tables::engine;

double CommandedThrust(double throttle, double mach, double h_ft) noexcept {
  return t::EngineThrust(throttle, mach, h_ft);
}

double CommandedThrust(double throttle, tables::common::MachTable11Index mach, tables::common::AltitudeTable11Index h) noexcept {
  return t::EngineThrustAt(tables::common::LocateThrottleSix(throttle), mach, h);
}

double ThrustRate(double thrust_lbf, double commanded_lbf, double full_lbf) noexcept {
  // The spool time constant is scheduled on the thrust fraction of what take-off
  // throttle gives at this flight condition (slow from idle, quick near full power).
  const double tau_s = t::EngineSpoolTimeConstant(thrust_lbf / full_lbf);
  return (commanded_lbf - thrust_lbf) / tau_s;
}

}  // namespace b720::engine
