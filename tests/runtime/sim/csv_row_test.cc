// SPDX-License-Identifier: MIT
// The cached row formatter must write exactly the reference text (every value through
// std::to_chars): over a flown run logged every step, and for the values its shortcuts touch.

#include "b720/output/csv_row.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "b720/run/runner.h"
#include "b720/scenario/scenario.h"

namespace {

using namespace b720::sim;
using namespace b720::eom;

TEST(CsvRowFormatterTest, SameTextAsTheReferenceOverAFlownRun) {
  // Cockpit controls with the autopilot on and a wheel doublet: every kind of column moves.
  const char* yaml = R"(name: csv_rows
initial:
  trim: {altitude_ft: 3000, keas: 180, flaps_deg: 30, gear: down}
simulation: {duration_s: 20, rate_hz: 100, output_rate_hz: 100, controls: cockpit}
pilot: {speed_hold_keas: 180}
inputs:
  - {channel: wheel_deg, shape: doublet, start_s: 2, duration_s: 4, amplitude: 30}
events:
  - when: {t_s: 10}
    do: [{engage: [pitch, roll, yaw]}, {airbrake_deg: 20}]
)";
  ScenarioError err;
  const auto sc = LoadScenarioText(yaml, "csv_rows.yaml", &err);
  ASSERT_TRUE(sc.has_value()) << err.Format();
  std::string reference, cached;
  CsvRowFormatter f;
  long rows = 0;
  Simulate(*sc, [&](double t, const auto& x, const auto& u, const auto& y, const auto& e) {
    AppendCsvRow(&reference, t, x, u, y, e);
    f.Append(&cached, t, x, u, y, e);
    ++rows;
  });
  EXPECT_EQ(rows, 2001);
  ASSERT_EQ(reference.size(), cached.size());
  EXPECT_TRUE(reference == cached);
}

TEST(CsvRowFormatterTest, ShortcutValuesFormatAsToChars) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  std::vector<double> values = {0.0, -0.0, 1.0, -1.0, 9999.0, -9999.0, 10000.0, -10000.0, 1e4 - 0.5, 0.5, 1e-7, 123456.0, 1e6,
                                2.5e-320, std::numeric_limits<double>::max(), -std::numeric_limits<double>::min(), nan, inf, -inf};
  for (int i = -10050; i <= 10050; i += 7) values.push_back(i);
  CsvRowFormatter f;
  const StateVector x{};
  const Controls u{};
  const RowExtras e{};
  for (double v : values) {
    Outputs y{};
    y.c_l = v;  // column 20
    std::string reference, cached;
    AppendCsvRow(&reference, v, x, u, y, e);  // and the time column
    f.Append(&cached, v, x, u, y, e);
    EXPECT_EQ(reference, cached) << v;
  }
}

}  // namespace

namespace {

// Splits one CSV line into its fields (empty fields kept).
std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') out.emplace_back();
    else if (c != '\n') out.back() += c;
  }
  return out;
}

TEST(CsvRowTest, HeaderAndRowsHaveOneFieldPerColumnAndTheLastColumnsLineUp) {
  const std::vector<std::string> names = Fields(CsvHeader());
  ASSERT_EQ(names.size(), static_cast<std::size_t>(b720::sim::kCsvColumns));
  const char* yaml = R"(name: csv_columns
initial:
  trim: {altitude_ft: 1500, keas: 140, flaps_deg: 50, gear: down, weight_lbf: 160000, cg_mac: 0.2, failed_engines: [3]}
simulation: {duration_s: 1, rate_hz: 100, output_rate_hz: 10}
environment: {wind_speed_kt: 10, wind_from_deg: 90}
)";
  b720::sim::ScenarioError err;
  const auto sc = b720::sim::LoadScenarioText(yaml, "csv_columns.yaml", &err);
  ASSERT_TRUE(sc.has_value()) << err.Format();
  std::string row;
  b720::sim::Simulate(*sc, [&](double t, const auto& x, const auto& u, const auto& y, const auto& e) {
    if (t == 0.0) b720::sim::AppendCsvRow(&row, t, x, u, y, e);
  });
  const std::vector<std::string> f = Fields(row);
  ASSERT_EQ(f.size(), names.size());
  auto col = [&](const std::string& n) {
    for (std::size_t i = 0; i < names.size(); ++i) if (names[i] == n) return f[i];
    ADD_FAILURE() << "no column " << n;
    return std::string();
  };
  // The loading, the failed engine and the wind (from the east: air moving west) come out where named.
  EXPECT_EQ(col("weight_lbf"), "160000");
  EXPECT_EQ(col("cg_mac"), "0.2");
  EXPECT_EQ(col("engine1_failed"), "0");
  EXPECT_EQ(col("engine3_failed"), "1");
  EXPECT_NEAR(std::stod(col("wind_east_fps")), -10.0 * 1852.0 / 3600.0 / 0.3048, 1e-9);
  EXPECT_EQ(col("weight_on_wheels"), "0");
  EXPECT_EQ(col("gear_left_lbf"), "0");
}

}  // namespace
