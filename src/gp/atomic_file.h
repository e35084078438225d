#pragma once
// Run files are replaced, never rewritten in place: the text goes to PATH.tmp.<pid>, then rename() puts it
// over PATH. A reader, or a run killed at any instant (SIGKILL included), sees the old file or the new one.
#include <string>
#include <string_view>

namespace snakebot::gp {

// Throws snakebot::UserError "PATH: cannot write: <reason>" (and removes the temporary file) on failure.
void write_file_atomically(const std::string& path, std::string_view text);

// Removes the PATH.tmp.<pid> files a killed process left in `dir` (not recursive).
void remove_stale_temporaries(const std::string& dir);

}  // namespace snakebot::gp
