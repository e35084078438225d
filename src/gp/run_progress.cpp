#include "gp/run_progress.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "gp/generation_stats.h"

namespace snakebot::gp {
namespace {

double total_seconds(const RunState& state) {
  double s = 0;
  for (const auto& row : state.history) s += row.seconds;
  return s;
}

}  // namespace

std::string clock_text(double seconds) {
  const long long t = std::llround(std::max(0.0, seconds));
  if (t >= 3600) return fmt::format("{}:{:02d}:{:02d}", t / 3600, t / 60 % 60, t % 60);
  return fmt::format("{}:{:02d}", t / 60, t % 60);
}

std::string progress_line(const Progress& p) {
  const int remaining = std::max(0, p.generations - p.generation);
  const double eta = p.stopped ? 0.0 : remaining * p.elapsed / static_cast<double>(p.generations_done);
  const double rate = p.seconds > 0 ? p.evaluations / p.seconds : 0.0;
  return fmt::format("gen {:>3}/{}  best {:.2f}{}{}  {}  trials {} new + {} cached  {:.1f}/s{}  elapsed {}  eta <= {}",
                     p.generation, p.generations, p.best, p.best_valid ? "" : " (invalid)", p.best_where, p.population,
                     p.evaluations, p.cache_hits, rate, p.rate_where, clock_text(p.elapsed), clock_text(eta));
}

Progress progress_of(const GpParams& gp, const RunState& state) {
  const GenerationStats& row = state.history.back();
  Progress p;
  p.generation = row.generation;
  p.generations = gp.generations;
  p.best = row.best;
  p.best_valid = row.best_valid;
  p.population = fmt::format("mean {:.2f}", row.mean);
  p.evaluations = row.evaluations;
  p.cache_hits = row.cache_hits;
  p.seconds = row.seconds;
  p.elapsed = total_seconds(state);
  p.generations_done = static_cast<int>(state.history.size());
  p.stopped = state.stopped.has_value();
  return p;
}

std::string summary_line(const GpParams& gp, const RunState& state, const std::string& dir) {
  long long hits = 0;
  for (const auto& row : state.history) hits += row.cache_hits;
  const long long trials = trials_spent(state.history);
  const Score& best = state.best->result;
  return fmt::format(
      "evolve: stopped after generation {} ({}); best fitness {:.2f} ({}, heading {:.1f} deg) from generation {} in "
      "{}/best.xml; {} trials, {} cache hits, {}",
      state.generation, describe(*state.stopped, gp), best.fitness, best.trial.valid ? "valid" : "invalid",
      best.trial.heading_deg, state.best_generation, dir, trials, hits, clock_text(total_seconds(state)));
}

}  // namespace snakebot::gp
