#pragma once
// Thrown by an engine (from inside ODE's error handler, or after a MuJoCo step that found a non-finite
// state) when the physics can no longer go on. The trial catches it and flags the result "nonfinite".
#include <stdexcept>

namespace snakebot::sim {

class PhysicsFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace snakebot::sim
