#pragma once
// Each subcommand lives in its own src/cli/cmd_NAME.cpp and registers itself on the app here.
// A command's callback throws snakebot::UserError for bad input; main() turns that into one stderr line
// and exit status 2.
#include <CLI/CLI.hpp>

namespace snakebot::cli {

void add_validate_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_replay_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_evolve_command(CLI::App& app);
void add_experiment_command(CLI::App& app);

}  // namespace snakebot::cli
