// rugged (seed Fig. 10): 200 obstacles, sizes uniform in 0.1 .. 1 segment diameter, scattered over the
// area the gait crosses. Each is a static cube of that edge standing on the ground (so its height is its
// size), turned by a random yaw, its centre uniform over a square around the body's start. Cubes that
// would touch the body at rest are drawn again, so the trial starts on clear ground; cubes may overlap
// each other (static boxes do not interact), which makes a rougher terrain.
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "sim/snake_body.h"
#include "sim/worlds/builders.h"
#include "sim/worlds/walls.h"
#include "sim/worlds/world_rng.h"

namespace snakebot::sim::worlds {
namespace {

// Whether a cube of `edge` centred at (x, y), at any yaw, reaches within `clear` of the body's footprint.
bool touches_body(const RestFootprint& body, double x, double y, double edge, double clear) {
  const double reach = edge * std::numbers::sqrt2 / 2 + clear;
  return x > body.x_min - reach && x < body.x_max + reach && y > body.y_min - reach && y < body.y_max + reach;
}

}  // namespace

WorldLayout rugged(const Config& config) {
  const auto& w = config.world;
  const double d = 2 * config.body.radius;
  const RestFootprint body = rest_footprint(config.body);
  const double half = w.rugged_half_extent_bodies * config.body.length();
  WorldRng rng(w.seed);
  WorldLayout layout;
  // Far more attempts than the square's free area could ever need, so a misconfiguration is an error, not a hang.
  for (long attempts = 0; static_cast<int>(layout.obstacles.size()) < w.rugged_count; ++attempts) {
    if (attempts > 1000L * w.rugged_count)
      throw UserError("world.rugged_half_extent_bodies: the square is too small to place the rugged obstacles");
    const double edge = rng.uniform(w.rugged_min_diameters, w.rugged_max_diameters) * d;
    const double x = body.com[0] + rng.uniform(-half, half), y = body.com[1] + rng.uniform(-half, half);
    const double turn = rng.uniform(0, std::numbers::pi / 2);
    if (touches_body(body, x, y, edge, 0.05 * d)) continue;
    Obstacle o;
    o.size = {edge, edge, edge};
    o.position = {x, y, edge / 2};
    o.orientation = yaw(turn);
    layout.obstacles.push_back(o);
  }
  return layout;
}

}  // namespace snakebot::sim::worlds
