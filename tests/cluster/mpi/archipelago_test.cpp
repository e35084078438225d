// Tests for src/cluster/archipelago.cpp across MPI ranks (the job of tests/cluster/mpi/main.cpp), one island
// a rank, on tiny budgets (population 10, generations 0-4, 40-step trials, migration into generations 2 and
// 4, as tests/cluster/islands_mpi.sh): evolve_islands records every generation, its migrants and the best
// island's genome; resume_islands from the last committed generation gives the uninterrupted run; and a
// problem found before the first generation -- on rank 0 (a directory that holds a run) or on one other
// rank only (its checkpoint missing) -- is the same snakebot::UserError on every rank.
#include "cluster/archipelago.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cluster/island_topology.h"
#include "cluster/mpi_collectives.h"
#include "core/files.h"
#include "support/error_of.h"
#include "support/scratch_dir.h"

namespace snakebot::cluster {
namespace {

namespace fs = std::filesystem;

using test::error_of;

void barrier() { allgather(""); }

// A scratch directory rank 0 makes, its path known to every rank; removed once every rank is done with it.
class SharedScratch {
 public:
  SharedScratch() {
    if (world_rank() == 0) dir_.emplace("archipelago_mpi");
    path_ = allgather(dir_ ? dir_->path().string() : "")[0];
  }
  ~SharedScratch() { barrier(); }
  SharedScratch(const SharedScratch&) = delete;
  SharedScratch& operator=(const SharedScratch&) = delete;
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::optional<test::ScratchDir> dir_;
  std::string path_;
};

Config tiny(int generations) {
  return load_config({}, {"gp.population=10", fmt::format("gp.generations={}", generations), "trial.steps=40",
                          "gp.seed=7", "gp.stagnation=100", "gp.target_fitness=1e9"});
}

IslandSettings every_second_generation() {
  IslandSettings s;
  s.migration_interval = 2;
  s.migrants = 2;
  s.topology = Topology::Ring;
  return s;
}

void evolve(const std::string& out, int generations) {
  evolve_islands(tiny(generations), every_second_generation(), {}, out, IslandRun{1, true});
}

std::string island_file(const std::string& dir, int island, const std::string& name) {
  return fmt::format("{}/islands/island_{}/{}", dir, island, name);
}

nlohmann::ordered_json read_json(const std::string& path) { return nlohmann::ordered_json::parse(read_file(path)); }

// Every "seconds" of a JSON document dropped: the one figure that differs between equal runs.
nlohmann::ordered_json without_seconds(nlohmann::ordered_json j) {
  if (j.is_object()) {
    j.erase("seconds");
    for (auto& [key, value] : j.items()) value = without_seconds(value);
  } else if (j.is_array()) {
    for (auto& value : j) value = without_seconds(value);
  }
  return j;
}

// A history.csv without its last column (seconds).
std::vector<std::string> without_last_column(const std::string& csv) {
  std::vector<std::string> rows;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) rows.push_back(line.substr(0, line.rfind(',')));
  return rows;
}

std::size_t lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// Rank 0 takes the last generation out of the record of the finished run in `dir`, as if the job had died
// before committing it: the checkpoint slot the record then names still holds the generation before.
void roll_back_one_generation(const std::string& dir) {
  nlohmann::ordered_json j = read_json(dir + "/archipelago.json");
  const std::size_t done = j.at("history").size() - 1;
  j["history"].erase(j["history"].begin() + static_cast<std::ptrdiff_t>(done));
  j["generations_done"] = done;
  j["checkpoint_slot"] = done % 2;
  j["stopped"] = nullptr;
  nlohmann::ordered_json kept = nlohmann::ordered_json::array();
  for (const auto& m : j.at("migrations"))
    if (m.at("generation").get<std::size_t>() < done) kept.push_back(m);
  j["migrations"] = kept;
  write_file_atomically(dir + "/archipelago.json", j.dump(1) + "\n");
}

// (valid, fitness) of a best.xml, from its <meta>.
std::pair<bool, double> best_of(const std::string& xml) {
  std::smatch valid, fitness;
  EXPECT_TRUE(std::regex_search(xml, valid, std::regex(R"re( valid="(true|false)")re"))) << xml;
  EXPECT_TRUE(std::regex_search(xml, fitness, std::regex(R"re( fitness="([^"]+)")re"))) << xml;
  return {valid.size() > 1 && valid[1] == "true", fitness.size() > 1 ? std::stod(fitness[1]) : 0.0};
}

TEST(ArchipelagoOverRanks, ATinyRunRecordsEveryGenerationItsMigrantsAndTheBestIslandsGenome) {
  const SharedScratch scratch;
  const std::string dir = scratch / "run";
  evolve(dir, 4);
  if (world_rank() != 0) return;  // rank 0 alone writes
  const int islands = world_size();
  const nlohmann::ordered_json record = read_json(dir + "/archipelago.json");
  EXPECT_EQ(record.at("islands"), islands);
  EXPECT_EQ(record.at("generations_done"), 5);  // generations 0-4
  EXPECT_EQ(record.at("checkpoint_slot"), 1);
  EXPECT_EQ(record.at("stopped"), "generations");
  for (int g = 0; g <= 4; ++g) EXPECT_EQ(record.at("history").at(g).at("generation"), g);
  EXPECT_EQ(lines(read_file(dir + "/history.csv")), 6u);  // a header and generations 0-4
  EXPECT_EQ(read_file(dir + "/config.toml"), to_toml(tiny(4)));

  // Generations 2 and 4, from every source island of each island, 2 migrants each: all accepted.
  std::size_t arrivals = 0;
  for (int r = 0; r < islands; ++r) arrivals += 2 * 2 * sources(Topology::Ring, r, islands).size();
  const std::string log = read_file(dir + "/migration.log");
  EXPECT_EQ(lines(log), 1 + arrivals) << log;
  std::istringstream in(log);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "generation\tfrom\tto\tresult\treason");
  while (std::getline(in, line))
    EXPECT_TRUE(std::regex_match(line, std::regex("[24]\t[0-9]+\t[0-9]+\taccepted\t"))) << line;
  EXPECT_EQ(record.at("migrations").size(), arrivals);

  // Every island's files, and best.xml is the best island's best.xml (valid first, then fitness).
  int best = 0;
  std::pair<bool, double> best_score;
  for (int r = 0; r < islands; ++r) {
    EXPECT_EQ(lines(read_file(island_file(dir, r, "history.csv"))), 6u) << r;
    EXPECT_TRUE(fs::exists(island_file(dir, r, "checkpoint_0.json"))) << r;
    EXPECT_TRUE(fs::exists(island_file(dir, r, "checkpoint_1.json"))) << r;
    const std::string xml = read_file(island_file(dir, r, "best.xml"));
    EXPECT_NE(xml.find(fmt::format(" island=\"{}\"", r)), std::string::npos) << xml;
    const std::pair<bool, double> score = best_of(xml);
    if (r == 0 || score > best_score) {
      best = r;
      best_score = score;
    }
  }
  EXPECT_EQ(read_file(dir + "/best.xml"), read_file(island_file(dir, best, "best.xml")));
  EXPECT_FALSE(fs::exists(dir + "/.lock"));  // let go at the end of the job
}

TEST(ArchipelagoOverRanks, ResumingAtTheLastCommittedGenerationGivesTheUninterruptedRun) {
  const SharedScratch scratch;
  const std::string full = scratch / "full", resumed = scratch / "resumed";
  evolve(full, 4);
  const int islands = world_size();
  if (world_rank() == 0) {
    // The job "died" after committing generation 3: generation 4's files are gone, slot 0 holds generation 3.
    fs::copy(full, resumed, fs::copy_options::recursive);
    roll_back_one_generation(resumed);
    for (const char* name : {"history.csv", "best.xml", "migration.log"}) fs::remove(resumed + "/" + name);
    for (int r = 0; r < islands; ++r)
      for (const char* name : {"history.csv", "best.xml", "checkpoint_1.json"})
        fs::remove(island_file(resumed, r, name));
  }
  barrier();
  resume_islands(resumed, IslandRun{1, true});
  if (world_rank() != 0) return;
  EXPECT_EQ(without_seconds(read_json(resumed + "/archipelago.json")),
            without_seconds(read_json(full + "/archipelago.json")));
  EXPECT_EQ(without_last_column(read_file(resumed + "/history.csv")),
            without_last_column(read_file(full + "/history.csv")));
  EXPECT_EQ(read_file(resumed + "/migration.log"), read_file(full + "/migration.log"));
  EXPECT_EQ(read_file(resumed + "/best.xml"), read_file(full + "/best.xml"));
  for (int r = 0; r < islands; ++r) {
    EXPECT_EQ(without_last_column(read_file(island_file(resumed, r, "history.csv"))),
              without_last_column(read_file(island_file(full, r, "history.csv"))))
        << r;
    EXPECT_EQ(read_file(island_file(resumed, r, "best.xml")), read_file(island_file(full, r, "best.xml"))) << r;
    EXPECT_EQ(without_seconds(read_json(island_file(resumed, r, "checkpoint_1.json"))),
              without_seconds(read_json(island_file(full, r, "checkpoint_1.json"))))
        << r;
  }
}

TEST(ArchipelagoOverRanks, ANewRunWhereARunIsFailsOnEveryRankWithRankZerosMessage) {
  const SharedScratch scratch;
  const std::string dir = scratch / "run";
  evolve(dir, 0);
  const std::string before = world_rank() == 0 ? read_file(dir + "/archipelago.json") : "";
  EXPECT_EQ(error_of([&] { evolve(dir, 0); }),
            dir + ": already holds a run; continue it with --resume " + dir + " or choose another --out");
  if (world_rank() == 0) {
    EXPECT_EQ(read_file(dir + "/archipelago.json"), before);
  }
}

TEST(ArchipelagoOverRanks, AFinishedRunIsNotResumedOnAnyRank) {
  const SharedScratch scratch;
  const std::string dir = scratch / "run";
  evolve(dir, 0);
  EXPECT_EQ(error_of([&] {
              resume_islands(dir, IslandRun{1, true});
            }),
            dir + ": the island run already finished at generation 0 (generations); nothing to resume");
}

TEST(ArchipelagoOverRanks, AResumeOneRankCannotStartFailsOnEveryRankWithThatRanksReason) {
  const SharedScratch scratch;
  const std::string dir = scratch / "run";
  evolve(dir, 1);
  const std::string missing = island_file(dir, 1, "checkpoint_1.json");  // island 1's, in the slot resumed
  if (world_rank() == 0) {
    roll_back_one_generation(dir);
    fs::remove(missing);
  }
  barrier();
  const std::string error = error_of([&] { resume_islands(dir, IslandRun{1, true}); });
  EXPECT_EQ(error, missing + ": cannot open: no checkpoint to resume from");  // rank 0's own checkpoint is there
}

TEST(ArchipelagoOverRanks, AResumeWithAnotherNumberOfRanksIsRefusedOnEveryRank) {
  const SharedScratch scratch;
  const std::string dir = scratch / "run";
  evolve(dir, 1);
  const int recorded = world_size() + 1;
  if (world_rank() == 0) {
    roll_back_one_generation(dir);
    nlohmann::ordered_json j = read_json(dir + "/archipelago.json");
    j["islands"] = recorded;
    write_file_atomically(dir + "/archipelago.json", j.dump(1) + "\n");
  }
  barrier();
  EXPECT_EQ(error_of([&] {
              resume_islands(dir, IslandRun{1, true});
            }),
            fmt::format("{}: the run has {} islands; resume it with mpirun -np {}", dir, recorded, recorded));
}

}  // namespace
}  // namespace snakebot::cluster
