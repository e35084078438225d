#pragma once
// The fitness evaluation of seed Fig. 2: run the trial in the config's world with its damage
// (sim::Scene), score it by the config's task (tasks::make_task, docs/TASKS.md).
#include "core/config.h"
#include "gp/genome.h"
#include "sim/controller.h"
#include "sim/trial.h"

namespace snakebot::tasks {

// Any controller (hand-designed gaits and postures, tests).
sim::TrialResult evaluate(const Config& config, sim::Controller& controller, sim::FrameSink* sink = nullptr);
// A genome: its controller, and the count of its non-finite outputs in the result.
sim::TrialResult evaluate(const Config& config, const gp::Genome& genome, sim::FrameSink* sink = nullptr);

}  // namespace snakebot::tasks
