// SPDX-License-Identifier: MIT
#include "b720/run/stall_warning.h"

#include <cstdio>

#include "b720/core/bit_memo.h"
#include "b720/tables/aero/stall.h"

namespace b720::sim {

double StallWarningAlphaDeg(double flap_deg) noexcept {
  // A step asks twice at the same flaps (the crew's sensing and the run's warning read the same
  // state): the last answer is kept per thread while the flaps keep their bits (issue 27).
  thread_local core::BitMemo<1, double> memo;
  return memo.Get({flap_deg}, [&] { return tables::aero::StallWarningAlpha(flap_deg); });
}

bool StallWarning::Update(double t_s, double alpha_deg, double flap_deg) {
  const double on_deg = StallWarningAlphaDeg(flap_deg);
  if (!active_ && alpha_deg > on_deg) {
    active_ = true;
    char what[128];
    std::snprintf(what, sizeof(what), "stall warning: alpha %.2f deg past %.2f deg (flaps %.0f)", alpha_deg, on_deg, flap_deg);
    events_.push_back(autopilot::ModeEvent{t_s, what});
  } else if (active_ && !(alpha_deg > on_deg - tables::aero::kStallWarningHysteresisDeg)) {
    active_ = false;
  }
  return active_;
}

}  // namespace b720::sim
