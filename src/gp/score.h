#pragma once
// A trial as evolution ranks it: what the simulator measured (sim::TrialResult, sim/trial.h) and the task's
// score of it (tasks::scored_trial, docs/TASKS.md). The simulator knows nothing of fitness; the tasks fill
// this type, and it is evolution's (gp::Evaluator returns it, selection and termination read it), as
// DEAP's Fitness belongs to the algorithm, not to the evaluation.
#include <map>
#include <string>

#include "sim/trial.h"

namespace snakebot::gp {

struct Score {
  sim::TrialResult trial;
  double fitness = 0;  // the task's fitness, 100 = the task's target; 0 when the trial is invalid
  // The task's own figures (docs/TASKS.md), e.g. "tunnel_inside_velocity", "head_elevation_diameters", and
  // the confirming trial's "fitness_first" / "fitness_confirm"; empty for the any and forward tasks without
  // one. Ordered, so that printing is stable.
  std::map<std::string, double> extra;
};

}  // namespace snakebot::gp
