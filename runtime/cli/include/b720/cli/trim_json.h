// SPDX-License-Identifier: MIT
#pragma once

// `b720 trim` and `b720 linearize` as library functions: the request from the trim options,
// the JSON their --json prints. The CLI and the Python module (b720.trim, b720.linearize) both
// call these, so their numbers are one code path's.

#include <string>
#include <vector>

#include "b720/aircraft/mass_properties.h"
#include "b720/analysis/linearize.h"
#include "b720/analysis/trim.h"
#include "b720/model/aircraft_model.h"
#include "b720/output/json.h"
#include "b720/run/envelope.h"
#include "b720/tables/aircraft/aircraft_constants.h"
#include "b720/tables/aircraft/mass_constants.h"

namespace b720::cli {

/// The trim options as parsed (b720 trim --help), finished by FinishTrimArgs.
struct TrimArgs {
  using TrimRequest = sim::TrimRequest;
  using ModelOptions = eom::ModelOptions;
  TrimRequest req;
  std::string gear = "up";
  std::string pitch = "stabilizer";
  double mach = -1.0, keas = -1.0;
  double weight_lbf = b720::tables::aircraft::kDefaultWeightLbf, cg_mac = b720::tables::aircraft::kCgPosition;
  double isa_deviation_degC = 0.0;
  std::vector<int> failed_engines;
  ModelOptions opt;
  bool json = false;
  bool allow_outside_data = false;
};

/// The request from the options (one of mach/keas, the loading, the failed engines); false
/// with the reason (no "b720: error: " prefix) when they do not make one.
bool FinishTrimArgs(TrimArgs* a, std::string* why);

/// The envelope variables a converged trim has outside the model's data (none when not converged).
std::vector<sim::EnvelopeViolation> DataViolations(const sim::TrimResult& r);
/// within_data and envelope_violations, into an open object.
void WriteDataJson(sim::JsonWriter& j, const sim::TrimResult& r, const std::vector<sim::EnvelopeViolation>& v);
/// `b720 trim --json`'s object (no newline).
std::string TrimJson(const sim::TrimResult& r, const std::vector<sim::EnvelopeViolation>& v);
/// `b720 linearize --json`'s object (no newline).
std::string LinearizeJson(const sim::TrimResult& r, const std::vector<sim::EnvelopeViolation>& v, const sim::Linearization& lin);

}  // namespace b720::cli
