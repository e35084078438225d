// Tests for src/sim/ode/ode_scene.cpp: the damage it applies to the body (seed Section 3.3): a damaged
// joint's actuators do nothing, limp or frozen.
#include <gtest/gtest.h>

#include "core/config.h"
#include "gp/genome_xml.h"
#include "sim/ode/ode_scene.h"
#include "sim/reference_gaits.h"
#include "sim/scene_config.h"
#include "sim/settle.h"
#include "support/fixtures.h"
#include "tasks/evaluate.h"

namespace snakebot {
namespace {

TEST(Damage, DamagedJointsHaveTheirMotorsOff) {
  Config c = load_config({}, {"damage.spec=\"2,9\""});
  sim::ode::OdeScene scene(sim::scene_config(c), sim::start_obstacles(c.world, sim::scene_config(c)));
  for (int j = 0; j < scene.body().joints(); ++j) EXPECT_EQ(scene.body().joint_powered(j), j != 2 && j != 9) << j;
}

struct HeadHeight : sim::FrameSink {
  double last = 0;
  void frame(const sim::Frame& f) override { last = f.position.back()[2]; }
};

TEST(Damage, ADamagedJointExertsNoTorqueAndHangsUnderGravity) {
  test::LiftHead lift;
  HeadHeight healthy, damaged;
  tasks::scored_trial(load_config({}, {"trial.steps=40"}), lift, &healthy);
  tasks::scored_trial(load_config({}, {"trial.steps=40", "damage.spec=13"}), lift, &damaged);
  EXPECT_GT(healthy.last, 0.2 + 0.1);    // the motor lifts the head
  EXPECT_NEAR(damaged.last, 0.2, 1e-3);  // the limp joint lets it lie on the ground
}

// damage.mode = "frozen" (the sensitivity study's alternative reading): the joint is locked straight; the
// head neither rises (no motor follows the command) nor hangs (the joint holds against gravity).
TEST(Damage, AFrozenJointHoldsStraightWhateverIsCommanded) {
  test::LiftHead lift;
  HeadHeight frozen;
  const Config c = load_config({}, {"trial.steps=40", "damage.spec=13", "damage.mode=frozen"});
  sim::ode::OdeScene scene(sim::scene_config(c), sim::start_obstacles(c.world, sim::scene_config(c)));
  EXPECT_FALSE(scene.body().joint_powered(13));
  EXPECT_TRUE(scene.body().joint_powered(12));
  tasks::scored_trial(c, lift, &frozen);
  EXPECT_NEAR(frozen.last, 0.2, 1e-3);
  // Frozen and limp differ on a moving gait: the frozen joint carries its neighbours' torque.
  const gp::Genome g = gp::read_genome_file(std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/sidewinding.xml");
  const auto limp = tasks::scored_trial(load_config({}, {"damage.spec=k:4", "trial.steps=60"}), g);
  const auto locked =
      tasks::scored_trial(load_config({}, {"damage.spec=k:4", "damage.mode=frozen", "trial.steps=60"}), g);
  EXPECT_TRUE(limp.trial.valid);
  EXPECT_TRUE(locked.trial.valid);
  EXPECT_NE(limp.trial.distance, locked.trial.distance);
}

TEST(Damage, ABodyWithEveryJointDamagedCannotMove) {
  const gp::Genome g = gp::read_genome_file(std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/sidewinding.xml");
  auto r = tasks::scored_trial(load_config({}, {"damage.spec=k:14", "trial.steps=60"}), g);
  EXPECT_TRUE(r.trial.valid);
  EXPECT_LT(r.trial.distance, 1e-3);
  EXPECT_LT(r.trial.max_com_rise, 1e-3);
}

}  // namespace
}  // namespace snakebot
