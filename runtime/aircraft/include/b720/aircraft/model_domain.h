// SPDX-License-Identifier: MIT
#pragma once

// The model's physical domain (tables/aircraft/domain.yaml): bounds on alpha, beta, airspeed,
// load factor and attitude that no flyable 720B state reaches. Leaving them ends a run with
// outcome left_model; the envelope monitor (run/envelope.h) keeps warning for the data's ranges.

#include <string>

#include "b720/state/state.h"

namespace b720::aircraft {

/// The first bound the airborne state breaks, as "alpha_deg = 31.2 (bound 30)", or empty.
/// `loads_known`: `y` holds the full outputs and no gear is in contact, so n_z is checked too.
[[nodiscard]] std::string OutsideModelDomain(const eom::StateVector& x, const eom::Outputs& y, bool loads_known);

}  // namespace b720::aircraft
