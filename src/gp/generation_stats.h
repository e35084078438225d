#pragma once
// One row of history.csv: what a generation achieved and what it cost.
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "gp/individual.h"

namespace snakebot::gp {

struct GenerationStats {
  int generation = 0;
  double best = 0, mean = 0, median = 0, worst = 0;  // fitness over the population (invalid counts as 0)
  int best_size = 0;                                 // nodes of GenH + GenV of the generation's best
  double mean_size = 0;
  int evaluations = 0;  // trials simulated for this generation
  int cache_hits = 0;   // members whose genome was already simulated
  double seconds = 0;   // wall time of the generation (evaluation + breeding)
  bool best_valid = false;
  double best_heading_deg = 0;
  bool operator==(const GenerationStats&) const = default;
};

// `best` is the index of the generation's best member (gp::ranking's first).
GenerationStats summarize(int generation, std::span<const Individual> pop, std::size_t best, int evaluations);

// Sets the mean, median and worst of a generation's fitness values, one a member: sorted first, so that they
// do not depend on the members' order. summarize() takes them over a population, an archipelago's row over
// every island's members (cluster/archipelago_history.h).
void summarize_fitness(GenerationStats& s, std::vector<double> fitness);

// True when a's generation best beats b's, in gp::better's order: a valid one first, then the fitness.
bool better_row(const GenerationStats& a, const GenerationStats& b);

// The trials a run has spent over these generations: their evaluations summed (gp.max_trials counts these).
long long trials_spent(const std::vector<GenerationStats>& history);

// The columns of a row by the names history.csv and the JSON rows give them, in history.csv's order: the one
// list the JSON form is written from and read back by, here and for an archipelago's rows
// (cluster/archipelago_history.cpp), which keep the same names in an order of their own.
template <class Stats, class Column>  // Stats: GenerationStats or const GenerationStats
void for_each_column(Stats& s, Column&& column) {
  column("generation", s.generation);
  column("best", s.best);
  column("mean", s.mean);
  column("median", s.median);
  column("worst", s.worst);
  column("best_size", s.best_size);
  column("mean_size", s.mean_size);
  column("evaluations", s.evaluations);
  column("cache_hits", s.cache_hits);
  column("best_valid", s.best_valid);
  column("best_heading_deg", s.best_heading_deg);
  column("seconds", s.seconds);
}

// The JSON form of a row, as checkpoints and island reports store it; NaN (written as null) reads back as NaN.
nlohmann::ordered_json to_json(const GenerationStats& s);
GenerationStats generation_stats_from_json(const nlohmann::ordered_json& j);

// history.csv of a run (docs/GP.md "Run directory"), one row per generation; also each island's.
std::string history_csv(const std::vector<GenerationStats>& history);

}  // namespace snakebot::gp
