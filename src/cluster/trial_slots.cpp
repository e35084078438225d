#include "cluster/trial_slots.h"

#include <chrono>
#include <stdexcept>

namespace snakebot::cluster {

TrialSlots::TrialSlots(int threads) {
  if (threads < 0) throw std::invalid_argument("TrialSlots: threads must be >= 0");
  for (int t = 0; t < threads; ++t) threads_.emplace_back([this] { serve(); });
}

TrialSlots::~TrialSlots() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void TrialSlots::submit(std::uint64_t id, Work work) {
  if (free() <= 0) throw std::logic_error("TrialSlots::submit: no free slot");
  ++busy_;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    queue_.emplace_back(id, std::move(work));
  }
  wake_.notify_one();
}

std::vector<TrialSlots::Finished> TrialSlots::take_finished() {
  std::vector<Finished> done;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (error_) std::rethrow_exception(error_);
    done.swap(finished_);
  }
  busy_ -= static_cast<int>(done.size());
  return done;
}

void TrialSlots::serve() {
  for (;;) {
    std::pair<std::uint64_t, Work> next;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;  // closing, nothing left
      next = std::move(queue_.front());
      queue_.pop_front();
    }
    try {
      const auto start = std::chrono::steady_clock::now();
      gp::TrialOutcome outcome = next.second();
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const std::lock_guard<std::mutex> lock(mutex_);
      finished_.push_back({next.first, std::move(outcome), seconds});
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!error_) error_ = std::current_exception();
    }
  }
}

}  // namespace snakebot::cluster
