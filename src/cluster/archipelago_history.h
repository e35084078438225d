#pragma once
// The history files of an island run: each island's history.csv (the columns of the single-population
// run, docs/GP.md) and the combined history.csv of the archipelago, one row per generation.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cluster/island_report.h"
#include "gp/generation_stats.h"

namespace snakebot::cluster {

// One generation of the whole archipelago, as if its islands were one population.
struct ArchipelagoRow {
  int generation = 0;
  double best = 0, mean = 0, median = 0, worst = 0;  // over every member of every island
  int best_island = 0;                               // whose generation best is `best`
  bool best_valid = false;
  double best_heading_deg = 0;
  int evaluations = 0, cache_hits = 0;  // summed over the islands
  std::vector<double> island_best;      // each island's generation best
  double seconds = 0;                   // the slowest island's: the ranks wait for it
  bool operator==(const ArchipelagoRow&) const = default;
};

ArchipelagoRow combine(const std::vector<IslandReport>& reports);

// Generations since the archipelago's best so far last improved (seed Table 1's stagnation rule applied
// to the global best): 0 when the last row set a new best. Rows compare like gp::better.
int generations_without_improvement(const std::vector<ArchipelagoRow>& rows);

// history.csv of the archipelago; each island's is gp::history_csv.
std::string combined_history_csv(const std::vector<ArchipelagoRow>& rows);

nlohmann::ordered_json to_json(const ArchipelagoRow& row);
ArchipelagoRow archipelago_row_from_json(const nlohmann::ordered_json& j);

}  // namespace snakebot::cluster
