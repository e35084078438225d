#include "tasks/evaluate.h"

#include "gp/genome_controller.h"

namespace snakebot::tasks {

sim::TrialResult evaluate(const Config& config, const gp::Genome& genome, sim::FrameSink* sink) {
  gp::GenomeController controller(genome);
  sim::TrialResult result = sim::run_trial(config, controller, sink);
  result.nonfinite_outputs = controller.nonfinite_count();
  return result;
}

}  // namespace snakebot::tasks
