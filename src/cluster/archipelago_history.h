#pragma once
// The history files of an island run: each island's history.csv (the columns of the single-population
// run, docs/GP.md) and the combined history.csv of the archipelago, one row per generation.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cluster/island_report.h"
#include "gp/generation_stats.h"

namespace snakebot::cluster {

// One generation of the whole archipelago: a population's row over every member of every island, and where
// its best is.
struct ArchipelagoRow {
  // As if the islands were one population: evaluations and cache_hits summed over them, seconds the slowest
  // island's (the ranks wait for it). best_size and mean_size stay 0: islands report no sizes, and the
  // archipelago's files have no such columns.
  gp::GenerationStats all;
  int best_island = 0;              // whose generation best is all.best
  std::vector<double> island_best;  // each island's generation best
  bool operator==(const ArchipelagoRow&) const = default;
};

ArchipelagoRow combine(const std::vector<IslandReport>& reports);

// The archipelago's history as one population's, for the rules gp keeps over a history (the stagnation
// count, the trials spent).
std::vector<gp::GenerationStats> as_one_population(const std::vector<ArchipelagoRow>& rows);

// history.csv of the archipelago; each island's is gp::history_csv.
std::string combined_history_csv(const std::vector<ArchipelagoRow>& rows);

nlohmann::ordered_json to_json(const ArchipelagoRow& row);
ArchipelagoRow archipelago_row_from_json(const nlohmann::ordered_json& j);

}  // namespace snakebot::cluster
