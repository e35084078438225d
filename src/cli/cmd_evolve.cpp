// snakebot evolve: the GP run of seed Section 2.2 / Table 1, with outputs and checkpoints in a run
// directory (docs/GP.md). Ctrl-C or SIGTERM stops after the current generation; --resume continues.
#include <fmt/format.h>
#include <tbb/info.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <optional>

#include "cli/commands.h"
#include "cli/config_options.h"
#include "cli/scenario_options.h"
#include "cli/stop_signal.h"
#include "core/error.h"
#include "core/preset.h"
#include "experiment/evolve_run.h"
#include "gp/run_directory.h"
#include "gp/run_progress.h"
#include "tasks/evaluate.h"
#ifdef SNAKEBOT_WITH_MPI
#include "cli/island_options.h"
#include "cli/mpi_launch.h"
#include "cluster/farm_command.h"
#include "cluster/island_command.h"
#endif

namespace snakebot::cli {
namespace {

struct EvolveOptions {
  std::string preset;
  ConfigOptions config;
  ScenarioOptions scenario;  // --world, --damage, --task
  long long seed = 0;
  int threads = 1;
  std::string out;
  std::string resume;
  std::string seed_genomes;
  bool quiet = false;
#ifdef SNAKEBOT_WITH_MPI
  IslandOptions islands;  // --islands and its settings (docs/CLUSTER.md)
  int rank0_threads = 0;  // farming: rank 0's own trial slots (default --threads)
#endif
  CLI::App* command = nullptr;
  bool given(const char* option) const { return command->count(option) > 0; }
};

std::string default_out_dir() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  return std::string("runs/") + stamp;
}

// A resumed run is defined by its directory; options that would change it are refused, not ignored.
void check_resume_options(const EvolveOptions& o) {
  for (const char* option :
       {"--preset", "--config", "--set", "--world", "--damage", "--task", "--seed", "--out", "--seed-genomes"})
    if (o.given(option))
      throw UserError(
          fmt::format("--resume {}: {} cannot be combined with --resume (the run continues with the "
                      "configuration and population saved in its directory)",
                      o.resume, option));
}

Config new_run_config(const EvolveOptions& o) {
  std::vector<std::string> overrides;
  if (!o.preset.empty()) overrides = preset_overrides(o.preset);
  overrides.insert(overrides.end(), o.config.overrides.begin(), o.config.overrides.end());
  if (o.given("--seed")) overrides.push_back(fmt::format("gp.seed={}", o.seed));
  return load_config(o.config.files, overrides, o.scenario.values());
}

// The run itself, in its directory, its genomes scored by `evaluator`; returns the exit status (0, or
// kInterruptedStatus after a stop). `stop_on_signal`: Ctrl-C / SIGTERM stop after the current generation.
// Not under mpirun: there the signal ends every rank (mpirun's way), so no rank may wait for the others to
// finish the generation; the last checkpoint is complete and --resume continues, as for the islands.
int evolve_in_directory(const EvolveOptions& o, const experiment::EvaluatorFactory& evaluator, bool stop_on_signal) {
  // The run directory, and with it the directory's lock (core/dir_lock.h), lives in this block only, so that
  // a stopped run lets go of it (and removes its .lock) before std::exit, which runs no destructors.
  bool finished = false;
  std::string dir;
  {
    gp::RunState state;
    const gp::RunDirectory run = o.resume.empty() ? gp::RunDirectory::start(o.out.empty() ? default_out_dir() : o.out,
                                                                            new_run_config(o), o.seed_genomes, state)
                                                  : gp::RunDirectory::resume(o.resume, state);
    dir = run.dir();
    const GpParams& gp = run.config().gp;
    if (!o.quiet)
      fmt::print(stderr, "evolve: {} {} at generation {}: population {}, generations up to {}, seed {}, {} threads\n",
                 o.resume.empty() ? "starting" : "resuming", dir, state.generation, gp.population, gp.generations,
                 gp.seed, o.threads);

    std::optional<StopSignal> stop;
    if (stop_on_signal) stop.emplace();
    finished = experiment::evolve(run, state,
                                  {.threads = o.threads,
                                   .quiet = o.quiet,
                                   .label = "",
                                   .stop_requested = [&stop] { return stop && stop->requested(); },
                                   .evaluator = evaluator});
    if (finished) {
      fmt::print("{}\n", gp::summary_line(gp, state, dir));
    } else {
      fmt::print(stderr, "evolve: stopped after generation {}; continue with: snakebot evolve --resume {}\n",
                 state.generation - 1, dir);
    }
  }
  if (!finished) return kInterruptedStatus;
  if (!o.quiet) fmt::print(stderr, "evolve: report in {}/report.html\n", dir);
  return 0;
}

void exit_unless_zero(int status) {
  if (status == 0) return;
  std::fflush(stdout);
  std::exit(status);
}

void run_evolve(const EvolveOptions& o) {
#ifdef SNAKEBOT_WITH_MPI
  if (o.islands.enabled) {
    if (o.given("--rank0-threads"))
      throw UserError("--rank0-threads: applies to one population farmed over the ranks, not to --islands");
    if (!o.resume.empty()) check_resume_options(o);
    cluster::IslandCommand command;
    command.settings = o.islands.chosen_settings();
    command.settings_given = o.islands.settings_given();
    command.resume = o.resume;
    command.out = o.out.empty() ? default_out_dir() : o.out;
    command.seed_genomes = o.seed_genomes;
    command.threads = o.threads;
    command.quiet = o.quiet;
    command.new_config = [&o] { return new_run_config(o); };
    return cluster::run_islands_command(command);
  }
  if (mpi_launch()) {
    // One population, its trials farmed out to the ranks: the run of plain evolve, file for file.
    if (!o.resume.empty()) check_resume_options(o);
    return exit_unless_zero(
        cluster::run_farmed({.threads = o.threads,
                             .own_threads = o.given("--rank0-threads") ? o.rank0_threads : o.threads,
                             .quiet = o.quiet,
                             .lead = [&o](cluster::TrialFarm& farm) {
                               return evolve_in_directory(
                                   o, [&farm](const Config& c) { return farm.evaluator(c); }, false);
                             }}));
  }
  if (o.given("--rank0-threads"))
    throw UserError("--rank0-threads: applies under mpirun (one population farmed over the ranks) only");
#endif
  if (!o.resume.empty()) check_resume_options(o);
  exit_unless_zero(evolve_in_directory(o, tasks::genome_evaluator, true));
}

}  // namespace

