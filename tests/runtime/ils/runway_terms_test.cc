// SPDX-License-Identifier: MIT
// ils::Compute keeps the last runway's own terms (heading trig, localizer angles) per thread
// (issue 27). Whatever runway came before, its signals must be those a fresh thread computes:
// this fails if the memo misses a change of heading, length or localizer offset.
#include <cstring>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "b720/ils/ils.h"

namespace {

using b720::ils::Compute;
using b720::ils::IlsSignals;
using b720::ils::Runway;

bool SameBits(const IlsSignals& a, const IlsSignals& b) {
  const double av[] = {a.along_ft, a.cross_ft, a.height_ft, a.loc_error_deg, a.loc_full_scale_deg, a.gs_error_deg,
                       a.loc_dots, a.gs_dots, a.range_to_gs_ft, a.course_error_deg};
  const double bv[] = {b.along_ft, b.cross_ft, b.height_ft, b.loc_error_deg, b.loc_full_scale_deg, b.gs_error_deg,
                       b.loc_dots, b.gs_dots, b.range_to_gs_ft, b.course_error_deg};
  return std::memcmp(av, bv, sizeof av) == 0 && a.last_marker_passed == b.last_marker_passed;
}

IlsSignals Fresh(const Runway& r) {  // in a new thread: its memo is empty
  IlsSignals s{};
  std::thread([&] { s = Compute(r, -30000.0, 400.0, 1500.0, 2.0); }).join();
  return s;
}

TEST(IlsRunwayTermsTest, EachRunwayGetsItsOwnTermsWhateverCameBefore) {
  Runway base;
  base.heading_deg = 10.0;
  std::vector<Runway> runways(4, base);
  runways[1].heading_deg = 190.0;
  runways[2].length_ft = base.length_ft + 1500.0;
  runways[3].localizer_offset_ft = 25.0;
  std::vector<IlsSignals> expected;
  for (const Runway& r : runways) expected.push_back(Fresh(r));
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < runways.size(); ++i) {
      EXPECT_TRUE(SameBits(Compute(runways[i], -30000.0, 400.0, 1500.0, 2.0), expected[i])) << "runway " << i;
      EXPECT_TRUE(SameBits(Compute(runways[i], -30000.0, 400.0, 1500.0, 2.0), expected[i])) << "runway " << i << " again";
    }
  }
  // The variants differ from the base where they should, so the check above can fail.
  EXPECT_NE(expected[1].along_ft, expected[0].along_ft);
  EXPECT_NE(expected[2].loc_error_deg, expected[0].loc_error_deg);
  EXPECT_NE(expected[3].loc_error_deg, expected[0].loc_error_deg);
}

}  // namespace
