#include "report/record_trial.h"

#include "tasks/evaluate.h"

namespace snakebot::report {

Recording record_trial(const Config& config, const gp::Genome& genome, const std::string& genome_name) {
  Recorder recorder(config, genome_name);
  const gp::Score result = tasks::scored_trial(config, genome, &recorder);
  return recorder.finish(result);
}

}  // namespace snakebot::report
