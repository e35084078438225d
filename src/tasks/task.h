#pragma once
// A task is a fitness definition (seed Section 3, docs/TASKS.md): it watches the trial's frames and then
// scores what the simulator measured (gp::Score: the trial, its fitness and the task's figures). One per
// file: any_direction, forward, tunnel, head_elevation; make_task picks the one named by config.fitness.task.
#include <memory>
#include <optional>

#include "core/config.h"
#include "gp/score.h"
#include "sim/trial.h"

namespace snakebot::tasks {

class Task : public sim::FrameSink {
 public:
  explicit Task(const Config& config);
  // Notes the centre of mass where the measured part of the trial begins, then shows the frame to watch().
  void frame(const sim::Frame& f) final;
  // Scores a valid trial whose frames this task saw: its fitness and the task's figures (extra). Invalid
  // trials are not scored: their fitness is 0, without figures (tasks/evaluate.cpp).
  virtual gp::Score score(const sim::TrialResult& trial) const = 0;
  // Whether the measured part of the trial has begun (its first frame seen), so that score() can be asked
  // of the trial so far (the Python environment's reward, python/).
  bool measuring() const { return start_step_ == 0 || start_com_.has_value(); }

 protected:
  // Most tasks need only the trial's summary; those that need the path override this.
  virtual void watch(const sim::Frame&) {}
  // The centre of mass's displacement over the measured part of the trial (fitness.measure_from to the
  // end), multiplied by steps / measured steps: the velocity of the measured part, expressed as the
  // displacement over a whole trial at that velocity, so that 100 keeps meaning two body lengths per trial.
  // With measure_from = 0 (the seed's definition) it is com_end - com_start.
  sim::Vec3 measured_displacement(const sim::TrialResult& r) const;

 private:
  int start_step_;  // the control step the measured part begins at (0 = the whole trial)
  double scale_;    // steps / (steps - start_step_)
  std::optional<sim::Vec3> start_com_;
};

std::unique_ptr<Task> make_task(const Config& config);

// Which part of the trial the fitness covers, for every place that shows it beside the velocity (which is
// always the whole trial): e.g. "second half of the trial, the lower of 5 and 10 sub-steps".
std::string fitness_scope(const Config& config);

// The seed's normalization (Section 2.2): 100 = a displacement of twice the body length over the trial.
inline double per_two_body_lengths(double body_length, double displacement) {
  return 100.0 * displacement / (2 * body_length);
}

}  // namespace snakebot::tasks
