#include "sim/scene.h"

#include "sim/mujoco/mujoco_scene.h"
#include "sim/ode/ode_scene.h"
#include "sim/settle.h"

namespace snakebot::sim {

std::unique_ptr<Scene> make_scene(const Config& config) {
  const std::vector<Obstacle> obstacles = start_obstacles(config);
  if (config.physics.engine == "mujoco") return std::make_unique<mujoco::MujocoScene>(config, obstacles);
  return std::make_unique<ode::OdeScene>(config, obstacles);
}

}  // namespace snakebot::sim
