#include "sim/ode/ode_scene.h"

#include <cmath>

#include "core/damage_spec.h"

namespace snakebot::sim::ode {

OdeScene::OdeScene(const SceneConfig& config, const std::vector<Obstacle>& obstacles)
    : world_(config.physics, config.contact, config.body.radius), body_(world_, config.body, config.actuator) {
  for (int j : damaged_joints(config.damage.spec, body_.joints())) {
    if (config.damage.mode == DamageMode::Frozen)
      body_.freeze_joint(j);
    else
      body_.disable_joint(j);
  }
  for (const Obstacle& o : obstacles) world_.add_obstacle(o);
}

Vec3 OdeScene::position(int i) const {
  const dReal* p = dBodyGetPosition(body_.sphere(i));
  return {p[0], p[1], p[2]};
}

Quat OdeScene::orientation(int i) const {
  const dReal* q = dBodyGetQuaternion(body_.sphere(i));
  return {q[0], q[1], q[2], q[3]};
}

Vec3 OdeScene::linear_velocity(int i) const {
  const dReal* v = dBodyGetLinearVel(body_.sphere(i));
  return {v[0], v[1], v[2]};
}

Vec3 OdeScene::angular_velocity(int i) const {
  const dReal* w = dBodyGetAngularVel(body_.sphere(i));
  return {w[0], w[1], w[2]};
}

std::vector<Obstacle> settle_obstacles(const SceneConfig& config, const std::vector<Obstacle>& obstacles,
                                       double seconds) {
  World world(config.physics, config.contact, config.body.radius);
  SnakeBody body(world, config.body, config.actuator);
  body.hold(true);
  for (const Obstacle& o : obstacles) world.add_obstacle(o);
  for (long i = 0, n = std::lround(seconds / config.dt); i < n; ++i) world.step(config.dt);
  return world.obstacles();
}

}  // namespace snakebot::sim::ode
