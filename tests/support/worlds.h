#pragma once
// The obstacles of a world as built into a real ODE scene (the tests of src/sim/worlds/), and the default body's
// measures they are checked against.
#include <string>
#include <vector>

#include "core/config.h"
#include "sim/obstacle.h"
#include "sim/ode/ode_scene.h"
#include "sim/scene_config.h"
#include "sim/settle.h"

namespace snakebot::test {

inline constexpr double kR = 0.2, kD = 0.4;  // default segment radius and diameter
inline constexpr double kEps = 1e-9;

// The world of load_config({}, sets), read back from the geoms of a scene built from it.
inline std::vector<sim::Obstacle> built(const std::vector<std::string>& sets) {
  const Config c = load_config({}, sets);
  sim::ode::OdeScene scene(sim::scene_config(c), sim::start_obstacles(c.world, sim::scene_config(c)));
  return scene.world().obstacles();
}

inline double bottom(const sim::Obstacle& o) { return o.position[2] - o.size[2] / 2; }

}  // namespace snakebot::test
