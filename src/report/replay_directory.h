#pragma once
// The output of `snakebot replay` (docs/REPORT.md): one directory with
//   recording.json                      the recording (docs/RECORDING.md)
//   top_view.svg cs_around_cm.svg ground_contacts.svg front_view.svg   the seed's figures
//   side_view.svg                       the body's profile (not a seed figure)
//   report.html                         the self-contained page with the 3D replay and the figures
#include <string>

#include "core/config.h"
#include "report/figures.h"
#include "report/recording.h"

namespace snakebot::report {

// Writes the directory atomically (core/files.h). Throws snakebot::UserError when it cannot.
void write_replay(const Recording& recording, const std::string& out_dir, const FigureOptions& options = {});

// Reads GENOME_PATH, locks `out_dir` (core/dir_lock.h; created if missing), records the genome under
// `config`, then write_replay. A bad genome throws snakebot::UserError before anything is written, a
// directory another process holds before the trial. Returns the recording (its result, for the caller's message).
Recording replay_genome_file(const Config& config, const std::string& genome_path, const std::string& out_dir);

}  // namespace snakebot::report
