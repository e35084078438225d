#pragma once
// A member of an evaluated population: its genome, the genome's canonical text (the fitness-cache key)
// and the result of its trial.
#include <string>

#include "gp/genome.h"
#include "sim/trial.h"

namespace snakebot::gp {

struct Individual {
  Genome genome;
  std::string key;  // canonical(genome)
  sim::TrialResult result;
};

}  // namespace snakebot::gp
