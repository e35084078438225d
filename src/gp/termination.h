#pragma once
// The three termination rules of seed Table 1, "(Fitness > 100) or (Generations > 30) or (no improvement
// of fitness for 16 generations)", with the limits of GpParams, and a budget of trials of ours (off by
// default; docs/GP.md "Termination").
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/config.h"
#include "gp/generation_stats.h"
#include "gp/score.h"

namespace snakebot::gp {

enum class StopReason { Target, Generations, Trials, Stagnation };

// Checked after generation `generation` (0 = the initial population) has been evaluated, in this order:
//   Target:      the best so far is valid and its fitness > gp.target_fitness;
//   Generations: generation >= gp.generations, i.e. the next one would exceed the limit;
//   Trials:      gp.max_trials > 0 and `trials` (spent by the run so far, this generation's included:
//                history.csv's evaluations summed) >= gp.max_trials;
//   Stagnation:  the best has not improved for gp.stagnation generations (`stale` counts them).
std::optional<StopReason> termination(const GpParams& gp, int generation, const Score& best, int stale,
                                      long long trials);

// The stagnation count: the generations since the best so far last improved, 0 when the history's last row
// set a new best (rows compare by better_row, the first one always sets it). The one rule of a population
// (gp::Engine's RunState::stale) and of an archipelago's global best (cluster/archipelago.cpp).
int generations_without_improvement(std::span<const GenerationStats> history);

std::string_view name(StopReason reason);  // "target", "generations", "trials", "stagnation"
std::optional<StopReason> stop_reason_named(std::string_view name);
std::string describe(StopReason reason, const GpParams& gp);  // e.g. "no improvement for 16 generations"

}  // namespace snakebot::gp
