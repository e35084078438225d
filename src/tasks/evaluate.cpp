#include "tasks/evaluate.h"

#include <algorithm>
#include <functional>

#include "core/damage_spec.h"
#include "gp/genome_controller.h"
#include "sim/worlds/layout.h"
#include "tasks/joint_spread.h"
#include "tasks/task.h"

namespace snakebot::tasks {
namespace {

// Shows every frame to the task and to the caller's sink, if any.
class Tee : public sim::FrameSink {
 public:
  Tee(Task& task, sim::FrameSink* sink) : task_(task), sink_(sink) {}
  void obstacles(const std::vector<sim::Obstacle>& all) override {
    task_.obstacles(all);
    if (sink_) sink_->obstacles(all);
  }
  void frame(const sim::Frame& f) override {
    task_.frame(f);
    if (sink_) sink_->frame(f);
  }

 private:
  Task& task_;
  sim::FrameSink* sink_;
};

// The worlds whose obstacles can lift the body or let it fall (docs/WORLDS.md).
bool launch_judged_on_flat(const Config& config) {
  return config.validity.launch_world == LaunchWorld::Flat && sim::is_obstacle_world(config.world.name);
}

// A body with limp damaged joints whose launches count only if its controller causes them
// (validity.launch_damage = "controller").
bool launch_judged_by_cause(const Config& config) {
  return config.validity.launch_damage == LaunchDamage::Controller && config.damage.mode == DamageMode::Limp &&
         !damaged_joints(config.damage.spec, config.body.segments - 1).empty();
}

// Called with the trial's result before anything else runs the controller again.
using AfterTrial = std::function<void(sim::TrialResult&)>;

// Makes `result` invalid with the flags of the trial that judged it, each prefixed "PREFIX:".
void judged_by(sim::TrialResult& result, const sim::TrialResult& judge, const std::string& prefix) {
  if (judge.valid) return;
  result.valid = false;
  for (const auto& flag : judge.flags) result.flags.push_back(prefix + ":" + flag);
}

// The options of the trial in the config's world: the launch rule judged in it, unless a trial of its own
// judges it (evaluate.h).
sim::TrialOptions options_judged(const Config& config, sim::TrialOptions options) {
  options.judge_launch = !launch_judged_on_flat(config) && !launch_judged_by_cause(config);
  return options;
}

sim::TrialResult run_judged(const Config& config, sim::Controller& controller, sim::FrameSink* sink,
                            sim::TrialOptions options, const AfterTrial& after = {});

// After the trial in the config's world, its launch judged by trials of its own where evaluate.h says: the
// same controller with the damaged joints frozen and working, or on flat ground.
void judge_launch_after(const Config& config, sim::Controller& controller, sim::TrialResult& result,
                        bool to_full_length) {
  const bool on_flat = launch_judged_on_flat(config);
  const bool by_cause = !on_flat && launch_judged_by_cause(config);
  const sim::TrialOptions judge_options{.to_full_length = to_full_length};
  if (by_cause && result.valid && sim::exceeds_launch_bounds(config, result)) {
    // The limp body flew. The limp joints' doing only if the same controller keeps the body on the ground
    // both with those joints frozen straight (what the limp joint does, removed) and with them working (what
    // it commands them to do, restored).
    Config frozen = config;
    frozen.damage.mode = DamageMode::Frozen;
    judged_by(result, sim::run_trial(frozen, controller, nullptr, judge_options), "frozen");
    if (result.valid) {
      Config healthy = config;
      healthy.damage.spec = "";
      judged_by(result, sim::run_trial(healthy, controller, nullptr, judge_options), "healthy");
    }
  }
  if (on_flat && result.valid) {
    Config flat = config;
    flat.world.name = WorldKind::Flat;
    judged_by(result, run_judged(flat, controller, nullptr, judge_options), "flat");
  }
}

// The trial in the config's world, without its score: validity judged as evaluate.h says.
sim::TrialResult run_judged(const Config& config, sim::Controller& controller, sim::FrameSink* sink,
                            sim::TrialOptions options, const AfterTrial& after) {
  sim::TrialResult result = sim::run_trial(config, controller, sink, options_judged(config, options));
  if (after) after(result);
  judge_launch_after(config, controller, result, options.to_full_length);
  return result;
}

gp::Score score_judged(const Task& task, const sim::TrialResult& trial) {
  if (!trial.valid) return {trial, 0, {}};  // not scored: fitness 0, no task figures
  return task.score(trial);
}

gp::Score run_and_score(const Config& config, sim::Controller& controller, sim::FrameSink* sink,
                        sim::TrialOptions options, const AfterTrial& after = {}) {
  std::unique_ptr<Task> task = make_task(config);
  Tee tee(*task, sink);
  return score_judged(*task, run_judged(config, controller, &tee, options, after));
}

}  // namespace

bool confirmation_pending(const Config& config, const gp::Score& first) {
  return config.fitness.confirm_finer > 0 && first.trial.valid && first.fitness > 0 &&
         !first.extra.contains("fitness_confirm");
}

namespace {

// The confirming trial of evaluate.h, for a first result worth confirming.
gp::Score confirmed(const Config& config, sim::Controller& controller, gp::Score result) {
  if (!confirmation_pending(config, result)) return result;
  Config finer = config;
  finer.physics.substeps *= config.fitness.confirm_finer;
  if (config.fitness.confirm_engine == ConfirmEngine::Other) finer.physics.engine = other_engine(config.physics.engine);
  const gp::Score confirm = run_and_score(finer, controller, nullptr, {});
  result.extra["fitness_first"] = result.fitness;
  result.extra["fitness_confirm"] = confirm.fitness;
  if (!confirm.trial.valid) {
    result.trial.valid = false;
    result.fitness = 0;
    for (const auto& flag : confirm.trial.flags) result.trial.flags.push_back("confirm:" + flag);
  } else {
    result.fitness = std::min(result.fitness, confirm.fitness);
  }
  return result;
}

gp::Score first_genome_trial(const Config& config, gp::GenomeController& controller, sim::FrameSink* sink,
                             sim::TrialOptions options) {
  return run_and_score(config, controller, sink, options,
                       [&](sim::TrialResult& r) { r.nonfinite_outputs = controller.nonfinite_count(); });
}

// fitness.min_joint_spread: whether the genome commands its joints too nearly alike to be scored.
bool in_unison(const Config& config, const gp::Genome& genome) {
  return config.fitness.min_joint_spread > 0 &&
         commanded_joint_spread(config, genome) < config.fitness.min_joint_spread;
}

// A genome in unison: fitness 0, flag "unison" alone. Not simulated unless a sink records the trial
// (replay, eval --loop), which then shows what the gait does; the score is the same either way, so a
// recorded trial's own flags (a launch) are not kept.
gp::Score rejected_in_unison(gp::Score recorded = {}) {
  recorded.trial.valid = false;
  recorded.trial.flags = {kUnisonFlag};
  recorded.fitness = 0;
  recorded.extra.clear();
  return recorded;
}

}  // namespace

gp::Score scored_trial(const Config& config, sim::Controller& controller, sim::FrameSink* sink,
                       sim::TrialOptions options) {
  return confirmed(config, controller, run_and_score(config, controller, sink, options));
}

gp::Score scored_trial(const Config& config, const gp::Genome& genome, sim::FrameSink* sink,
                       sim::TrialOptions options) {
  gp::GenomeController controller(genome, terminal_binding(config));
  if (in_unison(config, genome))
    return rejected_in_unison(sink ? first_genome_trial(config, controller, sink, options) : gp::Score{});
  gp::Score first = first_genome_trial(config, controller, sink, options);
  return confirmed(config, controller, std::move(first));
}

gp::Score first_trial(const Config& config, const gp::Genome& genome, sim::TrialOptions options) {
  if (in_unison(config, genome)) return rejected_in_unison();
  gp::GenomeController controller(genome, terminal_binding(config));
  return first_genome_trial(config, controller, nullptr, options);
}

gp::Score confirm(const Config& config, const gp::Genome& genome, const gp::Score& first) {
  gp::GenomeController controller(genome, terminal_binding(config));
  return confirmed(config, controller, first);
}

sim::TrialOptions first_trial_options(const Config& config) { return options_judged(config, {}); }

gp::Score score_first_trial(const Config& config, sim::Controller& replay, const Task& task, sim::TrialResult first) {
  judge_launch_after(config, replay, first, false);
  return confirmed(config, replay, score_judged(task, first));
}

gp::Evaluator genome_evaluator(const Config& config) {
  gp::Evaluator e;
  e.first = [config](const gp::Genome& g) { return first_trial(config, g); };
  e.pending = [config](const gp::Score& r) { return confirmation_pending(config, r); };
  e.confirm = [config](const gp::Genome& g, const gp::Score& first) { return confirm(config, g, first); };
  e.confirm_top = config.fitness.confirm_top;
  return e;
}

}  // namespace snakebot::tasks
