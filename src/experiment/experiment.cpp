#include "experiment/experiment.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/dir_lock.h"
#include "core/error.h"
#include "core/files.h"
#include "core/maximize.h"
#include "core/preset.h"
#include "experiment/experiments.h"
#include "experiment/gait_source.h"
#include "experiment/runs.h"
#include "experiment/sections.h"
#include "experiment/summary.h"
#include "gp/genome.h"
#include "gp/genome_xml.h"

namespace fs = std::filesystem;

namespace snakebot::experiment {
namespace {

// --search and the optimizer's flags: only the serpenoid takes them, and the optimizer's only with an optimizer.
void check_search(const Experiment& e, const ExperimentOptions& o) {
  const auto& modes = search_modes();
  if (std::find(modes.begin(), modes.end(), o.search) == modes.end())
    throw UserError(fmt::format("--search {}: unknown search (known: {})", o.search, fmt::join(modes, ", ")));
  if (!e.takes_search && o.search != "grid")
    throw UserError(fmt::format("experiment {}: --search does not apply (serpenoid only)", o.name));
  const bool optimizer = runs_optimizer(o);
  const auto refuse_unless_optimizer = [&](bool given, const char* flag) {
    if (given && !optimizer)
      throw UserError(fmt::format("experiment {}: {} applies to --search optimizer or both", o.name, flag));
  };
  refuse_unless_optimizer(o.trials.has_value(), "--trials");
  refuse_unless_optimizer(o.optimizer_seeds.has_value(), "--optimizer-seeds");
  refuse_unless_optimizer(o.algorithm.has_value(), "--algorithm");
  if (o.trials && *o.trials < 1) throw UserError(fmt::format("--trials {}: must be at least 1", *o.trials));
  if (o.optimizer_seeds && (*o.optimizer_seeds < 1 || *o.optimizer_seeds > 1000))
    throw UserError(fmt::format("--optimizer-seeds {}: must be 1 .. 1000", *o.optimizer_seeds));
  if (o.algorithm) global_algorithm_named(*o.algorithm);
}

void check_options(const Experiment& e, const ExperimentOptions& o) {
  if (o.summarize_only && o.name != "paper")
    throw UserError(fmt::format("experiment {}: --summarize-only applies to paper only", o.name));
  if (o.summarize_only && !fs::exists(o.out + "/experiment.json"))
    throw UserError(fmt::format("--out {}: no paper campaign there (no experiment.json) to summarize", o.out));
  if (o.runs && !e.takes_runs)
    throw UserError(fmt::format("experiment {}: --runs does not apply (it runs no evolution)", o.name));
  if (o.runs && *o.runs < 1) throw UserError(fmt::format("--runs {}: must be at least 1", *o.runs));
  if (e.from == FromDir::Required && o.from.empty())
    throw UserError(
        fmt::format("experiment {}: needs --from DIR, the directory of a sidewinding experiment "
                    "(or of genomes)",
                    o.name));
  if (!o.from.empty() && e.from == FromDir::Refused)
    throw UserError(fmt::format("experiment {}: --from does not apply", o.name));
  if (!o.from.empty()) gaits_from(o.from);  // a bad --from is refused before anything is written
  check_search(e, o);
  for (const auto& set : o.overrides)
    for (const auto& key : e.owned_sets)
      if (set.rfind(key + "=", 0) == 0)
        throw UserError(fmt::format("experiment {}: --set {}: the experiment sets {} itself", o.name, set, key));
  for (const auto& flag : o.scenario) {
    if (std::find(e.owned_keys.begin(), e.owned_keys.end(), flag.path) != e.owned_keys.end())
      throw UserError(fmt::format("experiment {}: {} cannot be given, the experiment sets {} itself", o.name, flag.flag,
                                  flag.path));
  }
}

// The experiment's configuration: defaults < its preset (for an evolving one) < --config < --set < flags.
Config experiment_config(const Experiment& e, const ExperimentOptions& o) {
  std::vector<std::string> overrides;
  if (e.evolves) overrides = preset_overrides(o.name);
  overrides.insert(overrides.end(), o.overrides.begin(), o.overrides.end());
  return load_config(o.config_files, overrides, o.scenario);
}

const char* const kCompleteFile = "complete.json";

// Whether every entry of `dir` is one of `adopts` or the lock file (core/dir_lock.h), which says nothing
// about what a directory holds; an empty directory does.
bool holds_only(const std::string& dir, const std::vector<std::string>& adopts) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (!is_lock_file(name) && std::find(adopts.begin(), adopts.end(), name) == adopts.end()) return false;
  }
  return !ec;
}

