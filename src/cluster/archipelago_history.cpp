#include "cluster/archipelago_history.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <string_view>

#include "core/json_row.h"

namespace snakebot::cluster {
namespace {

// A row's keys in archipelago.json, in their order, which is older than the row holding a gp::GenerationStats:
// a population's columns but the sizes, with the island of the best and every island's best among them.
constexpr std::array<const char*, 12> kJsonKeys = {"generation",  "best",        "mean",        "median",
                                                   "worst",       "best_island", "best_valid",  "best_heading_deg",
                                                   "evaluations", "cache_hits",  "island_best", "seconds"};

}  // namespace

ArchipelagoRow combine(const std::vector<IslandReport>& reports) {
  ArchipelagoRow a;
  gp::GenerationStats& all = a.all;
  all.generation = reports.front().row.generation;
  std::vector<double> fitness;
  for (std::size_t r = 0; r < reports.size(); ++r) {
    const gp::GenerationStats& row = reports[r].row;
    if (r == 0 || gp::better_row(row, all)) {
      all.best = row.best;
      all.best_valid = row.best_valid;
      a.best_island = static_cast<int>(r);
      all.best_heading_deg = row.best_heading_deg;
    }
    all.evaluations += row.evaluations;
    all.cache_hits += row.cache_hits;
    a.island_best.push_back(row.best);
    all.seconds = std::max(all.seconds, row.seconds);
    fitness.insert(fitness.end(), reports[r].fitness.begin(), reports[r].fitness.end());
  }
  gp::summarize_fitness(all, std::move(fitness));
  return a;
}

std::vector<gp::GenerationStats> as_one_population(const std::vector<ArchipelagoRow>& rows) {
  std::vector<gp::GenerationStats> all;
  for (const ArchipelagoRow& row : rows) all.push_back(row.all);
  return all;
}

// Doubles as fmt "{}" (shortest exact text) so that equal runs give equal files; seconds stay last, the
// one column that differs between equal runs.
std::string combined_history_csv(const std::vector<ArchipelagoRow>& rows) {
  std::string out = "generation,best,mean,median,worst,best_island,best_valid,best_heading_deg,evaluations,cache_hits";
  const std::size_t islands = rows.empty() ? 0 : rows.front().island_best.size();
  for (std::size_t r = 0; r < islands; ++r) out += fmt::format(",island_{}_best", r);
  out += ",seconds\n";
  for (const ArchipelagoRow& a : rows) {
    const gp::GenerationStats& all = a.all;
    out += fmt::format("{},{},{},{},{},{},{},{},{},{}", all.generation, all.best, all.mean, all.median, all.worst,
                       a.best_island, all.best_valid ? 1 : 0, all.best_heading_deg, all.evaluations, all.cache_hits);
    for (double b : a.island_best) out += fmt::format(",{}", b);
    out += fmt::format(",{:.3f}\n", all.seconds);
  }
  return out;
}

// The population's columns go through gp's one list of them (gp::for_each_column), in this file's order.
nlohmann::ordered_json to_json(const ArchipelagoRow& a) {
  nlohmann::ordered_json columns = gp::to_json(a.all);
  columns["best_island"] = a.best_island;
  columns["island_best"] = a.island_best;
  nlohmann::ordered_json j;
  for (const char* key : kJsonKeys) j[key] = std::move(columns.at(key));
  return j;
}

ArchipelagoRow archipelago_row_from_json(const nlohmann::ordered_json& j) {
  const JsonRow row(j);
  ArchipelagoRow a;
  for (const char* key : kJsonKeys) {
    const std::string_view k = key;
    if (k == "best_island") {
      row.read(key, a.best_island);
    } else if (k == "island_best") {
      row.read(key, a.island_best);
    } else {
      gp::for_each_column(a.all, [&](const char* name, auto& value) {
        if (name == k) row.read(key, value);
      });
    }
  }
  return a;
}

}  // namespace snakebot::cluster
