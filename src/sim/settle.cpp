#include "sim/settle.h"

#include <fmt/format.h>

#include <map>
#include <mutex>
#include <string>

#include "sim/mujoco/mujoco_scene.h"
#include "sim/ode/ode_scene.h"
#include "sim/worlds/layout.h"

namespace snakebot::sim {
namespace {

std::vector<Obstacle> settle(const SceneConfig& scene, const WorldLayout& layout) {
  if (layout.settle_s <= 0) return layout.obstacles;
  // Each engine settles its own boxes: where a pile comes to rest is part of the engine's physics.
  if (scene.physics.engine == Engine::Mujoco) return mujoco::settle_obstacles(scene, layout.obstacles, layout.settle_s);
  return ode::settle_obstacles(scene, layout.obstacles, layout.settle_s);
}

// Everything settling reads, as text: the world, the scene but its damage (the body is held), the physics
// step. The other sections are left blank, so that e.g. shorter trials of one world share its settled boxes.
std::string settling_key(const WorldParams& world, const SceneConfig& scene) {
  Config k;
  k.world = world;
  k.body = scene.body;
  k.actuator = scene.actuator;
  k.contact = scene.contact;
  k.physics = scene.physics;
  k.mujoco = scene.mujoco;
  return fmt::format("{}dt = {}\n", to_toml(k), scene.dt);
}

}  // namespace

std::vector<Obstacle> settle_obstacles(const WorldParams& world, const SceneConfig& scene) {
  return settle(scene, build_world_layout(world, scene.body));
}

std::vector<Obstacle> start_obstacles(const WorldParams& world, const SceneConfig& scene) {
  WorldLayout layout = build_world_layout(world, scene.body);
  if (layout.settle_s <= 0) return std::move(layout.obstacles);
  static std::mutex mutex;
  static std::map<std::string, std::vector<Obstacle>> settled;
  const std::string key = settling_key(world, scene);
  // Held while settling: a second thread asking for the same world waits for the first one's result.
  std::lock_guard lock(mutex);
  auto it = settled.find(key);
  if (it == settled.end()) it = settled.emplace(key, settle(scene, layout)).first;
  return it->second;
}

}  // namespace snakebot::sim
