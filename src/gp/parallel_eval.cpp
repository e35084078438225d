#include "gp/parallel_eval.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <stdexcept>

namespace snakebot::gp {

ParallelRunner::ParallelRunner(int threads) : threads_(threads), arena_(threads) {
  if (threads < 1) throw std::invalid_argument("ParallelRunner: threads must be >= 1");
}

void ParallelRunner::for_each(std::size_t count, const std::function<void(std::size_t)>& job) {
  // Grain 1: a trial takes 0.01-0.3 s, so scheduling overhead is nothing and fine-grained stealing
  // balances trials of unequal length (early-ended launches, docs/PERFORMANCE.md "Parallel efficiency").
  arena_.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 1), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) job(i);
    });
  });
}

}  // namespace snakebot::gp
