#include "sim/scene.h"

#include "sim/mujoco/mujoco_scene.h"
#include "sim/ode/ode_scene.h"
#include "sim/scene_config.h"
#include "sim/settle.h"

namespace snakebot::sim {

std::unique_ptr<Scene> make_scene(const Config& config) {
  const std::vector<Obstacle> obstacles = start_obstacles(config);
  const SceneConfig scene = scene_config(config);
  if (config.physics.engine == Engine::Mujoco) return std::make_unique<mujoco::MujocoScene>(scene, obstacles);
  return std::make_unique<ode::OdeScene>(scene, obstacles);
}

}  // namespace snakebot::sim
