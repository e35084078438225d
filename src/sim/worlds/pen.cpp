// pen (seed Fig. 11): four static walls as high as one segment diameter around the start. The pen is the
// body's rest footprint grown by a margin on every side (a rectangle hugging the body, so a gait meets a
// wall within its first second or two whichever way it goes), walls outside that clear area; the long
// walls run past the corners so the pen has no gaps.
#include "sim/rest_pose.h"
#include "sim/worlds/builders.h"
#include "sim/worlds/walls.h"

namespace snakebot::sim::worlds {

WorldLayout pen(const WorldParams& w, const BodyParams& snake) {
  const double d = 2 * snake.radius;
  const double m = w.pen_margin_diameters * d, t = w.wall_thickness_diameters * d, h = w.pen_height_diameters * d;
  const RestFootprint b = rest_footprint(snake);
  const double x0 = b.x_min - m, x1 = b.x_max + m, y0 = b.y_min - m, y1 = b.y_max + m;  // the clear inside
  WorldLayout layout;
  layout.obstacles = {wall(x0 - t, x0, y0 - t, y1 + t, h), wall(x1, x1 + t, y0 - t, y1 + t, h),
                      wall(x0, x1, y0 - t, y0, h), wall(x0, x1, y1, y1 + t, h)};
  return layout;
}

}  // namespace snakebot::sim::worlds
