#include "tasks/terminal_binding.h"

namespace snakebot::tasks {

gp::TerminalBinding terminal_binding(const Config& config) {
  return {.segment_id_offset = config.genome.segment_id == "segment" ? 1.0 : 0.0,
          .time_per_step = config.genome.time == "seconds" ? 1.0 / config.trial.control_hz : 1.0};
}

}  // namespace snakebot::tasks
