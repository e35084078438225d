// snakebot eval GENOME.xml: one trial of seed Fig. 2, printed as a line or as JSON (the fields of README's
// "Using it"; the same object as best.json, docs/GP.md, and a recording's result, docs/RECORDING.md).
#include <fmt/format.h>

#include <memory>
#include <optional>

#include "cli/commands.h"
#include "cli/config_options.h"
#include "cli/scenario_options.h"
#include "gp/genome_xml.h"
#include "gp/score_json.h"
#include "report/gait_measures.h"
#include "report/gait_shape.h"
#include "report/recording.h"
#include "tasks/evaluate.h"
#include "tasks/task.h"

namespace snakebot::cli {
namespace {

struct EvalOptions {
  std::string genome;
  bool json = false;
  bool loop = false;   // --loop: also the central segment's loop around the centre of mass (seed Fig. 4a)
  bool shape = false;  // --shape: also the gait's shape and contacts (report/gait_shape.h)
  ConfigOptions config;
  ScenarioOptions scenario;
};

// The task's own figures after the plain ones, e.g. "  tunnel_inside_velocity 0.412".
std::string extras(const gp::Score& r) {
  std::string out;
  for (const auto& [name, value] : r.extra) out += fmt::format("  {} {:.3f}", name, value);
  return out;
}

void run_eval(const EvalOptions& o) {
  Config config = load_config(o.config.files, o.config.overrides, o.scenario.values());
  gp::Genome genome = gp::read_genome_file(o.genome);
  std::optional<report::Recorder> recorder;  // with --loop: the trial recorded, as `replay` records it
  if (o.loop || o.shape) recorder.emplace(config, o.genome);
  const gp::Score r = tasks::scored_trial(config, genome, recorder ? &*recorder : nullptr);
  std::optional<report::LoopShape> loop;
  std::optional<report::GaitShape> shape;
  if (recorder) {
    const report::Recording recording = recorder->finish(r);
    if (o.loop) loop = report::central_segment_loop(recording, config.fitness.measure_from);
    if (o.shape) shape = report::gait_shape(recording, config.fitness.measure_from);
  }
  if (o.json) {
    nlohmann::ordered_json j = to_json(r);
    j["genome"] = o.genome;
    if (loop)
      j["cs_loop"] = {
          {"up_diameters", loop->up_diameters}, {"along_diameters", loop->along_diameters}, {"ratio", loop->ratio}};
    if (shape)
      j["shape"] = {{"class", shape->name()},
                    {"body", report::shape_name(shape->shape)},
                    {"contacts", report::contact_mode_name(shape->contacts)},
                    {"bend_rad", shape->bend_rad},
                    {"twist_rad", shape->twist_rad},
                    {"reversals", shape->reversals},
                    {"contact_share", shape->contact_share},
                    {"static_share", shape->static_share},
                    {"rolling_share", shape->rolling_share},
                    {"sliding_share", shape->sliding_share},
                    {"track_angle_deg", shape->track_angle_deg}};
    fmt::print("{}\n", j.dump(2));
    return;
  }
  // Which part of the trial each figure covers: the fitness the task's measured part, the rest the whole trial.
  fmt::print("{}: fitness {:.2f} ({})  distance {:.3f}  velocity {:.3f}/s (whole trial)  heading {:.1f} deg  {}{}{}\n",
             o.genome, r.fitness, tasks::fitness_scope(config), r.trial.distance, r.trial.velocity, r.trial.heading_deg,
             r.trial.valid ? "valid" : "INVALID",
             r.trial.flags.empty() ? "" : fmt::format(" [{}]", fmt::join(r.trial.flags, ", ")), extras(r));
  if (loop)
    fmt::print("  central segment's loop (second part of the trial): up {:.2f} d, along {:.2f} d, up/along {:.3f}\n",
               loop->up_diameters, loop->along_diameters, loop->ratio);
  if (shape)
    fmt::print(
        "  shape (second part of the trial): {}; bend {:.2f} rad, twist {:.2f} rad, {:g} reversals; contacts "
        "{:.0f} % of segments, static {:.0f} % / rolling {:.0f} % / sliding {:.0f} %; tracks {:.0f} deg to the "
        "travel\n",
        shape->name(), shape->bend_rad, shape->twist_rad, shape->reversals, 100 * shape->contact_share,
        100 * shape->static_share, 100 * shape->rolling_share, 100 * shape->sliding_share, shape->track_angle_deg);
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto opts = std::make_shared<EvalOptions>();
  CLI::App* cmd = app.add_subcommand("eval", "Run one trial of a genome and print its fitness");
  cmd->add_option("genome", opts->genome, "Genome XML file")->required();
  cmd->add_flag("--json", opts->json, "Print the result as one JSON object");
  cmd->add_flag("--loop", opts->loop,
                "Also measure the central segment's loop around the centre of mass (seed Fig. 4a; JSON: cs_loop)");
  cmd->add_flag("--shape", opts->shape,
                "Also measure the gait's shape (straight, arc, helix, wave), its contacts (static, rolling, sliding) "
                "and the tracks' angle to the travel (JSON: shape)");
  opts->config.add_to(*cmd);
  opts->scenario.add_to(*cmd);
  cmd->callback([opts] { run_eval(*opts); });
}

}  // namespace snakebot::cli
