// SPDX-License-Identifier: MIT
#pragma once

// Envelope monitor: the report's flight regime (tables/aircraft/envelope.yaml). Leaving
// it is reported with time, variable and value, since the data are not valid there.

#include <array>
#include <string>
#include <vector>

#include "b720/state/state.h"

namespace b720::sim {

struct EnvelopeEvent {
  double t_s;
  std::string variable;
  double value;
  double limit;
  bool left;  ///< true when leaving the range, false when coming back
};

/// One model-envelope variable outside its range at a single point (a trim, an initial state).
/// `min` and `max` are in the unit the variable's name ends with.
struct EnvelopeViolation {
  std::string variable;
  double value;
  double min, max;
  double limit;  ///< the end of [min, max] nearer to the value (the one exceeded)
};

/// Every envelope variable of (x, y) outside its range, in the monitor's order; empty when the
/// point lies within the data. A non-finite value counts as outside.
[[nodiscard]] std::vector<EnvelopeViolation> EnvelopeViolations(const eom::StateVector& x, const eom::Outputs& y);

class EnvelopeMonitor {
 public:
  static constexpr int kVariables = 12;  ///< the model-envelope variables (report EQUATIONS list)
  /// Checks one sample; appends an event per boundary crossing. Returns true while outside anywhere.
  bool Check(double t_s, const eom::StateVector& x, const eom::Outputs& y);
  const std::vector<EnvelopeEvent>& events() const { return events_; }

 private:
  std::array<bool, kVariables> outside_{};
  bool any_outside_ = false;  ///< some outside_ is true (the last Check's result)
  std::vector<EnvelopeEvent> events_;
};

}  // namespace b720::sim