// An existing --out that is neither this kind of experiment's directory nor one it adopts is refused.
void refuse_foreign(const ExperimentOptions& o, const std::vector<std::string>& adopts) {
  if (fs::exists(o.out + "/experiment.json") || !fs::exists(o.out) || holds_only(o.out, adopts)) return;
  throw UserError(fmt::format("--out {}: exists and is not an experiment directory; choose another --out", o.out));
}

// DIR/experiment.json says what the directory holds; running the same experiment again continues it
// (finished runs are kept), anything else is refused.
void claim_directory(const ExperimentOptions& o, const Config& config, const std::vector<std::string>& adopts) {
  nlohmann::ordered_json settings = {{"experiment", o.name},
                                     {"runs", o.runs ? nlohmann::json(*o.runs) : nlohmann::json()},
                                     {"seed", o.seed},
                                     {"from", o.from},
                                     {"world_seeds", o.world_seeds},
                                     {"grid_levels", o.grid_levels},
                                     {"config", to_toml(config)}};
  // Only a directory of the optimizer has its settings, so that every other directory's experiment.json
  // (the campaign's in results/full/ among them) reads as it did before the optimizer existed.
  if (runs_optimizer(o)) {
    const auto or_null = [](const auto& v) { return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(); };
    settings["search"] = o.search;
    settings["trials"] = or_null(o.trials);
    settings["optimizer_seeds"] = or_null(o.optimizer_seeds);
    settings["algorithm"] = or_null(o.algorithm);
  }
  const std::string path = o.out + "/experiment.json";
  std::error_code ec;
  if (fs::exists(path)) {
    nlohmann::ordered_json saved;
    try {
      saved = nlohmann::ordered_json::parse(read_file(path));
    } catch (const nlohmann::json::exception&) {
      throw UserError(fmt::format("{}: not JSON; choose another --out", path));
    }
    // The configuration is compared as values, not as text: keys added since the directory was made read
    // their defaults, so a campaign continues across versions that only add options.
    bool same_config = false;
    if (saved.contains("config") && saved["config"].is_string()) {
      same_config = to_toml(config_from_toml(saved["config"].get<std::string>(), path)) == to_toml(config);
      saved["config"] = settings["config"];
    }
    // More runs of the same experiment continue it: its finished runs are kept and the new ones added (the
    // seed's ten runs of forward and tunnel after a campaign's four); the section is then no longer complete.
    nlohmann::ordered_json fewer = settings;
    fewer["runs"] = saved.value("runs", nlohmann::ordered_json());
    const bool grows = same_config && saved != settings && saved == fewer && saved["runs"].is_number_integer() &&
                       settings["runs"].is_number_integer() && saved["runs"].get<int>() < settings["runs"].get<int>();
    if (grows) {
      if (!o.quiet)
        fmt::print(stderr, "experiment {}: {} runs instead of {}; the finished runs are kept\n", o.name,
                   settings["runs"].get<int>(), saved["runs"].get<int>());
      fs::remove(fs::path(o.out) / kCompleteFile, ec);
      write_file_atomically(path, settings.dump(2) + "\n");
      return;
    }
    if (!same_config || saved != settings)
      throw UserError(
          fmt::format("{}: holds {} experiment with other settings; the same command continues it, "
                      "anything else needs another --out",
                      o.out, saved.value("experiment", std::string("an"))));
    return;
  }
  refuse_foreign(o, adopts);
  fs::create_directories(o.out, ec);
  if (ec) throw UserError(fmt::format("--out {}: cannot create: {}", o.out, ec.message()));
  write_file_atomically(path, settings.dump(2) + "\n");
}

// What the result of a completed experiment depends on beyond its settings (which claim_directory holds to)
// and its own finished runs: the genome of every gait it reads from --from, by name. The gaits' run
// configurations belong to finished runs, which cannot change without their genomes.
nlohmann::ordered_json section_inputs(const ExperimentOptions& o) {
  nlohmann::ordered_json gaits = nlohmann::ordered_json::object();
  if (!o.from.empty())
    for (const Gait& g : gaits_from(o.from)) gaits[g.name] = gp::canonical(gp::read_genome_file(g.genome_path));
  return {{"gaits", gaits}};
}

// Whether DIR holds the finished result of this experiment on these inputs: its summary, and the inputs it
// was computed on (written after the summary, so a killed computation leaves no such record).
bool complete_on(const ExperimentOptions& o, const nlohmann::ordered_json& inputs) {
  const fs::path dir(o.out);
  if (!fs::exists(dir / "summary.json") || !fs::exists(dir / kCompleteFile)) return false;
  try {
    return nlohmann::ordered_json::parse(read_file((dir / kCompleteFile).string())) == inputs;
  } catch (const nlohmann::json::exception&) {
    return false;  // unreadable: computed again, and the record rewritten
  }
}

