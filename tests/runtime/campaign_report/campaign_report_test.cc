// SPDX-License-Identifier: MIT
// runtime/campaign_report's parts: the RFC 4180 reader, the default bins, Student t's quantile
// (against the exact values of the t tables).

#include <cmath>

#include <gtest/gtest.h>

#include "b720/campaign_report/breakdown.h"
#include "b720/campaign_report/compare.h"
#include "b720/campaign_report/csv_table.h"

namespace {

using namespace b720::campaign_report;

TEST(CsvTableTest, QuotedCommasQuotesAndLineBreaks) {
  std::string err;
  const auto t = ParseCsv("a,b,c\r\n1,\"x, \"\"y\"\"\",\"two\nlines\"\n2,,\n3,z,w", "f.csv", &err);
  ASSERT_TRUE(t) << err;
  ASSERT_EQ(t->rows.size(), 3u);
  EXPECT_EQ(t->rows[0][1], "x, \"y\"");
  EXPECT_EQ(t->rows[0][2], "two\nlines");
  EXPECT_EQ(t->rows[1][1], "");
  EXPECT_EQ(t->row_line[1], 4);  // the quoted line break counts
  EXPECT_EQ(t->rows[2][2], "w");  // no line end at the end of the file
  EXPECT_EQ(t->Column("c"), 2);
  EXPECT_EQ(t->Column("d"), -1);
}

TEST(CsvTableTest, MalformedFilesAreRefusedWithTheirLine) {
  std::string err;
  EXPECT_FALSE(ParseCsv("a,b\n1,\"open\n", "f.csv", &err));
  EXPECT_EQ(err, "f.csv:2:3: error: this quoted field is not closed by the end of the file (a quote inside a quoted field is doubled)");
  EXPECT_FALSE(ParseCsv("a,b\n1,2,3\n", "f.csv", &err));
  EXPECT_EQ(err, "f.csv:2: error: 3 fields where the header has 2");
  EXPECT_FALSE(ParseCsv("a,b\n1,x\"y\n", "f.csv", &err));
  EXPECT_EQ(err, "f.csv:2:4: error: a quote inside an unquoted field (RFC 4180 quotes the whole field and doubles its quotes)");
  EXPECT_FALSE(ParseCsv("", "f.csv", &err));
}

TEST(CsvTableTest, CellNumbers) {
  EXPECT_EQ(*CellNumber("1.5"), 1.5);
  EXPECT_EQ(*CellNumber("-2e3"), -2000.0);
  EXPECT_EQ(*CellNumber("+4"), 4.0);
  EXPECT_FALSE(CellNumber(""));
  EXPECT_FALSE(CellNumber("1.5x"));
  EXPECT_FALSE(CellNumber("nan"));
  EXPECT_FALSE(CellNumber("inf"));
}

TEST(BreakdownTest, DefaultEdgesAreRound) {
  EXPECT_EQ(DefaultEdges(15.02, 29.97), (std::vector<double>{15, 17.5, 20, 22.5, 25, 27.5, 30}));
  EXPECT_EQ(DefaultEdges(0.3, 24.9), (std::vector<double>{0, 2.5, 5, 7.5, 10, 12.5, 15, 17.5, 20, 22.5, 25}));  // a fifth is 4.92
  const std::vector<double> e = DefaultEdges(-0.21, 0.19);  // a fifth of 0.4 is 0.08: width 0.05
  ASSERT_EQ(e.size(), 10u);
  EXPECT_NEAR(e.front(), -0.25, 1e-15);
  EXPECT_NEAR(e.back(), 0.2, 1e-15);
  EXPECT_EQ(DefaultEdges(3, 3), (std::vector<double>{3, 3}));
}

TEST(BreakdownTest, ByArguments) {
  std::string err;
  const auto a = ParseBy("events[3].when.altitude_below_ft=10,20.5,1e2", &err);
  ASSERT_TRUE(a) << err;
  EXPECT_EQ(a->column, "events[3].when.altitude_below_ft");
  EXPECT_EQ(a->edges, (std::vector<double>{10, 20.5, 100}));
  EXPECT_FALSE(ParseBy("x=1,1", &err));
  EXPECT_EQ(err, "--by x=1,1: error: bin edges must be strictly increasing (1 after 1)");
  EXPECT_FALSE(ParseBy("x=1,", &err));
  EXPECT_FALSE(ParseBy("x=1", &err));
  EXPECT_FALSE(ParseBy("=1,2", &err));
}

TEST(CompareTest, StudentQuantileAgainstTheTables) {
  EXPECT_NEAR(StudentQuantile(0.975, 1), 12.706204736, 1e-8);
  EXPECT_NEAR(StudentQuantile(0.975, 2), 4.302652730, 1e-8);
  EXPECT_NEAR(StudentQuantile(0.975, 3), 3.182446305, 1e-8);
  EXPECT_NEAR(StudentQuantile(0.975, 5), 2.570581836, 1e-8);
  EXPECT_NEAR(StudentQuantile(0.975, 10), 2.228138852, 1e-8);
  EXPECT_NEAR(StudentQuantile(0.975, 30), 2.042272456, 1e-8);
  // Across the switch to the expansion: one more degree of freedom moves it by dq/dnu, about -2.4e-6.
  EXPECT_NEAR(StudentQuantile(0.975, 1001) - StudentQuantile(0.975, 1000), -2.37e-6, 0.05e-6);
  EXPECT_NEAR(StudentQuantile(0.975, 1000), 1.962339081, 1e-8);
  EXPECT_NEAR(StudentQuantile(0.025, 10), -2.228138852, 1e-8);
}

}  // namespace
