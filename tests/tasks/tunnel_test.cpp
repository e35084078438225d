// Tests for tasks/tunnel.cpp: the tunnel task's forward fitness and the velocities inside the tunnel and after
// it, on constructed paths of the centre of mass (the default tunnel: x within +-0.6, y within 2.8 +- 6), and on
// a real trial.
#include "tasks/tunnel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/config.h"
#include "gp/genome_xml.h"
#include "support/task_inputs.h"
#include "tasks/evaluate.h"

namespace snakebot::tasks {
namespace {

const std::string kGenomes = std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/";
const std::string kWholeTrial = "fitness.measure_from=0";  // the seed's definition: the whole trial

gp::Score eval_file(const std::string& genome, const std::vector<std::string>& sets) {
  return scored_trial(load_config({}, sets), gp::read_genome_file(kGenomes + genome));
}

using test::frame;
using test::moved;

TEST(Tasks, TunnelGivesTheVelocityInsideAndAfter) {
  // The default tunnel: y from 2.8 - 6 to 2.8 + 6. Inside 0.1 per step (2 units/s); the centre of mass
  // leaves at step 61 (y = 8.9), then 0.02 per step (0.4 units/s) to the end, step 180.
  const Config c = load_config({}, {"world.name=tunnel", "fitness.task=tunnel", kWholeTrial});
  auto task = make_task(c);
  double y = 2.8;
  for (int t = 0; t <= 180; ++t) {
    task->frame(frame(t, {0, y, 0.2}));
    y += t < 61 ? 0.1 : 0.02;
  }
  const auto r = task->score(moved({0, 2.8, 0.2}, {0, y - 0.02, 0.2}));
  EXPECT_DOUBLE_EQ(r.fitness, 100.0 * (y - 0.02 - 2.8) / 12);  // forward fitness
  EXPECT_NEAR(r.extra.at("tunnel_inside_velocity"), 2.0, 1e-9);
  EXPECT_NEAR(r.extra.at("tunnel_after_velocity"), 0.4, 1e-9);
  EXPECT_NEAR(r.extra.at("tunnel_exit_s"), 61 * 0.05, 1e-12);
  EXPECT_EQ(r.extra.at("tunnel_over_wall"), 0.0);
}

TEST(Tasks, TunnelWithoutAnExitOrOverAWall) {
  const Config c = load_config({}, {"world.name=tunnel", "fitness.task=tunnel"});
  auto stays = make_task(c), climbs = make_task(c), passes_beside = make_task(c);
  for (int t = 0; t <= 180; ++t) {
    stays->frame(frame(t, {0, 2.8 - 0.01 * t, 0.2}));
    climbs->frame(frame(t, {0.01 * t, 2.8, 0.2}));  // sideways through x = 0.6, the inner face of a wall
    // Onto a wall by step 60 (x = 1.2), then along it past the tunnel's end (y = 8.8) at step 81.
    passes_beside->frame(frame(t, {0.02 * std::min(t, 60), 2.8 + 0.3 * std::max(t - 60, 0), 0.2}));
  }
  const auto r = stays->score(moved({0, 2.8, 0.2}, {0, 2.8 - 1.8, 0.2}));
  const auto q = climbs->score(moved({0, 2.8, 0.2}, {1.8, 2.8, 0.2}));
  const auto p = passes_beside->score(moved({0, 2.8, 0.2}, {1.2, 2.8 + 36, 0.2}));
  EXPECT_NEAR(r.extra.at("tunnel_inside_velocity"), 0.2, 1e-9);
  EXPECT_FALSE(r.extra.contains("tunnel_after_velocity"));
  EXPECT_FALSE(r.extra.contains("tunnel_exit_s"));
  EXPECT_EQ(q.extra.at("tunnel_over_wall"), 1.0);
  EXPECT_DOUBLE_EQ(q.fitness, 0.0);
  // Past the end's Y from beside the tunnel is not leaving through its end: no exit, no velocity after it.
  EXPECT_EQ(p.extra.at("tunnel_over_wall"), 1.0);
  EXPECT_FALSE(p.extra.contains("tunnel_after_velocity"));
  EXPECT_FALSE(p.extra.contains("tunnel_exit_s"));
  EXPECT_GT(p.fitness, 0.0);  // the forward fitness still counts it (the seed's measure; flagged by the column)
}

TEST(Tasks, TheTunnelTaskReportsItsVelocitiesOnARealTrial) {
  const auto r = eval_file("sidewinding.xml", {"world.name=tunnel", "fitness.task=tunnel", "trial.steps=60",
                                               kWholeTrial, "fitness.confirm_finer=0"});
  ASSERT_TRUE(r.trial.valid);
  EXPECT_DOUBLE_EQ(r.fitness, 100.0 * std::abs(r.trial.com_end[1] - r.trial.com_start[1]) / 12);
  EXPECT_GT(r.extra.at("tunnel_inside_velocity"), 0.0);
  EXPECT_EQ(r.extra.at("tunnel_over_wall"), 0.0);
}

TEST(Tasks, TunnelLeftAtTheLastStepHasAnExitButNoVelocityAfterIt) {
  // 0.0335 per step: y = 8.7965 (inside, the end is at 8.8) at step 179, 8.83 at step 180, the last.
  auto task = make_task(load_config({}, {"world.name=tunnel", "fitness.task=tunnel", kWholeTrial}));
  for (int t = 0; t <= 180; ++t) task->frame(frame(t, {0, 2.8 + 0.0335 * t, 0.2}));
  const auto r = task->score(moved({0, 2.8, 0.2}, {0, 2.8 + 0.0335 * 180, 0.2}));
  EXPECT_NEAR(r.extra.at("tunnel_exit_s"), 180 * 0.05, 1e-12);
  EXPECT_NEAR(r.extra.at("tunnel_inside_velocity"), 0.0335 / 0.05, 1e-9);
  EXPECT_FALSE(r.extra.contains("tunnel_after_velocity"));
}

TEST(Tasks, TunnelWithoutFramesHasOnlyTheForwardFitness) {
  auto task = make_task(load_config({}, {"world.name=tunnel", "fitness.task=tunnel", kWholeTrial}));
  const auto r = task->score(moved({0, 2.8, 0.2}, {0.5, 2.8 - 3, 0.2}));
  EXPECT_DOUBLE_EQ(r.fitness, 100.0 * 3 / 12);  // |dy| per two body lengths (12 units)
  EXPECT_TRUE(r.extra.empty());
}

}  // namespace
}  // namespace snakebot::tasks
