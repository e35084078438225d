// Tests for cluster/trial_slots.cpp: every job submitted runs once and comes back with its id, never more
// at once than there are slots, and a job's exception reaches the thread that collects.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <set>
#include <stdexcept>
#include <thread>

#include "cluster/trial_slots.h"

namespace snakebot::cluster {
namespace {

std::vector<TrialSlots::Finished> wait_for(TrialSlots& slots, std::size_t count) {
  std::vector<TrialSlots::Finished> all;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (all.size() < count && std::chrono::steady_clock::now() < deadline) {
    for (auto& f : slots.take_finished()) all.push_back(std::move(f));
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return all;
}

TEST(ClusterTrialSlots, EveryJobRunsOnceOnAtMostTheSlotsThreads) {
  TrialSlots slots(3);
  std::atomic<int> running{0}, most{0};
  std::set<std::uint64_t> ids;
  std::size_t submitted = 0, collected = 0;
  for (std::uint64_t id = 0; id < 20; ++id) {
    while (slots.free() == 0)
      for (const auto& f : wait_for(slots, 1)) {
        ids.insert(f.id);
        EXPECT_EQ(f.outcome.score.fitness, static_cast<double>(f.id));
        ++collected;
      }
    slots.submit(id, [&, id] {
      most = std::max(most.load(), ++running);
      std::this_thread::sleep_for(std::chrono::milliseconds(2 + id % 3));
      --running;
      gp::TrialOutcome o;
      o.score.fitness = static_cast<double>(id);
      return o;
    });
    ++submitted;
  }
  for (const auto& f : wait_for(slots, submitted - collected)) ids.insert(f.id);
  EXPECT_EQ(ids.size(), 20u);
  EXPECT_LE(most.load(), 3);
  EXPECT_EQ(slots.free(), 3);
}

TEST(ClusterTrialSlots, AJobsExceptionReachesTheCollector) {
  TrialSlots slots(1);
  slots.submit(0, []() -> gp::TrialOutcome { throw std::runtime_error("trial failed"); });
  EXPECT_THROW(wait_for(slots, 1), std::runtime_error);
}

TEST(ClusterTrialSlots, NoSlotsTakeNoJob) {
  TrialSlots slots(0);
  EXPECT_EQ(slots.free(), 0);
  EXPECT_THROW(slots.submit(0, [] { return gp::TrialOutcome{}; }), std::logic_error);
}

}  // namespace
}  // namespace snakebot::cluster
