#pragma once
// What an island tells every other rank after each generation: its history row, its members' fitness,
// its best so far, its own stop rule, the migrants it received, and its history.csv. Every rank takes the
// same global decisions (termination, global best) from the same reports, and rank 0 writes them out.
#include <optional>
#include <string>
#include <vector>

#include "cluster/migration.h"
#include "gp/generation_stats.h"
#include "gp/termination.h"

namespace snakebot::cluster {

struct IslandReport {
  gp::GenerationStats row;      // the generation just evaluated, migration trials included
  std::vector<double> fitness;  // every member's, for the archipelago's mean and median
  bool best_valid = false;      // best so far, compared like gp::better: (valid, fitness)
  double best_fitness = 0;
  double best_heading_deg = 0;
  int best_generation = 0;
  std::string best_xml;                   // genome XML with its <meta> (island, generation, fitness)
  std::optional<gp::StopReason> stopped;  // a rule the island's engine fired (target, generation limit)
  std::vector<MigrationRecord> arrivals;
  std::string history_csv;  // the island's whole history so far
};

std::string to_text(const IslandReport& r);
IslandReport island_report_from_text(const std::string& text);

// True when island a's best so far beats island b's (the same order as gp::better).
bool better_best(const IslandReport& a, const IslandReport& b);

}  // namespace snakebot::cluster
