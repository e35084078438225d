// boxes (seed Fig. 8): a pile of 80 boxes in the gait's path. A sidewinding gait may leave to either side
// (it goes along +-X), so the boxes form two piles, one on each side, half of them each: ridges along the
// whole body, a clear gap away from its axis, which the body meets within its first body widths of travel.
#include "sim/rest_pose.h"
#include "sim/worlds/builders.h"
#include "sim/worlds/pile.h"

namespace snakebot::sim::worlds {

WorldLayout boxes(const WorldParams& w, const BodyParams& snake) {
  const double d = 2 * snake.radius, edge = w.box_size_diameters * d;
  const RestFootprint body = rest_footprint(snake);
  const double half_width = pile_width(w.pile_width_boxes, edge) / 2;
  WorldRng rng(w.seed);
  WorldLayout layout;
  layout.settle_s = w.settle_s;
  for (int side : {-1, 1}) {
    PileSpec pile;
    pile.x_centre = side * (w.pile_gap_diameters * d + half_width);
    pile.y_min = body.y_min;
    pile.y_max = body.y_max;
    pile.base_cols = w.pile_width_boxes;
    pile.count = side < 0 ? w.box_count - w.box_count / 2 : w.box_count / 2;
    pile.edge = edge;
    pile.mass = w.box_mass;
    for (const Obstacle& o : stepped_pile(pile, rng)) layout.obstacles.push_back(o);
  }
  return layout;
}

}  // namespace snakebot::sim::worlds
