// Tests for src/sim/ode/world.cpp.
// The ODE world wrapper: contact springs, support detection, and survival of ODE's internal errors.
#include <gtest/gtest.h>

#include <limits>

#include "core/config.h"
#include "sim/ode/ode_runtime.h"
#include "sim/ode/snake_body.h"
#include "sim/ode/world.h"

namespace snakebot::sim {
using namespace ode;
namespace {

TEST(World, ContactSpringGivesOdeErpCfm) {
  // ODE manual: ERP = h kp / (h kp + kd), CFM = 1 / (h kp + kd).
  EXPECT_DOUBLE_EQ(World::spring_erp(0.005, 2e6, 5000), 10000.0 / 15000.0);
  EXPECT_DOUBLE_EQ(World::spring_cfm(0.005, 2e6, 5000), 1.0 / 15000.0);
}

TEST(World, RestingBodyIsSupportedEverywhere) {
  Config c = load_config();
  World world(c.physics, c.contact, c.body.radius);
  SnakeBody body(world, c.body, c.actuator);
  for (int i = 0; i < 20; ++i) world.step(0.005);
  for (int s = 0; s < body.segments(); ++s) EXPECT_TRUE(world.supported(s)) << s;
  // Resting on the contact spring: sunk by about m g / kp.
  double sink = c.body.radius - dBodyGetPosition(body.sphere(7))[2];
  EXPECT_NEAR(sink, c.body.segment_mass * c.physics.gravity / c.contact.stiffness, 2e-5);
}

// contact.rolling_resistance (ours, off by default): a body rolling sideways on its spheres without slip keeps
// rolling as on free wheels; with the coefficient c its roll is braked by c x N x R per sphere (for a solid
// sphere a deceleration of c g / 1.4, so about 0.35 units/s^2 at c = 0.05).
double rolled_in_one_second(double rolling_resistance) {
  Config c = load_config();
  c.contact.rolling_resistance = rolling_resistance;
  World world(c.physics, c.contact, c.body.radius);
  SnakeBody body(world, c.body, c.actuator);
  for (int i = 0; i < 20; ++i) world.step(0.005);  // settle on the contact springs
  const double start = dBodyGetPosition(body.sphere(7))[0];
  for (int s = 0; s < body.segments(); ++s) {
    // Sideways (+X) at 1 unit/s, turning about the long axis (+Y) at v / R: the contact point stands still.
    dBodySetLinearVel(body.sphere(s), 1, 0, 0);
    dBodySetAngularVel(body.sphere(s), 0, 1 / c.body.radius, 0);
  }
  for (int i = 0; i < 200; ++i) world.step(0.005);
  return dBodyGetPosition(body.sphere(7))[0] - start;
}

TEST(World, WithoutRollingResistanceARollingBodyRollsOnAndWithItIsBraked) {
  const double free = rolled_in_one_second(0), braked = rolled_in_one_second(0.05);
  EXPECT_GT(free, 0.95);
  // Braked at ~0.35 units/s^2: about 0.175 units short after one second.
  EXPECT_NEAR(free - braked, 0.175, 0.06);
}

TEST(World, LiftedBodyIsNotSupported) {
  Config c = load_config();
  World world(c.physics, c.contact, c.body.radius);
  SnakeBody body(world, c.body, c.actuator);
  for (int s = 0; s < body.segments(); ++s) {
    const dReal* p = dBodyGetPosition(body.sphere(s));
    dBodySetPosition(body.sphere(s), p[0], p[1], p[2] + 1.0);
  }
  world.step(0.005);
  EXPECT_FALSE(world.any_supported());
}

TEST(World, OdeInternalErrorBecomesAnExceptionAndTheWorldCanBeDropped) {
  Config c = load_config();
  auto world = std::make_unique<World>(c.physics, c.contact, c.body.radius);
  SnakeBody body(*world, c.body, c.actuator);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  dBodySetAngularVel(body.sphere(3), nan, nan, nan);
  bool failed = false;
  try {
    for (int i = 0; i < 5; ++i) world->step(0.005);
  } catch (const OdeFailure&) {
    failed = true;
  }
  EXPECT_TRUE(failed);  // ODE's internal checks (on in Debian's build) catch the NaN inside the step
  world.reset();        // a poisoned world is dropped without ODE's destructor assertions aborting
}

TEST(WorldLayout, ObstacleContactsAreSupport) {
  Config c = load_config();
  World world(c.physics, c.contact, c.body.radius);
  SnakeBody body(world, c.body, c.actuator);
  // A static slab 0.1 high under the whole body, the body laid on it.
  Obstacle slab;
  slab.size = {2, 8, 0.1};
  slab.position = {0, 2.8, 0.05};
  world.add_obstacle(slab);
  for (int s = 0; s < body.segments(); ++s) {
    const dReal* p = dBodyGetPosition(body.sphere(s));
    dBodySetPosition(body.sphere(s), p[0], p[1], p[2] + 0.1);
  }
  for (int i = 0; i < 20; ++i) world.step(0.005);
  for (int s = 0; s < body.segments(); ++s) {
    EXPECT_TRUE(world.supported(s)) << s;
    EXPECT_NEAR(dBodyGetPosition(body.sphere(s))[2], c.body.radius + 0.1, 1e-4);  // on the slab, not through it
  }
}

}  // namespace
}  // namespace snakebot::sim
