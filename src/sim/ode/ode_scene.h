#pragma once
// The scene (sim/scene.h) in ODE, the reference engine: a World (collision spaces, ground, obstacles,
// contacts) and the SnakeBody in it, with the config's damage applied and the world's obstacles at their
// start poses. The flat world without damage builds exactly what the trial built before worlds existed,
// so its results are unchanged.
#include <vector>

#include "sim/ode/snake_body.h"
#include "sim/ode/world.h"
#include "sim/scene.h"
#include "sim/scene_config.h"

namespace snakebot::sim::ode {

class OdeScene final : public Scene {
 public:
  // `obstacles`: the world's obstacles at the trial's start (sim/settle.h).
  OdeScene(const SceneConfig& config, const std::vector<Obstacle>& obstacles);

  World& world() { return world_; }
  SnakeBody& body() { return body_; }
  const World& world() const { return world_; }
  const SnakeBody& body() const { return body_; }

  int segments() const override { return body_.segments(); }
  double angle_h(int j) const override { return body_.angle_h(j); }
  double angle_v(int j) const override { return body_.angle_v(j); }
  void set_velocity(int j, double vel_h, double vel_v) override { body_.set_velocity(j, vel_h, vel_v); }
  bool joint_powered(int j) const override { return body_.joint_powered(j); }
  void step(double dt) override { world_.step(dt); }
  bool supported(int segment) const override { return world_.supported(segment); }
  Vec3 position(int segment) const override;
  Quat orientation(int segment) const override;
  Vec3 linear_velocity(int segment) const override;
  Vec3 angular_velocity(int segment) const override;
  std::vector<Obstacle> obstacles() const override { return world_.obstacles(); }
  std::vector<ObstaclePose> dynamic_poses() const override { return world_.dynamic_poses(); }

 private:
  World world_;
  SnakeBody body_;
};

// Where the dynamic obstacles come to rest after `seconds` of physics at step config.dt with the body held
// still in its rest pose (sim/settle.h): every obstacle, the dynamic ones at their settled poses.
std::vector<Obstacle> settle_obstacles(const SceneConfig& config, const std::vector<Obstacle>& obstacles,
                                       double seconds);

}  // namespace snakebot::sim::ode
