#pragma once
// Writing a set of output files so that a failure leaves no half-written output (DESIGN.md: "never a
// partial output file left behind"). Everything is computed in memory first; then:
//   - a directory that does not exist yet is filled as DIR.tmp.PID next to it and renamed into place;
//   - into an existing directory (re-running into the same --out, or a run directory) each file is
//     written as NAME.tmp.PID and renamed over NAME, so every file is either old or new, never partial.
// An existing directory is never removed: --out may point at a directory holding other files. The
// temporaries are named like gp::write_file_atomically's, so gp::remove_stale_temporaries clears them.
#include <string>
#include <utility>
#include <vector>

namespace snakebot::report {

using OutputFile = std::pair<std::string, std::string>;  // file name inside the directory, contents

// Throws snakebot::UserError "DIR: cannot write: reason" (also when DIR exists and is not a directory).
// (One file alone: gp::write_file_atomically.)
void write_files_atomically(const std::string& dir, const std::vector<OutputFile>& files);

}  // namespace snakebot::report
