#pragma once
// The run directory of `snakebot evolve --out DIR` (docs/GP.md "Run directory"):
//   config.toml                      every configuration value of the run (to_toml)
//   history.csv                      one row per generation (GenerationStats)
//   best.xml, best.json              the best genome so far and its trial (the JSON of `eval --json`)
//   generations/gen_NNN_best.xml     the best genome of generation NNN
//   checkpoint.json                  what --resume needs (gp/checkpoint.h)
// Every file is replaced atomically, and the checkpoint is written last in each generation, so a run
// killed at any moment resumes from a checkpoint whose outputs all exist. A RunDirectory holds the
// directory's lock (core/dir_lock.h) from create() or resume() until its last copy is gone.
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "core/config.h"
#include "core/dir_lock.h"
#include "gp/engine.h"

namespace snakebot::gp {

class RunDirectory {
 public:
  // A new run in `dir`: creates and locks it, creates generations/, writes config.toml. Throws
  // snakebot::UserError when another process holds `dir`, when it already holds a checkpoint (that run is
  // continued with --resume) or cannot be created.
  static RunDirectory create(const std::string& dir, const Config& config);

  // A new run: `state` at generation 0, its first slots the *.xml genomes of directory `seed_genomes` (none
  // when empty; read first, so that a bad one leaves nothing behind), in a directory made by create().
  static RunDirectory start(const std::string& dir, const Config& config, const std::string& seed_genomes,
                            RunState& state);

  // The run in `dir`, to resume: its configuration from config.toml, which must equal the checkpoint's,
  // and its state from checkpoint.json, read once `dir` is locked. Throws snakebot::UserError when there is
  // no usable checkpoint, another process holds `dir`, the two configurations differ, or the run has
  // already finished.
  static RunDirectory resume(const std::string& dir, RunState& state);

  const std::string& dir() const { return dir_; }
  const Config& config() const { return config_; }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }

  // The outputs of the generation just evaluated (history.back()), then the checkpoint of `state`, then,
  // when the run has stopped, its stopped record.
  void record(const RunState& state, std::span<const Individual> evaluated) const;

 private:
  RunDirectory(std::string dir, Config config, std::shared_ptr<const DirLock> lock);
  std::string dir_;
  Config config_;
  std::shared_ptr<const DirLock> lock_;
};

// DIR/stopped.json: why a finished run stopped and its last generation, a few bytes that stand for the
// finished run's checkpoint (megabytes: the population and the fitness cache) where only "finished, and
// why" is needed -- a campaign kept in git keeps these instead (docs/RESULTS.md). Written after the
// checkpoint of the last generation; read_stopped_record gives the "stop" text, or nullopt when there is
// none, and throws snakebot::UserError for a file that is not one.
inline constexpr const char* kStoppedRecord = "stopped.json";
void write_stopped_record(const std::string& dir, const std::string& stop, int generation);
std::optional<std::string> read_stopped_record(const std::string& dir);

}  // namespace snakebot::gp
