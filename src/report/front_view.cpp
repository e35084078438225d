// Front view (seed Fig. 12b/c, Fig. 7 left): the body seen along the direction of travel, so that the
// lifted parts of a sidewinding body stand out above the ground line. A posture that does not travel
// (less than one diameter) is seen along the body's initial long axis +Y instead. The same snapshots as
// the top view, the start faint and the end solid.
#include <fmt/format.h>

#include "report/elevation.h"
#include "report/figure_parts.h"

namespace snakebot::report {

std::string front_view_svg(const Recording& r, const FigureOptions& options) {
  const std::optional<sim::Vec3> travel = parts::travel_direction(r);
  return parts::elevation_svg(
      r, options,
      {.id = "front_view",
       .what = "front view",
       .horizontal_axis = "across",
       .look = travel.value_or(sim::Vec3{0, 1, 0}),
       .legend = {
           fmt::format("Body every {} steps: the start faint, the end solid, the head red.", options.snapshot_every),
           travel ? "Seen along the direction of travel; the ground is at height 0."
                  : "Seen along +Y, the body's initial axis (it did not travel); the ground is at height 0."}});
}

}  // namespace snakebot::report
