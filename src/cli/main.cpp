// snakebot: evolve the locomotion of a simulated snake robot (Tanev, Ray, Buller) -- command line.
#include <fmt/format.h>

#include <cstdio>
#include <exception>

#include "cli/commands.h"
#include "cli/mpi_launch.h"
#include "core/error.h"

int main(int argc, char** argv) {
  CLI::App app{"snakebot: evolve the locomotion of a simulated snake robot by genetic programming"};
  app.require_subcommand(1);
  snakebot::cli::add_validate_command(app);
  snakebot::cli::add_eval_command(app);
  snakebot::cli::add_replay_command(app);
  snakebot::cli::add_report_command(app);
  snakebot::cli::add_evolve_command(app);
  snakebot::cli::add_experiment_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Under mpirun every rank parses the same command line: rank 0 says what is wrong, once.
    if (!snakebot::cli::secondary_rank()) fmt::print(stderr, "snakebot: {}\n", e.what());
    return 2;
  } catch (const snakebot::UserError& e) {
    if (!snakebot::cli::secondary_rank()) fmt::print(stderr, "snakebot: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "snakebot: internal error: {}\n", e.what());
    return 1;
  }
  return 0;
}
