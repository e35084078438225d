#include "cluster/archipelago.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>

#include "cluster/archipelago_directory.h"
#include "cluster/archipelago_history.h"
#include "cluster/mpi_collectives.h"
#include "core/dir_lock.h"
#include "core/error.h"
#include "core/files.h"
#include "gp/checkpoint.h"
#include "gp/engine.h"
#include "gp/genome_xml.h"
#include "gp/run_progress.h"
#include "gp/serpenoid_genome.h"
#include "gp/termination.h"
#include "tasks/evaluate.h"

namespace snakebot::cluster {

GpParams island_gp(const GpParams& gp, int rank) {
  GpParams local = gp;
  local.seed = island_seed(gp.seed, rank);
  local.stagnation = std::numeric_limits<int>::max();
  return local;
}

bool migrates_into(int generation, int islands, const IslandSettings& settings) {
  return islands > 1 && generation > 0 && generation % settings.migration_interval == 0;
}

std::optional<gp::StopReason> archipelago_stop(const GpParams& gp, const std::vector<IslandReport>& reports,
                                               const std::vector<ArchipelagoRow>& history) {
  std::optional<gp::StopReason> stop;
  for (const IslandReport& r : reports)
    if (r.stopped && (!stop || *r.stopped < *stop)) stop = r.stopped;
  if (!stop && gp::generations_without_improvement(as_one_population(history)) >= gp.stagnation)
    stop = gp::StopReason::Stagnation;
  return stop;
}

namespace {

struct World {
  int rank = 0, islands = 1;
};

World world() { return {world_rank(), world_size()}; }

// What a migration adds to the history row of the generation it feeds: the trials that ranked the
// population before it was sent from, and its wall time.
struct MigrationCost {
  int trials = 0;
  int cache_hits = 0;  // members whose genome had been simulated before this generation
  double seconds = 0;
};

// Migration into the population of generation state.generation, before it is evaluated. The population
// is ranked first (its trials go to the cache, so the engine does not repeat them) to find both the
// emigrants (its best N) and the places of the immigrants (its worst).
std::vector<MigrationRecord> migrate(const World& w, const IslandSettings& s, const GpParams& gp, gp::Engine& engine,
                                     gp::RunState& state, MigrationCost& cost) {
  const auto start = std::chrono::steady_clock::now();
  std::set<std::string> known;
  for (const auto& [key, result] : state.cache) known.insert(key);
  const std::vector<gp::Individual> ranked = engine.evaluate_population(state.population, state.cache, cost.trials);

  std::vector<std::string> texts = emigrants(ranked, s.migrants);
  if (w.rank == 0 && !texts.empty() && corrupt_migrant_requested()) texts.front() = corrupted(texts.front());
  std::vector<std::string> outgoing(static_cast<std::size_t>(w.islands));
  for (int d : destinations(s.topology, w.rank, w.islands)) outgoing[static_cast<std::size_t>(d)] = pack(texts);
  const std::vector<std::string> incoming = exchange(outgoing);

  std::vector<MigrationRecord> records;
  std::vector<gp::Genome> arrivals;
  std::vector<std::size_t> accepted;  // index in records of each arrival
  for (int from : sources(s.topology, w.rank, w.islands)) {
    const Unpacked message = unpack(incoming[static_cast<std::size_t>(from)], static_cast<std::size_t>(s.migrants));
    if (message.surplus > 0)
      records.push_back(
          {state.generation, from, w.rank, false,
           fmt::format("{} texts beyond --migrants {} in the message: not read", message.surplus, s.migrants)});
    for (const std::string& xml : message.texts) {
      MigrationRecord m{state.generation, from, w.rank, false, ""};
      if (std::optional<gp::Genome> g = receive_migrant(xml, gp, m.reason)) {
        m.accepted = true;
        accepted.push_back(records.size());
        arrivals.push_back(std::move(*g));
      }
      records.push_back(std::move(m));
    }
  }
  const std::size_t placed = replace_worst(state.population, ranked, arrivals);
  for (std::size_t k = placed; k < accepted.size(); ++k) {
    records[accepted[k]].accepted = false;
    records[accepted[k]].reason = "no room: the island keeps at least one of its own members";
  }
  for (const gp::Genome& g : state.population) cost.cache_hits += known.contains(gp::canonical(g)) ? 1 : 0;
  cost.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return records;
}

gp::GenomeMeta best_meta(const Config& config, int rank, const gp::RunState& state) {
  const gp::Score& r = state.best->result;
  return {{"seed", fmt::format("{}", config.gp.seed)},
          {"island", fmt::format("{}", rank)},
          {"generation", fmt::format("{}", state.best_generation)},
          {"fitness", fmt::format("{}", r.fitness)},
          {"valid", r.trial.valid ? "true" : "false"},
          {"heading_deg", fmt::format("{}", r.trial.heading_deg)}};
}

IslandReport report(const Config& config, int rank, const gp::RunState& state,
                    const std::vector<gp::Individual>& evaluated, std::vector<MigrationRecord> arrivals) {
  IslandReport r;
  r.row = state.history.back();
  for (const gp::Individual& ind : evaluated) r.fitness.push_back(ind.result.fitness);
  r.best_valid = state.best->result.trial.valid;
  r.best_fitness = state.best->result.fitness;
  r.best_heading_deg = state.best->result.trial.heading_deg;
  r.best_generation = state.best_generation;
  r.best_xml = gp::genome_to_xml(state.best->genome, best_meta(config, rank, state));
  r.stopped = state.stopped;
  r.arrivals = std::move(arrivals);
  r.history_csv = gp::history_csv(state.history);
  return r;
}

// The progress line of one population (gp/run_progress.h), with the island that holds the best, every
// island's best, and the ranks the trials ran on.
std::string progress_line(const GpParams& gp, const ArchipelagoRecord& record) {
  const ArchipelagoRow& last = record.history.back();
  const gp::GenerationStats& row = last.all;
  gp::Progress p;
  p.generation = row.generation;
  p.generations = gp.generations;
  p.best = row.best;
  p.best_valid = row.best_valid;
  p.best_where = fmt::format(" (island {})", last.best_island);
  p.population = "islands";
  for (double b : last.island_best) p.population += fmt::format(" {:.2f}", b);
  p.evaluations = row.evaluations;
  p.cache_hits = row.cache_hits;
  p.seconds = row.seconds;
  p.rate_where = fmt::format(" over {} ranks", record.islands);
  for (const ArchipelagoRow& a : record.history) p.elapsed += a.all.seconds;
  p.generations_done = static_cast<int>(record.history.size());
  p.stopped = record.stopped.has_value();
  return gp::progress_line(p);
}

std::string summary_line(const GpParams& gp, const ArchipelagoRecord& record, const std::vector<IslandReport>& reports,
                         const std::string& dir) {
  std::size_t best = 0;
  for (std::size_t r = 0; r < reports.size(); ++r)
    if (better_best(reports[r], reports[best])) best = r;
  const long long trials = gp::trials_spent(as_one_population(record.history));
  const IslandReport& b = reports[best];
  return fmt::format(
      "evolve: {} islands stopped after generation {} ({}); best fitness {:.2f} ({}, heading {:.1f} deg) "
      "from island {} generation {} in {}/best.xml; {} trials",
      record.islands, record.history.back().all.generation, gp::describe(*record.stopped, gp), b.best_fitness,
      b.best_valid ? "valid" : "invalid", b.best_heading_deg, best, b.best_generation, dir, trials);
}

// SNAKEBOT_TEST_ABORT_BEFORE_COMMIT=G ends the job the way a dead node does (MPI_Abort) at the worst
// moment: generation G's island checkpoints written, its archipelago.json not yet; for the resume test.
bool abort_before_commit_requested(int generation) {
  const char* v = std::getenv("SNAKEBOT_TEST_ABORT_BEFORE_COMMIT");
  return v != nullptr && std::to_string(generation) == v;
}

// Generations until the archipelago stops. `dir` is used on rank 0 only.
void run_islands(const World& w, const ArchipelagoDirectory& dir, ArchipelagoRecord& record, gp::RunState& state,
                 const IslandRun& run) {
  const Config& config = dir.config();
  const GpParams local = island_gp(config.gp, w.rank);
  const std::string config_toml = to_toml(config);
  gp::Engine engine(local, tasks::genome_evaluator(config), run.threads);
  for (;;) {
    MigrationCost cost;
    std::vector<MigrationRecord> arrivals;
    const bool migrating = migrates_into(state.generation, w.islands, record.settings);
    if (migrating) arrivals = migrate(w, record.settings, config.gp, engine, state, cost);

    std::vector<gp::Individual> evaluated;
    engine.run(
        state,
        [&evaluated](const gp::RunState&, std::span<const gp::Individual> pop) {
          evaluated.assign(pop.begin(), pop.end());
        },
        [] { return true; });  // one generation: migration and the collective decision come between two
    if (migrating) {
      gp::GenerationStats& row = state.history.back();
      row.evaluations += cost.trials;
      row.cache_hits = cost.cache_hits;
      row.seconds += cost.seconds;
    }

    std::vector<IslandReport> reports;
    for (const std::string& text : allgather(to_text(report(config, w.rank, state, evaluated, arrivals))))
      reports.push_back(island_report_from_text(text));
    record.history.push_back(combine(reports));
    for (const IslandReport& r : reports)
      record.migrations.insert(record.migrations.end(), r.arrivals.begin(), r.arrivals.end());
    record.stopped = archipelago_stop(config.gp, reports, record.history);
    if (record.stopped && !state.stopped) {
      // Stopped by another island or by the global stagnation rule: leave the state as the engine leaves a
      // stopped run, holding the last evaluated population.
      state.stopped = record.stopped;
      state.population.clear();
      for (const gp::Individual& ind : evaluated) state.population.push_back(ind.genome);
      --state.generation;
    }

    const std::vector<std::string> checkpoints = gather_to_root(gp::checkpoint_json(config_toml, state));
    if (w.rank == 0) {
      dir.record_islands(record, reports, checkpoints);
      if (abort_before_commit_requested(record.history.back().all.generation)) abort_job(137);
      dir.commit(record, reports);
      if (!run.quiet) fmt::print(stderr, "{}\n", progress_line(config.gp, record));
      if (record.stopped) fmt::print("{}\n", summary_line(config.gp, record, reports, dir.dir()));
    }
    if (record.stopped) return;
  }
}

// Anything that goes wrong inside the generation loop happens on some ranks only, while the others wait
// in a collective: end the whole job, which --resume then continues.
void run_or_abort(const World& w, const ArchipelagoDirectory& dir, ArchipelagoRecord& record, gp::RunState& state,
                  const IslandRun& run) {
  try {
    run_islands(w, dir, record, state, run);
  } catch (const std::exception& e) {
    fmt::print(stderr, "evolve: island {}: {}; aborting the job (continue it with --resume {})\n", w.rank, e.what(),
               dir.dir());
    std::fflush(stderr);
    abort_job(2);
  }
}

}  // namespace

void evolve_islands(const Config& config, const IslandSettings& settings, std::vector<gp::Genome> seeds,
                    const std::string& out, const IslandRun& run) {
  const World w = world();
  ArchipelagoRecord record;
  record.islands = w.islands;
  record.settings = settings;
  std::optional<ArchipelagoDirectory> dir;
  std::optional<DirLock> lock;  // rank 0 writes the whole archipelago directory: its lock covers it
  std::string error;
  if (w.rank == 0) {
    try {
      lock.emplace(out);
      dir = ArchipelagoDirectory::create(out, config, record);
    } catch (const UserError& e) {
      error = e.what();
    }
  }
  agree_or_throw(error);
  if (w.rank != 0) dir.emplace(ArchipelagoDirectory::attach(out, config));
  gp::RunState state =
      gp::new_run(island_gp(config.gp, w.rank), std::move(seeds), gp::serpenoid_box(config.actuator.stop_deg));
  if (w.rank == 0 && !run.quiet)
    fmt::print(stderr,
               "evolve: starting {} islands in {}: population {} each, generations up to {}, seed {}, "
               "migration every {} generations of {} genomes ({}), {} threads per island\n",
               w.islands, out, config.gp.population, config.gp.generations, config.gp.seed, settings.migration_interval,
               settings.migrants, name(settings.topology), run.threads);
  run_or_abort(w, *dir, record, state, run);
}

void resume_islands(const std::string& path, const IslandRun& run) {
  const World w = world();
  ArchipelagoRecord record;
  std::optional<ArchipelagoDirectory> dir;
  gp::RunState state;
  std::optional<DirLock> lock;  // rank 0's, as for a new run; a directory that does not exist is not created
  std::string error;
  try {
    if (w.rank == 0 && std::filesystem::is_directory(path)) lock.emplace(path);
    dir = ArchipelagoDirectory::open(path, record);
    if (record.islands != w.islands)
      throw UserError(fmt::format("{}: the run has {} islands; resume it with mpirun -np {}", path, record.islands,
                                  record.islands));
    const std::string checkpoint = dir->checkpoint_path(w.rank, record.slot());
    gp::Checkpoint c = gp::read_checkpoint(checkpoint);
    if (to_toml(config_from_toml(c.config_toml, checkpoint)) !=
        to_toml(dir->config()))  // as values (run_directory.cpp)
      throw UserError(fmt::format("{}/config.toml: differs from the configuration saved in {}", path, checkpoint));
    if (c.state.history.size() != record.history.size())
      throw UserError(fmt::format("{}: holds generation {}, archipelago.json generation {}", checkpoint,
                                  c.state.history.size(), record.history.size()));
    state = std::move(c.state);
  } catch (const UserError& e) {
    error = e.what();
  }
  agree_or_throw(error);
  if (w.rank == 0) {
    // A job killed while replacing a file leaves its temporary behind; the files themselves are complete.
    remove_stale_temporaries(path);
    for (int r = 0; r < w.islands; ++r) remove_stale_temporaries(dir->island_dir(r));
    if (!run.quiet)
      fmt::print(stderr, "evolve: resuming {} islands in {} at generation {}\n", w.islands, path, state.generation);
  }
  run_or_abort(w, *dir, record, state, run);
}

}  // namespace snakebot::cluster
