#pragma once
// The trial one control step at a time, behind snakebot.SnakebotEnv (python/snakebot/env.py, docs/PYTHON.md).
// It is sim::TrialStepper, the loop run_trial itself runs, driven by the caller's desired angles instead of a
// genome, with the config's task watching its frames; at the end the trial is scored as tasks::scored_trial
// scores one (tasks::score_first_trial), so nothing of the trial or its score is implemented twice.
//
// Observation, observation_size() doubles, in this order (J = joints, S = segments):
//   [0, J)          angle_h      every joint's angle about its horizontal actuator's axis (rad)
//   [J, 2J)         angle_v      ... about its vertical actuator's axis (rad)
//   [2J, 3J)        rate_h       their change over the last control step / control_dt (rad/s; 0 after reset)
//   [3J, 4J)        rate_v
//   [4J, 4J+3)      com          the centre of mass (x, y, z)
//   [4J+3, 4J+6)    com_velocity the mean of the segments' linear velocities (= the centre of mass's: equal masses)
//   [4J+6, 4J+6+S)  contacts     1 where the segment touched the ground or an obstacle during the last
//                                control step, else 0 (1 everywhere after reset, as the trial's frame 0)
// Action: 2J desired angles, angle_h of every joint then angle_v, clamped to the stops as a genome's are.
//
// Reward: the task's fitness of the trial so far (the trial scored as if it ended at this step; 0 before
// its measured part begins, fitness.measure_from) minus that of the step before. The last step's fitness is
// the trial's whole score (its launch judged on flat ground in the obstacle worlds, or with limp damaged
// joints frozen and working, validity.launch_damage; confirmed at finer physics with fitness.confirm_finer):
// so the rewards of an episode add up to its fitness, as evaluate() gives it.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/config.h"
#include "gp/score.h"
#include "sim/trial.h"
#include "tasks/task.h"

namespace snakebot::python {

struct StepOutcome {
  std::vector<double> observation;
  double reward = 0;
  bool terminated = false;  // the trial became invalid (launch, nonfinite, explosion): it scores 0
  bool truncated = false;   // every control step of the trial run
  bool over() const { return terminated || truncated; }
  gp::Score score;  // once over: the trial's score, as evaluate() returns it; before, the trial so far
};

class StepEnvironment {
 public:
  explicit StepEnvironment(const Config& config);
  ~StepEnvironment();

  // A new trial at its start; its observation.
  std::vector<double> reset();
  // One control step with `action` (action_size() values). Throws snakebot::UserError for a non-finite
  // value, std::logic_error when the episode is over or was never reset.
  StepOutcome step(std::span<const double> action);

  int joints() const { return config_.body.segments - 1; }
  int segments() const { return config_.body.segments; }
  int action_size() const { return 2 * joints(); }
  int observation_size() const { return 4 * joints() + 6 + segments(); }
  double stop_radians() const;
  const Config& config() const { return config_; }

 private:
  class Watcher;  // the task and the last frame, shown every frame of the trial
  std::vector<double> observe() const;
  double fitness_so_far() const;

  Config config_;
  std::unique_ptr<tasks::Task> task_;
  std::unique_ptr<Watcher> watcher_;
  std::unique_ptr<sim::TrialStepper> trial_;
  std::vector<std::vector<double>> actions_;  // what every step was commanded (the replay of the end)
  std::vector<double> previous_h_, previous_v_;
  double previous_fitness_ = 0;
  bool over_ = false;
};

}  // namespace snakebot::python
