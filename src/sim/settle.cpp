#include "sim/settle.h"

#include <cmath>
#include <map>
#include <mutex>
#include <string>

#include "sim/mujoco/mujoco_scene.h"
#include "sim/ode/ode_scene.h"
#include "sim/scene_config.h"
#include "sim/worlds/layout.h"

namespace snakebot::sim {
namespace {

std::vector<Obstacle> settle(const Config& config, const WorldLayout& layout) {
  if (layout.settle_s <= 0) return layout.obstacles;
  // Each engine settles its own boxes: where a pile comes to rest is part of the engine's physics.
  const SceneConfig scene = scene_config(config);
  if (config.physics.engine == Engine::Mujoco)
    return mujoco::settle_obstacles(scene, layout.obstacles, layout.settle_s);
  return ode::settle_obstacles(scene, layout.obstacles, layout.settle_s);
}

// The configuration with what settling does not read (trial length, validity, damage: the body is held,
// fitness, GP) blanked, so that e.g. shorter trials of one world share its settled boxes.
std::string settling_key(const Config& config) {
  Config k = config;
  k.trial.steps = 0;
  k.validity = {};
  k.damage = {};
  k.fitness = {};
  k.gp = {};
  return to_toml(k);
}

}  // namespace

std::vector<Obstacle> settle_obstacles(const Config& config) { return settle(config, build_world_layout(config)); }

std::vector<Obstacle> start_obstacles(const Config& config) {
  WorldLayout layout = build_world_layout(config);
  if (layout.settle_s <= 0) return std::move(layout.obstacles);
  static std::mutex mutex;
  static std::map<std::string, std::vector<Obstacle>> settled;
  const std::string key = settling_key(config);
  // Held while settling: a second thread asking for the same world waits for the first one's result.
  std::lock_guard lock(mutex);
  auto it = settled.find(key);
  if (it == settled.end()) it = settled.emplace(key, settle(config, layout)).first;
  return it->second;
}

}  // namespace snakebot::sim
