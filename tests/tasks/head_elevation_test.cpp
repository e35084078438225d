// Tests for tasks/head_elevation.cpp: the head task's held elevation over the final window minus the drift,
// on constructed frames, and its figures.
#include "tasks/head_elevation.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/config.h"
#include "support/task_inputs.h"
#include "tasks/task.h"

namespace snakebot::tasks {
namespace {

using test::frame;
using test::moved;

TEST(Tasks, HeadScoresTheHeldElevationMinusTheDrift) {
  // 3 diameters (1.2) above the resting height 0.2 over the final 20 % (steps 145..180); anything before
  // does not count.
  for (double drift : {0.0, 0.6, 2.0}) {
    auto task = make_task(load_config({}, {"fitness.task=head"}));
    for (int t = 0; t <= 180; ++t) task->frame(frame(t, {0, 2.8, 0.2}, t >= 145 ? 1.4 : 10.0));
    const auto r = task->score(moved({0, 2.8, 0.2}, {drift, 2.8, 0.2}));
    EXPECT_NEAR(r.fitness, std::max(0.0, 100.0 * (1.2 - drift) / 1.2), 1e-9) << drift;
    EXPECT_NEAR(r.extra.at("head_elevation_diameters"), 3.0, 1e-9);
    EXPECT_NEAR(r.extra.at("head_elevation_pct_length"), 20.0, 1e-9);
    EXPECT_DOUBLE_EQ(r.extra.at("head_drift"), drift);
  }
}

TEST(Tasks, HeadAveragesOverTheWindowAndHoldsAtLeastTheLastFrame) {
  // head_window 0.25 of 20 steps: the last 5 frames (16..20), heads 0.2 + 0.1, 0.2, 0.2 + 0.3, 0.2, 0.2 + 0.6:
  // elevation (0.1 + 0 + 0.3 + 0 + 0.6) / 5 = 0.2, of a target of 3 diameters (1.2); 0.1 of drift weighs 0.1.
  auto task = make_task(load_config({}, {"fitness.task=head", "trial.steps=20", "fitness.head_window=0.25"}));
  const double heads[] = {0.3, 0.2, 0.5, 0.2, 0.8};
  for (int t = 0; t <= 20; ++t) task->frame(frame(t, {0, 2.8, 0.2}, t >= 16 ? heads[t - 16] : 5.0));
  const auto r = task->score(moved({0, 2.8, 0.2}, {0.1, 2.8, 0.2}));
  EXPECT_NEAR(r.extra.at("head_elevation_diameters"), 0.2 / 0.4, 1e-12);
  EXPECT_NEAR(r.fitness, 100.0 * (0.2 - 0.1) / 1.2, 1e-9);

  // A window shorter than one frame (0.01 of 20 steps rounds to none) is the last frame alone.
  auto last = make_task(load_config({}, {"fitness.task=head", "trial.steps=20", "fitness.head_window=0.01"}));
  for (int t = 0; t <= 20; ++t) last->frame(frame(t, {0, 2.8, 0.2}, t == 20 ? 0.8 : 5.0));
  EXPECT_NEAR(last->score(moved({0, 2.8, 0.2}, {0, 2.8, 0.2})).extra.at("head_elevation_diameters"), 1.5, 1e-12);
}

TEST(Tasks, HeadWithoutFramesInItsWindowHasNoElevation) {
  auto task = make_task(load_config({}, {"fitness.task=head"}));
  for (int t = 0; t < 100; ++t) task->frame(frame(t, {0, 2.8, 0.2}, 3.0));  // all before the window
  const auto r = task->score(moved({0, 2.8, 0.2}, {0, 2.8, 0.2}));
  EXPECT_EQ(r.fitness, 0.0);
  EXPECT_EQ(r.extra.at("head_elevation_diameters"), 0.0);
}

TEST(Tasks, TheDriftWeightScalesThePenaltyOfMoving) {
  for (double weight : {0.0, 0.5, 2.0}) {
    auto task = make_task(load_config({}, {"fitness.task=head", fmt::format("fitness.head_drift_weight={}", weight)}));
    for (int t = 0; t <= 180; ++t) task->frame(frame(t, {0, 2.8, 0.2}, 1.4));  // 1.2 above rest: the target
    const auto r = task->score(moved({0, 2.8, 0.2}, {0.3, 2.8, 0.2}));
    EXPECT_NEAR(r.fitness, std::max(0.0, 100.0 * (1.2 - weight * 0.3) / 1.2), 1e-9) << weight;
  }
}

}  // namespace
}  // namespace snakebot::tasks
