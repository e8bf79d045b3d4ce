// SPDX-License-Identifier: MIT
#include "b720/campaign/sweep_summary.h"

#include "b720/campaign/statistics.h"
#include "b720/campaign/sweep.h"
#include "b720/scenario/yaml_read.h"

namespace b720::campaign {

void SweepSummaryJson(const Campaign& c, const std::vector<RunRecord>& done, sim::JsonWriter* w) {
  if (c.sweep.empty()) return;
  const std::vector<std::string> paths = SweptPaths(c);
  w->Key("sweep").BeginObject().Key("points").Value(c.points).Key("runs_per_point").Value(c.runs_per_point);
  w->Key("paths").BeginArray();
  for (const std::string& p : paths) w->Value(p);
  w->EndArray();
  w->Key("by_point").BeginArray();
  // `done` is in run order and runs fly point by point: each point's runs are one stretch.
  std::size_t at = 0;
  for (long p = 0; p < c.points; ++p) {
    std::size_t end = at;
    while (end < done.size() && PointOf(c, done[end].run) == p) ++end;
    const long n = static_cast<long>(end - at);
    if (n == 0) continue;  // not reached (an interrupted campaign): no entry, points_done says how many
    w->BeginObject().Key("point").Value(p).Key("values").BeginObject();
    const std::vector<std::string> v = PointValues(c, p);
    for (std::size_t k = 0; k < paths.size(); ++k) {
      double x = 0.0;
      w->Key(paths[k]);
      if (yamlread::ParseNumber(v[k], &x)) w->Value(x);
      else w->Value(v[k]);
    }
    w->EndObject().Key("runs_done").Value(n);
    std::array<long, kCampaignOutcomes> counts{};
    long touchdowns = 0;
    for (std::size_t r = at; r < end; ++r) {
      ++counts[done[r].outcome];
      touchdowns += done[r].touchdown ? 1 : 0;
    }
    w->Key("outcomes").BeginObject();
    for (int k = 0; k < kCampaignOutcomes; ++k) {
      const Interval ci = Wilson95(counts[k], n);
      w->Key(CampaignOutcomeName(k)).BeginObject().Key("n").Value(counts[k]);
      w->Key("wilson95").BeginArray().Value(ci.lo).Value(ci.hi).EndArray().EndObject();
    }
    w->EndObject().Key("touchdowns").Value(touchdowns);
    // Means over the point's runs with a value (as the campaign's metrics: NaN not counted).
    w->Key("metric_means").BeginObject();
    for (int m = 0; m < kMetrics; ++m) {
      std::vector<double> x;
      x.reserve(end - at);
      for (std::size_t r = at; r < end; ++r) x.push_back(done[r].metrics[m]);
      w->Key(kMetricNames[m]).Value(Describe(x).mean);
    }
    w->EndObject().EndObject();
    at = end;
  }
  w->EndArray();
  long reached = 0;
  for (std::size_t r = 0; r < done.size(); ++r) reached += (r == 0 || PointOf(c, done[r].run) != PointOf(c, done[r - 1].run)) ? 1 : 0;
  w->Key("points_done").Value(reached).EndObject();
}

}  // namespace b720::campaign
