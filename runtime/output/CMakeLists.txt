# SPDX-License-Identifier: MIT
# What runs write: JSON, CSV rows, the summary, the report, atomic files.
b720_floor(output
  SOURCES src/csv_row.cc src/json.cc src/output_file.cc src/run_files.cc
  DEPENDS b720_run b720_scenario)
