#include "cluster/archipelago_history.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/json_row.h"
#include "gp/selection.h"

namespace snakebot::cluster {
namespace {

gp::Score as_result(bool valid, double fitness) {
  gp::Score r;
  r.trial.valid = valid;
  r.fitness = fitness;
  return r;
}

}  // namespace

int generations_without_improvement(const std::vector<ArchipelagoRow>& rows) {
  int stale = 0;
  gp::Score best;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const gp::Score here = as_result(rows[i].best_valid, rows[i].best);
    if (i == 0 || gp::better(here, best)) {
      best = here;
      stale = 0;
    } else {
      ++stale;
    }
  }
  return stale;
}

ArchipelagoRow combine(const std::vector<IslandReport>& reports) {
  ArchipelagoRow a;
  a.generation = reports.front().row.generation;
  std::vector<double> fitness;
  for (std::size_t r = 0; r < reports.size(); ++r) {
    const gp::GenerationStats& row = reports[r].row;
    if (r == 0 || gp::better(as_result(row.best_valid, row.best), as_result(a.best_valid, a.best))) {
      a.best = row.best;
      a.best_valid = row.best_valid;
      a.best_island = static_cast<int>(r);
      a.best_heading_deg = row.best_heading_deg;
    }
    a.evaluations += row.evaluations;
    a.cache_hits += row.cache_hits;
    a.island_best.push_back(row.best);
    a.seconds = std::max(a.seconds, row.seconds);
    fitness.insert(fitness.end(), reports[r].fitness.begin(), reports[r].fitness.end());
  }
  // As gp::summarize does: sorted first, so the mean does not depend on the order of the members.
  std::sort(fitness.begin(), fitness.end());
  const std::size_t n = fitness.size();
  double sum = 0;
  for (double f : fitness) sum += f;
  a.mean = sum / static_cast<double>(n);
  a.median = n % 2 == 1 ? fitness[n / 2] : (fitness[n / 2 - 1] + fitness[n / 2]) / 2;
  a.worst = fitness.front();
  return a;
}

// Doubles as fmt "{}" (shortest exact text) so that equal runs give equal files; seconds stay last, the
// one column that differs between equal runs.
std::string combined_history_csv(const std::vector<ArchipelagoRow>& rows) {
  std::string out = "generation,best,mean,median,worst,best_island,best_valid,best_heading_deg,evaluations,cache_hits";
  const std::size_t islands = rows.empty() ? 0 : rows.front().island_best.size();
  for (std::size_t r = 0; r < islands; ++r) out += fmt::format(",island_{}_best", r);
  out += ",seconds\n";
  for (const ArchipelagoRow& a : rows) {
    out += fmt::format("{},{},{},{},{},{},{},{},{},{}", a.generation, a.best, a.mean, a.median, a.worst, a.best_island,
                       a.best_valid ? 1 : 0, a.best_heading_deg, a.evaluations, a.cache_hits);
    for (double b : a.island_best) out += fmt::format(",{}", b);
    out += fmt::format(",{:.3f}\n", a.seconds);
  }
  return out;
}

nlohmann::ordered_json to_json(const ArchipelagoRow& a) {
  return {{"generation", a.generation},
          {"best", a.best},
          {"mean", a.mean},
          {"median", a.median},
          {"worst", a.worst},
          {"best_island", a.best_island},
          {"best_valid", a.best_valid},
          {"best_heading_deg", a.best_heading_deg},
          {"evaluations", a.evaluations},
          {"cache_hits", a.cache_hits},
          {"island_best", a.island_best},
          {"seconds", a.seconds}};
}

ArchipelagoRow archipelago_row_from_json(const nlohmann::ordered_json& j) {
  const JsonRow row(j);
  ArchipelagoRow a;
  row.read("generation", a.generation);
  row.read("best", a.best);
  row.read("mean", a.mean);
  row.read("median", a.median);
  row.read("worst", a.worst);
  row.read("best_island", a.best_island);
  row.read("best_valid", a.best_valid);
  row.read("best_heading_deg", a.best_heading_deg);
  row.read("evaluations", a.evaluations);
  row.read("cache_hits", a.cache_hits);
  row.read("island_best", a.island_best);
  row.read("seconds", a.seconds);
  return a;
}

}  // namespace snakebot::cluster
