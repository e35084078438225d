#include "experiment/runs.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/dir_lock.h"
#include "core/error.h"
#include "core/files.h"
#include "experiment/evolve_run.h"
#include "gp/checkpoint.h"
#include "gp/genome_xml.h"
#include "gp/run_directory.h"
#include "gp/termination.h"
#include "report/gait_measures.h"
#include "report/history_csv.h"
#include "report/record_trial.h"
#include "report/run_report.h"
#include "tasks/evaluate.h"
#include "tasks/joint_spread.h"

namespace fs = std::filesystem;

namespace snakebot::experiment {
namespace {

nlohmann::json read_json(const std::string& path) {
  const std::optional<std::string> text = try_read_file(path);
  if (!text) throw UserError(fmt::format("{}: cannot read", path));
  try {
    return nlohmann::json::parse(*text);
  } catch (const nlohmann::json::exception& e) {
    throw UserError(fmt::format("{}: not JSON: {}", path, e.what()));
  }
}

void write_report_if_missing(const std::string& dir) {
  if (!fs::exists(dir + "/report.html")) report::write_run_report(dir);
}

// A run with a stopped record, or whose checkpoint says a termination rule fired (then the record is
// written now: a run finished by an older version, or killed between the two). If it was stopped while
// writing its report, or its report is not kept (a campaign in git), the report is written now.
bool finished(const std::string& dir) {
  if (!fs::is_directory(dir)) return false;
  const DirLock lock(dir);  // what follows may write into the run (core/dir_lock.h)
  if (!gp::read_stopped_record(dir)) {
    const std::string checkpoint = dir + "/checkpoint.json";
    if (!fs::exists(checkpoint)) return false;
    const gp::Checkpoint c = gp::read_checkpoint(checkpoint);
    if (!c.state.stopped) return false;
    gp::write_stopped_record(dir, gp::describe(*c.state.stopped, load_recorded_config(dir + "/config.toml").gp),
                             c.state.history.back().generation);
  }
  write_report_if_missing(dir);
  return true;
}

}  // namespace

std::vector<std::string> finished_run_dirs(const std::string& dir) {
  std::vector<fs::path> runs;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.path().filename() == gp::kStoppedRecord) runs.push_back(entry.path().parent_path());
  std::sort(runs.begin(), runs.end());  // the same order on every file system
  return {runs.begin(), runs.end()};
}

void write_missing_run_reports(const std::string& dir) {
  for (const std::string& run : finished_run_dirs(dir)) write_report_if_missing(run);
}

std::string run_dir(const std::string& base, int index) { return fmt::format("{}/run_{:02d}", base, index + 1); }

Config fine_step_config(const Config& config) {
  Config fine = config;
  fine.physics.substeps = std::max(kFineSubsteps, 4 * config.physics.substeps);
  fine.fitness.confirm_finer = 0;  // this trial alone
  return fine;
}

double fine_step_fitness(const Config& config, const std::string& genome_path) {
  return tasks::scored_trial(fine_step_config(config), gp::read_genome_file(genome_path)).fitness;
}

Config guarded_config(const Config& config) {
  const Config defaults = load_config();
  Config guarded = config;
  guarded.fitness.measure_from = defaults.fitness.measure_from;
  guarded.fitness.confirm_finer = defaults.fitness.confirm_finer;
  guarded.validity = defaults.validity;
  return guarded;
}

double joint_spread(const Config& config, const std::string& genome_path) {
  return tasks::commanded_joint_spread(config, gp::read_genome_file(genome_path));
}

RunRecord read_run(const std::string& dir) {
  RunRecord r;
  r.dir = dir;
  const Config config = load_recorded_config(dir + "/config.toml");
  r.seed = config.gp.seed;
  try {
    const nlohmann::json best = read_json(dir + "/best.json");
    r.best = best.at("fitness").get<double>();
    r.best_generation = best.at("generation").get<int>();
    r.heading_deg = best.at("heading_deg").get<double>();
    r.valid = best.at("valid").get<bool>();
    r.distance = best.at("distance").get<double>();
    r.velocity = best.value("velocity", 0.0);
    for (const auto& [key, value] : best.at("extra").items()) r.extra[key] = value.get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw UserError(fmt::format("{}/best.json: {}", dir, e.what()));
  }
  const report::History history = report::read_history_csv(dir + "/history.csv");
  r.best_per_generation = history.numbers("best");
  r.generations = static_cast<int>(r.best_per_generation.size());
  for (double t : history.numbers("seconds")) r.seconds += t;
  if (const std::optional<std::string> stop = gp::read_stopped_record(dir)) {
    r.stop = *stop;
  } else {
    const gp::Checkpoint checkpoint = gp::read_checkpoint(dir + "/checkpoint.json");
    r.stop = checkpoint.state.stopped ? gp::describe(*checkpoint.state.stopped, config.gp) : "not finished";
  }
  return r;
}

RunRecord read_and_recheck_run(const std::string& dir) {
  RunRecord r = read_run(dir);
  const Config config = load_recorded_config(dir + "/config.toml");
  r.fine_step_fitness = fine_step_fitness(config, dir + "/best.xml");
  r.guarded = tasks::scored_trial(guarded_config(config), gp::read_genome_file(dir + "/best.xml"));
  r.joint_spread_rad = joint_spread(config, dir + "/best.xml");
  const report::Recording recording =
      report::record_trial(config, gp::read_genome_file(dir + "/best.xml"), dir + "/best.xml");
  r.cs_loop = report::central_segment_loop(recording, config.fitness.measure_from);
  r.shape = report::gait_shape(recording, config.fitness.measure_from);
  return r;
}

std::vector<RunRecord> run_series(const RunSeries& series, const ExperimentOptions& options) {
  std::vector<RunRecord> records;
  for (int i = 0; i < series.count; ++i) {
    const std::string dir = run_dir(series.base, i);
    Config run_config = series.config;
    run_config.gp.seed = options.seed + i;
    const std::string run_label = fmt::format("{}run {}/{} ", series.label, i + 1, series.count);
    if (!finished(dir)) {
      gp::RunState state;
      const gp::RunDirectory run = fs::exists(dir + "/checkpoint.json")
                                       ? gp::RunDirectory::resume(dir, state)
                                       : gp::RunDirectory::start(dir, run_config, series.seed_genomes, state);
      if (to_toml(run.config()) != to_toml(run_config))
        throw UserError(fmt::format("{}: holds a run of another configuration; choose another --out", dir));
      if (!options.quiet) fmt::print(stderr, "experiment: {}in {}\n", run_label, dir);
      if (!evolve(run, state,
                  {.threads = options.threads,
                   .quiet = options.quiet,
                   .label = run_label,
                   .stop_requested = options.stop_requested,
                   .evaluator = options.evaluator ? options.evaluator : EvaluatorFactory(tasks::genome_evaluator)}))
        throw Interrupted{};
    }
    records.push_back(read_and_recheck_run(dir));
  }
  return records;
}

}  // namespace snakebot::experiment
