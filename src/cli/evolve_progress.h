#pragma once
// The human-readable lines of `snakebot evolve`: one progress line per generation and the final summary.
#include <string>

#include "core/config.h"
#include "gp/engine.h"

namespace snakebot::cli {

// "gen  3/30  best 45.21  mean 12.30  trials 180 new + 20 cached  9.8/s  elapsed 1:02  eta <= 8:40".
// The estimate assumes every remaining generation up to gp.generations takes the mean time so far; the
// target and stagnation rules can only end the run sooner, hence "<=".
std::string progress_line(const GpParams& gp, const gp::RunState& state);

// What the run achieved, where its best genome is, and what it cost.
std::string summary_line(const GpParams& gp, const gp::RunState& state, const std::string& dir);

// Seconds as m:ss, or h:mm:ss from an hour on.
std::string clock_text(double seconds);

}  // namespace snakebot::cli
