// SPDX-License-Identifier: MIT
#pragma once

// The process exit status of every b720 subcommand (README "Exit status"). `b720 run` adds
// 5 (crashed) and 6 (low airspeed on the ground), set by the runner.

namespace b720::cli {

inline constexpr int kExitSuccess = 0;
/// trim, linearize, margins: no steady flight at the condition (converged: false).
inline constexpr int kExitNoTrim = 1;
/// validate --check: a row of the validation table lies outside its published band.
inline constexpr int kExitValidationFailed = 1;
/// A usage or input error: unknown option, bad or missing value, unknown id, bad scenario; a
/// campaign whose every run the scenario refused (no run flown), or whose output failed.
inline constexpr int kExitUsage = 2;
/// A result or state became non-finite (coeff: an infinite or NaN value; run: diverged).
inline constexpr int kExitNotFinite = 3;
/// What the user expected did not hold: a trim outside the model's data without
/// --allow-outside-data, a run that left the envelope with `envelope: error`.
inline constexpr int kExitExpectationFailed = 4;
/// SIGINT or SIGTERM (128 + SIGINT, the shell's convention). Documentation only for now: the
/// run to its files (runtime/output/src/run_files.cc) sets 3, 4 and 130 for a run itself; the values agree.
inline constexpr int kExitInterrupted = 130;

}  // namespace b720::cli
