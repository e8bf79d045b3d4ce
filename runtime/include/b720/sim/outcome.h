// SPDX-License-Identifier: MIT
#pragma once

// A run's judged outcome (summary `outcome`, `b720 run --expect`): landed inside the criteria of
// tables/ground/landing.yaml, landed outside them, no touchdown, crashed, left the model's
// domain, diverged or interrupted; and the one-line statement of the run's conditions.

#include <optional>
#include <string>

namespace b720::sim {

enum class Outcome { kLanded, kLandedOutsideCriteria, kNoTouchdown, kCrashed, kLeftModel, kDiverged, kInterrupted };

inline constexpr const char* kOutcomeNames[] = {"landed", "landed_outside_criteria", "no_touchdown", "crashed",
                                                "left_model", "diverged", "interrupted"};

[[nodiscard]] inline const char* OutcomeName(Outcome o) noexcept { return kOutcomeNames[static_cast<int>(o)]; }
/// The outcome a name stands for (`--expect`), or nullopt.
[[nodiscard]] std::optional<Outcome> OutcomeFromName(const std::string& name) noexcept;

struct Scenario;
struct RunOutcome;

/// Sets out->outcome (and out->criteria when there was a touchdown) from how the run ended.
void JudgeOutcome(RunOutcome* out);

/// "wind 270/15 kt, turbulence moderate (seed 3), ISA +10 degC, 160000 lbf, cg 0.25 MAC, ...":
/// the scenario's conditions, for the summary and plot titles.
[[nodiscard]] std::string ConditionsText(const Scenario& sc);

}  // namespace b720::sim
