// SPDX-License-Identifier: MIT
// Golden trajectories: every tests/golden/<case>.yaml is flown and compared with
// <case>.csv column by column under the case's tolerances. B720_UPDATE_GOLDENS=1
// rewrites the CSVs instead (cmake --build build --target update_goldens).

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "b720/output/csv_row.h"
#include "b720/run/runner.h"
#include "b720/scenario/scenario.h"

namespace {

namespace fs = std::filesystem;
using namespace b720::sim;

struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
};

Table Parse(std::istream& in) {
  Table t;
  std::string line, c;
  std::getline(in, line);
  std::stringstream hs(line);
  while (std::getline(hs, c, ',')) t.names.push_back(c);
  while (std::getline(in, line)) {
    // Split by hand: an empty field (not applicable) is NaN, including a trailing one.
    std::vector<double> r;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      const std::string f = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      r.push_back(f.empty() ? NAN : std::strtod(f.c_str(), nullptr));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    t.rows.push_back(r);
  }
  return t;
}

// tests/golden/<case>.yaml, plus the default approach (scenarios/approach.yaml), whose
// stored trajectory keeps one row per second and the touchdown row.
std::vector<std::string> Cases() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(B720_GOLDEN_DIR)) {
    if (e.path().extension() == ".yaml") out.push_back(e.path().stem().string());
  }
  std::sort(out.begin(), out.end());
  out.push_back("approach");
  return out;
}

std::string YamlFor(const std::string& c) {
  return c == "approach" ? std::string(B720_SCENARIO_DIR) + "/approach.yaml" : std::string(B720_GOLDEN_DIR) + "/" + c + ".yaml";
}

std::string Fly(const Scenario& sc, bool whole_seconds_only = false) {
  std::string csv = CsvHeader();
  Simulate(sc, [&](double t, const auto& x, const auto& u, const auto& y, const auto& e) {
    const bool keep = !whole_seconds_only || std::fabs(t - std::round(t)) < 1e-9 || y.h_gear_ft <= 0.0;
    if (keep) AppendCsvRow(&csv, t, x, u, y, e);
  });
  return csv;
}

class GoldenTest : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenTest, MatchesStoredTrajectory) {
  const std::string base = std::string(B720_GOLDEN_DIR) + "/" + GetParam();
  ScenarioError err;
  const auto sc = LoadScenario(YamlFor(GetParam()), &err);
  ASSERT_TRUE(sc.has_value()) << err.Format();
  const std::string got_text = Fly(*sc, GetParam() == "approach");
  const char* update = std::getenv("B720_UPDATE_GOLDENS");
  if (update != nullptr && std::string(update) == "1") {
    std::ofstream(base + ".csv", std::ios::binary) << got_text;
    GTEST_SKIP() << "rewrote " << base << ".csv";
  }
  std::ifstream f(base + ".csv", std::ios::binary);
  ASSERT_TRUE(f.good()) << "no " << base << ".csv: run cmake --build build --target update_goldens";
  const Table want = Parse(f);
  std::stringstream gs(got_text);
  const Table got = Parse(gs);
  ASSERT_EQ(got.names, want.names) << "CSV columns changed: regenerate the goldens";
  ASSERT_EQ(got.rows.size(), want.rows.size()) << "row count changed (run length or output rate)";
  for (std::size_t r = 0; r < want.rows.size(); ++r) {
    ASSERT_EQ(want.rows[r].size(), want.names.size()) << "stored row " << r << " has the wrong field count";
    ASSERT_EQ(got.rows[r].size(), want.names.size()) << "row " << r << " has the wrong field count";
  }
  auto tol = [&](const std::string& col) {
    const auto it = sc->tolerances.find(col);
    if (it != sc->tolerances.end()) return it->second;
    const auto d = sc->tolerances.find("default");
    return d != sc->tolerances.end() ? d->second : ColumnTolerance{1e-9, 1e-9};
  };
  bool first_reported = false;
  double worst_excess = 0.0;
  std::string worst;
  for (std::size_t r = 0; r < want.rows.size(); ++r) {
    for (std::size_t c = 0; c < want.names.size(); ++c) {
      const double ref = want.rows[r][c], val = got.rows[r][c];
      const ColumnTolerance t = tol(want.names[c]);
      const double allowed = t.abs + t.rel * std::fabs(ref);
      if (std::isnan(ref) && std::isnan(val)) continue;  // both "not applicable"
      const double delta = std::fabs(val - ref);
      if (!(delta <= allowed)) {
        char buf[256];
        std::snprintf(buf, sizeof(buf), "t = %.4g s, column %s: reference %.17g, value %.17g, delta %.3g (allowed %.3g)",
                      want.rows[r][0], want.names[c].c_str(), ref, val, delta, allowed);
        if (!first_reported) {
          ADD_FAILURE() << "first divergence at " << buf;
          first_reported = true;
        }
        if (delta - allowed > worst_excess || std::isnan(delta)) {
          worst_excess = std::isnan(delta) ? INFINITY : delta - allowed;
          worst = buf;
        }
      }
    }
  }
  if (first_reported) ADD_FAILURE() << "worst point: " << worst;
}

INSTANTIATE_TEST_SUITE_P(Cases, GoldenTest, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

TEST(DeterminismTest, SameScenarioGivesByteIdenticalCsv) {
  ScenarioError err;
  const auto sc = LoadScenario(std::string(B720_GOLDEN_DIR) + "/rudder_doublet.yaml", &err);
  ASSERT_TRUE(sc.has_value()) << err.Format();
  EXPECT_EQ(Fly(*sc), Fly(*sc));
}

}  // namespace
