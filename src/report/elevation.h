#pragma once
// An elevation: the body seen horizontally, with Z up and the ground at height 0 (the front and the side
// views share it). Internal to the gait figures.
#include <string>
#include <vector>

#include "report/figures.h"
#include "report/recording.h"

namespace snakebot::report::parts {

struct Elevation {
  std::string id;                   // the figure's name: the SVG's id and its prefix
  std::string what;                 // the title's "NAME: WHAT"
  std::string horizontal_axis;      // the label of the screen's horizontal axis
  sim::Vec3 look;                   // the horizontal unit direction the viewer looks along
  std::vector<std::string> legend;  // lines under the plot
};

// The snapshots of frames_every(r, options.snapshot_every, true), the start faint and the end solid, and the
// obstacles at the last frame, projected on the plane normal to `e.look`: the screen's right is look x Z.
std::string elevation_svg(const Recording& r, const FigureOptions& options, const Elevation& e);

}  // namespace snakebot::report::parts
