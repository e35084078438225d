#pragma once
// How differently a genome commands its joints: what tells a travelling wave from a body bent in unison.
#include "core/config.h"
#include "gp/genome.h"

namespace snakebot::tasks {

// The mean over the trial's control steps of the spread of the desired angles, clamped to the stops -- half
// their range (max - min) over the joints -- summed over the two actuators, in radians (0 to twice the stop
// angle); no simulation. About 0 when every joint is
// commanded the same angles at every step (a genome that never reads segment_ID is one): the body then
// bends into one uniform arc whose plane turns -- it rolls sideways, which the heading alone cannot tell
// from sidewinding's travelling wave.
double commanded_joint_spread(const Config& config, const gp::Genome& genome);

// The flag of a genome rejected by fitness.min_joint_spread (docs/TASKS.md "Joints in unison").
inline constexpr const char* kUnisonFlag = "unison";

}  // namespace snakebot::tasks
