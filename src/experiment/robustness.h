#pragma once
// The statistics of robustness (seed Section 3.2; the experiment is experiment/robustness.cpp): what share of
// its flat-ground measure a gait keeps in each obstacle world. Functions of the trials' scores alone.
#include <cstddef>
#include <vector>

#include "gp/score.h"

namespace snakebot::experiment {

// One gait's trials: on flat ground once, and in each obstacle world the sums over its world seeds, of the
// seed's measure (the centre of mass's velocity over the whole trial) and of ours (the guarded fitness).
struct RobustnessTrials {
  double flat_velocity = 0, flat_fitness = 0;
  std::vector<double> velocity_sum, fitness_sum;  // one per world

  explicit RobustnessTrials(std::size_t worlds) : velocity_sum(worlds, 0), fitness_sum(worlds, 0) {}
  // Adds one trial's score in world `world` (an index into the worlds; -1 = flat ground, whose trial is the
  // last one given). An invalid trial (broken physics, a launch on flat) moves nowhere: velocity 0.
  void add(int world, const gp::Score& score);
  // Whether it moves on flat ground (velocity and fitness above 0); a gait that does not keeps nothing.
  bool moves_on_flat() const;
};

// The share kept in each world in %, 100 * sum / world_seeds / on_flat (the mean over the world seeds of
// the world's measure, against flat ground's), and the mean of those shares over the worlds. Throws
// std::invalid_argument for world_seeds < 1 or on_flat <= 0 (a gait that does not move on flat ground).
struct Kept {
  std::vector<double> per_world;
  double mean = 0;
};
Kept kept_share(const std::vector<double>& sum_in_world, int world_seeds, double on_flat);

}  // namespace snakebot::experiment
