#pragma once
// The Snakebot of seed Table 2: identical spheres along +Y, linked by universal joints whose stops are
// +-stop_deg, each joint driven by one dAMotorEuler with two actuators:
//   horizontal actuator: axis along world X (on the first sphere)  -> bends the body in the vertical plane;
//   vertical actuator:   axis along world Z (on the second sphere) -> bends the body in the horizontal plane.
// (Seed Fig. 1: "horizontal and vertical actuators ... perform rotation ... in vertical and horizontal
// planes respectively".) GenH drives the horizontal actuator, GenV the vertical one.
#include <ode/ode.h>

#include <vector>

#include "core/config.h"
#include "sim/obstacle.h"
#include "sim/ode/world.h"
#include "sim/rest_pose.h"

namespace snakebot::sim::ode {

class SnakeBody {
 public:
  // The morphology and the actuators with their stops: all a body reads.
  SnakeBody(World& world, const BodyParams& body, const ActuatorParams& actuator);

  int segments() const { return static_cast<int>(spheres_.size()); }
  int joints() const { return static_cast<int>(motors_.size()); }
  dBodyID sphere(int i) const { return spheres_[i]; }

  // Current angles of joint j's horizontal (about X) and vertical (about Z) actuator, radians.
  double angle_h(int j) const;
  double angle_v(int j) const;
  // Commands the servo velocities (rad/s) of joint j's two actuators.
  void set_velocity(int j, double vel_h, double vel_v);
  // Switches joint j's actuators off (damage): FMax 0, the joint then only resists with its stops.
  void disable_joint(int j);
  // Locks joint j where it is (damage.mode "frozen"): its motors hold zero velocity with unbounded
  // torque, whatever set_velocity commands.
  void freeze_joint(int j);
  // Whether joint j's actuators still work (false after disable_joint or freeze_joint), read from ODE.
  bool joint_powered(int j) const;
  // Held, the spheres are kinematic: gravity, joints and boxes landing on them do not move them (the
  // burial world settles its boxes on the body this way). Released, they are dynamic again, at rest.
  void hold(bool held);

  double mass() const { return total_mass_; }

 private:
  std::vector<dBodyID> spheres_;
  std::vector<dJointID> joints_;  // universal joints
  std::vector<dJointID> motors_;  // dAMotorEuler
  std::vector<char> frozen_;      // per joint: freeze_joint was called
  double total_mass_ = 0;
};

}  // namespace snakebot::sim::ode
