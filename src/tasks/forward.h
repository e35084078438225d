#pragma once
// forward (seed Section 3.1, Fig. 5: "velocity in forward (non-sidewinding) direction only"): only the
// displacement along the body's initial long axis (Y) counts, head first or tail first alike (|dy|), with
// the same normalization and measured part of the trial as any.
#include <cmath>

#include "tasks/task.h"

namespace snakebot::tasks {

class Forward : public Task {
 public:
  explicit Forward(const Config& config) : Task(config), body_length_(config.body.length()) {}
  gp::Score score(const sim::TrialResult& trial) const override {
    return {trial, per_two_body_lengths(body_length_, std::abs(measured_displacement(trial)[1])), {}};
  }

 private:
  double body_length_;
};

}  // namespace snakebot::tasks
