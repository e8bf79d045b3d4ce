# SPDX-License-Identifier: MIT
# Reading a campaign's folder back: runs.csv (RFC 4180), breakdowns by a column, the paired
# comparison of two campaigns on the same seed.
b720_floor(campaign_report
  SOURCES src/csv_table.cc src/campaign_table.cc src/breakdown.cc src/compare.cc
  DEPENDS b720_campaign nlohmann_json::nlohmann_json)
