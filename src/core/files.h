#pragma once
// Reading and writing whole files, the one home of both for every layer.
//
// Output files are replaced, never rewritten in place: the text goes to PATH.tmp.<pid>, then rename() puts
// it over PATH. A reader, or a run killed at any instant (SIGKILL included), sees the old file or the new
// one -- "nothing is left half-written" (README, "Bad input"; docs/GP.md "Run directory").
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/limits.h"

namespace snakebot {

// The whole contents of `path`. Throws snakebot::UserError "PATH: cannot open: <reason>", or "PATH: cannot
// read: <reason>" (e.g. a directory, which opens but does not read, or a file above kMaxInputBytes).
std::string read_file(const std::string& path);

// The same, but nullopt when `path` cannot be opened, for callers that say themselves what a missing file
// means ("no checkpoint to resume from").
std::optional<std::string> try_read_file(const std::string& path);

// Throws snakebot::UserError "PATH: cannot write: <reason>" (and removes the temporary file) on failure.
void write_file_atomically(const std::string& path, std::string_view text);

// The temporary file beside an output `path` (PATH.tmp.<pid><suffix>, so that remove_stale_temporaries
// clears what a killed process left), for write_file_atomically and for other programs that write or read a
// file of their own (gnuplot's script and its SVG). Removed when it goes out of scope, unless put_in_place()
// renamed it over `path`.
class TemporaryFile {
 public:
  explicit TemporaryFile(std::string path, std::string_view suffix = "");
  ~TemporaryFile();
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  const std::string& path() const { return temporary_; }

  // rename() over `path`: a reader sees the old file or the whole new one. Throws snakebot::UserError
  // "PATH: cannot write: <reason>".
  void put_in_place();

 private:
  std::string target_, temporary_;
  bool placed_ = false;
};

// A set of output files written so that a failure leaves no half-written output. Everything is computed
// in memory first; then:
//   - a directory that does not exist yet is filled as DIR.tmp.PID next to it and renamed into place;
//   - into an existing directory (re-running into the same --out, or a run directory) each file is
//     written as NAME.tmp.PID and renamed over NAME, so every file is either old or new, never partial.
// An existing directory is never removed: --out may point at a directory holding other files.
using OutputFile = std::pair<std::string, std::string>;  // file name inside the directory, contents

// Throws snakebot::UserError "DIR: cannot write: reason" (also when DIR exists and is not a directory).
void write_files_atomically(const std::string& dir, const std::vector<OutputFile>& files);

// Removes the PATH.tmp.<pid> files a killed process left in `dir` (not recursive).
void remove_stale_temporaries(const std::string& dir);

}  // namespace snakebot
