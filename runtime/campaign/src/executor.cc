// SPDX-License-Identifier: MIT
#include "b720/campaign/executor.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace b720::campaign {

std::vector<RunRecord> Execute(const Campaign& c, const std::vector<long>& runs, const ExecuteOptions& opt) {
  std::vector<RunRecord> records(runs.size());
  std::atomic<std::size_t> next{0};
  std::atomic<long> done{0};
  std::array<std::atomic<long>, kCampaignOutcomes> outcomes{};
  std::mutex m;
  std::condition_variable cv;
  // The in-order writer: which runs are done, the first not yet given, and a refused record.
  std::mutex order_m;
  std::vector<char> ready(runs.size(), 0);
  std::size_t given = 0;
  std::atomic<bool> sink_failed{false};
  const auto give = [&](std::size_t k) {
    if (sink_failed.load(std::memory_order_relaxed)) return;
    if (!opt.in_order(records[k])) sink_failed.store(true, std::memory_order_relaxed);
  };
  int finished = 0;
  long milestones = 0, reported_milestones = 0;
  const long total = static_cast<long>(std::max<std::size_t>(1, runs.size()));
  const auto stop_taking = [&] { return (opt.stop_taking && *opt.stop_taking != 0) || sink_failed.load(std::memory_order_relaxed); };
  const auto stop_now = [&] { return opt.stop_now && *opt.stop_now != 0; };
  const auto worker = [&] {
    const RunBuilder builder(c);
    for (;;) {
      if (stop_taking()) break;
      const std::size_t k = next.fetch_add(1, std::memory_order_relaxed);
      if (k >= runs.size()) break;
      RunRecord r = RunOne(c, builder, runs[k], opt.stop_now);
      // A run the second interrupt cut short is not a result: it is left out, not judged.
      if (stop_now() && r.outcome == static_cast<int>(landing::Outcome::kInterrupted)) break;
      outcomes[r.outcome].fetch_add(1, std::memory_order_relaxed);
      records[k] = std::move(r);
      if (opt.in_order) {
        const std::lock_guard<std::mutex> lock(order_m);
        ready[k] = 1;
        for (; given < runs.size() && ready[given]; ++given) give(given);
      }
      const long now = done.fetch_add(1, std::memory_order_release) + 1;
      // Each tenth of the campaign is reported as it is reached, not at the next tick.
      if (10 * now / total > 10 * (now - 1) / total) {
        const std::lock_guard<std::mutex> lock(m);
        ++milestones;
        cv.notify_all();
      }
    }
    const std::lock_guard<std::mutex> lock(m);
    ++finished;
    cv.notify_all();
  };
  const int n = std::max(1, std::min<int>(opt.threads, static_cast<int>(std::max<std::size_t>(1, runs.size()))));
  const auto t0 = std::chrono::steady_clock::now();
  const auto report = [&] {
    if (!opt.progress) return;
    Progress p;
    p.done = done.load(std::memory_order_acquire);
    p.total = static_cast<long>(runs.size());
    for (int k = 0; k < kCampaignOutcomes; ++k) p.outcomes[k] = outcomes[k].load(std::memory_order_relaxed);
    p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    p.stopping = stop_taking();
    opt.progress(p);
  };
  std::vector<std::thread> threads;
  threads.reserve(n);
  for (int i = 0; i < n; ++i) threads.emplace_back(worker);
  {
    std::unique_lock<std::mutex> lock(m);
    const auto interval = std::chrono::duration<double>(opt.progress_interval_s);
    for (;;) {
      if (cv.wait_for(lock, interval, [&] { return finished == n || milestones > reported_milestones; }) && finished == n) break;
      reported_milestones = milestones;
      lock.unlock();
      report();
      lock.lock();
    }
  }
  for (auto& t : threads) t.join();
  if (opt.in_order) {
    for (; given < runs.size(); ++given) {
      if (records[given].run >= 0) give(given);
    }
  }
  report();
  return records;
}

}  // namespace b720::campaign
