#pragma once
// any (seed Section 3.1, the default): the velocity of the centre of mass in any direction,
// fitness = 100 * horizontal displacement / (2 body lengths), the displacement measured from
// fitness.measure_from of the trial to its end and scaled to a whole trial (Task::measured_displacement).
#include <cmath>

#include "tasks/task.h"

namespace snakebot::tasks {

class AnyDirection : public Task {
 public:
  explicit AnyDirection(const Config& config) : Task(config), body_length_(config.body.length()) {}
  gp::Score score(const sim::TrialResult& trial) const override {
    const sim::Vec3 d = measured_displacement(trial);
    return {trial, per_two_body_lengths(body_length_, std::hypot(d[0], d[1])), {}};
  }

 private:
  double body_length_;
};

}  // namespace snakebot::tasks
