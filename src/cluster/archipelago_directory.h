#pragma once
// The run directory of `evolve --islands --out DIR` (docs/CLUSTER.md "Run directory"):
//   config.toml                          every configuration value (as for one population)
//   history.csv                          the archipelago, one row per generation (ArchipelagoRow)
//   best.xml                             the best genome of all islands so far
//   migration.log                        one line per migrant: generation, from, to, accepted/rejected, why
//   islands/island_R/history.csv         island R's history, columns of the one-population run
//   islands/island_R/best.xml            island R's best so far
//   islands/island_R/checkpoint_S.json   island R's RunState (gp/checkpoint.h), S = generations done % 2
//   archipelago.json                     the commit record: settings, generations done, which checkpoint
//                                        slot is complete, combined history, migration records
// Only rank 0 writes, every file atomically, archipelago.json last; it holds the directory's lock
// (core/dir_lock.h, taken in cluster/archipelago.cpp) from before create() or open() to the end of the job.
// The island checkpoints alternate between two slots, so when a job dies while writing generation g's,
// the slot archipelago.json names still holds generation g-1 of every island, and --resume restarts all
// of them from the same point.
#include <optional>
#include <string>
#include <vector>

#include "cluster/archipelago_history.h"
#include "cluster/island_report.h"
#include "cluster/island_settings.h"
#include "cluster/migration.h"
#include "core/config.h"
#include "gp/termination.h"

namespace snakebot::cluster {

// What archipelago.json holds.
struct ArchipelagoRecord {
  int islands = 1;
  IslandSettings settings;
  std::vector<ArchipelagoRow> history;  // history.size() = generations done; their checkpoints: slot()
  std::vector<MigrationRecord> migrations;
  std::optional<gp::StopReason> stopped;
  int slot() const { return static_cast<int>(history.size() % 2); }
};

class ArchipelagoDirectory {
 public:
  // A new run (rank 0): creates DIR and islands/island_R, writes config.toml and archipelago.json. Throws
  // snakebot::UserError when DIR already holds an island run or cannot be created.
  static ArchipelagoDirectory create(const std::string& dir, const Config& config, const ArchipelagoRecord& record);
  // The run in DIR (every rank reads it): its configuration and record. Throws snakebot::UserError when
  // there is none, it is unreadable, or it has finished.
  static ArchipelagoDirectory open(const std::string& dir, ArchipelagoRecord& record);

  // The run rank 0 created, seen from the other ranks: its name and configuration; they write nothing.
  static ArchipelagoDirectory attach(const std::string& dir, const Config& config) { return {dir, config}; }

  const std::string& dir() const { return dir_; }
  const Config& config() const { return config_; }
  std::string island_dir(int island) const;
  std::string island_path(int island, const std::string& name) const { return island_dir(island) + "/" + name; }
  std::string checkpoint_path(int island, int slot) const;

  // After a generation (rank 0): every island's files, with checkpoints[R] = island R's checkpoint text
  // (into slot record.slot()); then commit: the combined files and, last, archipelago.json.
  void record_islands(const ArchipelagoRecord& record, const std::vector<IslandReport>& reports,
                      const std::vector<std::string>& checkpoints) const;
  void commit(const ArchipelagoRecord& record, const std::vector<IslandReport>& reports) const;

 private:
  ArchipelagoDirectory(std::string dir, Config config) : dir_(std::move(dir)), config_(std::move(config)) {}
  std::string dir_;
  Config config_;
};

}  // namespace snakebot::cluster
