// Tests for src/sim/mujoco/mjcf.cpp: the MJCF text of the body and a world, read back from the model MuJoCo
// compiles from it: the chain of segments, its hinges and stops, the servo's actuators, damage, the held
// body, the obstacles and the options.
#include "sim/mujoco/mjcf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/config.h"
#include "sim/mujoco/mujoco_model.h"
#include "sim/scene_config.h"

namespace snakebot::sim::mujoco {
namespace {

SceneConfig scene(std::vector<std::string> sets = {}) {
  sets.push_back("physics.engine=\"mujoco\"");
  return scene_config(load_config({}, sets));
}

std::shared_ptr<const mjModel> model(const SceneConfig& c, const std::vector<Obstacle>& obstacles = {},
                                     MjcfOptions o = {}) {
  if (o.timestep == 0) o.timestep = 0.001;
  return compiled_model(snake_mjcf(c, obstacles, o));
}

int id(const mjModel& m, mjtObj type, const std::string& name) { return mj_name2id(&m, type, name.c_str()); }

TEST(Mjcf, TheBodyIsAChainOfSpheresWithTwoStoppedHingesPerJoint) {
  const SceneConfig c = scene();
  const auto m = model(c);
  ASSERT_EQ(m->nbody, 1 + 15);  // the world and the segments
  ASSERT_EQ(m->njnt, 1 + 2 * 14);
  EXPECT_EQ(m->jnt_type[0], mjJNT_FREE);  // segment 0 is the root
  const double stop = 50.0 * std::numbers::pi / 180.0;
  for (int j = 0; j < 14; ++j)
    for (const char* axis : {"h", "v"}) {
      const int k = id(*m, mjOBJ_JOINT, axis + std::to_string(j));
      ASSERT_GE(k, 0) << axis << j;
      EXPECT_EQ(m->jnt_type[k], mjJNT_HINGE);
      EXPECT_TRUE(m->jnt_limited[k]);
      EXPECT_NEAR(m->jnt_range[2 * k], -stop, 1e-12);
      EXPECT_NEAR(m->jnt_range[2 * k + 1], stop, 1e-12);
      EXPECT_EQ(m->jnt_bodyid[k], id(*m, mjOBJ_BODY, "seg" + std::to_string(j + 1)));  // on the child
    }
  for (int i = 0; i < 15; ++i) {
    const int b = id(*m, mjOBJ_BODY, "seg" + std::to_string(i));
    ASSERT_GE(b, 0);
    EXPECT_EQ(m->body_parentid[b], i == 0 ? 0 : id(*m, mjOBJ_BODY, "seg" + std::to_string(i - 1)));
    EXPECT_DOUBLE_EQ(m->body_mass[b], c.body.segment_mass);
    const int g = id(*m, mjOBJ_GEOM, "seg" + std::to_string(i));
    EXPECT_EQ(m->geom_type[g], mjGEOM_SPHERE);
    EXPECT_DOUBLE_EQ(m->geom_size[3 * g], c.body.radius);
    EXPECT_DOUBLE_EQ(m->geom_friction[3 * g], c.contact.mu);  // Coulomb friction only, as ODE's contacts
    EXPECT_EQ(m->geom_friction[3 * g + 1], 0);
    EXPECT_EQ(m->geom_friction[3 * g + 2], 0);
    // Each child sits one diameter along +Y from its parent.
    if (i > 0) EXPECT_DOUBLE_EQ(m->body_pos[3 * b + 1], 2 * c.body.radius);
  }
}

TEST(Mjcf, TheOptionsAreTheStepAndGravityAsked) {
  MjcfOptions o;
  o.timestep = 0.00025;
  const auto m = model(scene({"physics.gravity=4.5"}), {}, o);
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.00025);
  EXPECT_DOUBLE_EQ(m->opt.gravity[2], -4.5);
}

TEST(Mjcf, EachServoHasItsActuatorsAndTheConstraintServoNone) {
  EXPECT_EQ(model(scene({"mujoco.servo=\"constraint\""}))->nu, 0);
  const auto motors = model(scene({"mujoco.servo=\"explicit\""}));
  ASSERT_EQ(motors->nu, 28);
  EXPECT_EQ(motors->actuator_trnid[2 * id(*motors, mjOBJ_ACTUATOR, "ah3")], id(*motors, mjOBJ_JOINT, "h3"));
  EXPECT_EQ(motors->actuator_trnid[2 * id(*motors, mjOBJ_ACTUATOR, "av3")], id(*motors, mjOBJ_JOINT, "v3"));
  const auto velocity = model(scene({"mujoco.servo=\"actuator\"", "actuator.max_force=7"}));
  ASSERT_EQ(velocity->nu, 28);
  EXPECT_DOUBLE_EQ(velocity->actuator_forcerange[1], 7);  // torque bounded by max_force
}

TEST(Mjcf, ADamagedJointHasNoActuatorAndAFrozenOneIsHeldStraight) {
  MjcfOptions o;
  o.damaged = {2, 5};
  const auto m = model(scene({"mujoco.servo=\"explicit\""}), {}, o);
  EXPECT_EQ(m->nu, 28 - 4);
  EXPECT_LT(id(*m, mjOBJ_ACTUATOR, "ah2"), 0);
  EXPECT_LT(id(*m, mjOBJ_ACTUATOR, "av5"), 0);
  EXPECT_GE(id(*m, mjOBJ_ACTUATOR, "ah3"), 0);
  EXPECT_EQ(m->neq, 0);
  // The constraint servo's friction row is absent on a damaged joint too: nothing drives or damps it.
  const auto c = model(scene({"mujoco.servo=\"constraint\""}), {}, o);
  EXPECT_EQ(c->dof_frictionloss[c->jnt_dofadr[id(*c, mjOBJ_JOINT, "h2")]], 0);
  EXPECT_GT(c->dof_frictionloss[c->jnt_dofadr[id(*c, mjOBJ_JOINT, "h3")]], 0);
  o.frozen = {5};
  const auto f = model(scene(), {}, o);
  ASSERT_EQ(f->neq, 2);  // q = 0 on both hinges of joint 5
  EXPECT_EQ(f->eq_type[0], mjEQ_JOINT);
  EXPECT_EQ(f->eq_obj1id[0], id(*f, mjOBJ_JOINT, "h5"));
  EXPECT_EQ(f->eq_obj1id[1], id(*f, mjOBJ_JOINT, "v5"));
}

TEST(Mjcf, AHeldBodyIsPartOfTheWorld) {
  MjcfOptions o;
  o.held = true;
  const auto m = model(scene(), {}, o);
  EXPECT_EQ(m->nbody, 1);  // the world alone: nothing moves the spheres
  EXPECT_EQ(m->njnt, 0);
  EXPECT_EQ(m->nu, 0);
  EXPECT_EQ(m->ngeom, 1 + 15);
  EXPECT_EQ(m->geom_bodyid[id(*m, mjOBJ_GEOM, "seg14")], 0);
}

TEST(Mjcf, StaticBoxesAreWorldGeomsAndDynamicOnesFreeBodiesWithTheirMass) {
  Obstacle wall{{1, 2, 0.5}, {3, 0, 0.25}};
  Obstacle box{{0.4, 0.4, 0.4}, {0, 5, 0.2}, {1, 0, 0, 0}, true, 0.25};
  const auto m = model(scene(), {wall, box});
  const int g0 = id(*m, mjOBJ_GEOM, "box0"), g1 = id(*m, mjOBJ_GEOM, "box1");
  ASSERT_GE(g0, 0);
  ASSERT_GE(g1, 0);
  EXPECT_EQ(m->geom_type[g0], mjGEOM_BOX);
  EXPECT_EQ(m->geom_bodyid[g0], 0);
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(m->geom_size[3 * g0 + k], wall.size[k] / 2);  // half sizes
  EXPECT_DOUBLE_EQ(m->geom_pos[3 * g0], 3);
  const int b1 = id(*m, mjOBJ_BODY, "box1");
  ASSERT_GE(b1, 0);
  EXPECT_EQ(m->geom_bodyid[g1], b1);
  EXPECT_EQ(m->body_parentid[b1], 0);
  EXPECT_EQ(m->jnt_type[m->body_jntadr[b1]], mjJNT_FREE);
  EXPECT_DOUBLE_EQ(m->body_mass[b1], 0.25);
  EXPECT_DOUBLE_EQ(m->body_pos[3 * b1 + 1], 5);
}

TEST(Mjcf, TheTextIsTheSameForTheSameInputs) {
  MjcfOptions o;
  o.timestep = 0.001;
  EXPECT_EQ(snake_mjcf(scene(), {}, o), snake_mjcf(scene(), {}, o));
  EXPECT_NE(snake_mjcf(scene(), {}, o), snake_mjcf(scene({"contact.mu=0.5"}), {}, o));
}

}  // namespace
}  // namespace snakebot::sim::mujoco
