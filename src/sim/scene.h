#pragma once
// Everything a trial runs in, ready at t = 0: the world with the obstacles of config.world at their start
// poses (docs/WORLDS.md; dynamic boxes already settled, sim/settle.h), and the body in its rest pose with
// the joints of config.damage disabled. The flat world without damage builds exactly what the trial built
// before worlds existed, so its results are unchanged.
#include "core/config.h"
#include "sim/snake_body.h"
#include "sim/world.h"

namespace snakebot::sim {

class Scene {
 public:
  explicit Scene(const Config& config);
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  World& world() { return world_; }
  SnakeBody& body() { return body_; }
  const World& world() const { return world_; }
  const SnakeBody& body() const { return body_; }

 private:
  World world_;
  SnakeBody body_;
};

}  // namespace snakebot::sim
