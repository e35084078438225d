#pragma once
// any (seed Section 3.1, the default): the velocity of the centre of mass in any direction,
// fitness = 100 * horizontal displacement / (2 body lengths).
#include "tasks/task.h"

namespace snakebot::tasks {

class AnyDirection : public Task {
 public:
  explicit AnyDirection(const Config& config) : body_length_(config.body.length()) {}
  void score(sim::TrialResult& r) const override { r.fitness = per_two_body_lengths(body_length_, r.distance); }

 private:
  double body_length_;
};

}  // namespace snakebot::tasks
