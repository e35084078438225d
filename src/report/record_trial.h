#pragma once
// Recording one trial of a genome: the trial of seed Fig. 2 (tasks::scored_trial) with a Recorder attached.
#include <string>

#include "core/config.h"
#include "gp/genome.h"
#include "report/recording.h"

namespace snakebot::report {

// `genome_name` (usually the file's path) titles the figures and the page.
Recording record_trial(const Config& config, const gp::Genome& genome, const std::string& genome_name);

}  // namespace snakebot::report
