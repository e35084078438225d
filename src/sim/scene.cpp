#include "sim/scene.h"

#include "sim/mujoco/mujoco_scene.h"
#include "sim/ode/ode_scene.h"
#include "sim/settle.h"

namespace snakebot::sim {

std::unique_ptr<Scene> make_scene(const WorldParams& world, const SceneConfig& scene) {
  const std::vector<Obstacle> obstacles = start_obstacles(world, scene);
  if (scene.physics.engine == Engine::Mujoco) return std::make_unique<mujoco::MujocoScene>(scene, obstacles);
  return std::make_unique<ode::OdeScene>(scene, obstacles);
}

}  // namespace snakebot::sim
