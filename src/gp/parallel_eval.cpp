#include "gp/parallel_eval.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace snakebot::gp {

ParallelRunner::ParallelRunner(int threads) : threads_(threads), arena_(threads) {
  if (threads < 1) throw std::invalid_argument("ParallelRunner: threads must be >= 1");
}

// -fsanitize=thread: gcc says so with __SANITIZE_THREAD__, clang with __has_feature.
#if defined(__SANITIZE_THREAD__)
#define SNAKEBOT_THREAD_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define SNAKEBOT_THREAD_SANITIZER 1
#endif
#endif

#if defined(SNAKEBOT_THREAD_SANITIZER)
// ThreadSanitizer cannot see the synchronization inside Debian's libtbb (not built with it): it reports
// TBB's hand-over of a task and the join at the end of parallel_for as races (docs/HARDENING.md). In that
// build the same loop runs on std::threads, whose start and join it does see, so that what it reports is
// about the jobs. Same contract: every job once, on up to threads() threads, the first exception rethrown.
void ParallelRunner::for_each(std::size_t count, const std::function<void(std::size_t)>& job) {
  std::atomic<std::size_t> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  const auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < count;) {
      try {
        job(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = count;
      }
    }
  };
  std::vector<std::thread> helpers;
  const std::size_t workers = std::min<std::size_t>(static_cast<std::size_t>(threads_), count);
  for (std::size_t t = 1; t < workers; ++t) helpers.emplace_back(work);
  work();
  for (std::thread& t : helpers) t.join();
  if (error) std::rethrow_exception(error);
}
#else
void ParallelRunner::for_each(std::size_t count, const std::function<void(std::size_t)>& job) {
  // Grain 1: a trial takes 0.01-0.3 s, so scheduling overhead is nothing and fine-grained stealing
  // balances trials of unequal length (early-ended launches, docs/PERFORMANCE.md "Parallel efficiency").
  arena_.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 1), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) job(i);
    });
  });
}
#endif

}  // namespace snakebot::gp
