// burial (seed Fig. 9): the body starts under 80 boxes. They are stacked over the body's whole length,
// the bottom layer resting on top of the spheres (its outer columns overhang and drop to the ground beside
// the body), and settle into a heap on and around the held body before the trial starts.
#include "sim/rest_pose.h"
#include "sim/worlds/builders.h"
#include "sim/worlds/pile.h"

namespace snakebot::sim::worlds {

WorldLayout burial(const WorldParams& w, const BodyParams& snake) {
  const double d = 2 * snake.radius;
  const RestFootprint body = rest_footprint(snake);
  WorldRng rng(w.seed);
  PileSpec pile;
  pile.x_centre = body.com[0];
  pile.y_min = body.y_min;
  pile.y_max = body.y_max;
  pile.base_cols = w.burial_width_boxes;
  pile.count = w.box_count;
  pile.edge = w.box_size_diameters * d;
  pile.mass = w.box_mass;
  pile.base_z = body.top + 0.02 * pile.edge;  // starts just clear of the spheres
  return {stepped_pile(pile, rng), w.settle_s};
}

}  // namespace snakebot::sim::worlds
