#include "gp/parallel_eval.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <stdexcept>

namespace snakebot::gp {

ParallelEvaluator::ParallelEvaluator(Evaluator evaluate, int threads)
    : evaluate_(std::move(evaluate)), threads_(threads), arena_(threads) {
  if (threads < 1) throw std::invalid_argument("ParallelEvaluator: threads must be >= 1");
}

std::vector<sim::TrialResult> ParallelEvaluator::operator()(const std::vector<const Genome*>& genomes) {
  std::vector<sim::TrialResult> results(genomes.size());
  // Grain 1: a trial takes ~0.2 s, so scheduling overhead is nothing and fine-grained stealing balances
  // trials of unequal length.
  arena_.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, genomes.size(), 1),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i != r.end(); ++i) results[i] = evaluate_(*genomes[i]);
                      });
  });
  return results;
}

}  // namespace snakebot::gp
