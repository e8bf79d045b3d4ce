// SPDX-License-Identifier: MIT
#include "b720/campaign_report/campaign_table.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "b720/campaign/run_record.h"

namespace b720::campaign_report {

namespace fs = std::filesystem;

std::optional<CampaignRuns> ReadCampaignRuns(const std::string& dir, std::string* err) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    *err = dir + ": error: " + (fs::exists(dir, ec) ? "not a folder" : "no such folder") + " (give a campaign's output folder, b720 campaign ... -o DIR)";
    return std::nullopt;
  }
  CampaignRuns c;
  c.dir = dir;
  c.runs_csv = (fs::path(dir) / "runs.csv").string();
  if (!fs::is_regular_file(c.runs_csv, ec)) {
    *err = c.runs_csv + ": error: no runs.csv in the folder (is " + dir + " a campaign's output folder?)";
    return std::nullopt;
  }
  std::optional<CsvTable> t = ReadCsv(c.runs_csv, err);
  if (!t) return std::nullopt;
  c.table = std::move(*t);
  const int run_col = c.table.Column("run"), outcome_col = c.table.Column("outcome");
  if (run_col < 0 || outcome_col < 0) {
    *err = c.runs_csv + ":1: error: no '" + std::string(run_col < 0 ? "run" : "outcome") + "' column: not a campaign's runs.csv";
    return std::nullopt;
  }
  if (c.table.rows.empty()) {
    *err = c.runs_csv + ":1: error: no runs (a header only): nothing to report";
    return std::nullopt;
  }
  std::map<long, long> first_line;  // run index -> its line: a run twice is not a campaign's runs.csv
  for (std::size_t r = 0; r < c.table.rows.size(); ++r) {
    const std::optional<double> i = CellNumber(c.table.rows[r][run_col]);
    if (!i || *i < 0 || *i != std::floor(*i)) {
      *err = c.runs_csv + ":" + std::to_string(c.table.row_line[r]) + ": error: run '" + c.table.rows[r][run_col] + "' is not a run index";
      return std::nullopt;
    }
    if (const auto [it, fresh] = first_line.emplace(static_cast<long>(*i), c.table.row_line[r]); !fresh) {
      *err = c.runs_csv + ":" + std::to_string(c.table.row_line[r]) + ": error: run " + c.table.rows[r][run_col] + " again (first at line " +
             std::to_string(it->second) + ")";
      return std::nullopt;
    }
    c.run.push_back(static_cast<long>(*i));
    c.outcome.push_back(c.table.rows[r][outcome_col]);
  }
  c.runs = static_cast<long>(c.run.size());
  c.name = fs::path(dir).filename().string();
  if (c.name.empty()) c.name = fs::path(dir).parent_path().filename().string();
  const std::string summary = (fs::path(dir) / "summary.json").string();
  if (fs::is_regular_file(summary, ec)) {
    std::ifstream in(summary, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    const nlohmann::json j = nlohmann::json::parse(s.str(), nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded() || !j.is_object() || !j.contains("seed") || !j["seed"].is_number_unsigned() || !j.contains("runs") ||
        !j["runs"].is_number_integer()) {
      *err = summary + ": error: not a campaign's summary (JSON with a seed and runs)";
      return std::nullopt;
    }
    c.has_summary = true;
    c.seed = j["seed"].get<unsigned long long>();
    c.runs = j["runs"].get<long>();
    if (j.contains("campaign") && j["campaign"].is_string()) c.name = j["campaign"].get<std::string>();
  }
  return c;
}

std::optional<ColumnValues> Column(const CampaignRuns& c, const std::string& name, const std::string& argument, std::string* err) {
  const int k = c.table.Column(name);
  if (k < 0) {
    std::string list;
    for (const std::string& h : c.table.header) (list += list.empty() ? "" : ", ") += h;
    *err = argument + ": error: " + c.runs_csv + " has no column '" + name + "'; its columns: " + list;
    return std::nullopt;
  }
  ColumnValues v;
  v.rows = &c.table.rows;
  v.column = k;
  bool any = false;
  for (std::size_t r = 0; r < c.table.rows.size(); ++r) {
    const std::vector<std::string>& row = c.table.rows[r];
    if (row[k].empty()) {
      v.number.push_back(NAN);
      continue;
    }
    const std::optional<double> x = CellNumber(row[k]);
    if (!x && v.numeric) {
      v.numeric = false;
      v.first_word = r;
      v.first_word_line = c.table.row_line[r];
    }
    any = true;
    v.number.push_back(x ? *x : NAN);
  }
  if (!any) v.numeric = true;  // all empty: numbers, none given
  if (!v.numeric) v.number.clear();
  return v;
}

std::string Repeated(const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (names[i] == names[j]) return names[i];
    }
  }
  return {};
}

std::vector<std::string> OutcomeOrder(const std::vector<const CampaignRuns*>& tables) {
  std::vector<std::string> present;
  for (const CampaignRuns* t : tables) {
    for (const std::string& o : t->outcome) {
      if (std::find(present.begin(), present.end(), o) == present.end()) present.push_back(o);
    }
  }
  std::vector<std::string> order;
  for (int k = 0; k < campaign::kCampaignOutcomes; ++k) {
    const std::string name = campaign::CampaignOutcomeName(k);
    if (std::find(present.begin(), present.end(), name) != present.end()) order.push_back(name);
  }
  std::vector<std::string> other;
  for (const std::string& o : present) {
    if (std::find(order.begin(), order.end(), o) == order.end()) other.push_back(o);
  }
  std::sort(other.begin(), other.end());
  order.insert(order.end(), other.begin(), other.end());
  return order;
}

std::vector<std::string> DefaultMetrics(const CampaignRuns& c) {
  std::vector<std::string> m;
  for (const char* name : {"sink_rate_fps", "distance_past_threshold_ft", "lateral_offset_ft"}) {
    if (c.table.Column(name) >= 0) m.push_back(name);
  }
  return m;
}

}  // namespace b720::campaign_report
