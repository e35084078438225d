// Tests for src/sim/mujoco/mujoco_scene.cpp: the MuJoCo body is ODE's body (the same rest pose, masses,
// joint axes and signs, stops, servo and damage), a MuJoCo trial is deterministic and thread-independent,
// every world builds in it from ODE's layout, and its dynamic boxes settle where they rest.
#include "sim/mujoco/mujoco_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <thread>

#include "core/config.h"
#include "gp/genome_xml.h"
#include "sim/reference_gaits.h"
#include "sim/scene.h"
#include "sim/scene_config.h"
#include "sim/trial.h"
#include "sim/worlds/layout.h"
#include "support/fixtures.h"
#include "tasks/evaluate.h"

namespace snakebot {
namespace {

const std::string kGenomes = std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/";
constexpr double kStop = 50.0 * std::numbers::pi / 180.0;

using test::engine;

TEST(MujocoBody, RestsWhereOdesBodyRestsWithItsMassesAndStops) {
  const Config c = engine("mujoco"), in_ode = engine("ode");
  auto mj = sim::make_scene(c.world, sim::scene_config(c));
  auto ode = sim::make_scene(in_ode.world, sim::scene_config(in_ode));
  ASSERT_EQ(mj->segments(), 15);
  for (int i = 0; i < mj->segments(); ++i) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(mj->position(i)[k], ode->position(i)[k], 1e-12) << i;
    EXPECT_EQ(mj->orientation(i), (sim::Quat{1, 0, 0, 0}));
  }
  const mjModel& m = dynamic_cast<sim::mujoco::MujocoScene&>(*mj).model();
  EXPECT_EQ(m.nu, 0);  // the default servo is a constraint on each hinge, not an actuator
  int hinges = 0;
  for (int j = 0; j < m.njnt; ++j) {
    if (m.jnt_type[j] != mjJNT_HINGE) continue;
    ++hinges;
    EXPECT_DOUBLE_EQ(m.dof_frictionloss[m.jnt_dofadr[j]], 12.0);  // the servo's force bound: max_force
    EXPECT_TRUE(m.jnt_limited[j]);
    EXPECT_DOUBLE_EQ(m.jnt_range[2 * j], -kStop);
    EXPECT_DOUBLE_EQ(m.jnt_range[2 * j + 1], kStop);
  }
  EXPECT_EQ(hinges, 28);
  double mass = 0;
  for (int b = 1; b < m.nbody; ++b) mass += m.body_mass[b];
  EXPECT_DOUBLE_EQ(mass, 15.0);
  EXPECT_NEAR(m.body_inertia[3], 0.4 * 1.0 * 0.2 * 0.2, 1e-15);  // a solid sphere, as ODE's
}

// Which way the body curves in the ground plane: the sum of the turns between consecutive segments.
double turning(const sim::Frame& f) {
  double turn = 0;
  for (std::size_t i = 0; i + 2 < f.position.size(); ++i) {
    const double ax = f.position[i + 1][0] - f.position[i][0], ay = f.position[i + 1][1] - f.position[i][1];
    const double bx = f.position[i + 2][0] - f.position[i + 1][0], by = f.position[i + 2][1] - f.position[i + 1][1];
    turn += std::atan2(ax * by - ay * bx, ax * bx + ay * by);
  }
  return turn;
}

// The signs of docs/MODEL.md "Body" in both engines: a negative horizontal angle lifts the next segment
// (to the same height: the torque limit holds the head where gravity lets it); a positive vertical angle
// turns the body the same way round in the ground plane. How far it turns against mu = 5 in 2 s differs
// between the engines (printed; docs/MODEL.md "MuJoCo": an open point of the calibration).
TEST(MujocoBody, AnglesHaveOdesSigns) {
  test::LastFrame ode, mj;
  test::LiftHead lift;
  sim::run_trial(engine("ode", {"trial.steps=40"}), lift, &ode);
  sim::run_trial(engine("mujoco", {"trial.steps=40"}), lift, &mj);
  EXPECT_GT(ode.last.position.back()[2], 0.2 + 0.1);
  EXPECT_NEAR(mj.last.position.back()[2], ode.last.position.back()[2], 0.01);
  sim::ConstantController bend(0.0, 0.15);
  test::LastFrame explicit_servo;
  sim::run_trial(engine("ode", {"trial.steps=40"}), bend, &ode);
  sim::run_trial(engine("mujoco", {"trial.steps=40"}), bend, &mj);
  sim::run_trial(engine("mujoco", {"trial.steps=40", "mujoco.servo=\"explicit\""}), bend, &explicit_servo);
  std::cout << "turn of the body under v = 0.15 per joint: ODE " << turning(ode.last) << ", MuJoCo " << turning(mj.last)
            << " (explicit servo " << turning(explicit_servo.last) << ") rad (13 x 0.15 = 1.95)\n";
  EXPECT_LT(turning(ode.last), -0.1);  // the same way round, clearly
  EXPECT_LT(turning(mj.last), -0.1);
  EXPECT_LT(turning(explicit_servo.last), -0.1);
}

TEST(MujocoBody, TheExplicitServoIsTwoTorqueLimitedMotorsPerJoint) {
  const Config c = engine("mujoco", {"mujoco.servo=\"explicit\""});
  auto mj = sim::make_scene(c.world, sim::scene_config(c));
  const mjModel& m = dynamic_cast<sim::mujoco::MujocoScene&>(*mj).model();
  EXPECT_EQ(m.nu, 28);
  for (int a = 0; a < m.nu; ++a) {
    EXPECT_DOUBLE_EQ(m.actuator_ctrlrange[2 * a], -12.0);
    EXPECT_DOUBLE_EQ(m.actuator_ctrlrange[2 * a + 1], 12.0);
  }
  for (int d = 0; d < m.nv; ++d) EXPECT_EQ(m.dof_frictionloss[d], 0.0) << d;
}

// The constraint servo does what ODE's AMotor does: an unloaded joint reaches the commanded velocity within
// one physics sub-step, and a loaded one gets no more than max_force (the head-lift heights of
// AnglesHaveOdesSigns agree with ODE's, where the torque limit holds the head).
TEST(MujocoBody, TheConstraintServoReachesTheCommandedVelocityInOneSubStep) {
  for (const char* name : {"ode", "mujoco"}) {
    const Config c = engine(name);
    auto s = sim::make_scene(c.world, sim::scene_config(c));
    const double dt = c.trial.control_dt() / c.physics.substeps;
    for (int j = 0; j < s->joints(); ++j) s->set_velocity(j, 0, 0);
    s->set_velocity(13, -1.0, 0);  // lift the head at 1 rad/s: its weight needs 3.9 N*m of the 12
    const double before = s->angle_h(13);
    s->step(dt);
    const double first = s->angle_h(13);
    s->step(dt);
    EXPECT_NEAR((s->angle_h(13) - first) / dt, -1.0, 0.05) << name;
    EXPECT_LT(first - before, -0.5 * dt) << name;
  }
}

TEST(MujocoBody, AJointStopsAtTheSeedsFiftyDegrees) {
  for (const char* name : {"ode", "mujoco"}) {
    const Config c = engine(name);
    auto s = sim::make_scene(c.world, sim::scene_config(c));
    const double dt = c.trial.control_dt() / c.physics.substeps;
    for (int i = 0; i < 100; ++i) {  // 1 s: the head driven hard up and sideways, against both stops
      for (int j = 0; j < s->joints(); ++j) s->set_velocity(j, 0, 0);
      s->set_velocity(13, -10.0, 10.0);
      s->step(dt);
    }
    EXPECT_NEAR(s->angle_h(13), -kStop, 0.01) << name;
    EXPECT_NEAR(s->angle_v(13), kStop, 0.01) << name;
  }
}

TEST(MujocoBody, ADamagedJointExertsNoTorqueAndHangsUnderGravity) {
  test::LiftHead lift;
  test::LastFrame healthy, damaged;
  sim::run_trial(engine("mujoco", {"trial.steps=40"}), lift, &healthy);
  const Config broken = engine("mujoco", {"trial.steps=40", "damage.spec=13"});
  sim::run_trial(broken, lift, &damaged);
  EXPECT_GT(healthy.last.position.back()[2], 0.2 + 0.1);
  EXPECT_NEAR(damaged.last.position.back()[2], 0.2, 2e-3);
  auto s = sim::make_scene(broken.world, sim::scene_config(broken));
  for (int j = 0; j < s->joints(); ++j) EXPECT_EQ(s->joint_powered(j), j != 13) << j;
  const mjModel& m = dynamic_cast<sim::mujoco::MujocoScene&>(*s).model();
  for (int j = 0; j < m.njnt; ++j)  // no servo constraint on the damaged joint's two hinges, one on all others
    if (m.jnt_type[j] == mjJNT_HINGE) {
      const bool limp = std::string(mj_id2name(&m, mjOBJ_JOINT, j)).substr(1) == "13";
      EXPECT_EQ(m.dof_frictionloss[m.jnt_dofadr[j]], limp ? 0.0 : 12.0) << j;
    }
}

TEST(MujocoBody, AFrozenJointHoldsStraightWhateverIsCommanded) {
  test::LiftHead lift;
  test::LastFrame frozen;
  const Config c = engine("mujoco", {"trial.steps=40", "damage.spec=13", "damage.mode=frozen"});
  sim::run_trial(c, lift, &frozen);
  EXPECT_NEAR(frozen.last.position.back()[2], 0.2, 2e-3);
  auto s = sim::make_scene(c.world, sim::scene_config(c));
  EXPECT_FALSE(s->joint_powered(13));
}

TEST(MujocoTrial, IsBitIdenticalRunToRunAndInAnyThread) {
  const Config c = engine("mujoco");
  const gp::Genome g = gp::read_genome_file(kGenomes + "sidewinding.xml");
  const auto a = tasks::scored_trial(c, g);
  const auto b = tasks::scored_trial(c, g);
  EXPECT_EQ(a.fitness, b.fitness);
  EXPECT_EQ(a.trial.com_end, b.trial.com_end);
  gp::Score threaded[2];
  std::thread t0([&] { threaded[0] = tasks::scored_trial(c, g); });
  std::thread t1([&] { threaded[1] = tasks::scored_trial(c, g); });
  t0.join();
  t1.join();
  for (const auto& r : threaded) {
    EXPECT_EQ(r.fitness, a.fitness);
    EXPECT_EQ(r.trial.com_end, a.trial.com_end);
  }
}

// Every world of docs/WORLDS.md builds in MuJoCo from the layout ODE builds it from: the static obstacles are the
// layout's, the dynamic ones settle near where they were dropped (each engine settles its own), and a
// short trial among them runs.
// (20 boxes settling for 0.5 s instead of 80 for 2 s: the same code, at a test's cost.)
TEST(MujocoWorlds, EveryWorldBuildsFromItsLayout) {
  for (const char* world : {"flat", "boxes", "burial", "rugged", "pen", "tunnel"}) {
    const std::vector<std::string> small = {std::string("world.name=\"") + world + "\"", "world.box_count=20",
                                            "world.settle_s=0.5"};
    const Config c = engine("mujoco", small);
    const auto layout = sim::build_world_layout(c.world, c.body).obstacles;
    auto s = sim::make_scene(c.world, sim::scene_config(c));
    const auto built = s->obstacles();
    ASSERT_EQ(built.size(), layout.size()) << world;
    for (std::size_t k = 0; k < layout.size(); ++k) {
      EXPECT_EQ(built[k].dynamic, layout[k].dynamic);
      EXPECT_EQ(built[k].size, layout[k].size);
      if (!layout[k].dynamic)
        EXPECT_EQ(built[k].position, layout[k].position) << world << " box " << k;
      else
        EXPECT_GT(built[k].position[2], 0.0) << world << " box " << k;  // above the ground, not through it
    }
    EXPECT_EQ(s->dynamic_poses().size(),
              static_cast<std::size_t>(std::count_if(layout.begin(), layout.end(), [](auto& o) { return o.dynamic; })));
    std::vector<std::string> short_sets = small;
    short_sets.push_back("trial.steps=20");
    const Config short_trial = engine("mujoco", short_sets);
    sim::SerpenoidController gait(sim::SerpenoidParams{0.5, 0.5, 0.4, 0.6, 1.57});
    const auto r = sim::run_trial(short_trial, gait);
    EXPECT_TRUE(r.valid || !r.flags.empty()) << world;
    EXPECT_GT(r.distance, 0.0) << world;
  }
}

TEST(MujocoSettle, StaticBoxesStayAndDynamicOnesComeToRestOnWhatIsBelowThem) {
  const Config c = engine("mujoco");
  const sim::Obstacle wall{{1, 1, 0.5}, {4, 0, 0.25}};
  // One box dropped from 0.6 m onto open ground; a flat one onto the held body's segment 7, on which it
  // rests stably (its centre of mass 0.05 above the contact, below the sphere's radius of 0.2).
  const sim::Obstacle ground_box{{0.4, 0.4, 0.4}, {-4, 0, 0.6}, {1, 0, 0, 0}, true, 0.25};
  const sim::Vec3 seg7 = sim::mujoco::MujocoScene(sim::scene_config(c), {}).position(7);
  const sim::Obstacle body_box{{0.4, 0.4, 0.1}, {seg7[0], seg7[1], 0.6}, {1, 0, 0, 0}, true, 0.25};
  const auto settled = sim::mujoco::settle_obstacles(sim::scene_config(c), {wall, ground_box, body_box}, 1.5);
  ASSERT_EQ(settled.size(), 3u);
  EXPECT_EQ(settled[0], wall);
  EXPECT_NEAR(settled[1].position[2], 0.2, 0.01);             // on the ground: half its height up
  EXPECT_NEAR(settled[1].position[0], -4, 0.01);              // where it fell
  EXPECT_NEAR(settled[2].position[2], 2 * 0.2 + 0.05, 0.01);  // on top of the sphere: the body holds it up
  EXPECT_EQ(settled[1].size, ground_box.size);
  EXPECT_EQ(settled[2].mass, body_box.mass);
  // The same inputs settle the same way.
  EXPECT_EQ(sim::mujoco::settle_obstacles(sim::scene_config(c), {wall, ground_box, body_box}, 1.5), settled);
}

}  // namespace
}  // namespace snakebot
