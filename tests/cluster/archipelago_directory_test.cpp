// Tests for src/cluster/archipelago_directory.cpp, the run directory of `evolve --islands`: create() makes
// every island's directory with config.toml and archipelago.json and refuses a directory that holds a run;
// open() reads back what commit() wrote and refuses a missing, unfinished-at-zero, finished or foreign
// record with a snakebot::UserError naming it; record_islands() writes each island's files with its
// checkpoint in the record's slot (alternating) and leaves archipelago.json alone; commit() writes the
// combined files, best.xml being the best island's.
#include "cluster/archipelago_directory.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/files.h"
#include "support/error_of.h"
#include "support/scratch_dir.h"

namespace snakebot::cluster {
namespace {

namespace fs = std::filesystem;

using test::error_of;

Config small_config() { return load_config({}, {"gp.population=6", "gp.seed=11"}); }

ArchipelagoRecord new_record(int islands) {
  ArchipelagoRecord r;
  r.islands = islands;
  r.settings.migration_interval = 3;
  r.settings.migrants = 1;
  r.settings.topology = Topology::All;
  return r;
}

ArchipelagoRow row(int generation, double best, int best_island, std::vector<double> island_best) {
  ArchipelagoRow a;
  a.all.generation = generation;
  a.all.best = best;
  a.all.mean = best / 2;
  a.all.best_valid = true;
  a.all.evaluations = 6;
  a.all.seconds = 1.25;
  a.best_island = best_island;
  a.island_best = std::move(island_best);
  return a;
}

IslandReport island(bool valid, double fitness, const std::string& name) {
  IslandReport r;
  r.best_valid = valid;
  r.best_fitness = fitness;
  r.best_xml = "<genome name=\"" + name + "\"/>\n";
  r.history_csv = "history of " + name + "\n";
  return r;
}

nlohmann::json record_file(const std::string& dir) {
  return nlohmann::json::parse(read_file(dir + "/archipelago.json"));
}

TEST(ArchipelagoDirectory, CreateMakesEveryIslandsDirectoryWithConfigAndRecord) {
  const test::ScratchDir scratch("archipelago_directory");
  const std::string dir = scratch / "run";
  const Config config = small_config();
  const ArchipelagoDirectory run = ArchipelagoDirectory::create(dir, config, new_record(3));
  EXPECT_EQ(run.dir(), dir);
  EXPECT_EQ(to_toml(run.config()), to_toml(config));
  for (int r = 0; r < 3; ++r) EXPECT_TRUE(fs::is_directory(dir + "/islands/island_" + std::to_string(r))) << r;
  EXPECT_FALSE(fs::exists(dir + "/islands/island_3"));
  EXPECT_EQ(read_file(dir + "/config.toml"), to_toml(config));
  const nlohmann::json j = record_file(dir);
  EXPECT_EQ(j.at("format"), "snakebot-archipelago");
  EXPECT_EQ(j.at("version"), 1);
  EXPECT_EQ(j.at("islands"), 3);
  EXPECT_EQ(j.at("settings").at("migration_interval"), 3);
  EXPECT_EQ(j.at("settings").at("migrants"), 1);
  EXPECT_EQ(j.at("settings").at("topology"), "all");
  EXPECT_EQ(j.at("generations_done"), 0);
  EXPECT_EQ(j.at("checkpoint_slot"), 0);
  EXPECT_TRUE(j.at("stopped").is_null());
  EXPECT_TRUE(j.at("history").empty());
  EXPECT_TRUE(j.at("migrations").empty());
}

TEST(ArchipelagoDirectory, PathsOfAnIslandAndItsCheckpointSlots) {
  const ArchipelagoDirectory run = ArchipelagoDirectory::attach("out/run", small_config());
  EXPECT_EQ(run.dir(), "out/run");
  EXPECT_EQ(run.island_dir(2), "out/run/islands/island_2");
  EXPECT_EQ(run.island_path(2, "best.xml"), "out/run/islands/island_2/best.xml");
  EXPECT_EQ(run.checkpoint_path(0, 1), "out/run/islands/island_0/checkpoint_1.json");
  EXPECT_EQ(to_toml(run.config()), to_toml(small_config()));
}

TEST(ArchipelagoDirectory, CreateRefusesADirectoryThatHoldsARun) {
  const test::ScratchDir scratch("archipelago_directory");
  const std::string islands = scratch / "islands_run";
  ArchipelagoDirectory::create(islands, small_config(), new_record(2));
  const std::string before = read_file(islands + "/archipelago.json");
  EXPECT_EQ(error_of([&] { ArchipelagoDirectory::create(islands, small_config(), new_record(3)); }),
            islands + ": already holds a run; continue it with --resume " + islands + " or choose another --out");
  EXPECT_EQ(read_file(islands + "/archipelago.json"), before);
  EXPECT_FALSE(fs::exists(islands + "/islands/island_2"));
  // A one-population run (its checkpoint.json) is a run too.
  const std::string plain = scratch / "plain_run";
  fs::create_directories(plain);
  write_file_atomically(plain + "/checkpoint.json", "{}");
  EXPECT_NE(error_of([&] {
              ArchipelagoDirectory::create(plain, small_config(), new_record(2));
            }).find(plain + ": already holds a run"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(plain + "/islands"));
}

TEST(ArchipelagoDirectory, CreateSaysWhichIslandDirectoryItCannotCreate) {
  const test::ScratchDir scratch("archipelago_directory");
  const std::string file = scratch / "a_file";
  write_file_atomically(file, "not a directory");
  EXPECT_NE(error_of([&] {
              ArchipelagoDirectory::create(file, small_config(), new_record(2));
            }).find(file + "/islands/island_0: cannot create: "),
            std::string::npos);
}

TEST(ArchipelagoDirectory, OpenReadsBackTheCommittedRecordAndConfig) {
  const test::ScratchDir scratch("archipelago_directory");
  const std::string dir = scratch / "run";
  const Config config = small_config();
  ArchipelagoRecord sent = new_record(2);
  const ArchipelagoDirectory run = ArchipelagoDirectory::create(dir, config, sent);
  sent.history = {row(0, 3, 1, {2, 3}), row(1, 1.0 / 3.0, 0, {1.0 / 3.0, 0.25})};
  sent.migrations = {{1, 0, 1, true, ""}, {1, 1, 0, false, "too deep"}};
  run.commit(sent, {island(true, 3, "a"), island(true, 2, "b")});

  ArchipelagoRecord got;
  const ArchipelagoDirectory opened = ArchipelagoDirectory::open(dir, got);
  EXPECT_EQ(opened.dir(), dir);
  EXPECT_EQ(to_toml(opened.config()), to_toml(config));
  EXPECT_EQ(got.islands, 2);
  EXPECT_EQ(got.settings, sent.settings);
  EXPECT_EQ(got.history, sent.history);  // 1/3 to the last bit
  EXPECT_EQ(got.migrations, sent.migrations);
  EXPECT_FALSE(got.stopped.has_value());
  EXPECT_EQ(got.slot(), 0);
}

TEST(ArchipelagoDirectory, OpenRefusesARunWithNoFinishedGeneration) {
  const test::ScratchDir scratch("archipelago_directory");
  const std::string dir = scratch / "run";
  ArchipelagoDirectory::create(dir, small_config(), new_record(2));
  ArchipelagoRecord record;
  EXPECT_EQ(error_of([&] { ArchipelagoDirectory::open(dir, record); }),
            dir + ": no generation finished yet, nothing to resume; start the run again");
}

TEST(ArchipelagoDirectory, OpenRefusesAFinishedRun) {
  const test::ScratchDir scratch("archipelago_directory");
  const std::string dir = scratch / "run";
  ArchipelagoRecord record = new_record(1);
  const ArchipelagoDirectory run = ArchipelagoDirectory::create(dir, small_config(), record);
  record.history = {row(0, 1, 0, {1}), row(1, 2, 0, {2}), row(2, 2, 0, {2})};
  record.stopped = gp::StopReason::Generations;
  run.commit(record, {island(true, 2, "a")});
  EXPECT_EQ(record_file(dir).at("stopped"), "generations");
  ArchipelagoRecord got;
  EXPECT_EQ(error_of([&] { ArchipelagoDirectory::open(dir, got); }),
            dir + ": the island run already finished at generation 2 (generations); nothing to resume");
}

TEST(ArchipelagoDirectory, OpenOfADirectoryWithoutARecordSaysItIsNoIslandRun) {
  const test::ScratchDir scratch("archipelago_directory");
  const std::string dir = scratch.path().string();
  ArchipelagoRecord record;
  EXPECT_EQ(error_of([&] { ArchipelagoDirectory::open(dir, record); }),
            dir + "/archipelago.json: cannot open: not an island run (evolve --islands --out writes it)");
}

TEST(ArchipelagoDirectory, ARecordThatIsNotOursIsAUserErrorNamingTheFile) {
  const test::ScratchDir scratch("archipelago_directory");
  const std::string dir = scratch / "run";
  ArchipelagoRecord record = new_record(2);
  const ArchipelagoDirectory run = ArchipelagoDirectory::create(dir, small_config(), record);
  record.history = {row(0, 1, 0, {1, 0.5})};
  run.commit(record, {island(true, 1, "a"), island(true, 0.5, "b")});
  const std::string path = dir + "/archipelago.json";
  nlohmann::json good = record_file(dir);
  ArchipelagoRecord got;
  ASSERT_EQ(error_of([&] { ArchipelagoDirectory::open(dir, got); }), "");  // the record as written opens

  const auto open_with = [&](const std::string& text) {
    write_file_atomically(path, text);
    return error_of([&] { ArchipelagoDirectory::open(dir, got); });
  };
  const std::string foreign = path + ": not a snakebot island run record (format snakebot-archipelago version 1)";
  nlohmann::json other = good;
  other["format"] = "snakebot-run";
  EXPECT_EQ(open_with(other.dump()), foreign);
  other = good;
  other["version"] = 2;
  EXPECT_EQ(open_with(other.dump()), foreign);

  const std::string unusable = path + ": not a usable island run record: ";
  EXPECT_EQ(open_with("{\"format\": \"snakebot-archipelago\", tru").rfind(unusable, 0), 0u);  // not JSON
  EXPECT_EQ(open_with("[1, 2]").rfind(unusable, 0), 0u);                                      // JSON, not an object
  nlohmann::json no_history = good;
  no_history.erase("history");
  EXPECT_EQ(open_with(no_history.dump()).rfind(unusable, 0), 0u);
  nlohmann::json bad_migration = good;
  bad_migration["migrations"] = nlohmann::json::array({nlohmann::json{{"generation", "one"}}});
  EXPECT_EQ(open_with(bad_migration.dump()).rfind(unusable, 0), 0u);
  nlohmann::json bad_settings = good;
  bad_settings["settings"]["topology"] = "star";
  EXPECT_EQ(open_with(bad_settings.dump()), path + ": unknown topology \"star\"");
}

TEST(ArchipelagoDirectory, RecordIslandsWritesEachIslandsFilesIntoTheRecordsSlot) {
  const test::ScratchDir scratch("archipelago_directory");
  const std::string dir = scratch / "run";
  ArchipelagoRecord record = new_record(2);
  const ArchipelagoDirectory run = ArchipelagoDirectory::create(dir, small_config(), record);
  const std::string committed = read_file(dir + "/archipelago.json");

  // Generation 0 done: the checkpoints go to slot 1 (1 generation done).
  record.history = {row(0, 1, 0, {1, 0.5})};
  run.record_islands(record, {island(true, 1, "a0"), island(true, 0.5, "b0")}, {"cp a0", "cp b0"});
  EXPECT_EQ(read_file(run.island_path(0, "history.csv")), "history of a0\n");
  EXPECT_EQ(read_file(run.island_path(1, "history.csv")), "history of b0\n");
  EXPECT_EQ(read_file(run.island_path(0, "best.xml")), "<genome name=\"a0\"/>\n");
  EXPECT_EQ(read_file(run.island_path(1, "best.xml")), "<genome name=\"b0\"/>\n");
  EXPECT_EQ(read_file(run.checkpoint_path(0, 1)), "cp a0");
  EXPECT_EQ(read_file(run.checkpoint_path(1, 1)), "cp b0");
  EXPECT_FALSE(fs::exists(run.checkpoint_path(0, 0)));
  // Nothing is committed until commit(): a job that dies here resumes from the record's slot.
  EXPECT_EQ(read_file(dir + "/archipelago.json"), committed);
  EXPECT_FALSE(fs::exists(dir + "/best.xml"));

  // Generation 1 done: slot 0; slot 1 still holds generation 0's checkpoints.
  record.history.push_back(row(1, 2, 1, {1, 2}));
  run.record_islands(record, {island(true, 1, "a1"), island(true, 2, "b1")}, {"cp a1", "cp b1"});
  EXPECT_EQ(read_file(run.checkpoint_path(0, 0)), "cp a1");
  EXPECT_EQ(read_file(run.checkpoint_path(1, 0)), "cp b1");
  EXPECT_EQ(read_file(run.checkpoint_path(0, 1)), "cp a0");
  EXPECT_EQ(read_file(run.checkpoint_path(1, 1)), "cp b0");
  EXPECT_EQ(read_file(run.island_path(1, "best.xml")), "<genome name=\"b1\"/>\n");

  // Generation 2 done: slot 1 again, generation 1's stay in slot 0.
  record.history.push_back(row(2, 2, 1, {1, 2}));
  run.record_islands(record, {island(true, 1, "a2"), island(true, 2, "b2")}, {"cp a2", "cp b2"});
  EXPECT_EQ(read_file(run.checkpoint_path(0, 1)), "cp a2");
  EXPECT_EQ(read_file(run.checkpoint_path(0, 0)), "cp a1");
}

TEST(ArchipelagoDirectory, CommitWritesTheCombinedFilesAndTheRecordLast) {
  const test::ScratchDir scratch("archipelago_directory");
  const std::string dir = scratch / "run";
  ArchipelagoRecord record = new_record(2);
  const ArchipelagoDirectory run = ArchipelagoDirectory::create(dir, small_config(), record);
  record.history = {row(0, 3, 1, {2, 3}), row(1, 4, 0, {4, 3}), row(2, 4, 0, {4, 3})};
  record.migrations = {{2, 0, 1, true, ""}, {2, 1, 0, false, "no room: the island keeps one of its own"}};
  run.commit(record, {island(true, 4, "a"), island(true, 3, "b")});
  EXPECT_EQ(read_file(dir + "/history.csv"), combined_history_csv(record.history));
  EXPECT_EQ(read_file(dir + "/migration.log"),
            "generation\tfrom\tto\tresult\treason\n"
            "2\t0\t1\taccepted\t\n"
            "2\t1\t0\trejected\tno room: the island keeps one of its own\n");
  const nlohmann::json j = record_file(dir);
  EXPECT_EQ(j.at("generations_done"), 3);
  EXPECT_EQ(j.at("checkpoint_slot"), 1);  // where record_islands put generation 2's checkpoints
  EXPECT_EQ(j.at("history").size(), 3u);
  EXPECT_EQ(j.at("migrations").size(), 2u);
  EXPECT_TRUE(j.at("stopped").is_null());
}

TEST(ArchipelagoDirectory, BestXmlIsTheBestIslandsAValidOneBeforeAFitterInvalidOne) {
  const test::ScratchDir scratch("archipelago_directory");
  const std::string dir = scratch / "run";
  ArchipelagoRecord record = new_record(4);
  const ArchipelagoDirectory run = ArchipelagoDirectory::create(dir, small_config(), record);
  record.history = {row(0, 1, 0, {1, 1, 1, 1})};
  const auto best_after = [&](const std::vector<IslandReport>& reports) {
    run.commit(record, reports);
    return read_file(dir + "/best.xml");
  };
  EXPECT_EQ(best_after({island(true, 2, "a"), island(true, 7, "b"), island(false, 90, "c"), island(true, 5, "d")}),
            "<genome name=\"b\"/>\n");
  EXPECT_EQ(best_after({island(false, 2, "a"), island(false, 7, "b"), island(false, 3, "c"), island(true, 1, "d")}),
            "<genome name=\"d\"/>\n");
  // Equals: the lowest island keeps it.
  EXPECT_EQ(best_after({island(true, 5, "a"), island(true, 7, "b"), island(true, 7, "c"), island(true, 1, "d")}),
            "<genome name=\"b\"/>\n");
}

}  // namespace
}  // namespace snakebot::cluster
