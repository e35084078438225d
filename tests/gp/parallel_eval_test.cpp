// Tests for src/gp/parallel_eval.cpp: every job runs once on at most the runner's threads, results land in
// their own slot whatever the schedule, and a job's exception reaches the caller.
#include "gp/parallel_eval.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace snakebot::gp {
namespace {

TEST(ParallelRunner, EveryJobRunsExactlyOnce) {
  ParallelRunner runner(3);
  std::vector<std::atomic<int>> runs(1000);
  runner.for_each(runs.size(), [&](std::size_t i) { ++runs[i]; });
  for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i], 1) << i;
}

TEST(ParallelRunner, NoMoreThanItsThreadsWorkAtOnce) {
  for (int threads : {1, 2, 4}) {
    ParallelRunner runner(threads);
    EXPECT_EQ(runner.threads(), threads);
    std::atomic<int> running{0}, most{0};
    std::mutex ids_mutex;
    std::set<std::thread::id> ids;
    runner.for_each(64, [&](std::size_t) {
      const int now = ++running;
      for (int seen = most; now > seen && !most.compare_exchange_weak(seen, now);) {
      }
      {
        const std::lock_guard<std::mutex> lock(ids_mutex);
        ids.insert(std::this_thread::get_id());
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));  // long enough for the others to overlap
      --running;
    });
    EXPECT_LE(most, threads);
    EXPECT_LE(static_cast<int>(ids.size()), threads);
  }
}

TEST(ParallelRunner, MapKeepsTheInputsOrderWhateverTheSchedule) {
  ParallelRunner runner(4);
  // Later jobs finish first: the slots, not the finishing order, decide where a result goes.
  const std::vector<int> squares = runner.map<int>(40, [](std::size_t i) {
    std::this_thread::sleep_for(std::chrono::microseconds(50 * (40 - i)));
    return static_cast<int>(i * i);
  });
  ASSERT_EQ(squares.size(), 40u);
  for (std::size_t i = 0; i < squares.size(); ++i) EXPECT_EQ(squares[i], static_cast<int>(i * i));
}

TEST(ParallelRunner, AJobsExceptionReachesTheCaller) {
  ParallelRunner runner(2);
  EXPECT_THROW(runner.for_each(100,
                               [](std::size_t i) {
                                 if (i == 37) throw std::runtime_error("job 37");
                               }),
               std::runtime_error);
  // The runner is still usable afterwards.
  std::atomic<int> done{0};
  runner.for_each(10, [&](std::size_t) { ++done; });
  EXPECT_EQ(done, 10);
}

TEST(ParallelRunner, NoJobsRunNothingAndNoThreadsAreRefused) {
  ParallelRunner runner(2);
  bool ran = false;
  runner.for_each(0, [&](std::size_t) { ran = true; });
  EXPECT_FALSE(ran);
  EXPECT_THROW(ParallelRunner(0), std::invalid_argument);
  EXPECT_THROW(ParallelRunner(-1), std::invalid_argument);
}

}  // namespace
}  // namespace snakebot::gp
