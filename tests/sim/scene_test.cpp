// Tests for src/sim/scene.cpp (make_scene: the engine a config names), src/sim/mujoco/ and src/sim/ode/ode_scene.cpp.
// The two physics engines behind sim::Scene (src/sim/scene.h): ODE (src/sim/ode/, the reference) and MuJoCo
// (src/sim/mujoco/). The MuJoCo body is ODE's body: the same rest pose, masses, joint axes and signs, stops
// and damage; every world builds in both; a MuJoCo trial is deterministic and thread-independent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <span>
#include <thread>

#include "core/config.h"
#include "core/error.h"
#include "gp/genome_xml.h"
#include "sim/mujoco/mujoco_scene.h"
#include "sim/ode/ode_scene.h"
#include "sim/reference_gaits.h"
#include "sim/scene.h"
#include "sim/scene_config.h"
#include "sim/settle.h"
#include "sim/trial.h"
#include "sim/worlds/layout.h"
#include "support/fixtures.h"
#include "tasks/evaluate.h"

namespace snakebot {
namespace {

const std::string kGenomes = std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/";
constexpr double kStop = 50.0 * std::numbers::pi / 180.0;

Config engine(const std::string& name, std::vector<std::string> sets = {}) {
  sets.push_back("physics.engine=\"" + name + "\"");
  return load_config({}, sets);
}

// Steps a scene for `seconds` with every servo holding still, at the trial's physics step.
void run(sim::Scene& s, const Config& c, double seconds) {
  const double dt = c.trial.control_dt() / c.physics.substeps;
  for (long i = 0, n = std::lround(seconds / dt); i < n; ++i) {
    for (int j = 0; j < s.joints(); ++j) s.set_velocity(j, 0, 0);
    s.step(dt);
  }
}

TEST(MujocoBody, RestsWhereOdesBodyRestsWithItsMassesAndStops) {
  const Config c = engine("mujoco");
  auto mj = sim::make_scene(c);
  auto ode = sim::make_scene(engine("ode"));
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
  auto mj = sim::make_scene(c);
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
    auto s = sim::make_scene(c);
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
    auto s = sim::make_scene(c);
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
  auto s = sim::make_scene(broken);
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
  auto s = sim::make_scene(c);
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
    const auto layout = sim::build_world_layout(c).obstacles;
    auto s = sim::make_scene(c);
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

// The physical criteria of docs/MODEL.md "MuJoCo" (the calibration), measured in both engines. Each prints
// its figures: `ctest -R EngineCriteria -V`.
std::unique_ptr<sim::Scene> scene_of(const Config& c, const std::vector<sim::Obstacle>& obstacles) {
  if (c.physics.engine == "mujoco") return std::make_unique<sim::mujoco::MujocoScene>(sim::scene_config(c), obstacles);
  return std::make_unique<sim::ode::OdeScene>(sim::scene_config(c), obstacles);
}

double resting_sink(const Config& c) {
  auto s = sim::make_scene(c);
  run(*s, c, 1.0);
  double worst = 0;
  for (int i = 0; i < s->segments(); ++i) worst = std::max(worst, c.body.radius - s->position(i)[2]);
  return worst;
}

TEST(EngineCriteria, ARestingBodySinksNoMoreInMujocoThanInOde) {
  const double ode = resting_sink(engine("ode")), mj = resting_sink(engine("mujoco"));
  std::cout << "resting sink (deepest segment after 1 s): ODE " << ode << ", MuJoCo " << mj << "\n";
  EXPECT_GT(ode, 0.0);
  EXPECT_LE(mj, std::max(ode, 1e-5));
}

// A thin plate (0.5 x 0.5 x 0.05, 0.25 kg: it would slide long before it tips) on a static slab tilted by
// atan(slope); returns how far it moved in 1 s. Coulomb's law with mu = 5: it stays below slope 5 and
// slides above it.
double slide_on_slope(const Config& c, double slope) {
  const double theta = std::atan(slope);
  const sim::Quat q{std::cos(theta / 2), std::sin(theta / 2), 0, 0};  // about +X
  const sim::Vec3 normal{0, -std::sin(theta), std::cos(theta)};
  const sim::Vec3 slab_at{6, 0, 2};
  const double gap = 0.1 + 0.025;  // half the slab's thickness + half the plate's
  sim::Obstacle slab{{3, 4, 0.2}, slab_at, q, false, 0};
  sim::Obstacle plate{{0.5, 0.5, 0.05},
                      {slab_at[0] + gap * normal[0], slab_at[1] + gap * normal[1], slab_at[2] + gap * normal[2]},
                      q,
                      true,
                      0.25};
  auto s = scene_of(c, {slab, plate});
  const sim::Vec3 start = s->dynamic_poses().at(0).position;
  run(*s, c, 1.0);
  const sim::Vec3 end = s->dynamic_poses().at(0).position;
  return std::hypot(end[0] - start[0], end[1] - start[1], end[2] - start[2]);
}

TEST(EngineCriteria, FrictionHoldsJustBelowMuAndSlidesJustAbove) {
  for (const char* name : {"ode", "mujoco"}) {
    const Config c = engine(name);
    const double below = slide_on_slope(c, 4.5), above = slide_on_slope(c, 5.5);
    std::cout << name << ": plate moved " << below << " in 1 s on slope 4.5, " << above << " on slope 5.5\n";
    EXPECT_LT(below, 0.01) << name;
    EXPECT_GT(above, 0.1) << name;  // Coulomb: 0.5 g (sin - 5 cos) t^2 = 0.44
  }
}

TEST(MujocoConfig, AnUnknownEngineIsAnErrorNamingTheKey) {
  try {
    load_config({}, {"physics.engine=\"bullet\""});
    FAIL();
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("physics.engine"), std::string::npos) << e.what();
  }
}

TEST(MujocoConfig, AnOdeOnlyValueUnderMujocoIsAnErrorNamingTheKey) {
  for (const char* set :
       {"physics.solver=\"quick\"", "contact.stiffness=1e5", "physics.erp=0.5", "contact.rolling_resistance=0.015"}) {
    try {
      load_config({}, {"physics.engine=\"mujoco\"", set});
      FAIL() << set;
    } catch (const UserError& e) {
      const std::string key = std::string(set).substr(0, std::string(set).find('='));
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(load_config({}, {"physics.engine=\"mujoco\"", "contact.mu=3"}));  // both engines honour mu
}

TEST(MujocoConfig, AMujocoValueUnderOdeAndAContactFasterThanTwoStepsAreErrorsNamingTheKey) {
  const auto message = [](std::vector<std::string> sets) {
    try {
      load_config({}, sets);
    } catch (const UserError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({"mujoco.servo_gain=5"}).find("mujoco.servo_gain"), std::string::npos);
  // 10 ms MuJoCo steps cannot make a 4 ms contact.
  EXPECT_NE(message({"physics.engine=\"mujoco\"", "mujoco.inner_steps=1"}).find("mujoco.contact_timeconst"),
            std::string::npos);
  EXPECT_NE(message({"physics.engine=\"mujoco\"", "mujoco.inner_steps=1", "mujoco.contact_timeconst=0.02",
                     "mujoco.limit_timeconst=0.02"})
                .find("mujoco.servo_timeconst"),
            std::string::npos);
  EXPECT_EQ(message({"physics.engine=\"mujoco\"", "mujoco.inner_steps=1", "mujoco.contact_timeconst=0.02",
                     "mujoco.limit_timeconst=0.02", "mujoco.servo_timeconst=0.02"}),
            "");
}

}  // namespace
}  // namespace snakebot