// What a paper directory holds besides its own files: a directory per section (experiment/sections.h) and its
// page, so that a campaign started section by section is adopted.
std::vector<std::string> paper_entries() {
  std::vector<std::string> entries;
  for (const Section& s : paper_sections()) entries.push_back(s.name);
  entries.push_back("paper.html");
  return entries;
}

}  // namespace

const std::vector<Experiment>& experiments() {
  // The task, world and damage an experiment is about are its own (tunnel's world is its preset's).
  using enum FromDir;
  // A table in columns, kept as written:
  // clang-format off
  static const std::vector<Experiment> all = {
      // name          evolves takes_runs from      owned_keys                       world_seeds grid_levels search run, adopts, owned_sets
      {"sidewinding",  true,   true,      Refused,  {},                              false,      true,       false, sidewinding_experiment, {}, {}},
      {"forward",      true,   true,      Optional, {"fitness.task"},                false,      false,      false, forward_experiment, {}, {}},
      {"tunnel",       true,   true,      Optional, {"fitness.task", "world.name"},  false,      false,      false, tunnel_experiment, {}, {}},
      {"head",         true,   true,      Refused,  {"fitness.task"},                false,      false,      false, head_experiment, {}, {}},
      {"robustness",   false,  false,     Required, {"fitness.task", "world.name"},  true,       false,      false, robustness_experiment, {}, {}},
      {"adaptation",   false,  true,      Required, {"fitness.task", "damage.spec"}, false,      false,      false, adaptation_experiment, {}, {}},
      {"serpenoid",    false,  false,     Refused,  {},                              false,      true,       true,  serpenoid_experiment, {}, {}},
      {"transfer",     false,  false,     Required, {},                              false,      false,      false, transfer_experiment, {},
       {"physics.engine"}},
      {"paper",        false,  false,     Refused,  {"fitness.task", "world.name", "damage.spec"},
                                                                                      true,       true,       false, paper_experiment,
       paper_entries(), {}},
  };
  // clang-format on
  return all;
}

const std::vector<std::string>& experiment_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Experiment& e : experiments()) n.push_back(e.name);
    return n;
  }();
  return names;
}

const Experiment& experiment_named(const std::string& name) {
  for (const Experiment& e : experiments())
    if (e.name == name) return e;
  throw UserError(
      fmt::format("experiment {}: unknown experiment (known: {})", name, fmt::join(experiment_names(), ", ")));
}

const std::vector<std::string>& search_modes() {
  static const std::vector<std::string> modes = {"grid", "optimizer", "both"};
  return modes;
}

bool runs_optimizer(const ExperimentOptions& o) { return o.search == "optimizer" || o.search == "both"; }

std::string experiment_title(const ExperimentOptions& o) { return fmt::format("Experiment `{}`", o.name); }

void finish_summary(Summary& summary, const ExperimentOptions& o) {
  summary.command(o.command_line);
  if (experiment_named(o.name).evolves)
    summary.command(fmt::format("snakebot report {}/runs/run_01   # one run's report again", o.out));
  summary.paragraph(
      "Everything here is computed from the files of this directory by the command under "
      "\"Reproduce\"; the same command on a finished directory rewrites this summary, and on an "
      "interrupted one continues the runs. docs/EXPERIMENTS.md says what each figure means.");
}

void run_experiment(const ExperimentOptions& o) {
  const Experiment& e = experiment_named(o.name);
  check_options(e, o);
  const Config config = experiment_config(e, o);
  // One writer per directory (core/dir_lock.h): held until the summary is written. A foreign directory is
  // refused before the lock would put its file there. A section of `paper` locks its own directory inside
  // the paper's, and each GP run its run directory.
  refuse_foreign(o, e.adopts);
  const DirLock lock(o.out);
  claim_directory(o, config, e.adopts);
  if (!o.quiet) fmt::print(stderr, "experiment {}: in {}\n", o.name, o.out);
  // A section with runs is complete once all of them finished (its summary is written only then, and a
  // finished run never changes); one computed whole, once its summary is written. Either is kept as it is
  // while its settings and the gaits it reads are the same.
  std::optional<nlohmann::ordered_json> inputs;
  if (o.keep_complete) {
    inputs = section_inputs(o);
    if (complete_on(o, *inputs)) {
      if (!o.quiet) fmt::print(stderr, "experiment {}: complete on the same gaits and settings; kept\n", o.name);
      write_missing_run_reports(o.out);  // the replays its page links to, not kept in git
      return;
    }
  }

  Summary summary(experiment_title(o));
  e.run(o, config, summary);
  finish_summary(summary, o);
  summary.write(o.out);
  if (inputs) write_file_atomically((fs::path(o.out) / kCompleteFile).string(), inputs->dump(2) + "\n");
}

}  // namespace snakebot::experiment
