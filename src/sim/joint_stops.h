#pragma once
// The joint stops of seed Table 2 (+-actuator.stop_deg on both axes of every joint), in radians, and a
// controller's desired angles clamped to them, as the trial clamps them before its servo sees them.
// One definition for every engine's body, the trial and the measures of a genome's outputs.
#include <algorithm>
#include <numbers>
#include <span>

#include "core/config.h"

namespace snakebot::sim {

inline double stop_radians(const ActuatorParams& actuator) { return actuator.stop_deg * std::numbers::pi / 180.0; }

inline void clamp_to_stops(std::span<double> angles, double stop) {
  for (double& a : angles) a = std::clamp(a, -stop, stop);
}

}  // namespace snakebot::sim
