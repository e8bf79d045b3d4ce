// SPDX-License-Identifier: MIT
#pragma once

// A run's judged outcome (summary `outcome`, `b720 run --expect`): landed inside the criteria of
// tables/ground/landing.yaml, landed outside them, no touchdown, crashed, left the model's
// domain, diverged or interrupted.

#include <iterator>
#include <optional>
#include <string>

#include "b720/landing/criteria.h"

namespace b720::landing {

enum class Outcome { kLanded, kLandedOutsideCriteria, kNoTouchdown, kCrashed, kLeftModel, kDiverged, kInterrupted };

inline constexpr const char* kOutcomeNames[] = {"landed", "landed_outside_criteria", "no_touchdown", "crashed",
                                                "left_model", "diverged", "interrupted"};

[[nodiscard]] inline const char* OutcomeName(Outcome o) noexcept { return kOutcomeNames[static_cast<int>(o)]; }
/// The outcome a name stands for (`--expect`), or nullopt.
[[nodiscard]] std::optional<Outcome> OutcomeFromName(const std::string& name) noexcept;

/// How the run ended, as far as the judgement cares: flown (to a touchdown, a stop or its
/// duration) or cut short.
enum class RunEnd { kFlown, kInterrupted, kDiverged, kLeftModel, kCrashed };

/// The first main-gear contact, when there was one.
struct Contact {
  TouchdownMeasures measures;
  bool on_runway;
};

struct Judgement {
  Outcome outcome;
  std::optional<Criteria> criteria;  ///< with a contact
};

/// A contact off the paved runway, or faster than the gear survives, is a crash however the
/// struts then behave; otherwise a contact is judged by every criterion.
[[nodiscard]] Judgement Judge(RunEnd end, const std::optional<Contact>& contact) noexcept;

}  // namespace b720::landing
