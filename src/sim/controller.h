#pragma once
// What drives the joints: at control step t, the desired angles (radians) of both actuators of every
// joint. The trial clamps them to the stops and turns them into servo velocities.
#include <span>

namespace snakebot::sim {

class Controller {
 public:
  virtual ~Controller() = default;
  // h[j], v[j]: desired angles of joint j (0 .. joints-1) at control step t (0 .. steps-1).
  virtual void desired_angles(int t, std::span<double> h, std::span<double> v) = 0;
};

}  // namespace snakebot::sim
