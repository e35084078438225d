#include "report/gait_measures.h"

#include <algorithm>
#include <limits>

#include "report/figure_parts.h"

namespace snakebot::report {

LoopShape central_segment_loop(const Recording& r, double from_fraction) {
  LoopShape shape;
  if (r.frames.empty() || r.segments <= 0) return shape;
  const sim::Vec3 along = parts::travel_direction(r).value_or(sim::Vec3{1, 0, 0});
  const int cs = r.segments / 2;  // as cs_around_cm draws it
  const auto first = static_cast<std::size_t>(std::clamp(from_fraction, 0.0, 1.0) * (r.frames.size() - 1));
  double up_lo = std::numeric_limits<double>::infinity(), up_hi = -up_lo, al_lo = up_lo, al_hi = -up_lo;
  for (std::size_t k = first; k < r.frames.size(); ++k) {
    const sim::Frame& f = r.frames[k];
    const sim::Vec3& p = f.position[cs];
    const double a = (p[0] - f.com[0]) * along[0] + (p[1] - f.com[1]) * along[1], u = p[2] - f.com[2];
    up_lo = std::min(up_lo, u), up_hi = std::max(up_hi, u);
    al_lo = std::min(al_lo, a), al_hi = std::max(al_hi, a);
  }
  shape.up_diameters = (up_hi - up_lo) / r.diameter();
  shape.along_diameters = (al_hi - al_lo) / r.diameter();
  shape.ratio = shape.along_diameters > 0 ? shape.up_diameters / shape.along_diameters : 0;
  return shape;
}

}  // namespace snakebot::report
