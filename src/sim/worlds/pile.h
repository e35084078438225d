#pragma once
// A pile of dynamic cubes laid like bricks in a stepped ridge along Y, for the boxes and burial worlds.
// Layer 0 has `base_cols` columns (along X) and as many rows (along Y) as fit in [y_min, y_max]; each
// layer above has one column and one row fewer (never fewer than one column) and sits half a pitch over
// the gaps of the layer below. Layers are filled bottom up; the last, partial layer takes random cells.
// Each box is jittered a little in X, Y and yaw. The cubes start apart (pitch 1.25 edges, 2 % vertical
// gaps) and fall into a heap while the world settles.
#include <vector>

#include "sim/obstacle.h"
#include "sim/worlds/world_rng.h"

namespace snakebot::sim::worlds {

// Centre spacing of neighbouring cubes, in edges: room for the jitter (a cube turned by 8 degrees reaches
// 0.565 edges from its centre, plus 0.05 shift), so no two start overlapping.
inline constexpr double kPilePitch = 1.25;

// The extent along X of a bottom layer of `cols` cubes of `edge`.
inline double pile_width(int cols, double edge) { return ((cols - 1) * kPilePitch + 1) * edge; }

struct PileSpec {
  double x_centre = 0;
  double y_min = 0, y_max = 0;  // the extent of the bottom layer along Y
  int base_cols = 1;
  int count = 0;
  double edge = 0;  // cube edge
  double mass = 0;
  double base_z = 0;  // height of the bottom layer's underside
};

std::vector<Obstacle> stepped_pile(const PileSpec& spec, WorldRng& rng);

}  // namespace snakebot::sim::worlds
