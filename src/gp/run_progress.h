#pragma once
// The human-readable lines of a GP run: one progress line per generation -- of one population (`snakebot
// evolve`, every evolving experiment) or of an archipelago (`evolve --islands`), in one format -- and the
// final summary of a one-population run.
#include <string>

#include "core/config.h"
#include "gp/engine.h"

namespace snakebot::gp {

// What the progress line shows of the generation just evaluated.
struct Progress {
  int generation = 0;
  int generations = 0;  // gp.generations, the limit
  double best = 0;      // the generation's best fitness
  bool best_valid = false;
  std::string best_where;  // after the best, e.g. " (island 2)"; empty for one population
  std::string population;  // e.g. "mean 12.30", or "islands 40.00 45.21"
  int evaluations = 0;     // trials simulated for the generation
  int cache_hits = 0;
  double seconds = 0;        // the generation's wall time
  std::string rate_where;    // after trials/s, e.g. " over 2 ranks"
  double elapsed = 0;        // wall time of every generation so far, this one included
  int generations_done = 1;  // rows of the history so far, this one included
  bool stopped = false;      // a termination rule fired
};

// "gen  3/30  best 45.21  mean 12.30  trials 180 new + 20 cached  9.8/s  elapsed 1:02  eta <= 8:40".
// The estimate assumes every remaining generation up to gp.generations takes the mean time so far; the
// target and stagnation rules can only end the run sooner, hence "<=".
std::string progress_line(const Progress& progress);

// The progress of a one-population run after its last generation (state.history.back()).
Progress progress_of(const GpParams& gp, const RunState& state);

// What the run achieved, where its best genome is, and what it cost.
std::string summary_line(const GpParams& gp, const RunState& state, const std::string& dir);

// Seconds as m:ss, or h:mm:ss from an hour on.
std::string clock_text(double seconds);

}  // namespace snakebot::gp
