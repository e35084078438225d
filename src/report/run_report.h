#pragma once
// The report of one GP run directory (as `snakebot evolve --out DIR` leaves it: history.csv, best.xml,
// config.toml). `evolve` calls write_run_report at the end; `snakebot report RUN_DIR` calls it again.
#include <string>

namespace snakebot::report {

// Writes, each atomically:
//   RUN_DIR/replay/          the replay of best.xml under the run's own config.toml (report/replay_directory.h)
//   RUN_DIR/convergence.svg  best fitness per generation (seed Fig. 3a style)
//   RUN_DIR/report.html      the convergence chart, the last generation, the best gait's numbers and top
//                            view, and a link to replay/report.html
// RUN_DIR is locked first (core/dir_lock.h), so this is refused while another process writes the run.
// Everything is read and checked before anything is written. Throws snakebot::UserError for a missing or
// invalid history.csv, best.xml or config.toml; std::runtime_error when gnuplot is missing or fails.
void write_run_report(const std::string& run_dir);

}  // namespace snakebot::report
