#include "sim/scene.h"

#include "core/damage_spec.h"
#include "sim/settle.h"

namespace snakebot::sim {

Scene::Scene(const Config& config) : world_(config), body_(world_, config) {
  for (int j : damaged_joints(config.damage.spec, body_.joints())) {
    if (config.damage.mode == "frozen")
      body_.freeze_joint(j);
    else
      body_.disable_joint(j);
  }
  for (const Obstacle& o : start_obstacles(config)) world_.add_obstacle(o);
}

}  // namespace snakebot::sim
