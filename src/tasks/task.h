#pragma once
// A task is a fitness definition (seed Section 3, docs/TASKS.md): it watches the trial's frames and then
// scores the trial. One per file: any_direction, forward, tunnel, head_elevation; make_task picks the one
// named by config.fitness.task.
#include <memory>

#include "core/config.h"
#include "sim/trial.h"

namespace snakebot::tasks {

class Task : public sim::FrameSink {
 public:
  // Most tasks need only the trial's summary; those that need the path override this.
  void frame(const sim::Frame&) override {}
  // Sets r.fitness (and any figures of the task in r.extra) for a valid trial whose frames this task saw.
  // Invalid trials are not scored: their fitness stays 0.
  virtual void score(sim::TrialResult& r) const = 0;
};

std::unique_ptr<Task> make_task(const Config& config);

// The seed's normalization (Section 2.2): 100 = a displacement of twice the body length over the trial.
inline double per_two_body_lengths(double body_length, double displacement) {
  return 100.0 * displacement / (2 * body_length);
}

}  // namespace snakebot::tasks
