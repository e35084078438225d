// Tests for gp/run_directory.cpp, a run's directory: created and locked with its config.toml, each generation's
// outputs and then its checkpoint recorded, a finished run's stopped.json, and the rules of a resume (a
// checkpoint is needed, the configurations must agree, a finished run is not resumed, stale temporaries go).
// The trials are a fake (fitness = tree size, no physics), so that runs take milliseconds.
#include "gp/run_directory.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/error.h"
#include "core/files.h"
#include "gp/checkpoint.h"
#include "gp/genome_xml.h"
#include "support/error_of.h"
#include "support/lock_holder.h"
#include "support/scratch_dir.h"

namespace snakebot::gp {
namespace {

namespace fs = std::filesystem;

using test::error_of;

// Generations 0, 1 and 2 of 8 genomes; nothing stops the run before the generation limit.
Config small_run() {
  return load_config({}, {"gp.population=8", "gp.generations=2", "gp.stagnation=100", "gp.target_fitness=1e9",
                          "gp.init_serpenoids=0", "gp.seed=7"});
}

Score size_fitness(const Genome& g) {
  Score r;
  r.fitness = static_cast<double>(g.h.nodes.size() + g.v.nodes.size());
  r.trial.heading_deg = 45;
  return r;
}

// Runs `state` recording every generation into `run`, until the run ends or `stop_after` generations ran.
bool run_recorded(const RunDirectory& run, RunState& state, int stop_after = 1000) {
  Engine engine(run.config().gp, size_fitness, 1);
  int done = 0;
  return engine.run(
      state,
      [&](const RunState& s, std::span<const Individual> evaluated) {
        run.record(s, evaluated);
        ++done;
      },
      [&] { return done >= stop_after; });
}

TEST(RunDirectory, CreateMakesTheDirectoryWithItsConfigAndHoldsItsLock) {
  const test::ScratchDir scratch("run_directory");
  const std::string dir = scratch / "a/run";
  const Config config = small_run();
  {
    RunDirectory run = RunDirectory::create(dir, config);
    EXPECT_EQ(run.dir(), dir);
    EXPECT_EQ(run.path("best.xml"), dir + "/best.xml");
    EXPECT_TRUE(fs::is_directory(dir + "/generations"));
    EXPECT_EQ(read_file(dir + "/config.toml"), to_toml(config));
    EXPECT_EQ(to_toml(run.config()), to_toml(config));
    EXPECT_TRUE(fs::exists(dir + "/.lock"));  // held while the run lives
    std::optional<RunDirectory> copy(run);    // copies share the lock
    { const RunDirectory moved = std::move(run); }
    EXPECT_TRUE(fs::exists(dir + "/.lock"));  // one copy is still alive
  }
  // Released with the last copy; a new run may start there, as nothing was recorded.
  EXPECT_FALSE(fs::exists(dir + "/.lock"));
  EXPECT_NO_THROW(RunDirectory::create(dir, config));
}

TEST(RunDirectory, ADirectoryAnotherProcessHoldsIsRefused) {
  const test::ScratchDir scratch("run_directory");
  const std::string dir = scratch / "run";
  const test::LockHolder holder(dir);
  ASSERT_TRUE(holder.held());
  EXPECT_NE(error_of([&] { RunDirectory::create(dir, small_run()); }).find("in use by pid"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir + "/config.toml"));
}

TEST(RunDirectory, EveryGenerationIsRecordedAndAFinishedRunSaysWhyItStopped) {
  const test::ScratchDir scratch("run_directory");
  const std::string dir = scratch / "run";
  RunState state;
  const RunDirectory run = RunDirectory::start(dir, small_run(), "", state);
  EXPECT_EQ(state.generation, 0);
  EXPECT_EQ(state.population.size(), 8u);
  ASSERT_TRUE(run_recorded(run, state));
  ASSERT_EQ(state.generation, 2);  // generations 0, 1, 2: the limit
  for (int g = 0; g <= 2; ++g) EXPECT_TRUE(fs::exists(fmt::format("{}/generations/gen_{:03d}_best.xml", dir, g))) << g;
  EXPECT_FALSE(fs::exists(dir + "/generations/gen_003_best.xml"));
  // best.xml is the best of the run, and best.json its trial, where it came from and when.
  EXPECT_EQ(canonical(read_genome_file(dir + "/best.xml")), canonical(state.best->genome));
  const nlohmann::json best = nlohmann::json::parse(read_file(dir + "/best.json"));
  EXPECT_EQ(best.at("genome"), "best.xml");
  EXPECT_EQ(best.at("generation"), state.best_generation);
  EXPECT_EQ(best.at("fitness").get<double>(),
            static_cast<double>(state.best->genome.h.nodes.size() + state.best->genome.v.nodes.size()));
  // history.csv has a header and one row per generation.
  const std::string history = read_file(dir + "/history.csv");
  EXPECT_EQ(std::count(history.begin(), history.end(), '\n'), 4);
  EXPECT_EQ(history.rfind("generation,", 0), 0u);
  // The checkpoint holds the state the run ended in.
  const Checkpoint c = read_checkpoint(dir + "/checkpoint.json");
  EXPECT_EQ(c.config_toml, to_toml(small_run()));
  EXPECT_EQ(c.state.generation, 2);
  EXPECT_EQ(c.state.stopped, StopReason::Generations);
  EXPECT_EQ(read_stopped_record(dir), "generation limit 2 reached");
  EXPECT_EQ(nlohmann::json::parse(read_file(dir + "/stopped.json")).at("generation"), 2);
  // No temporary is left behind.
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

TEST(RunDirectory, ADirectoryThatHoldsARunIsNotStartedAgain) {
  const test::ScratchDir scratch("run_directory");
  const std::string dir = scratch / "run";
  {
    RunState state;
    const RunDirectory run = RunDirectory::start(dir, small_run(), "", state);
    run_recorded(run, state, 1);
  }
  const std::string before = read_file(dir + "/checkpoint.json");
  EXPECT_EQ(
      error_of([&] { RunDirectory::create(dir, small_run()); }),
      dir + ": already holds a run (checkpoint.json); continue it with --resume " + dir + " or choose another --out");
  EXPECT_EQ(read_file(dir + "/checkpoint.json"), before);
}

TEST(RunDirectory, AnInterruptedRunResumesWhereItStoppedAndEndsAsAnUninterruptedOne) {
  const test::ScratchDir scratch("run_directory");
  const std::string whole = scratch / "whole", parts = scratch / "parts";
  RunState uninterrupted;
  ASSERT_TRUE(run_recorded(RunDirectory::start(whole, small_run(), "", uninterrupted), uninterrupted));
  {
    RunState state;
    const RunDirectory run = RunDirectory::start(parts, small_run(), "", state);
    EXPECT_FALSE(run_recorded(run, state, 1));  // stopped after generation 0
  }
  // A run killed while replacing its files leaves temporaries; a resume removes them.
  std::ofstream(parts + "/history.csv.tmp.12345") << "half";
  std::ofstream(parts + "/generations/gen_001_best.xml.tmp.12345") << "half";
  RunState state;
  const RunDirectory run = RunDirectory::resume(parts, state);
  EXPECT_FALSE(fs::exists(parts + "/history.csv.tmp.12345"));
  EXPECT_FALSE(fs::exists(parts + "/generations/gen_001_best.xml.tmp.12345"));
  EXPECT_EQ(to_toml(run.config()), to_toml(small_run()));  // from config.toml
  EXPECT_EQ(state.history.size(), 1u);
  ASSERT_TRUE(run_recorded(run, state));
  // The same end as the run that was not interrupted (but for the wall times).
  EXPECT_EQ(state.generation, uninterrupted.generation);
  EXPECT_EQ(canonical(state.best->genome), canonical(uninterrupted.best->genome));
  ASSERT_EQ(state.population.size(), uninterrupted.population.size());
  for (std::size_t i = 0; i < state.population.size(); ++i)
    EXPECT_EQ(canonical(state.population[i]), canonical(uninterrupted.population[i])) << i;
  EXPECT_EQ(read_file(parts + "/best.xml"), read_file(whole + "/best.xml"));
  EXPECT_EQ(read_stopped_record(parts), read_stopped_record(whole));
}

TEST(RunDirectory, AResumeNeedsACheckpointOfTheSameConfigurationAndAnUnfinishedRun) {
  const test::ScratchDir scratch("run_directory");
  const std::string missing = scratch / "missing";
  RunState state;
  EXPECT_EQ(error_of([&] { RunDirectory::resume(missing, state); }),
            missing + ": no checkpoint.json, nothing to resume (a run writes it after its first generation)");
  EXPECT_FALSE(fs::exists(missing));  // not created by the attempt

  const std::string dir = scratch / "run";
  {
    RunState s;
    run_recorded(RunDirectory::start(dir, small_run(), "", s), s, 1);
  }
  // config.toml edited after the run started: the run's configuration is the checkpoint's, and they differ.
  const std::string saved = read_file(dir + "/config.toml");
  write_file_atomically(dir + "/config.toml", to_toml(load_config({}, {"gp.population=8", "gp.seed=8"})));
  EXPECT_EQ(error_of([&] { RunDirectory::resume(dir, state); }),
            dir + "/config.toml: differs from the configuration saved in " + dir +
                "/checkpoint.json; a run resumes with its own configuration");
  write_file_atomically(dir + "/config.toml", saved);
  {
    RunState s;
    const RunDirectory run = RunDirectory::resume(dir, s);
    ASSERT_TRUE(run_recorded(run, s));
  }
  EXPECT_EQ(error_of([&] { RunDirectory::resume(dir, state); }),
            dir + ": the run already finished at generation 2 (generation limit 2 reached); nothing to resume");
}

TEST(RunDirectory, SeedGenomesFillTheFirstSlotsAndABadOneLeavesNothing) {
  const test::ScratchDir scratch("run_directory");
  const std::string seeds = scratch / "seeds";
  fs::create_directory(seeds);
  const std::string xml = R"(<genome><GenH><sin><time/></sin></GenH><GenV><const value="0.5"/></GenV></genome>)";
  std::ofstream(seeds + "/a.xml") << xml;
  RunState state;
  { const RunDirectory run = RunDirectory::start(scratch / "run", small_run(), seeds, state); }
  EXPECT_EQ(canonical(state.population.at(0)), canonical(parse_genome_xml(xml, "a.xml")));
  EXPECT_EQ(state.population.size(), 8u);

  std::ofstream(seeds + "/b.xml") << "<genome>";
  EXPECT_THROW(RunDirectory::start(scratch / "other", small_run(), seeds, state), UserError);
  EXPECT_FALSE(fs::exists(scratch / "other"));  // read before the directory is made
}

TEST(RunDirectory, TheStoppedRecordReadsBackAndIsCheckedWhenRead) {
  const test::ScratchDir scratch("run_directory");
  const std::string dir = scratch.path().string();
  EXPECT_EQ(read_stopped_record(dir), std::nullopt);
  write_stopped_record(dir, "no improvement for 16 generations", 41);
  EXPECT_EQ(read_stopped_record(dir), "no improvement for 16 generations");
  EXPECT_EQ(nlohmann::json::parse(read_file(dir + "/stopped.json")),
            nlohmann::json::parse(R"({"stop": "no improvement for 16 generations", "generation": 41})"));
  std::ofstream(dir + "/stopped.json") << R"({"generation": 3})";
  EXPECT_EQ(error_of([&] { read_stopped_record(dir); }).rfind(dir + "/stopped.json: not a stopped record: ", 0), 0u);
}

}  // namespace
}  // namespace snakebot::gp
