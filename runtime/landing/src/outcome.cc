// SPDX-License-Identifier: MIT
#include "b720/landing/outcome.h"

namespace b720::landing {

std::optional<Outcome> OutcomeFromName(const std::string& name) noexcept {
  for (int i = 0; i < static_cast<int>(std::size(kOutcomeNames)); ++i) {
    if (name == kOutcomeNames[i]) return static_cast<Outcome>(i);
  }
  return std::nullopt;
}

Judgement Judge(RunEnd end, const std::optional<Contact>& contact) noexcept {
  Judgement j{Outcome::kNoTouchdown, std::nullopt};
  if (contact) j.criteria = Judge(contact->measures);
  switch (end) {
    case RunEnd::kInterrupted: j.outcome = Outcome::kInterrupted; return j;
    case RunEnd::kDiverged: j.outcome = Outcome::kDiverged; return j;
    case RunEnd::kLeftModel: j.outcome = Outcome::kLeftModel; return j;
    case RunEnd::kCrashed: j.outcome = Outcome::kCrashed; return j;
    case RunEnd::kFlown: break;
  }
  if (!contact) return j;
  if (!contact->on_runway || BeyondStructuralSink(contact->measures.sink_rate_fps)) {
    j.outcome = Outcome::kCrashed;
  } else {
    j.outcome = AllPass(*j.criteria) ? Outcome::kLanded : Outcome::kLandedOutsideCriteria;
  }
  return j;
}

}  // namespace b720::landing
