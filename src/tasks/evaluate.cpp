#include "tasks/evaluate.h"

#include <algorithm>

#include "gp/genome_controller.h"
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

sim::TrialResult run_and_score(const Config& config, sim::Controller& controller, sim::FrameSink* sink) {
  std::unique_ptr<Task> task = make_task(config);
  Tee tee(*task, sink);
  sim::TrialResult result = sim::run_trial(config, controller, &tee);
  if (result.valid) task->score(result);
  return result;
}

// The confirming trial of evaluate.h, for a first result worth confirming.
sim::TrialResult confirmed(const Config& config, sim::Controller& controller, sim::TrialResult result) {
  if (config.fitness.confirm_finer == 0 || !result.valid || result.fitness <= 0) return result;
  Config finer = config;
  finer.physics.substeps *= config.fitness.confirm_finer;
  const sim::TrialResult confirm = run_and_score(finer, controller, nullptr);
  result.extra["fitness_first"] = result.fitness;
  result.extra["fitness_confirm"] = confirm.fitness;
  if (!confirm.valid) {
    result.valid = false;
    result.fitness = 0;
    for (const auto& flag : confirm.flags) result.flags.push_back("confirm:" + flag);
  } else {
    result.fitness = std::min(result.fitness, confirm.fitness);
  }
  return result;
}

}  // namespace

sim::TrialResult evaluate(const Config& config, sim::Controller& controller, sim::FrameSink* sink) {
  return confirmed(config, controller, run_and_score(config, controller, sink));
}

sim::TrialResult evaluate(const Config& config, const gp::Genome& genome, sim::FrameSink* sink) {
  gp::GenomeController controller(genome);
  sim::TrialResult result = run_and_score(config, controller, sink);
  result.nonfinite_outputs = controller.nonfinite_count();
  return confirmed(config, controller, std::move(result));
}

}  // namespace snakebot::tasks
