// SPDX-License-Identifier: MIT
// b720 coeff / data: evaluation by id, argument errors, listing, provenance summary.

#include "b720/cli/coeff_command.h"

#include <sstream>

#include <gtest/gtest.h>

#include "b720/tables/registry.h"

namespace {

using b720::cli::RunCoeff;

TEST(CoeffCommandTest, EvaluatesTableById) {
  std::ostringstream out, err;
  EXPECT_EQ(RunCoeff("cl_basic", {"alpha=4", "flap=30"}, out, err), 0);
  EXPECT_EQ(out.str(), "cl_basic = 0.93 [1]\n");
}

TEST(CoeffCommandTest, EvaluatesConstantAndFormula) {
  std::ostringstream out, err;
  EXPECT_EQ(RunCoeff("cl_elevator", {}, out, err), 0);
  EXPECT_EQ(out.str(), "cl_elevator = 0.0042 [1/deg]\n");
  out.str("");
  EXPECT_EQ(RunCoeff("dcm_gear", {"flap=0"}, out, err), 0);
  EXPECT_EQ(out.str(), "dcm_gear = 0.014 [1]\n");
}

TEST(CoeffCommandTest, RejectsBadArguments) {
  std::ostringstream out, err;
  EXPECT_EQ(RunCoeff("no_such_id", {}, out, err), 2);
  EXPECT_NE(err.str().find("no entry with id 'no_such_id'"), std::string::npos);
  err.str("");
  EXPECT_EQ(RunCoeff("cl_basic", {"alpha=4"}, out, err), 2);
  EXPECT_NE(err.str().find("'flap' is missing"), std::string::npos);
  err.str("");
  EXPECT_EQ(RunCoeff("cl_basic", {"alpha=4", "flap=x"}, out, err), 2);
  err.str("");
  EXPECT_EQ(RunCoeff("cl_basic", {"alpha=4", "flap=0", "mach=1"}, out, err), 2);
  EXPECT_NE(err.str().find("has no input 'mach'"), std::string::npos);
  EXPECT_TRUE(out.str().empty());
}

TEST(CoeffCommandTest, EveryIdAnswersAtTheMiddleOfItsRange) {
  for (const auto& e : b720::tables::AllEntries()) {
    std::vector<std::string> args;
    for (const auto& in : e.inputs) args.push_back(std::string(in.name) + "=" + b720::cli::FormatDouble(0.5 * (in.lo + in.hi)));
    std::ostringstream out, err;
    EXPECT_EQ(RunCoeff(e.id, args, out, err), 0) << e.id << ": " << err.str();
  }
}

TEST(DataCommandTest, CountsAddUp) {
  std::ostringstream out;
  b720::cli::PrintDataSummary(out);
  const auto c = b720::tables::CountProvenance();
  EXPECT_EQ(static_cast<size_t>(c.report + c.erratum + c.estimated), b720::tables::AllEntries().size());
  EXPECT_NE(out.str().find("estimated"), std::string::npos);
}

}  // namespace
