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
  World world(c.physics, c.contact);
  SnakeBody body(world, c.body, c.actuator);
  for (int i = 0; i < 20; ++i) world.step(0.005);
  for (int s = 0; s < body.segments(); ++s) EXPECT_TRUE(world.supported(s)) << s;
  // Resting on the contact spring: sunk by about m g / kp.
  double sink = c.body.radius - dBodyGetPosition(body.sphere(7))[2];
  EXPECT_NEAR(sink, c.body.segment_mass * c.physics.gravity / c.contact.stiffness, 2e-5);
}

TEST(World, LiftedBodyIsNotSupported) {
  Config c = load_config();
  World world(c.physics, c.contact);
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
  auto world = std::make_unique<World>(c.physics, c.contact);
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

}  // namespace
}  // namespace snakebot::sim
