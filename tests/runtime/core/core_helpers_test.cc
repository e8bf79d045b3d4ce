// SPDX-License-Identifier: MIT
// The core floor's one-of-each helpers: the UTF-8 decoder, the number formatters, the bounded file
// reader, the stop signals; and the wind's one conversion (environment floor).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>

#include "b720/core/format.h"
#include "b720/core/read_file.h"
#include "b720/core/signals.h"
#include "b720/core/units.h"
#include "b720/core/utf8.h"
#include "b720/environment/wind_field.h"

namespace b720::core {
namespace {

TEST(Utf8Test, WellFormedSequencesOfEachLength) {
  EXPECT_EQ(DecodeUtf8("a", 0).len, 1u);
  EXPECT_EQ(DecodeUtf8("\xC3\xA9", 0).len, 2u);          // e acute
  EXPECT_EQ(DecodeUtf8("\xE2\x82\xAC", 0).len, 3u);      // euro sign
  EXPECT_EQ(DecodeUtf8("\xF0\x9F\x9B\xA9", 0).len, 4u);  // a small airplane
  EXPECT_EQ(FirstInvalidUtf8("plain \xC3\xA9\xE2\x82\xAC text"), std::string::npos);
}

TEST(Utf8Test, OverlongSurrogateAndOutOfRangeFormsAreInvalid) {
  EXPECT_EQ(DecodeUtf8("\xC0\xAF", 0).kind, Utf8::kInvalid);      // overlong '/'
  EXPECT_EQ(DecodeUtf8("\xE0\x80\xAF", 0).kind, Utf8::kInvalid);  // overlong, 3 bytes
  EXPECT_EQ(DecodeUtf8("\xED\xA0\x80", 0).kind, Utf8::kInvalid);  // a surrogate, U+D800
  EXPECT_EQ(DecodeUtf8("\xF4\x90\x80\x80", 0).kind, Utf8::kInvalid);  // above U+10FFFF
  EXPECT_EQ(DecodeUtf8("\xF5\x80\x80\x80", 0).kind, Utf8::kInvalid);
  EXPECT_EQ(DecodeUtf8("\x80", 0).kind, Utf8::kInvalid);          // a lone continuation byte
  EXPECT_EQ(FirstInvalidUtf8("ok\xFFrest"), 2u);
}

TEST(Utf8Test, ASequenceCutShortIsUnfinishedAndInvalidAtTheEnd) {
  EXPECT_EQ(DecodeUtf8("\xE2\x82", 0).kind, Utf8::kUnfinished);
  EXPECT_EQ(FirstInvalidUtf8("abc\xE2\x82"), 3u);
}

TEST(FormatTest, EachFormOfANumber) {
  EXPECT_EQ(FormatNumber(0.1), "0.1");
  EXPECT_EQ(FormatNumber(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(FormatShortest(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(FormatShortest(1e300), "1e+300");
  std::string s = "a,";
  AppendNumberOrEmpty(&s, std::numeric_limits<double>::quiet_NaN());
  AppendNumberOrEmpty(&s, 2.5);
  EXPECT_EQ(s, "a,2.5");
  EXPECT_EQ(FormatForMessage(300000.0), "300000");
  EXPECT_EQ(FormatForMessage(1e-5), "1e-05");
  EXPECT_EQ(FormatForMessage(0.0), "0");
}

std::string TempPath(const char* name) { return ::testing::TempDir() + "b720_core_" + std::to_string(::getpid()) + "_" + name; }

TEST(ReadFileTest, ReadsAFileWithinTheBoundWhole) {
  const std::string p = TempPath("small");
  std::ofstream(p, std::ios::binary) << "0123456789";
  std::string text;
  EXPECT_EQ(ReadFileBounded(p, 10, &text).status, ReadStatus::kOk);
  EXPECT_EQ(text, "0123456789");
  std::remove(p.c_str());
}

TEST(ReadFileTest, AFileOverTheBoundIsReadOneBytePastItOnly) {
  const std::string p = TempPath("large");
  std::ofstream(p, std::ios::binary) << std::string(200000, 'x');
  std::string text;
  EXPECT_EQ(ReadFileBounded(p, 1000, &text).status, ReadStatus::kTooLarge);
  EXPECT_EQ(text.size(), 1001u);
  std::remove(p.c_str());
}

TEST(ReadFileTest, DevZeroIsRefusedWithoutReadingItWhole) {
  std::string text;
  EXPECT_EQ(ReadFileBounded("/dev/zero", 4096, &text).status, ReadStatus::kTooLarge);
  EXPECT_EQ(text.size(), 4097u);
}

TEST(ReadFileTest, ADirectoryAndAMissingFileAreTold) {
  std::string text;
  EXPECT_EQ(ReadFileBounded("/", 10, &text).status, ReadStatus::kDirectory);
  const ReadResult r = ReadFileBounded(TempPath("missing"), 10, &text);
  EXPECT_EQ(r.status, ReadStatus::kUnreadable);
  EXPECT_NE(r.error_number, 0);
}

TEST(SignalsTest, TheFirstSignalRequestsAStopTheSecondAStopNow) {
  InstallStopSignals(StopSignalSet::kCampaign);
  const int before = *StopSignalCount();
  std::raise(SIGTERM);
  EXPECT_NE(*StopRequested(), 0);
  EXPECT_EQ(*StopSignalCount(), before + 1);
  if (before == 0) {
    EXPECT_EQ(*StopNowRequested(), 0);
  }
  std::raise(SIGHUP);
  EXPECT_NE(*StopNowRequested(), 0);
  std::signal(SIGTERM, SIG_DFL);
  std::signal(SIGHUP, SIG_DFL);
}

TEST(SignalsTest, TheRunSetTakesUsr1AndKeepsAnIgnoredSigint) {
  std::signal(SIGINT, SIG_IGN);  // a background job's
  InstallStopSignals(StopSignalSet::kRun);
  struct sigaction now {};
  sigaction(SIGINT, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_IGN);
  sigaction(SIGUSR1, nullptr, &now);
  EXPECT_NE(now.sa_handler, SIG_DFL);
  EXPECT_NE(now.sa_handler, SIG_IGN);
  const int before = *StopSignalCount();
  std::raise(SIGUSR1);
  EXPECT_EQ(*StopSignalCount(), before + 1);
  EXPECT_NE(*StopRequested(), 0);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGUSR1, SIGUSR2, SIGALRM, SIGPIPE}) std::signal(s, SIG_DFL);
}

TEST(SignalsTest, TheCampaignSetTakesTheRunsSignalsButIgnoresSigpipe) {
  // Issue 26: SIGUSR1/2 and SIGALRM ended a campaign with no outputs; a closed progress pipe
  // (SIGPIPE) stopped it as an interrupt.
  InstallStopSignals(StopSignalSet::kCampaign);
  struct sigaction now {};
  for (int s : {SIGUSR1, SIGUSR2, SIGALRM}) {
    sigaction(s, nullptr, &now);
    EXPECT_NE(now.sa_handler, SIG_DFL) << s;
    EXPECT_NE(now.sa_handler, SIG_IGN) << s;
  }
  sigaction(SIGPIPE, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_IGN);
  const int before = *StopSignalCount();
  std::raise(SIGPIPE);
  EXPECT_EQ(*StopSignalCount(), before);
  std::raise(SIGALRM);
  EXPECT_EQ(*StopSignalCount(), before + 1);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGUSR1, SIGUSR2, SIGALRM, SIGPIPE}) std::signal(s, SIG_DFL);
}

TEST(SignalsTest, TheLiveSetTakesAnIgnoredSigintAndIgnoresSigpipe) {
  std::signal(SIGINT, SIG_IGN);
  InstallStopSignals(StopSignalSet::kLive);
  struct sigaction now {};
  sigaction(SIGINT, nullptr, &now);
  EXPECT_NE(now.sa_handler, SIG_IGN);
  sigaction(SIGPIPE, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_IGN);
  sigaction(SIGUSR1, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_DFL);  // not the live set's
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE}) std::signal(s, SIG_DFL);
}

}  // namespace
}  // namespace b720::core

namespace b720::environment {
namespace {

TEST(SteadyWindTest, AWindFromTheWestBlowsEastAndComesBack) {
  const SteadyWind w = SteadyWindFrom(270.0, 25.0);
  EXPECT_NEAR(w.north_fps, 0.0, 1e-12);
  EXPECT_NEAR(w.east_fps, units::KtToFps(25.0), 1e-12);  // toward the east
  EXPECT_NEAR(WindSpeedKt(w), 25.0, 1e-12);
  EXPECT_NEAR(WindFromDeg(w), 270.0, 1e-9);
}

TEST(SteadyWindTest, CalmIsPlusZeroWhateverItsDirection) {
  const SteadyWind w = SteadyWindFrom(123.0, 0.0);
  EXPECT_FALSE(std::signbit(w.north_fps));
  EXPECT_FALSE(std::signbit(w.east_fps));
  EXPECT_EQ(WindFromDeg(w), 0.0);
}

}  // namespace
}  // namespace b720::environment
