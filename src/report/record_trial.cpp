#include "report/record_trial.h"

#include "sim/trial_json.h"
#include "tasks/evaluate.h"

namespace snakebot::report {

Recording record_trial(const Config& config, const gp::Genome& genome, const std::string& genome_name) {
  Recorder recorder;
  const sim::TrialResult result = tasks::scored_trial(config, genome, &recorder);
  Recording r;
  r.genome = genome_name;
  r.control_hz = config.trial.control_hz;
  r.segments = config.body.segments;
  r.radius = config.body.radius;
  r.config_toml = to_toml(config);
  r.result = sim::to_json(result);  // the same object `eval --json` prints
  r.obstacles = recorder.take_obstacles();
  r.frames = recorder.take_frames();
  return r;
}

}  // namespace snakebot::report
