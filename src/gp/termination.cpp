#include "gp/termination.h"

#include <fmt/format.h>

namespace snakebot::gp {

std::optional<StopReason> termination(const GpParams& gp, int generation, const Score& best, int stale,
                                      long long trials) {
  if (best.trial.valid && best.fitness > gp.target_fitness) return StopReason::Target;
  if (generation >= gp.generations) return StopReason::Generations;
  if (gp.max_trials > 0 && trials >= gp.max_trials) return StopReason::Trials;
  if (stale >= gp.stagnation) return StopReason::Stagnation;
  return std::nullopt;
}

int generations_without_improvement(std::span<const GenerationStats> history) {
  int stale = 0;
  const GenerationStats* best = nullptr;
  for (const GenerationStats& row : history) {
    if (best == nullptr || better_row(row, *best)) {
      best = &row;
      stale = 0;
    } else {
      ++stale;
    }
  }
  return stale;
}

std::string_view name(StopReason reason) {
  switch (reason) {
    case StopReason::Target: return "target";
    case StopReason::Generations: return "generations";
    case StopReason::Trials: return "trials";
    case StopReason::Stagnation: return "stagnation";
  }
  return "?";
}

std::optional<StopReason> stop_reason_named(std::string_view n) {
  for (StopReason r : {StopReason::Target, StopReason::Generations, StopReason::Trials, StopReason::Stagnation})
    if (name(r) == n) return r;
  return std::nullopt;
}

std::string describe(StopReason reason, const GpParams& gp) {
  switch (reason) {
    case StopReason::Target: return fmt::format("best fitness above the target {}", gp.target_fitness);
    case StopReason::Generations: return fmt::format("generation limit {} reached", gp.generations);
    case StopReason::Trials: return fmt::format("trial budget {} spent", gp.max_trials);
    case StopReason::Stagnation: return fmt::format("no improvement for {} generations", gp.stagnation);
  }
  return "?";
}

}  // namespace snakebot::gp
