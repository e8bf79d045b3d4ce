// SPDX-License-Identifier: MIT
// No heap allocation per step: a counting global operator new around RK4 steps of the full
// model, and around whole runs of different lengths (the per-step count must be zero).

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>

#include <gtest/gtest.h>

#include "b720/campaign/campaign.h"
#include "b720/campaign/run_record.h"
#include "b720/model/aircraft_model.h"
#include "b720/model/integrator.h"
#include "b720/output/csv_row.h"
#include "b720/run/runner.h"
#include "b720/scenario/scenario.h"
#include "b720/analysis/trim.h"
#include "../../common/reference_conditions.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

using namespace b720;

TEST(AllocationTest, Rk4StepOfTheFullModelAllocatesNothing) {
  const sim::TrimRequest r = b720::testing::ApproachTrim();
  const auto t = sim::Trim(r);
  ASSERT_TRUE(t.converged);
  eom::StateVector x = t.x;
  auto f = [&](double, const eom::StateVector& s, eom::StateVector* d) { eom::Derivatives(s, t.u, r.env, eom::ModelOptions{}, d, nullptr); };
  const long before = g_allocations.load();
  for (int k = 0; k < 1000; ++k) sim::Step(sim::Method::kRk4, f, k * 0.01, 0.01, &x);
  EXPECT_EQ(g_allocations.load() - before, 0);
}

long AllocationsOfRun(double duration_s) {
  sim::ScenarioError err;
  auto sc = sim::LoadScenario(std::string(B720_SCENARIO_DIR) + "/approach.yaml", &err);
  EXPECT_TRUE(sc.has_value());
  sc->duration_s = duration_s;
  std::string csv = sim::CsvHeader();
  csv.reserve(1 << 24);
  const long before = g_allocations.load();
  sim::Simulate(*sc, [&](double tt, const auto& x, const auto& u, const auto& y, const auto& e) { sim::AppendCsvRow(&csv, tt, x, u, y, e); });
  return g_allocations.load() - before;
}

TEST(AllocationTest, AutopilotRunAllocatesNothingPerStep) {
  // Both runs pass the same events (engage, select, brakes and the planned descent at 20 s,
  // the Mach warning and its return by 70 s; the next, flaps 30, is at 610 s); any per-step
  // allocation would make the longer run allocate more.
  AllocationsOfRun(100.0);  // first use pays one-time static initialisation
  const long short_run = AllocationsOfRun(100.0);
  const long long_run = AllocationsOfRun(300.0);
  EXPECT_EQ(long_run, short_run) << "allocations grew with the number of steps";
}

long AllocationsOfCampaignRun(double duration_s) {
  // A campaign worker's run: draws, the run's scenario built from the parsed base, the flight
  // with the campaign's deviation sink, the record.
  const std::string path = ::testing::TempDir() + "/allocation_campaign.yaml";
  {
    FILE* f = std::fopen(path.c_str(), "w");
    std::fprintf(f, "scenario: %s/approach.yaml\nruns: 2\nseed: 4\ndispersions:\n  simulation.duration_s: {fixed: %g}\n"
                    "  environment.wind_speed_kt: {uniform: [0, 20]}\n",
                 B720_SCENARIO_DIR, duration_s);
    std::fclose(f);
  }
  campaign::CampaignError err;
  const auto c = campaign::LoadCampaign(path, &err);
  EXPECT_TRUE(c.has_value()) << err.Format();
  const campaign::RunBuilder b(*c);
  const long before = g_allocations.load();
  const campaign::RunRecord r = campaign::RunOne(*c, b, 1);
  EXPECT_EQ(r.run, 1);
  return g_allocations.load() - before;
}

TEST(AllocationTest, CampaignWorkerAllocatesNothingPerStep) {
  AllocationsOfCampaignRun(100.0);
  const long short_run = AllocationsOfCampaignRun(100.0);
  const long long_run = AllocationsOfCampaignRun(300.0);
  EXPECT_EQ(long_run, short_run) << "a campaign run's allocations grew with the number of steps";
}

}  // namespace
