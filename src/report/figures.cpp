#include "report/figures.h"

namespace snakebot::report {

std::vector<Figure> gait_figures(const Recording& r, const FigureOptions& o) {
  return {
      {"top_view", "Top view: body snapshots and the centre-of-mass trail (seed Fig. 3b/c).", top_view_svg(r, o)},
      {"cs_around_cm", "Path of the central segment around the centre of mass (seed Fig. 4a).", cs_around_cm_svg(r, o)},
      {"ground_contacts", "Traces of the ground contacts (seed Fig. 4b).", ground_contacts_svg(r, o)},
      {"front_view", "Front view along the direction of travel (seed Fig. 12b/c).", front_view_svg(r, o)},
      {"side_view", "Side view across the direction of travel: the body's profile.", side_view_svg(r, o)},
  };
}

}  // namespace snakebot::report
