#include "tasks/terminal_binding.h"

namespace snakebot::tasks {

gp::TerminalBinding terminal_binding(const Config& config) {
  return {.segment_id_offset = config.genome.segment_id == SegmentNumbering::Segment ? 1.0 : 0.0,
          .time_per_step = config.genome.time == TimeUnit::Seconds ? 1.0 / config.trial.control_hz : 1.0};
}

}  // namespace snakebot::tasks
