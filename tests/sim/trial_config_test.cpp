// Tests for sim/trial_config.h and sim/scene_config.h: the parts of a Config the trial and the engines
// take, and the one physics step (core/config.h) both step at.
#include <gtest/gtest.h>

#include "core/config.h"
#include "sim/scene_config.h"
#include "sim/trial_config.h"

namespace snakebot::sim {
namespace {

TEST(TrialConfig, TakesTheSimulatorsSectionsOfTheConfigAsTheyAre) {
  const Config c = load_config({}, {"world.name=pen", "trial.steps=77", "validity.max_airborne_s=0.2",
                                    "damage.spec=\"3\"", "body.segments=9", "physics.engine=mujoco"});
  const TrialConfig t = c;
  EXPECT_EQ(t.world.name, WorldKind::Pen);
  EXPECT_EQ(t.trial.steps, 77);
  EXPECT_EQ(t.validity.max_airborne_s, 0.2);
  EXPECT_EQ(t.scene.damage.spec, "3");
  EXPECT_EQ(t.scene.body.segments, 9);
  EXPECT_EQ(t.scene.physics.engine, Engine::Mujoco);
}

TEST(TrialConfig, ThePhysicsStepIsOneControlStepOverTheSubStepsAndMujocosAFractionOfIt) {
  for (const int substeps : {1, 5, 7, 40}) {
    const Config c = load_config({}, {"physics.substeps=" + std::to_string(substeps), "trial.control_hz=30"});
    const double step = 1.0 / 30 / substeps;
    EXPECT_EQ(physics_step_seconds(c), step);  // bit for bit: the same division every caller made before
    EXPECT_EQ(scene_config(c).dt, step);
    EXPECT_EQ(TrialConfig(c).scene.dt, step);
    EXPECT_EQ(mujoco_step_seconds(c.mujoco, step), step / c.mujoco.inner_steps);
  }
}

}  // namespace
}  // namespace snakebot::sim
