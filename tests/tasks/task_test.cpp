// Tests for tasks/task.cpp and the tasks it makes (any_direction.h, forward.h; tunnel.cpp and head_elevation.cpp
// have their own tests), through tasks/evaluate.cpp. The tasks of docs/TASKS.md: each fitness is its definition
// on constructed trials, and means what it should on real ones.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/config.h"
#include "gp/genome_xml.h"
#include "support/task_inputs.h"
#include "tasks/evaluate.h"
#include "tasks/task.h"

namespace snakebot::tasks {
namespace {

const std::string kGenomes = std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/";

using test::frame;
using test::moved;

// The seed's definition: displacement over the whole trial.
const std::string kWholeTrial = "fitness.measure_from=0";

TEST(Tasks, AnyIsTheDisplacementPerTwoBodyLengths) {
  auto task = make_task(load_config({}, {kWholeTrial}));
  const gp::Score r = task->score(moved({0, 2.8, 0.2}, {-3, 2.8 - 4, 0.2}));  // 5 units
  EXPECT_DOUBLE_EQ(r.fitness, 100.0 * 5 / 12);
  EXPECT_TRUE(r.extra.empty());
}

TEST(Tasks, ForwardCountsOnlyTheLongAxisEitherWay) {
  auto task = make_task(load_config({}, {"fitness.task=forward", kWholeTrial}));
  const auto ahead = task->score(moved({0, 2.8, 0.2}, {-3, 2.8 + 4, 0.2}));
  const auto back = task->score(moved({0, 2.8, 0.2}, {3, 2.8 - 4, 0.2}));
  const auto sideways = task->score(moved({0, 2.8, 0.2}, {6, 2.8, 0.2}));
  EXPECT_DOUBLE_EQ(ahead.fitness, 100.0 * 4 / 12);
  EXPECT_DOUBLE_EQ(back.fitness, 100.0 * 4 / 12);
  EXPECT_DOUBLE_EQ(sideways.fitness, 0.0);
}

TEST(Tasks, TheMeasuredPartStartsAtMeasureFromAndIsScaledToTheWholeTrial) {
  // measure_from 0.5 of 180 steps: from frame 90. A body that moves 3 units in the first half and 1 in the
  // second scores as if it kept up the second half's velocity for the whole trial: 2 units.
  for (const char* name : {"any", "forward"}) {
    auto task = make_task(load_config({}, {std::string("fitness.task=") + name, "fitness.measure_from=0.5"}));
    for (int t = 0; t <= 180; ++t)
      task->frame(frame(t, {0, t <= 90 ? 2.8 + 3.0 * t / 90 : 5.8 + 1.0 * (t - 90) / 90, 0.2}));
    const auto r = task->score(moved({0, 2.8, 0.2}, {0, 6.8, 0.2}));
    EXPECT_DOUBLE_EQ(r.fitness, 100.0 * 2 / 12) << name;
  }
}

TEST(Tasks, AFixedPostureReachedEarlyScoresLittleWithTheDefaults) {
  // A posture that shifts the centre of mass 3 units while the body settles in the first half of the trial,
  // then holds still: worth 25 with the seed's whole-trial measure, nothing with the default measure.
  auto whole = make_task(load_config({}, {kWholeTrial})), measured = make_task(load_config());
  for (int t = 0; t <= 180; ++t) {
    const auto f = frame(t, {std::min(t, 80) * 3.0 / 80, 2.8, 0.2});
    whole->frame(f);
    measured->frame(f);
  }
  const auto trial = moved({0, 2.8, 0.2}, {3, 2.8, 0.2});
  const auto a = whole->score(trial), b = measured->score(trial);
  EXPECT_DOUBLE_EQ(a.fitness, 25.0);
  EXPECT_DOUBLE_EQ(b.fitness, 0.0);
}

class NanAfter10 : public sim::Controller {
 public:
  void desired_angles(int t, std::span<double> h, std::span<double> v) override {
    for (auto& x : h) x = t < 10 ? 0.3 : std::numeric_limits<double>::quiet_NaN();
    for (auto& x : v) x = 0.3;
  }
};

TEST(Tasks, InvalidTrialsScoreZeroInEveryTask) {
  for (const std::vector<std::string>& sets : std::vector<std::vector<std::string>>{
           {}, {"fitness.task=forward"}, {"fitness.task=head"}, {"fitness.task=tunnel", "world.name=tunnel"}}) {
    NanAfter10 nan;
    auto r = scored_trial(load_config({}, sets), nan);
    EXPECT_FALSE(r.trial.valid);
    EXPECT_EQ(r.fitness, 0.0);
    EXPECT_TRUE(r.extra.empty());
  }
}

gp::Score eval_file(const std::string& genome, const std::vector<std::string>& sets) {
  return scored_trial(load_config({}, sets), gp::read_genome_file(kGenomes + genome));
}

TEST(Tasks, TheConfirmingTrialKeepsTheLowerFitnessAndBothFigures) {
  const auto single = eval_file("sidewinding.xml", {"fitness.confirm_finer=0"});
  const std::string twice = "physics.substeps=" + std::to_string(2 * load_config().physics.substeps);
  const auto finer = eval_file("sidewinding.xml", {"fitness.confirm_finer=0", twice});
  const auto confirmed = eval_file("sidewinding.xml", {});  // default: confirm_finer = 2
  EXPECT_EQ(confirmed.extra.at("fitness_first"), single.fitness);
  EXPECT_EQ(confirmed.extra.at("fitness_confirm"), finer.fitness);
  EXPECT_EQ(confirmed.fitness, std::min(single.fitness, finer.fitness));
  EXPECT_EQ(confirmed.trial.distance, single.trial.distance);  // the result describes the first trial
  EXPECT_TRUE(single.extra.empty());
}

// fitness.confirm_engine = "other": the confirming trial is the same genome's trial in the other engine at
// confirm_finer x the sub-steps, in both directions; the result still describes the first trial.
TEST(Tasks, TheConfirmingTrialCanRunInTheOtherEngine) {
  const std::vector<std::string> short_trial = {"trial.steps=60"};
  for (const std::string engine : {"ode", "mujoco"}) {
    const std::string other = engine == "ode" ? "mujoco" : "ode";
    auto sets = [&](std::vector<std::string> more) {
      more.insert(more.end(), short_trial.begin(), short_trial.end());
      return more;
    };
    const auto first = eval_file("sidewinding.xml", sets({"physics.engine=" + engine, "fitness.confirm_finer=0"}));
    const auto in_other = eval_file("sidewinding.xml", sets({"physics.engine=" + other, "fitness.confirm_finer=0"}));
    const auto confirmed =
        eval_file("sidewinding.xml",
                  sets({"physics.engine=" + engine, "fitness.confirm_finer=1", "fitness.confirm_engine=other"}));
    ASSERT_TRUE(first.trial.valid && in_other.trial.valid) << engine;
    EXPECT_NE(first.fitness, in_other.fitness) << engine;  // two simulators, two numbers
    EXPECT_EQ(confirmed.extra.at("fitness_first"), first.fitness) << engine;
    EXPECT_EQ(confirmed.extra.at("fitness_confirm"), in_other.fitness) << engine;
    EXPECT_EQ(confirmed.fitness, std::min(first.fitness, in_other.fitness)) << engine;
    EXPECT_EQ(confirmed.trial.distance, first.trial.distance) << engine;
  }
  EXPECT_NE(fitness_scope(load_config({}, {"fitness.confirm_finer=1", "fitness.confirm_engine=other"})).find("mujoco"),
            std::string::npos);
}

TEST(Tasks, TheCoilThatWonUnderTheWholeTrialMeasureIsWorthLittleUnderTheDefaults) {
  const auto coil = gp::read_genome_file(std::string(SNAKEBOT_SOURCE_DIR) + "/tests/data/coil_posture.xml");
  // The physics of that run: 10 sub-steps, the default then.
  const auto seed_measure =
      scored_trial(load_config({}, {kWholeTrial, "fitness.confirm_finer=0", "physics.substeps=10"}), coil);
  const auto defaults = scored_trial(load_config(), coil);
  const auto sidewinder = eval_file("sidewinding.xml", {});
  EXPECT_GT(seed_measure.fitness, 20.0);  // what the first full run's best scored: 26.1
  EXPECT_LT(defaults.fitness, 5.0);
  EXPECT_GT(sidewinder.fitness, 10 * defaults.fitness);
}

TEST(Tasks, OnRealTrialsForwardPenalizesSidewindingAndHeadRewardsTheHandPosture) {
  const auto any = eval_file("sidewinding.xml", {}), forward = eval_file("sidewinding.xml", {"fitness.task=forward"});
  EXPECT_EQ(forward.trial.distance, any.trial.distance);  // the same trial...
  EXPECT_LT(forward.fitness, 0.5 * any.fitness);          // ...mostly sideways, so worth little forward

  const auto head = eval_file("head.xml", {"fitness.task=head"});
  EXPECT_TRUE(head.trial.valid);
  EXPECT_GT(head.extra.at("head_elevation_diameters"), 2.0);
  EXPECT_GT(head.fitness, 50.0);
  EXPECT_EQ(eval_file("sidewinding.xml", {"fitness.task=head"}).fitness, 0.0);  // it leaves its place
}

}  // namespace
}  // namespace snakebot::tasks
