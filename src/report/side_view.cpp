// Side view: the body seen across the direction of travel, the travel pointing right, so that a profile
// stands out: a head raised over the body it rests on (the seed's Fig. 7 shows the head posture from the
// front and from above; from the side its height and what carries it read at once), or the waves a
// body lifts along its travel. A posture that does not travel (less than one diameter) is seen across
// its initial long axis +Y, +Y pointing right. The same snapshots as the top view.
#include <fmt/format.h>

#include "report/elevation.h"
#include "report/figure_parts.h"

namespace snakebot::report {

std::string side_view_svg(const Recording& r, const FigureOptions& options) {
  const std::optional<sim::Vec3> travel = parts::travel_direction(r);
  const sim::Vec3 forward = travel.value_or(sim::Vec3{0, 1, 0});
  // The screen's right is look x Z; for it to be `forward`, look is `forward` turned 90° anticlockwise.
  const sim::Vec3 look{-forward[1], forward[0], 0};
  return parts::elevation_svg(
      r, options,
      {.id = "side_view",
       .what = "side view",
       .horizontal_axis = travel ? "along the travel" : "along +Y",
       .look = look,
       .legend = {
           fmt::format("Body every {} steps: the start faint, the end solid, the head red.", options.snapshot_every),
           travel ? "Seen across the direction of travel, the travel to the right; the ground is at height 0."
                  : "Seen across +Y, the body's initial axis (it did not travel), +Y to the right; the ground "
                    "is at height 0."}});
}

}  // namespace snakebot::report
