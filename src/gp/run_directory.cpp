#include "gp/run_directory.h"

#include <fmt/format.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/error.h"
#include "core/files.h"
#include "gp/checkpoint.h"
#include "gp/genome_xml.h"
#include "gp/score_json.h"
#include "gp/seed_genomes.h"
#include "gp/selection.h"
#include "gp/serpenoid_genome.h"
#include "gp/termination.h"

namespace snakebot::gp {
namespace {

namespace fs = std::filesystem;

constexpr const char* kCheckpoint = "checkpoint.json";
constexpr const char* kConfig = "config.toml";
constexpr const char* kGenerations = "generations";

GenomeMeta meta(const Config& config, int generation, const Score& r) {
  return {{"seed", fmt::format("{}", config.gp.seed)},
          {"generation", fmt::format("{}", generation)},
          {"fitness", fmt::format("{}", r.fitness)},
          {"valid", r.trial.valid ? "true" : "false"},
          {"heading_deg", fmt::format("{}", r.trial.heading_deg)}};
}

// SNAKEBOT_TEST_KILL_BEFORE_CHECKPOINT=G ends the process (SIGKILL) at the worst moment for a resume:
// generation G's outputs written, its checkpoint not yet (tests/cli/cmd_evolve_test.cpp). The island run
// has the same hook before its commit (cluster/archipelago.cpp).
void kill_before_checkpoint_if_requested(int generation) {
  const char* v = std::getenv("SNAKEBOT_TEST_KILL_BEFORE_CHECKPOINT");
  if (v != nullptr && std::to_string(generation) == v) std::raise(SIGKILL);
}

}  // namespace

RunDirectory::RunDirectory(std::string dir, Config config, std::shared_ptr<const DirLock> lock)
    : dir_(std::move(dir)), config_(std::move(config)), lock_(std::move(lock)) {}

RunDirectory RunDirectory::create(const std::string& dir, const Config& config) {
  RunDirectory run(dir, config, std::make_shared<const DirLock>(dir));  // before anything is looked at or written
  if (fs::exists(run.path(kCheckpoint)))
    throw UserError(
        fmt::format("{}: already holds a run (checkpoint.json); continue it with --resume {} or "
                    "choose another --out",
                    dir, dir));
  std::error_code ec;
  fs::create_directories(run.path(kGenerations), ec);
  if (ec) throw UserError(fmt::format("{}: cannot create: {}", run.path(kGenerations), ec.message()));
  write_file_atomically(run.path(kConfig), to_toml(config));
  return run;
}

RunDirectory RunDirectory::start(const std::string& dir, const Config& config, const std::string& seed_genomes,
                                 RunState& state) {
  std::vector<Genome> seeds;
  if (!seed_genomes.empty()) seeds = load_seed_genomes(seed_genomes, config.gp);
  RunDirectory run = create(dir, config);
  state = new_run(config.gp, std::move(seeds), serpenoid_box(config.actuator.stop_deg));
  return run;
}

RunDirectory RunDirectory::resume(const std::string& dir, RunState& state) {
  const std::string checkpoint_path = dir + "/" + kCheckpoint;
  // Locked before anything is read or removed; a directory that does not exist is not created.
  std::shared_ptr<const DirLock> lock;
  if (fs::is_directory(dir)) lock = std::make_shared<const DirLock>(dir);
  if (!fs::exists(checkpoint_path))
    throw UserError(
        fmt::format("{}: no checkpoint.json, nothing to resume (a run writes it after its first "
                    "generation)",
                    dir));
  Checkpoint c = read_checkpoint(checkpoint_path);
  Config config = load_recorded_config(dir + "/" + kConfig);
  // Compared as values: a checkpoint written before a config key existed reads that key's default, so a
  // run (a campaign's) continues across versions that only add options.
  if (to_toml(config) != to_toml(config_from_toml(c.config_toml, checkpoint_path)))
    throw UserError(
        fmt::format("{}/{}: differs from the configuration saved in {}; a run resumes with its own "
                    "configuration",
                    dir, kConfig, checkpoint_path));
  if (c.state.stopped)
    throw UserError(fmt::format("{}: the run already finished at generation {} ({}); nothing to resume", dir,
                                c.state.generation, describe(*c.state.stopped, config.gp)));
  // A run killed while replacing a file leaves its temporary behind; the files themselves are complete.
  remove_stale_temporaries(dir);
  remove_stale_temporaries(dir + "/" + kGenerations);
  state = std::move(c.state);
  return RunDirectory(dir, std::move(config), std::move(lock));
}

void RunDirectory::record(const RunState& state, std::span<const Individual> evaluated) const {
  const GenerationStats& row = state.history.back();
  const Individual& gen_best = evaluated[ranking(evaluated).front()];
  write_genome_file(path(fmt::format("{}/gen_{:03d}_best.xml", kGenerations, row.generation)), gen_best.genome,
                    meta(config_, row.generation, gen_best.result));
  write_file_atomically(path("history.csv"), history_csv(state.history));
  write_genome_file(path("best.xml"), state.best->genome, meta(config_, state.best_generation, state.best->result));
  nlohmann::ordered_json best = to_json(state.best->result);
  best["genome"] = "best.xml";
  best["generation"] = state.best_generation;
  write_file_atomically(path("best.json"), best.dump(2) + "\n");
  kill_before_checkpoint_if_requested(row.generation);
  write_checkpoint(path(kCheckpoint), to_toml(config_), state);
  if (state.stopped) write_stopped_record(dir_, describe(*state.stopped, config_.gp), row.generation);
}

void write_stopped_record(const std::string& dir, const std::string& stop, int generation) {
  const nlohmann::ordered_json j = {{"stop", stop}, {"generation", generation}};
  write_file_atomically(dir + "/" + kStoppedRecord, j.dump(2) + "\n");
}

std::optional<std::string> read_stopped_record(const std::string& dir) {
  const std::string path = dir + "/" + kStoppedRecord;
  const std::optional<std::string> text = try_read_file(path);
  if (!text) return std::nullopt;
  try {
    return nlohmann::json::parse(*text).at("stop").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw UserError(fmt::format("{}: not a stopped record: {}", path, e.what()));
  }
}

}  // namespace snakebot::gp
