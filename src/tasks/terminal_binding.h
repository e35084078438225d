#pragma once
// The binding of a genome's terminals (segment_ID, time) that the config's [genome] section names: what every
// trial and every reading of a genome's commands (tasks/joint_spread.h) evaluates the genome with.
#include "core/config.h"
#include "gp/genome_controller.h"

namespace snakebot::tasks {

gp::TerminalBinding terminal_binding(const Config& config);

}  // namespace snakebot::tasks
