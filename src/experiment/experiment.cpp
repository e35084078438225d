#include "experiment/experiment.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/files.h"
#include "core/preset.h"
#include "experiment/experiments.h"
#include "experiment/gait_source.h"
#include "experiment/summary.h"

namespace fs = std::filesystem;

namespace snakebot::experiment {
namespace {

bool evolving(const std::string& name) {
  return name == "sidewinding" || name == "forward" || name == "tunnel" || name == "head";
}

void check_options(const ExperimentOptions& o) {
  const auto& names = experiment_names();
  if (std::find(names.begin(), names.end(), o.name) == names.end())
    throw UserError(fmt::format("experiment {}: unknown experiment (known: {})", o.name, fmt::join(names, ", ")));
  if (o.runs && (o.name == "robustness" || o.name == "serpenoid"))
    throw UserError(fmt::format("experiment {}: --runs does not apply (it runs no evolution)", o.name));
  if (o.runs && *o.runs < 1) throw UserError(fmt::format("--runs {}: must be at least 1", *o.runs));
  if ((o.name == "robustness" || o.name == "adaptation") && o.from.empty())
    throw UserError(fmt::format("experiment {}: needs --from DIR, the directory of a sidewinding experiment "
                                "(or of genomes)",
                                o.name));
  if (!o.from.empty() && (o.name == "sidewinding" || o.name == "head" || o.name == "serpenoid"))
    throw UserError(fmt::format("experiment {}: --from does not apply", o.name));
  if (!o.from.empty()) gaits_from(o.from);  // a bad --from is refused before anything is written
  for (const auto& flag : o.scenario) {
    const bool owned = (o.name == "adaptation" && flag.path == "damage.spec") ||
                       (o.name == "robustness" && flag.path == "world.name") ||
                       (o.name != "sidewinding" && o.name != "serpenoid" && flag.path == "fitness.task") ||
                       (o.name == "tunnel" && flag.path == "world.name");
    if (owned)
      throw UserError(fmt::format("experiment {}: {} cannot be given, the experiment sets {} itself", o.name,
                                  flag.flag, flag.path));
  }
}

// The experiment's configuration: defaults < its preset (for an evolving one) < --config < --set < flags.
Config experiment_config(const ExperimentOptions& o) {
  std::vector<std::string> overrides;
  if (evolving(o.name)) overrides = preset_overrides(o.name);
  overrides.insert(overrides.end(), o.overrides.begin(), o.overrides.end());
  return load_config(o.config_files, overrides, o.scenario);
}

// DIR/experiment.json says what the directory holds; running the same experiment again continues it
// (finished runs are kept), anything else is refused.
void claim_directory(const ExperimentOptions& o, const Config& config) {
  nlohmann::ordered_json settings = {{"experiment", o.name},
                                     {"runs", o.runs ? nlohmann::json(*o.runs) : nlohmann::json()},
                                     {"seed", o.seed},
                                     {"from", o.from},
                                     {"world_seeds", o.world_seeds},
                                     {"grid_levels", o.grid_levels},
                                     {"config", to_toml(config)}};
  const std::string path = o.out + "/experiment.json";
  std::error_code ec;
  if (fs::exists(path)) {
    nlohmann::ordered_json saved;
    try {
      saved = nlohmann::ordered_json::parse(read_file(path));
    } catch (const nlohmann::json::exception&) {
      throw UserError(fmt::format("{}: not JSON; choose another --out", path));
    }
    if (saved != settings)
      throw UserError(fmt::format("{}: holds {} experiment with other settings; the same command continues it, "
                                  "anything else needs another --out",
                                  o.out, saved.value("experiment", std::string("an"))));
    return;
  }
  if (fs::exists(o.out) && !fs::is_empty(o.out, ec))
    throw UserError(fmt::format("--out {}: exists and is not an experiment directory; choose another --out", o.out));
  fs::create_directories(o.out, ec);
  if (ec) throw UserError(fmt::format("--out {}: cannot create: {}", o.out, ec.message()));
  write_file_atomically(path, settings.dump(2) + "\n");
}

}  // namespace

const std::vector<std::string>& experiment_names() {
  static const std::vector<std::string> names = {"sidewinding", "forward",    "tunnel",   "head",
                                                 "robustness",  "adaptation", "serpenoid"};
  return names;
}

void run_experiment(const ExperimentOptions& o) {
  check_options(o);
  const Config config = experiment_config(o);
  claim_directory(o, config);
  if (!o.quiet) fmt::print(stderr, "experiment {}: in {}\n", o.name, o.out);

  Summary summary(fmt::format("Experiment `{}`", o.name));
  if (evolving(o.name)) evolving_experiment(o, config, summary);
  else if (o.name == "robustness") robustness_experiment(o, config, summary);
  else if (o.name == "adaptation") adaptation_experiment(o, config, summary);
  else serpenoid_experiment(o, config, summary);

  summary.command(o.command_line);
  if (evolving(o.name)) summary.command(fmt::format("snakebot report {}/runs/run_01   # one run's report again", o.out));
  summary.paragraph("Everything here is computed from the files of this directory by the command under "
                    "\"Reproduce\"; the same command on a finished directory rewrites this summary, and on an "
                    "interrupted one continues the runs. docs/EXPERIMENTS.md says what each figure means.");
  summary.write(o.out);
}

}  // namespace snakebot::experiment
