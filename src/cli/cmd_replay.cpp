// snakebot replay GENOME.xml [--world NAME] [--damage LIST] [--task NAME] --out DIR: records one trial
// (the trial `eval` scores, with the same options) and writes its recording, the seed's figures and a
// self-contained report.html with a 3D replay (docs/REPORT.md).
#include <fmt/format.h>

#include <memory>

#include "cli/commands.h"
#include "cli/config_options.h"
#include "cli/scenario_options.h"
#include "report/replay_directory.h"

namespace snakebot::cli {
namespace {

struct ReplayOptions {
  std::string genome;
  std::string out;
  ConfigOptions config;
  ScenarioOptions scenario;
};

void run_replay(const ReplayOptions& o) {
  const Config config = load_config(o.config.files, o.config.overrides, o.scenario.values());
  const report::Recording r = report::replay_genome_file(config, o.genome, o.out);
  fmt::print(
      "{}: wrote {}/report.html, recording.json and the gait figures ({} frames; fitness {:.2f}, heading {:.1f} "
      "deg{})\n",
      o.genome, o.out, r.frames.size(), r.result.value("fitness", 0.0), r.result.value("heading_deg", 0.0),
      r.result.value("valid", false) ? "" : ", INVALID");
}

}  // namespace

void add_replay_command(CLI::App& app) {
  auto opts = std::make_shared<ReplayOptions>();
  CLI::App* cmd = app.add_subcommand("replay", "Record one trial of a genome: figures and a 3D replay page");
  cmd->add_option("genome", opts->genome, "Genome XML file")->required();
  cmd->add_option("--out", opts->out, "Output directory (created, or its files replaced)")->required();
  opts->config.add_to(*cmd);
  opts->scenario.add_to(*cmd);
  cmd->callback([opts] { run_replay(*opts); });
}

}  // namespace snakebot::cli
