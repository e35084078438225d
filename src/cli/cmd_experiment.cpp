// snakebot experiment NAME: one of the seed's experiments (Section 3) with its summary beside the seed's
// figures (docs/EXPERIMENTS.md). Ctrl-C stops after the current generation; the same command continues.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <tbb/info.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>

#include "cli/commands.h"
#include "cli/config_options.h"
#include "cli/scenario_options.h"
#include "cli/stop_signal.h"
#include "core/error.h"
#include "experiment/experiment.h"
#ifdef SNAKEBOT_WITH_MPI
#include "cli/mpi_launch.h"
#include "cluster/farm_command.h"
#endif

namespace snakebot::cli {
namespace {

struct Options {
  experiment::ExperimentOptions experiment;
  int runs = 0;
  int trials = 0, optimizer_seeds = 0;
  std::string algorithm;
  ConfigOptions config;
  ScenarioOptions scenario;
  int rank0_threads = 0;  // under mpirun: rank 0's own trial slots (default --threads)
  CLI::App* command = nullptr;
};

// Single quotes where the shell would otherwise split or expand.
std::string shell_word(const std::string& w) {
  if (!w.empty() && w.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=.,:/@%") ==
                        std::string::npos)
    return w;
  std::string out = "'";
  for (char c : w) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The command that reproduces this experiment, with every option that shapes it spelled out.
std::string command_line(const Options& o) {
  const auto& e = o.experiment;
  const experiment::Experiment& kind = experiment::experiment_named(e.name);
  std::vector<std::string> words = {"snakebot", "experiment", e.name};
  if (e.runs) words.insert(words.end(), {"--runs", fmt::format("{}", *e.runs)});
  const bool optimizer = kind.takes_search && experiment::runs_optimizer(e);
  if (kind.takes_runs || optimizer) words.insert(words.end(), {"--seed", fmt::format("{}", e.seed)});
  words.insert(words.end(), {"--out", e.out});
  if (!e.from.empty()) words.insert(words.end(), {"--from", e.from});
  if (kind.takes_world_seeds) words.insert(words.end(), {"--world-seeds", fmt::format("{}", e.world_seeds)});
  if (kind.takes_grid_levels) words.insert(words.end(), {"--grid-levels", fmt::format("{}", e.grid_levels)});
  if (kind.takes_search && e.search != "grid") words.insert(words.end(), {"--search", e.search});
  if (e.trials) words.insert(words.end(), {"--trials", fmt::format("{}", *e.trials)});
  if (e.optimizer_seeds) words.insert(words.end(), {"--optimizer-seeds", fmt::format("{}", *e.optimizer_seeds)});
  if (e.algorithm) words.insert(words.end(), {"--algorithm", *e.algorithm});
  for (const auto& f : o.config.files) words.insert(words.end(), {"--config", f});
  for (const auto& s : o.config.overrides) words.insert(words.end(), {"--set", s});
  for (const auto& f : o.scenario.values()) words.insert(words.end(), {f.flag, f.value});
  std::vector<std::string> quoted;
  for (const auto& w : words) quoted.push_back(shell_word(w));
  return fmt::format("{}", fmt::join(quoted, " "));
}

// Runs the experiment in this process (rank 0 of a farmed job: its GP runs' trials through e.evaluator);
// returns the exit status. `stop_on_signal`: Ctrl-C stops after the current generation -- not under mpirun,
// where the signal ends every rank and the same command continues (cmd_evolve.cpp says why).
int run_here(experiment::ExperimentOptions& e, bool stop_on_signal) {
  std::optional<StopSignal> stop;
  if (stop_on_signal) stop.emplace();
  e.stop_requested = [&stop] { return stop && stop->requested(); };
  try {
    experiment::run_experiment(e);
  } catch (const experiment::Interrupted&) {
    fmt::print(stderr, "experiment: stopped; continue with: {}\n", e.command_line);
    return kInterruptedStatus;
  }
  fmt::print("{}/summary.md\n", e.out);
  return 0;
}

void run(Options& o) {
  auto& e = o.experiment;
  if (o.command->count("--runs")) e.runs = o.runs;
  if (o.command->count("--trials")) e.trials = o.trials;
  if (o.command->count("--optimizer-seeds")) e.optimizer_seeds = o.optimizer_seeds;
  if (o.command->count("--algorithm")) e.algorithm = o.algorithm;
  if (e.out.empty()) e.out = "runs/experiment-" + e.name;
  e.config_files = o.config.files;
  e.overrides = o.config.overrides;
  e.scenario = o.scenario.values();
  e.command_line = command_line(o);
#ifdef SNAKEBOT_WITH_MPI
  if (mpi_launch()) {
    // Every GP run's trials farmed out to the ranks; rank 0 does everything else, so the files are those of
    // a one-machine experiment.
    const int status =
        cluster::run_farmed({.threads = e.threads,
                             .own_threads = o.command->count("--rank0-threads") ? o.rank0_threads : e.threads,
                             .quiet = e.quiet,
                             .lead = [&e](cluster::TrialFarm& farm) {
                               e.evaluator = [&farm](const Config& c) { return farm.evaluator(c); };
                               return run_here(e, false);
                             }});
    if (status != 0) {
      std::fflush(stdout);
      std::exit(status);
    }
    return;
  }
  if (o.command->count("--rank0-threads"))
    throw UserError("--rank0-threads: applies under mpirun (the runs' trials farmed over the ranks) only");
#endif
  if (const int status = run_here(e, true); status != 0) {
    std::fflush(stdout);
    std::exit(status);
  }
}

}  // namespace

void add_experiment_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("experiment", "Run one of the seed's experiments and summarise it (docs/EXPERIMENTS.md)");
  o->command = cmd;
  auto& e = o->experiment;
  e.threads = static_cast<int>(tbb::info::default_concurrency());
  cmd->add_option("name", e.name, fmt::format("{}", fmt::join(experiment::experiment_names(), " | ")))->required();
  cmd->add_option("--runs", o->runs, "Independent GP runs (default 10; adaptation: per damage level, default 4)");
  cmd->add_option("--seed", e.seed,
                  "gp.seed of the first run; run i uses seed + i (default 1); serpenoid optimizer: its first seed")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", e.out, "Experiment directory (default runs/experiment-NAME)");
  cmd->add_option(
      "--from", e.from,
      "robustness, adaptation, transfer (required), forward, tunnel (comparison): an experiment's directory");
  cmd->add_option("--world-seeds", e.world_seeds, "robustness: worlds of each obstacle kind (world.seed 1..N)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--grid-levels", e.grid_levels, "serpenoid, sidewinding: values per serpenoid parameter")
      ->check(CLI::Range(1, 12));
  cmd->add_option("--search", e.search, "serpenoid: grid (default), optimizer (NLopt) or both");
  cmd->add_option("--trials", o->trials,
                  "serpenoid optimizer: trials per seed (default one GP run's: gp.population x (gp.generations + 1))");
  cmd->add_option("--optimizer-seeds", o->optimizer_seeds,
                  "serpenoid optimizer: seeds --seed .. --seed + K - 1 (default 4)");
  cmd->add_option("--algorithm", o->algorithm, "serpenoid optimizer: crs2 (default), isres or esch (NLopt GN_*)");
  cmd->add_option("--threads", e.threads, "Parallel trials (default: all cores); results do not depend on it")
      ->check(CLI::Range(1, 4096));
  cmd->add_flag("--quiet", e.quiet, "No progress lines");
#ifdef SNAKEBOT_WITH_MPI
  cmd->add_option("--rank0-threads", o->rank0_threads,
                  "Under mpirun: trials rank 0 runs itself besides handing them out (default --threads; 0: none)")
      ->check(CLI::Range(0, 4096));
#endif
  cmd->add_flag("--summarize-only", e.summarize_only,
                "paper: write DIR/paper.html and DIR/summary.* from the files in DIR, and run nothing");
  o->config.add_to(*cmd);
  o->scenario.add_to(*cmd);
  cmd->callback([o] { run(*o); });
}

}  // namespace snakebot::cli
