#pragma once
// Running gnuplot on a script: the plotting tool of the static charts.
#include <string>

namespace snakebot::report {

// Runs `gnuplot SCRIPT_FILE` (found on PATH) with the script written to a temporary file next to
// `work_path`. Throws std::runtime_error with gnuplot's own messages when it cannot start or fails.
void run_gnuplot(const std::string& script, const std::string& work_path);

// A gnuplot single-quoted string literal: inside one, only '' (a quote) is special.
std::string gnuplot_quote(const std::string& text);

}  // namespace snakebot::report
