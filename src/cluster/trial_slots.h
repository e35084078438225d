#pragma once
// A fixed number of threads that run trial jobs one at a time each, handed in and collected by one thread
// (the MPI thread of a rank: cluster/trial_farm.h) without waiting: submit() while free() > 0, take the
// finished ones with take_finished(). Each job runs gp::run_trial_job, whose outcome does not depend on
// the thread, so that results are those of the engine's own runner (gp/parallel_eval.h).
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "gp/trial_job.h"

namespace snakebot::cluster {

class TrialSlots {
 public:
  using Work = std::function<gp::TrialOutcome()>;  // owns what its job points to
  explicit TrialSlots(int threads);                // 0: no slots (a rank that only hands out work)
  ~TrialSlots();
  TrialSlots(const TrialSlots&) = delete;
  TrialSlots& operator=(const TrialSlots&) = delete;

  int threads() const { return static_cast<int>(threads_.size()); }
  int free() const { return threads() - busy_; }
  // Requires free() > 0.
  void submit(std::uint64_t id, Work work);
  struct Finished {
    std::uint64_t id = 0;
    gp::TrialOutcome outcome;
    double seconds = 0;  // the job's run on its thread (the farm's measure of its own overhead)
  };
  // The jobs finished since the last call; rethrows the first exception a job threw.
  std::vector<Finished> take_finished();

 private:
  void serve();

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::pair<std::uint64_t, Work>> queue_;
  std::vector<Finished> finished_;
  std::exception_ptr error_;
  bool closing_ = false;
  int busy_ = 0;  // submitted and not yet taken back; touched by the owning thread only
  std::vector<std::thread> threads_;
};

}  // namespace snakebot::cluster