void add_evolve_command(CLI::App& app) {
  auto opts = std::make_shared<EvolveOptions>();
  CLI::App* cmd = app.add_subcommand("evolve", "Evolve a gait by genetic programming (seed Table 1)");
  opts->command = cmd;
  opts->threads = static_cast<int>(tbb::info::default_concurrency());
  cmd->add_option("--preset", opts->preset, "Named experiment settings (sidewinding = the defaults)");
  opts->config.add_to(*cmd);
  opts->scenario.add_to(*cmd);
  cmd->get_option("--preset")->excludes(cmd->get_option("--config"));
  cmd->add_option("--seed", opts->seed, "Random seed of the run (overrides gp.seed)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--threads", opts->threads, "Parallel trials (default: all cores); results do not depend on it")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--out", opts->out, "Run directory (default: runs/YYYYmmdd-HHMMSS)");
  cmd->add_option("--resume", opts->resume, "Continue the run in this directory from its checkpoint");
  cmd->add_option("--seed-genomes", opts->seed_genomes,
                  "Directory whose *.xml genomes (name order) fill the first slots of generation 0");
  cmd->add_flag("--quiet", opts->quiet, "No progress lines");
#ifdef SNAKEBOT_WITH_MPI
  opts->islands.add_to(*cmd);
  cmd->add_option("--rank0-threads", opts->rank0_threads,
                  "Under mpirun without --islands: trials rank 0 runs itself besides handing them out "
                  "(default --threads; 0: none)")
      ->check(CLI::Range(0, 4096));
#endif
  cmd->callback([opts] { run_evolve(*opts); });
}

}  // namespace snakebot::cli
