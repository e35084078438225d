#pragma once
// Everything a trial runs in, ready at t = 0, in the engine of physics.engine: the world with the
// obstacles of the world section at their start poses (docs/WORLDS.md; dynamic boxes already settled,
// sim/settle.h) and the body of seed Table 2 in its rest pose (sim/rest_pose.h) with the joints of
// the damage section disabled. The trial (sim/trial.cpp) reads and drives the body only through this interface,
// so nothing above it knows which engine runs: ODE (sim/ode/, the reference) or MuJoCo (sim/mujoco/).
#include <memory>
#include <vector>

#include "core/config.h"
#include "sim/obstacle.h"
#include "sim/physics_failure.h"
#include "sim/scene_config.h"

namespace snakebot::sim {

class Scene {
 public:
  virtual ~Scene() = default;

  virtual int segments() const = 0;
  int joints() const { return segments() - 1; }

  // Joint j's current angles (radians) about its horizontal actuator's axis (X: bends the body in the
  // vertical plane; negative lifts segment j+1) and its vertical actuator's axis (Z), as ODE's universal
  // joint measures them (docs/MODEL.md "Body"). Both engines use the same signs.
  virtual double angle_h(int j) const = 0;
  virtual double angle_v(int j) const = 0;
  // The servo's velocity commands (rad/s) for joint j's two actuators, which the engine follows with a
  // torque of at most actuator.max_force until the next command. Ignored by a damaged joint.
  virtual void set_velocity(int j, double vel_h, double vel_v) = 0;
  // Whether joint j's actuators still work (false when config.damage names it).
  virtual bool joint_powered(int j) const = 0;

  // One physics step of dt. Afterwards, supported(i) tells whether segment i touched the ground or an
  // obstacle during it. Throws PhysicsFailure when the engine's state became non-finite.
  virtual void step(double dt) = 0;
  virtual bool supported(int segment) const = 0;
  bool any_supported() const {
    for (int i = 0; i < segments(); ++i)
      if (supported(i)) return true;
    return false;
  }

  // Segment i's centre, orientation (w, x, y, z), linear and angular velocity, in world coordinates.
  virtual Vec3 position(int segment) const = 0;
  virtual Quat orientation(int segment) const = 0;
  virtual Vec3 linear_velocity(int segment) const = 0;
  virtual Vec3 angular_velocity(int segment) const = 0;

  // Every obstacle in the order added, dynamic ones at their current pose; and only the dynamic ones'
  // poses, in that order (what a replay needs per frame).
  virtual std::vector<Obstacle> obstacles() const = 0;
  virtual std::vector<ObstaclePose> dynamic_poses() const = 0;
};

// Builds the scene in the engine of scene.physics: the obstacles of `world` at their start (sim/settle.h),
// the rest from `scene`, all an engine's scene gets. Settling the boxes of a world steps the physics, so this
// can throw PhysicsFailure too.
std::unique_ptr<Scene> make_scene(const WorldParams& world, const SceneConfig& scene);

}  // namespace snakebot::sim
