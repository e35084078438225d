#include "sim/worlds/pile.h"

#include <algorithm>
#include <numbers>

#include "sim/worlds/walls.h"

namespace snakebot::sim::worlds {
namespace {

constexpr double kLayerGap = 1.02;  // vertical centre spacing, in edges
constexpr double kShift = 0.05;     // max jitter in X and Y, in edges
constexpr double kTurn = 8.0 * std::numbers::pi / 180.0;

}  // namespace

std::vector<Obstacle> stepped_pile(const PileSpec& s, WorldRng& rng) {
  const double pitch = kPilePitch * s.edge;
  const int base_rows = std::max(1, static_cast<int>((s.y_max - s.y_min - s.edge) / pitch) + 1);
  const double y_centre = (s.y_min + s.y_max) / 2;
  std::vector<Obstacle> out;
  for (int layer = 0; static_cast<int>(out.size()) < s.count; ++layer) {
    const int cols = std::max(1, s.base_cols - layer), rows = std::max(1, base_rows - layer);
    std::vector<int> cells(cols * rows);
    for (int i = 0; i < cols * rows; ++i) cells[i] = i;
    const int take = std::min(cols * rows, s.count - static_cast<int>(out.size()));
    // Fisher-Yates on our own generator (std::shuffle's algorithm is not fixed by the standard); only a
    // partial layer needs it, but drawing for every layer keeps the code one path.
    for (int i = cols * rows - 1; i > 0; --i) std::swap(cells[i], cells[rng.below(i + 1)]);
    std::sort(cells.begin(), cells.begin() + take);  // build order = position order, easier to read
    for (int k = 0; k < take; ++k) {
      const int c = cells[k] % cols, r = cells[k] / cols;
      Obstacle o;
      o.dynamic = true;
      o.mass = s.mass;
      o.size = {s.edge, s.edge, s.edge};
      o.position = {s.x_centre + (c - (cols - 1) / 2.0) * pitch + rng.uniform(-kShift, kShift) * s.edge,
                    y_centre + (r - (rows - 1) / 2.0) * pitch + rng.uniform(-kShift, kShift) * s.edge,
                    s.base_z + s.edge / 2 + layer * kLayerGap * s.edge};
      o.orientation = yaw(rng.uniform(-kTurn, kTurn));
      out.push_back(o);
    }
  }
  return out;
}

}  // namespace snakebot::sim::worlds
