#pragma once
// The convergence figure (seed Fig. 3a): best fitness per generation of one or more runs, overlaid,
// plotted by gnuplot (Debian package gnuplot-nox) with its SVG terminal.
#include <string>
#include <vector>

namespace snakebot::report {

struct ConvergenceOptions {
  std::string title = "Fitness convergence";
  // One legend label per history; empty: each run's directory name (the parent of its history.csv).
  std::vector<std::string> labels;
};

// Reads the `generation` and `best` columns of every history.csv and writes one SVG atomically.
// Throws snakebot::UserError for unreadable histories or an unwritable output, std::runtime_error when
// gnuplot is missing or fails.
void write_convergence_svg(const std::vector<std::string>& history_csv_paths, const std::string& out_svg,
                           const ConvergenceOptions& options = {});

}  // namespace snakebot::report
