// Tests for the directory lock (core/dir_lock.h) as every writing command takes it: cli/cmd_evolve.cpp
// (gp/run_directory.cpp), cli/cmd_experiment.cpp (experiment/experiment.cpp), cli/cmd_replay.cpp
// (report/replay_directory.cpp), cli/cmd_report.cpp (report/run_report.cpp).
// A second writer on a directory another process holds exits 2 at once with one line naming the directory
// and the holder, and the directory is unchanged; a killed writer's directory is taken by the next one;
// readers are not blocked. Tiny budgets: population 8, generation 0..1, 20-step trials.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "support/lock_holder.h"
#include "support/run_cli.h"
#include "support/scratch_dir.h"

namespace snakebot::test {
namespace {

namespace fs = std::filesystem;

const std::string kTiny = "--set gp.population=8 --set gp.generations=1 --set trial.steps=20 --threads 1 --quiet";

std::string q(const std::string& path) { return "'" + path + "'"; }

// A finished tiny run in `dir`.
void make_run(const std::string& dir) {
  const CliRun r = run_snakebot("evolve " + kTiny + " --seed 3 --out " + q(dir));
  ASSERT_EQ(r.status, 0) << r.err;
}

// A run SIGKILLed after generation 1's outputs, before its checkpoint (gp/run_directory.cpp's test hook):
// resumable from generation 0's checkpoint.
void kill_a_run_before_its_second_checkpoint(const std::string& dir) {
  ::setenv("SNAKEBOT_TEST_KILL_BEFORE_CHECKPOINT", "1", 1);
  const CliRun r = run_snakebot("evolve " + kTiny + " --set gp.generations=3 --seed 3 --out " + q(dir));
  ::unsetenv("SNAKEBOT_TEST_KILL_BEFORE_CHECKPOINT");
  ASSERT_NE(r.status, 0) << r.err;  // killed: no exit status
  ASSERT_TRUE(fs::exists(dir + "/checkpoint.json"));
}

// What every refused writer prints: one line naming the directory and the holder.
void expect_refused(const CliRun& r, const std::string& dir, pid_t holder) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("snakebot: " + dir + ": ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("in use by pid " + std::to_string(holder) + " on "), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

// `command` (a snakebot command line after the binary) refused on `dir` while another process holds it,
// and `dir` byte for byte as before.
void expect_refused_while_held(const std::string& dir, const std::string& command) {
  const LockHolder holder(dir);
  ASSERT_TRUE(holder.held());
  const auto before = snapshot(dir);
  const auto start = std::chrono::steady_clock::now();
  expect_refused(run_snakebot(command), dir, holder.pid());
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));  // at once, no trial run
  EXPECT_EQ(snapshot(dir), before);
}

TEST(OneWriterPerDirectory, ASecondEvolveIntoAHeldDirectoryExitsTwoAndChangesNothing) {
  ScratchDir scratch("lock_evolve");
  const std::string dir = scratch / "x";
  fs::create_directories(dir);
  std::ofstream(dir + "/notes.txt") << "mine\n";
  expect_refused_while_held(dir, "evolve " + kTiny + " --seed 4 --out " + q(dir));
}

TEST(OneWriterPerDirectory, TwoEvolvesStartedAtOnceOnOneOutLeaveTheFirstsRunAlone) {
  ScratchDir scratch("lock_two_evolves");
  const std::string dir = scratch / "x";
  // The first: a run long enough to be under way when the second starts (killed at the end).
  const pid_t first = ::fork();
  if (first == 0) {
    std::freopen("/dev/null", "w", stderr);
    ::execl(SNAKEBOT_BINARY, SNAKEBOT_BINARY, "evolve", "--set", "gp.population=8", "--set", "gp.generations=1000",
            "--set", "gp.stagnation=1000", "--set", "trial.steps=20", "--threads", "1", "--quiet", "--seed", "3",
            "--out", dir.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (slurp(dir + "/.lock").find("pid ") == std::string::npos && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const CliRun second = run_snakebot("evolve " + kTiny + " --seed 4 --out " + q(dir));
  ::kill(first, SIGKILL);
  ::waitpid(first, nullptr, 0);
  expect_refused(second, dir, first);
  EXPECT_NE(second.err.find("--seed 3"), std::string::npos) << second.err;  // the holder's command
  // Every file is the first run's: its seed, not the second's.
  EXPECT_NE(slurp(dir + "/config.toml").find("seed = 3\n"), std::string::npos);
}

TEST(OneWriterPerDirectory, AResumeOfAHeldRunExitsTwoAndChangesNothing) {
  ScratchDir scratch("lock_resume");
  const std::string dir = scratch / "run";
  kill_a_run_before_its_second_checkpoint(dir);
  std::ofstream(dir + "/history.csv.tmp.999999") << "a temporary of the killed run, which a resume removes\n";
  expect_refused_while_held(dir, "evolve --resume " + q(dir) + " --threads 1 --quiet");
}

TEST(OneWriterPerDirectory, AKilledWritersRunIsResumedByTheNextWriterAndLeftWithoutALockFile) {
  ScratchDir scratch("lock_killed");
  const std::string dir = scratch / "run";
  kill_a_run_before_its_second_checkpoint(dir);
  ASSERT_TRUE(fs::exists(dir + "/.lock"));  // left by the killed writer, holding no lock
  const CliRun resumed = run_snakebot("evolve --resume " + q(dir) + " --threads 1 --quiet");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_TRUE(fs::exists(dir + "/stopped.json"));
  EXPECT_FALSE(fs::exists(dir + "/.lock"));
}

TEST(OneWriterPerDirectory, AnExperimentIntoAHeldDirectoryExitsTwoAndChangesNothing) {
  ScratchDir scratch("lock_experiment");
  expect_refused_while_held(
      scratch / "exp", "experiment sidewinding --runs 1 --grid-levels 1 " + kTiny + " --out " + q(scratch / "exp"));
}

TEST(OneWriterPerDirectory, APaperIntoAHeldDirectoryExitsTwoAndChangesNothing) {
  ScratchDir scratch("lock_paper");
  const std::string dir = scratch / "full";
  fs::create_directories(dir + "/sidewinding");
  std::ofstream(dir + "/paper.html") << "<p>an earlier page</p>\n";
  expect_refused_while_held(dir, "experiment paper " + kTiny + " --out " + q(dir));
}

TEST(OneWriterPerDirectory, AReplayIntoAHeldDirectoryExitsTwoAndChangesNothing) {
  ScratchDir scratch("lock_replay");
  const std::string genome = std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/sidewinding.xml";
  expect_refused_while_held(scratch / "replay",
                            "replay " + q(genome) + " --set trial.steps=20 --out " + q(scratch / "replay"));
}

TEST(OneWriterPerDirectory, AReportOfAHeldRunExitsTwoAndChangesNothing) {
  ScratchDir scratch("lock_report");
  make_run(scratch / "run");
  EXPECT_FALSE(fs::exists(scratch / "run/.lock"));  // a finished writer leaves none
  expect_refused_while_held(scratch / "run", "report " + q(scratch / "run"));
}

TEST(OneWriterPerDirectory, AWriterInsideADirectoryAnotherProcessHoldsIsRefused) {
  ScratchDir scratch("lock_inside");
  const std::string campaign = scratch / "campaign", run = campaign + "/runs/run_01";
  make_run(run);
  const LockHolder holder(campaign);
  ASSERT_TRUE(holder.held());
  const auto before = snapshot(campaign);
  for (const std::string& command : {"report " + q(run), "evolve --resume " + q(run) + " --quiet"}) {
    const CliRun r = run_snakebot(command);
    expect_refused(r, run, holder.pid());
    EXPECT_NE(r.err.find(": inside " + fs::canonical(campaign).string() + ", in use by"), std::string::npos) << r.err;
  }
  EXPECT_EQ(snapshot(campaign), before);
}

TEST(OneWriterPerDirectory, ReadersOfAHeldRunAreNotBlocked) {
  ScratchDir scratch("lock_readers");
  make_run(scratch / "run");
  const LockHolder holder(scratch / "run");
  ASSERT_TRUE(holder.held());
  const std::string best = q(scratch / "run/best.xml");
  for (const std::string& command : {"eval " + best + " --set trial.steps=20", "validate " + best}) {
    const CliRun r = run_snakebot(command);
    EXPECT_EQ(r.status, 0) << command << ": " << r.err;
  }
}

}  // namespace
}  // namespace snakebot::test
