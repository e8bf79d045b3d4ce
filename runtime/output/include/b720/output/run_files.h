// SPDX-License-Identifier: MIT
#pragma once

// A scenario run to its files (b720 run): the CSV written as the run goes, the JSON summary at the
// end (or at the failure point), the end-of-run report and the exit status. The loop itself is
// run/runner.h's; this is what it writes.

#include <optional>
#include <ostream>
#include <string>

#include "b720/output/json.h"
#include "b720/run/runner.h"
#include "b720/scenario/scenario.h"
#include "b720/tables/common/run_limits_constants.h"

namespace b720::sim {

struct RunOptions {
  std::string csv_path;      ///< empty: no CSV
  std::string summary_path;  ///< empty: no summary file
  std::optional<Outcome> expect;  ///< --expect: exit 4 unless the outcome is this
  /// --max-output-mb: a CSV estimated larger than this [MB, 10^6 bytes] is refused before the run.
  double max_output_mb = tables::common::kCsvOutputMaxMb;
  /// Besides the CSV, each row handed to this too (the Python module's trajectory arrays).
  RowSink row_sink;
};

struct RunResult {
  int exit_code = 0;
  std::string report;  ///< human-readable end-of-run report
  RunOutcome outcome;
};

/// The run ends after its current step when a stop signal arrives (core/signals.h; the caller
/// installs the set it wants).
RunResult RunScenarioToFiles(const Scenario& sc, const RunOptions& opt, std::ostream& err);

/// The summary JSON text (end state, envelope events, touchdown); `output_error` says which
/// output could not be written (empty: none).
std::string SummaryJson(const Scenario& sc, const RunOutcome& out, const std::string& output_error = "");

/// The summary's fields, written into an open object (a caller with more to say, `b720 fly`,
/// adds its own fields and closes it).
void WriteSummaryFields(const Scenario& sc, const RunOutcome& out, const std::string& output_error, JsonWriter* j);

}  // namespace b720::sim
