#pragma once
// Numbers that describe a gait's shape, measured from a recording (docs/EXPERIMENTS.md).
#include "report/recording.h"

namespace snakebot::report {

// The seed's signature of sidewinding (Fig. 4a): the central segment circles the centre of mass — the body
// is a rolling helix. Measured in the vertical plane of travel (the side panel of cs_around_cm), over the
// frames from `from_fraction` of the trial on (the steady part; the fitness's measured part by default):
// the extent of the central segment's path up and down and along the travel, relative to the centre of
// mass, in body diameters, and their ratio. A circle-like loop has a ratio near 1; a flat loop (the body
// sliding, the segment barely lifted) near 0. A body that did not travel uses +X as "along".
struct LoopShape {
  double up_diameters = 0;     // max - min of the height relative to the centre of mass
  double along_diameters = 0;  // max - min along the direction of travel
  double ratio = 0;            // up / along (0 when along is 0)
};
LoopShape central_segment_loop(const Recording& recording, double from_fraction = 0.5);

}  // namespace snakebot::report
