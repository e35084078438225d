#pragma once
// The seed's figures of one gait, drawn from a recording as SVG (docs/REPORT.md describes each):
//   top_view        body snapshots from above and the centre-of-mass trail (seed Fig. 3b/c, Fig. 7 right)
//   cs_around_cm    path of the central segment relative to the centre of mass (Fig. 4a)
//   ground_contacts traces of the ground contacts on the ground plane (Fig. 4b)
//   front_view      the body seen along the direction of travel (Fig. 12b/c, Fig. 7 left)
//   side_view       the body seen across the direction of travel (a head posture's profile; not a seed figure)
// Each function returns an <svg> element (no XML declaration) whose ids start with the figure's name.
// Countable elements carry classes: snapshot (a body pose; also start / end), com-mark, cs-path,
// cs-mark, contact, obstacle.
#include <string>
#include <vector>

#include "report/recording.h"

namespace snakebot::report {

struct FigureOptions {
  int snapshot_every = 30;  // steps between body snapshots (the last frame is always drawn)
  int com_every = 10;       // steps between centre-of-mass marks (seed Fig. 3: 10)
};

std::string top_view_svg(const Recording& recording, const FigureOptions& options = {});
std::string cs_around_cm_svg(const Recording& recording, const FigureOptions& options = {});
std::string ground_contacts_svg(const Recording& recording, const FigureOptions& options = {});
std::string front_view_svg(const Recording& recording, const FigureOptions& options = {});
std::string side_view_svg(const Recording& recording, const FigureOptions& options = {});

struct Figure {
  std::string name;     // file stem: NAME.svg
  std::string caption;  // one sentence for the page
  std::string svg;
};

// All five, in the order above.
std::vector<Figure> gait_figures(const Recording& recording, const FigureOptions& options = {});

}  // namespace snakebot::report
