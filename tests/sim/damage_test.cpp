// Tests for src/core/damage_spec.cpp and the damage of src/sim/ode/ode_scene.cpp.
// Damage (seed Section 3.3): which joints a spec names, and that a damaged joint's actuators do nothing.
#include <gtest/gtest.h>

#include "core/config.h"
#include "core/damage_spec.h"
#include "core/error.h"
#include "gp/genome_xml.h"
#include "sim/ode/ode_scene.h"
#include "sim/reference_gaits.h"
#include "sim/scene_config.h"
#include "sim/settle.h"
#include "support/fixtures.h"
#include "tasks/evaluate.h"

namespace snakebot {
namespace {

using V = std::vector<int>;

TEST(Damage, CountsSpreadEvenlyAlongTheBody) {
  EXPECT_EQ(damaged_joints("", 14), V{});
  EXPECT_EQ(damaged_joints("k:0", 14), V{});
  EXPECT_EQ(damaged_joints("k:1", 14), V{7});
  EXPECT_EQ(damaged_joints("k:2", 14), (V{4, 9}));
  EXPECT_EQ(damaged_joints("k:4", 14), (V{2, 5, 8, 11}));
  EXPECT_EQ(damaged_joints("k:8", 14), (V{1, 2, 4, 6, 7, 9, 11, 12}));
  EXPECT_EQ(damaged_joints("k:14", 14), (V{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13}));
  EXPECT_EQ(damaged_joints("k:3", 4), (V{0, 2, 3}));  // 5/4, 10/4, 15/4 rounded half up, minus 1
}

TEST(Damage, ExplicitIndicesAreJoints) {
  EXPECT_EQ(damaged_joints("3,7,11", 14), (V{3, 7, 11}));
  EXPECT_EQ(damaged_joints("11,0", 14), (V{0, 11}));
  EXPECT_EQ(damaged_joints("13", 14), V{13});
}

TEST(Damage, BadSpecsAreUserErrors) {
  for (const char* bad : {"14", "99", "3,3", "k:15", "k:", "k:-1", "-1", "3,,4", "3,", " 3", "a", "k4", "1e3"})
    EXPECT_THROW(damaged_joints(bad, 14), UserError) << bad;
}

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
