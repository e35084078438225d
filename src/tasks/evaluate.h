#pragma once
// The fitness evaluation of seed Fig. 2 for one genome: build its controller, run the trial, score it.
#include "core/config.h"
#include "gp/genome.h"
#include "sim/trial.h"

namespace snakebot::tasks {

sim::TrialResult evaluate(const Config& config, const gp::Genome& genome, sim::FrameSink* sink = nullptr);

}  // namespace snakebot::tasks
