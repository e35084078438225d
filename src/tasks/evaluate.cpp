#include "tasks/evaluate.h"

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

}  // namespace

sim::TrialResult evaluate(const Config& config, sim::Controller& controller, sim::FrameSink* sink) {
  std::unique_ptr<Task> task = make_task(config);
  Tee tee(*task, sink);
  sim::TrialResult result = sim::run_trial(config, controller, &tee);
  if (result.valid) task->score(result);
  return result;
}

sim::TrialResult evaluate(const Config& config, const gp::Genome& genome, sim::FrameSink* sink) {
  gp::GenomeController controller(genome);
  sim::TrialResult result = evaluate(config, controller, sink);
  result.nonfinite_outputs = controller.nonfinite_count();
  return result;
}

}  // namespace snakebot::tasks
