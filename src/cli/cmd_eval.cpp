// snakebot eval GENOME.xml: one trial of seed Fig. 2, printed as a line or as JSON (DESIGN.md contract).
#include <fmt/format.h>

#include <memory>

#include "cli/commands.h"
#include "cli/config_options.h"
#include "cli/result_json.h"
#include "gp/genome_xml.h"
#include "tasks/evaluate.h"

namespace snakebot::cli {
namespace {

struct EvalOptions {
  std::string genome;
  bool json = false;
  ConfigOptions config;
};

void run_eval(const EvalOptions& o) {
  Config config = o.config.load();
  gp::Genome genome = gp::read_genome_file(o.genome);
  sim::TrialResult r = tasks::evaluate(config, genome);
  if (o.json) {
    nlohmann::ordered_json j = to_json(r);
    j["genome"] = o.genome;
    fmt::print("{}\n", j.dump(2));
    return;
  }
  fmt::print("{}: fitness {:.2f}  distance {:.3f}  velocity {:.3f}/s  heading {:.1f} deg  {}{}\n", o.genome,
             r.fitness, r.distance, r.velocity, r.heading_deg, r.valid ? "valid" : "INVALID",
             r.flags.empty() ? "" : fmt::format(" [{}]", fmt::join(r.flags, ", ")));
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto opts = std::make_shared<EvalOptions>();
  CLI::App* cmd = app.add_subcommand("eval", "Run one trial of a genome and print its fitness");
  cmd->add_option("genome", opts->genome, "Genome XML file")->required();
  cmd->add_flag("--json", opts->json, "Print the result as one JSON object");
  opts->config.add_to(*cmd);
  cmd->callback([opts] { run_eval(*opts); });
}

}  // namespace snakebot::cli
