#pragma once
// A member of an evaluated population: its genome, the genome's canonical text (the fitness-cache key)
// and its score (its trial and the task's fitness of it, gp/score.h).
#include <string>

#include "gp/genome.h"
#include "gp/score.h"

namespace snakebot::gp {

struct Individual {
  Genome genome;
  std::string key;  // canonical(genome)
  Score result;
};

}  // namespace snakebot::gp
