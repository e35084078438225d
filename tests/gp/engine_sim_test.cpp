// Tests for gp/engine.cpp on the real simulator (tasks/evaluate.cpp).
// Small evolutions on the real simulator (population 12, generations 0..3, 60-step trials): elitism
// keeps the best from falling, and one seed gives the same run on 1 and on 2 threads.
#include <gtest/gtest.h>

#include "core/config.h"
#include "gp/engine.h"
#include "tasks/evaluate.h"

namespace snakebot::gp {
namespace {

Config small_config() {
  return load_config({}, {"gp.population=12", "gp.generations=3", "trial.steps=60", "gp.seed=5"});
}

RunState evolve(const Config& config, int threads) {
  RunState state = new_run(config.gp);
  Engine engine(
      config.gp, [&](const Genome& g) { return tasks::scored_trial(config, g); }, threads);
  engine.run(
      state, [](const RunState&, std::span<const Individual>) {}, [] { return false; });
  return state;
}

TEST(GpEvolveSim, OneAndTwoThreadsGiveTheSameRunAndTheBestNeverFalls) {
  const Config config = small_config();
  const RunState one = evolve(config, 1);
  const RunState two = evolve(config, 2);
  ASSERT_EQ(one.history.size(), 4u);
  ASSERT_EQ(two.history.size(), 4u);
  for (std::size_t i = 0; i < one.history.size(); ++i) {
    GenerationStats a = one.history[i], b = two.history[i];
    a.seconds = b.seconds = 0;
    EXPECT_EQ(a, b) << "generation " << i;  // bit-identical doubles
    if (i > 0) {
      EXPECT_GE(one.history[i].best, one.history[i - 1].best);
    }
  }
  EXPECT_EQ(one.best->genome, two.best->genome);
  EXPECT_EQ(one.best->result.fitness, two.best->result.fitness);
  EXPECT_EQ(one.best->result.fitness, one.history.back().best);
  EXPECT_GT(one.best->result.fitness, 0.0);  // something moved
}

}  // namespace
}  // namespace snakebot::gp
