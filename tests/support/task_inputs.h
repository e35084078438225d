#pragma once
// The tasks' tests' inputs, written once: a trial that moved the centre of mass, and a frame of a body at rest.
#include <cmath>

#include "sim/trial.h"

namespace snakebot::test {

inline sim::TrialResult moved(sim::Vec3 from, sim::Vec3 to) {
  sim::TrialResult r;
  r.com_start = from;
  r.com_end = to;
  r.distance = std::hypot(to[0] - from[0], to[1] - from[1]);
  return r;
}

// A body of 15 segments with its centre of mass at `com` and its head (last segment) at height `head_z`.
inline sim::Frame frame(int step, sim::Vec3 com, double head_z = 0.2) {
  sim::Frame f;
  f.step = step;
  f.com = com;
  f.position.assign(15, {com[0], com[1], 0.2});
  f.position.back()[2] = head_z;
  return f;
}

}  // namespace snakebot::test
