#include "cli/evolve_progress.h"

#include <fmt/format.h>

#include <cmath>

namespace snakebot::cli {
namespace {

double total_seconds(const gp::RunState& state) {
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

std::string progress_line(const GpParams& gp, const gp::RunState& state) {
  const gp::GenerationStats& row = state.history.back();
  const double elapsed = total_seconds(state);
  const int remaining = std::max(0, gp.generations - row.generation);
  const double eta = state.stopped ? 0.0 : remaining * elapsed / static_cast<double>(state.history.size());
  const double rate = row.seconds > 0 ? row.evaluations / row.seconds : 0.0;
  return fmt::format("gen {:>3}/{}  best {:.2f}{}  mean {:.2f}  trials {} new + {} cached  {:.1f}/s  elapsed {}  eta <= {}",
                     row.generation, gp.generations, row.best, row.best_valid ? "" : " (invalid)", row.mean,
                     row.evaluations, row.cache_hits, rate, clock_text(elapsed), clock_text(eta));
}

std::string summary_line(const GpParams& gp, const gp::RunState& state, const std::string& dir) {
  long long trials = 0, hits = 0;
  for (const auto& row : state.history) {
    trials += row.evaluations;
    hits += row.cache_hits;
  }
  const sim::TrialResult& best = state.best->result;
  return fmt::format(
      "evolve: stopped after generation {} ({}); best fitness {:.2f} ({}, heading {:.1f} deg) from generation {} in "
      "{}/best.xml; {} trials, {} cache hits, {}",
      state.generation, describe(*state.stopped, gp), best.fitness, best.valid ? "valid" : "invalid",
      best.heading_deg, state.best_generation, dir, trials, hits, clock_text(total_seconds(state)));
}

}  // namespace snakebot::cli
