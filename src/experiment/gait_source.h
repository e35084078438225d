#pragma once
// The healthy gaits the robustness and adaptation experiments start from (`--from DIR`): the best-of-run
// genomes of a sidewinding experiment (DIR/runs/run_*/best.xml, each with its run's config.toml), of one
// run directory (DIR/best.xml), or every *.xml of a directory of genomes (e.g. genomes/).
#include <optional>
#include <string>
#include <vector>

#include "core/config.h"

namespace snakebot::experiment {

struct Gait {
  std::string name;  // "run_03", or the file's stem
  std::string genome_path;
  std::optional<std::string> config;  // the run's config.toml, when the gait comes from a run
};

// Throws snakebot::UserError when DIR is missing or holds none of the above.
std::vector<Gait> gaits_from(const std::string& dir);

// The configuration a gait is scored under: defaults < its run's config.toml (when it has one) <
// `config_files` (--config) < `overrides` (--set, then what the experiment sets itself).
Config gait_config(const Gait& gait, const std::vector<std::string>& config_files,
                   const std::vector<std::string>& overrides);

}  // namespace snakebot::experiment
