#pragma once
// The statistics of adaptation (seed Section 3.3, Fig. 12a; the experiment is experiment/adaptation.cpp):
// how much of the best healthy gait's fitness and velocity the runs on a damaged body recover. Functions of
// the scores and run records alone.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "experiment/runs.h"
#include "gp/score.h"

namespace snakebot::experiment {

// The fittest of the healthy gaits' scores (the first of equals), and its whole-trial velocity (the seed's
// measure; 0 when its trial is invalid). Fitness 0 when none scores above 0: none moves.
struct Healthy {
  double fitness = 0, velocity = 0;
};
Healthy fittest_healthy(const std::vector<gp::Score>& scores);

// The mean over the runs of 100 * best / healthy per generation, as long as the longest run; a run that
// ended keeps its last best (a GP run's best never gets worse, so this is what it would have shown had it
// gone on). Throws std::invalid_argument for a run without a generation.
std::vector<double> mean_recovery(const std::vector<RunRecord>& runs, double healthy);

// Each run's final recovery in %: by fitness, 100 * best / healthy; by velocity (the seed's measure),
// 100 * velocity / healthy_velocity, none when the healthy gait's velocity is not above 0.
struct FinalRecovery {
  std::vector<double> fitness_pct, velocity_pct;
};
FinalRecovery final_recovery(const std::vector<RunRecord>& runs, const Healthy& healthy);

// The first generation whose mean recovery reaches `pct`, if any.
std::optional<std::size_t> generation_reaching(const std::vector<double>& curve, double pct);

// One number per run, for the verdicts' intervals: "42.10 50.30 ..." (2 decimals).
std::string per_run(const std::vector<double>& values);

}  // namespace snakebot::experiment
