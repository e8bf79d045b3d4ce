// SPDX-License-Identifier: MIT
// b720 coeff / data: evaluation by id, argument errors, listing, provenance summary.

#include "b720/cli/coeff_command.h"
#include "b720/core/format.h"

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

TEST(CoeffCommandTest, NonFiniteResultIsAnErrorNamingTheEntryAndItsInputs) {
  // dC_mT divides by ve^2: ve=0 gives an infinity (thrust) or a NaN (no thrust). Both exit 3.
  std::ostringstream out, err;
  EXPECT_EQ(RunCoeff("dcm_thrust", {"t1=4000", "t2=4000", "t3=4000", "t4=4000", "ve=0"}, out, err), 3);
  EXPECT_TRUE(out.str().empty()) << out.str();
  EXPECT_NE(err.str().find("b720 coeff: error: dcm_thrust is not finite (inf) at t1=4000 t2=4000 t3=4000 t4=4000 ve=0\n"),
            std::string::npos)
      << err.str();
  err.str("");
  EXPECT_EQ(RunCoeff("dcm_thrust", {"t1=0", "t2=0", "t3=0", "t4=0", "ve=0"}, out, err), 3);
  EXPECT_TRUE(out.str().empty()) << out.str();
  EXPECT_NE(err.str().find("dcm_thrust is not finite (nan) at t1=0 t2=0 t3=0 t4=0 ve=0"), std::string::npos) << err.str();
}

TEST(CoeffCommandTest, EscapesControlCharactersInEchoedText) {
  std::ostringstream out, err;
  EXPECT_EQ(RunCoeff("\x1b[2Jcl_basic", {}, out, err), 2);
  EXPECT_NE(err.str().find("no entry with id '\\x1b[2Jcl_basic'"), std::string::npos) << err.str();
  err.str("");
  EXPECT_EQ(RunCoeff("cl_basic", {"alpha=4", "flap=0", "m\x07" "ach=1"}, out, err), 2);
  EXPECT_NE(err.str().find("has no input 'm\\x07ach'"), std::string::npos) << err.str();
  err.str("");
  EXPECT_EQ(RunCoeff("cl_basic", {"alpha=4", "flap=\x1b[0m"}, out, err), 2);
  EXPECT_NE(err.str().find("not a finite number: '\\x1b[0m'"), std::string::npos) << err.str();
  err.str("");
  EXPECT_EQ(RunCoeff("cl_basic", {"\x9b"}, out, err), 2);
  EXPECT_NE(err.str().find("'\\x9b' is not NAME=VALUE"), std::string::npos) << err.str();
  EXPECT_EQ(err.str().find('\x1b'), std::string::npos);
  EXPECT_TRUE(out.str().empty());
}

TEST(CoeffCommandTest, EveryIdAnswersAtTheMiddleOfItsRange) {
  for (const auto& e : b720::tables::AllEntries()) {
    std::vector<std::string> args;
    for (const auto& in : e.inputs) args.push_back(std::string(in.name) + "=" + b720::core::FormatShortest(0.5 * (in.lo + in.hi)));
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
