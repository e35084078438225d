// rugged (seed Fig. 10): 200 obstacles, sizes uniform in 0.1 .. 1 segment diameter, scattered over the
// area the gait crosses. Each is a static cube of that edge standing on the ground (so its height is its
// size), turned by a random yaw, its centre uniform over a square around the body's start. Cubes that
// would touch the body at rest are drawn again, so the trial starts on clear ground; cubes may overlap
// each other (static boxes do not interact), which makes a rougher terrain. With world.rugged_obstacles =
// "dynamic" (ours, for the sensitivity study) they are boxes of the box worlds' density that the body can
// push, drawn again where they would overlap, and settled like the piles before the trial.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "sim/rest_pose.h"
#include "sim/worlds/builders.h"
#include "sim/worlds/walls.h"
#include "sim/worlds/world_rng.h"

namespace snakebot::sim::worlds {
namespace {

// Whether two cubes at any yaw (their circumscribed circles) can touch.
bool overlaps(const Obstacle& a, double x, double y, double edge) {
  const double reach = (a.size[0] + edge) * std::numbers::sqrt2 / 2, dx = a.position[0] - x, dy = a.position[1] - y;
  return dx * dx + dy * dy < reach * reach;
}

// Whether a cube of `edge` centred at (x, y), at any yaw, reaches within `clear` of the body's footprint.
bool touches_body(const RestFootprint& body, double x, double y, double edge, double clear) {
  const double reach = edge * std::numbers::sqrt2 / 2 + clear;
  return x > body.x_min - reach && x < body.x_max + reach && y > body.y_min - reach && y < body.y_max + reach;
}

}  // namespace

WorldLayout rugged(const WorldParams& w, const BodyParams& snake) {
  const double d = 2 * snake.radius;
  const RestFootprint body = rest_footprint(snake);
  const double half = w.rugged_half_extent_bodies * snake.length();
  WorldRng rng(w.seed);
  WorldLayout layout;
  const bool dynamic = w.rugged_obstacles == RuggedObstacles::Dynamic;
  const double box_edge = w.box_size_diameters * d, box_density = w.box_mass / (box_edge * box_edge * box_edge);
  // Far more attempts than the square's free area could ever need, so a misconfiguration is an error, not a hang.
  for (long attempts = 0; static_cast<int>(layout.obstacles.size()) < w.rugged_count; ++attempts) {
    if (attempts > 1000L * w.rugged_count)
      throw UserError("world.rugged_half_extent_bodies: the square is too small to place the rugged obstacles");
    const double edge = rng.uniform(w.rugged_min_diameters, w.rugged_max_diameters) * d;
    const double x = body.com[0] + rng.uniform(-half, half), y = body.com[1] + rng.uniform(-half, half);
    const double turn = rng.uniform(0, std::numbers::pi / 2);
    if (touches_body(body, x, y, edge, 0.05 * d)) continue;
    // Dynamic cubes must not start inside one another (they would fly apart): drawn again too.
    if (dynamic && std::any_of(layout.obstacles.begin(), layout.obstacles.end(),
                               [&](const Obstacle& o) { return overlaps(o, x, y, edge); }))
      continue;
    Obstacle o;
    o.size = {edge, edge, edge};
    o.position = {x, y, edge / 2};
    o.orientation = yaw(turn);
    if (dynamic) {
      o.dynamic = true;
      o.mass = box_density * edge * edge * edge;  // as dense as the boxes of the box worlds
    }
    layout.obstacles.push_back(o);
  }
  if (dynamic) layout.settle_s = w.settle_s;
  return layout;
}

}  // namespace snakebot::sim::worlds
