#pragma once
// The three termination rules of seed Table 1, "(Fitness > 100) or (Generations > 30) or (no improvement
// of fitness for 16 generations)", with the limits of GpParams (docs/GP.md "Termination").
#include <optional>
#include <string>
#include <string_view>

#include "core/config.h"
#include "gp/score.h"

namespace snakebot::gp {

enum class StopReason { Target, Generations, Stagnation };

// Checked after generation `generation` (0 = the initial population) has been evaluated, in this order:
//   Target:      the best so far is valid and its fitness > gp.target_fitness;
//   Generations: generation >= gp.generations, i.e. the next one would exceed the limit;
//   Stagnation:  the best has not improved for gp.stagnation generations (`stale` counts them).
std::optional<StopReason> termination(const GpParams& gp, int generation, const Score& best, int stale);

std::string_view name(StopReason reason);  // "target", "generations", "stagnation"
std::optional<StopReason> stop_reason_named(std::string_view name);
std::string describe(StopReason reason, const GpParams& gp);  // e.g. "no improvement for 16 generations"

}  // namespace snakebot::gp
