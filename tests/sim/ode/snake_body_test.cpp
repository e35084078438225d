// Tests for sim/ode/snake_body.cpp, the ODE body of seed Table 2: spheres along +Y in the rest pose, a joint
// between neighbours whose horizontal actuator bends the body in the vertical plane and whose vertical one in
// the horizontal plane, up to the stops; a disabled joint is limp, a frozen one holds, a held body stays put.
// Most tests run without gravity and off the ground, so that only the actuators move the body.
#include "sim/ode/snake_body.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/config.h"
#include "sim/ode/world.h"

namespace snakebot::sim {
using namespace ode;
namespace {

constexpr double kDt = 0.005;

// The default body, `segments` long, in a world whose gravity is `gravity`.
struct Fixture {
  Config c;
  explicit Fixture(int segments, double gravity = 0) {
    c = load_config();
    c.body.segments = segments;
    c.physics.gravity = gravity;
  }
};

sim::Vec3 position(const SnakeBody& body, int i) {
  const dReal* p = dBodyGetPosition(body.sphere(i));
  return {p[0], p[1], p[2]};
}

// Lifts every sphere by `dz`, off the ground.
void lift(SnakeBody& body, double dz) {
  for (int i = 0; i < body.segments(); ++i) {
    const sim::Vec3 p = position(body, i);
    dBodySetPosition(body.sphere(i), p[0], p[1], p[2] + dz);
  }
}

void run(World& world, int steps) {
  for (int i = 0; i < steps; ++i) world.step(kDt);
}

TEST(SnakeBody, TheRestPoseIsARowOfTouchingSpheresAlongPlusYOnTheGround) {
  Fixture f(15);
  World world(f.c.physics, f.c.contact, f.c.body.radius);
  const SnakeBody body(world, f.c.body, f.c.actuator);
  const double r = f.c.body.radius;
  EXPECT_EQ(body.segments(), 15);
  EXPECT_EQ(body.joints(), 14);
  for (int i = 0; i < 15; ++i) {
    const sim::Vec3 p = position(body, i);
    EXPECT_EQ(p[0], 0) << i;
    EXPECT_DOUBLE_EQ(p[1], 2 * r * i) << i;
    EXPECT_DOUBLE_EQ(p[2], r) << i;  // touching the ground
    dMass m;
    dBodyGetMass(body.sphere(i), &m);
    EXPECT_DOUBLE_EQ(m.mass, f.c.body.segment_mass);
  }
  EXPECT_DOUBLE_EQ(body.mass(), 15 * f.c.body.segment_mass);
  for (int j = 0; j < 14; ++j) {
    EXPECT_EQ(body.angle_h(j), 0) << j;
    EXPECT_EQ(body.angle_v(j), 0) << j;
    EXPECT_TRUE(body.joint_powered(j)) << j;
  }
}

// Joint 0 of a two-sphere body off the ground, driven at (vel_h, vel_v) rad/s for `steps` steps.
struct Driven {
  Fixture f{2};
  World world{f.c.physics, f.c.contact, f.c.body.radius};
  SnakeBody body{world, f.c.body, f.c.actuator};
  Driven() { lift(body, 5); }
  void drive(double vel_h, double vel_v, int steps) {
    for (int i = 0; i < steps; ++i) {
      body.set_velocity(0, vel_h, vel_v);
      world.step(kDt);
    }
  }
  // How far sphere i moved from its start, 5 above its rest pose.
  sim::Vec3 moved(int i) const {
    const sim::Vec3 p = position(body, i);
    const double r = f.c.body.radius;
    return {p[0], p[1] - 2 * r * i, p[2] - (r + 5)};
  }
};

// Two equal spheres bent by an angle a at their joint, nothing else acting: they turn a / 2 each, opposite ways,
// about the actuator's axis (their joint point leaves the row), and their centres come r (1 - cos(a / 2))
// closer to the joint each.
sim::Quat orientation(const SnakeBody& body, int i) {
  const dReal* q = dBodyGetQuaternion(body.sphere(i));
  return {q[0], q[1], q[2], q[3]};
}

TEST(SnakeBody, TheHorizontalActuatorBendsInTheVerticalPlaneAtTheCommandedRate) {
  Driven d;
  d.drive(0.5, 0, 40);                        // 0.2 s at 0.5 rad/s: 0.1 rad
  EXPECT_NEAR(d.body.angle_h(0), 0.1, 0.01);  // a positive velocity raises the angle, as the servo needs
  EXPECT_NEAR(d.body.angle_v(0), 0, 1e-6);
  // About X, a / 4 in each quaternion, opposite signs; nothing about Y or Z.
  const double r = d.f.c.body.radius, half = d.body.angle_h(0) / 2;
  const sim::Quat q0 = orientation(d.body, 0), q1 = orientation(d.body, 1);
  EXPECT_NEAR(std::abs(q1[1]), std::sin(half / 2), 1e-4);
  EXPECT_NEAR(q0[1], -q1[1], 1e-4);
  for (const sim::Quat& q : {q0, q1}) {
    EXPECT_NEAR(q[2], 0, 1e-6);
    EXPECT_NEAR(q[3], 0, 1e-6);
  }
  const sim::Vec3 a = d.moved(0), b = d.moved(1);
  EXPECT_NEAR(a[1], r * (1 - std::cos(half)), 1e-3 * r);
  EXPECT_NEAR(b[1], -r * (1 - std::cos(half)), 1e-3 * r);
}

TEST(SnakeBody, TheVerticalActuatorBendsInTheHorizontalPlane) {
  Driven d;
  d.drive(0, -0.5, 40);
  EXPECT_NEAR(d.body.angle_v(0), -0.1, 0.01);
  EXPECT_NEAR(d.body.angle_h(0), 0, 1e-6);
  // About Z only.
  const double half = d.body.angle_v(0) / 2;
  const sim::Quat q0 = orientation(d.body, 0), q1 = orientation(d.body, 1);
  EXPECT_NEAR(std::abs(q1[3]), std::abs(std::sin(half / 2)), 1e-4);
  EXPECT_NEAR(q0[3], -q1[3], 1e-4);
  for (const sim::Quat& q : {q0, q1}) {
    EXPECT_NEAR(q[1], 0, 1e-6);
    EXPECT_NEAR(q[2], 0, 1e-6);
  }
}

TEST(SnakeBody, AJointStopsAtItsStops) {
  Driven d;
  const double stop = d.f.c.actuator.stop_deg * std::numbers::pi / 180;
  d.drive(2, -2, 400);  // 2 s at 2 rad/s: far beyond the stops
  EXPECT_NEAR(d.body.angle_h(0), stop, 0.02);
  EXPECT_NEAR(d.body.angle_v(0), -stop, 0.02);
}

TEST(SnakeBody, ADisabledJointIsUnpoweredAndDoesNotMove) {
  Driven d;
  d.body.disable_joint(0);
  EXPECT_FALSE(d.body.joint_powered(0));
  d.drive(0.5, 0.5, 40);
  EXPECT_NEAR(d.body.angle_h(0), 0, 1e-6);
  EXPECT_NEAR(d.body.angle_v(0), 0, 1e-6);
}

TEST(SnakeBody, AFrozenJointHoldsWhatItIsCommanded) {
  Driven d;
  d.drive(0.5, 0, 40);
  const double bent = d.body.angle_h(0);
  ASSERT_GT(bent, 0.05);
  d.body.freeze_joint(0);
  EXPECT_FALSE(d.body.joint_powered(0));
  d.drive(-1, 1, 40);  // ignored
  EXPECT_NEAR(d.body.angle_h(0), bent, 1e-3);
  EXPECT_NEAR(d.body.angle_v(0), 0, 1e-3);
}

TEST(SnakeBody, AHeldBodyStaysWhereItIsAndFallsOnceReleased) {
  Fixture f(3, load_config().physics.gravity);
  World world(f.c.physics, f.c.contact, f.c.body.radius);
  SnakeBody body(world, f.c.body, f.c.actuator);
  lift(body, 1);
  const double r = f.c.body.radius;
  body.hold(true);
  run(world, 40);
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(position(body, i)[2], r + 1) << i;
  body.hold(false);
  for (int i = 0; i < 3; ++i) {
    dMass m;
    dBodyGetMass(body.sphere(i), &m);
    EXPECT_DOUBLE_EQ(m.mass, f.c.body.segment_mass);  // dynamic again with its own mass
  }
  run(world, 40);  // 0.2 s of free fall: g t^2 / 2
  const double g = f.c.physics.gravity;
  EXPECT_NEAR(position(body, 1)[2], r + 1 - g * 0.2 * 0.2 / 2, 0.02);
}

}  // namespace
}  // namespace snakebot::sim
