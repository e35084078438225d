#pragma once
// The trial of seed Fig. 2: 180 control steps at 20 Hz; at each, every joint's desired angles come from the
// controller, the servos follow them, and the physics is sub-stepped. Fitness is the velocity of the
// centre of mass, normalized so that 100 = a displacement of twice the body length over the trial.
#include <array>
#include <string>
#include <vector>

#include "core/config.h"
#include "sim/controller.h"

namespace snakebot::sim {

using Vec3 = std::array<double, 3>;
using Quat = std::array<double, 4>;  // ODE order: w, x, y, z

// One control step of a recorded trial (for replay and figures).
struct Frame {
  int step = 0;                       // control step index, 0 .. steps (the last is the final state)
  std::vector<Vec3> position;         // every segment's centre
  std::vector<Quat> orientation;      // every segment's orientation
  std::vector<bool> ground_contact;   // per segment: touching the ground or an obstacle during this step
  Vec3 com{};                         // centre of mass
};

// Receives the state of the body once before the first control step and after every control step.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void frame(const Frame& f) = 0;
};

struct TrialResult {
  double fitness = 0;       // normalized: 100 = 2 body lengths per trial; 0 when invalid
  double distance = 0;      // horizontal (XY) displacement of the centre of mass over the trial
  double velocity = 0;      // distance / trial duration (units/s)
  double heading_deg = 0;   // angle of the displacement to the initial long axis (Y): 90 = sidewinding
  bool valid = true;
  std::vector<std::string> flags;  // "launch", "nonfinite", "explosion", ...
  Vec3 com_start{}, com_end{};
  double max_com_rise = 0;         // highest centre-of-mass rise above its start (units)
  double max_airborne_s = 0;       // longest time with no segment touching any support (s)
  double head_height_final = 0;    // height of the last segment (the head) at the end
  long long nonfinite_outputs = 0; // controller outputs that were NaN/inf and replaced by 0
};

// Normalizing coefficient: fitness = kFitnessPer2Lengths * distance / (2 * body length).
inline constexpr double kFitnessPer2Lengths = 100.0;

TrialResult run_trial(const Config& config, Controller& controller, FrameSink* sink = nullptr);

}  // namespace snakebot::sim
