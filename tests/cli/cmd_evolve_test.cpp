// Tests for cli/cmd_evolve.cpp, cli/stop_signal.cpp, experiment/evolve_run.cpp, gp/run_directory.cpp.
// `snakebot evolve` as a user runs it: the run directory's files, a run killed with SIGKILL (mid-generation,
// or between a generation's outputs and its checkpoint) or stopped with SIGINT or SIGTERM and then resumed
// ends exactly like an uninterrupted one, and bad input is one stderr line with exit status 2. Small
// budget: population 16, generations 0..3, 60-step trials.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/config.h"
#include "gp/checkpoint.h"
#include "gp/genome_xml.h"
#include "support/scratch_dir.h"

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kSmallRun = {"--set", "gp.population=16", "--set",  "gp.generations=3",
                                            "--set", "trial.steps=60",   "--seed", "7"};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Child {
  pid_t pid = -1;
  fs::path out, err;
};

struct Finished {
  int status = -1;  // exit status, or -signal when killed
  std::string out, err;
};

void expect_same_run(const fs::path& a, const fs::path& b);

class GpEvolveCli : public ::testing::Test {
 protected:
  void expect_an_edited_run_resumes(const std::string& name, const std::function<std::string(std::string)>& edit);
  const snakebot::test::ScratchDir scratch{"evolve_cli"};
  const fs::path& base = scratch.path();
  int launches = 0;

  // Starts `snakebot evolve ARGS...` with stdout and stderr in files, and `env` (NAME, value) added to its
  // environment.
  Child start(const std::vector<std::string>& args, const std::vector<std::pair<std::string, std::string>>& env = {}) {
    Child c;
    c.out = base / fmt_name("out");
    c.err = base / fmt_name("err");
    ++launches;
    std::vector<std::string> argv_s = {SNAKEBOT_BINARY, "evolve"};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    c.pid = ::fork();
    if (c.pid == 0) {
      for (const auto& [name, value] : env) ::setenv(name.c_str(), value.c_str(), 1);
      std::freopen(c.out.c_str(), "w", stdout);
      std::freopen(c.err.c_str(), "w", stderr);
      std::vector<char*> argv;
      for (auto& a : argv_s) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    return c;
  }
  std::string fmt_name(const char* what) const { return std::to_string(launches) + "." + what; }

  Finished wait(const Child& c) {
    int raw = 0;
    ::waitpid(c.pid, &raw, 0);
    Finished f;
    f.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -WTERMSIG(raw);
    f.out = slurp(c.out);
    f.err = slurp(c.err);
    return f;
  }
  Finished run(const std::vector<std::string>& args) { return wait(start(args)); }

  // Runs `args` into NAME1 on one thread and NAME2 on two, expects both to succeed with the same run, and
  // returns the one-thread run (its files are in base / NAME1).
  Finished run_on_one_and_two_threads(const std::vector<std::string>& args, const std::string& name) {
    std::vector<std::string> one = args, two = args;
    one.insert(one.end(), {"--out", (base / (name + "1")).string(), "--threads", "1"});
    two.insert(two.end(), {"--out", (base / (name + "2")).string(), "--threads", "2"});
    const Finished f1 = run(one), f2 = run(two);
    EXPECT_EQ(f1.status, 0) << f1.err;
    EXPECT_EQ(f2.status, 0) << f2.err;
    expect_same_run(base / (name + "1"), base / (name + "2"));
    return f1;
  }

  std::vector<std::string> small_run(const fs::path& out) {
    std::vector<std::string> args = kSmallRun;
    args.insert(args.end(), {"--out", out.string(), "--threads", "2", "--quiet"});
    return args;
  }

  // Ctrl-C (SIGINT) and SIGTERM stop cleanly: the current generation is finished and checkpointed, exit
  // 130 with the resume command; resuming reaches the result of the uninterrupted run in `whole`.
  void stop_cleanly_and_resume(int signal, const fs::path& whole, const fs::path& stopped) {
    const Child s = start(small_run(stopped));
    wait_for(stopped / "checkpoint.json");
    ::kill(s.pid, signal);
    const Finished sf = wait(s);
    EXPECT_EQ(sf.status, 130) << sf.err;
    EXPECT_NE(sf.err.find("snakebot evolve --resume " + stopped.string()), std::string::npos) << sf.err;
    const Finished sr = run({"--resume", stopped.string(), "--quiet"});
    ASSERT_EQ(sr.status, 0) << sr.err;
    expect_same_run(whole, stopped);
  }

  // Waits until `file` exists (the first checkpoint) and returns at once, mid-generation 1.
  static void wait_for(const fs::path& file) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!fs::exists(file) && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_TRUE(fs::exists(file));
  }
};

// history.csv without its last column (seconds, the only one that depends on the machine's load).
std::string history_without_seconds(const fs::path& dir) {
  std::istringstream in(slurp(dir / "history.csv"));
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

void expect_same_run(const fs::path& a, const fs::path& b) {
  EXPECT_EQ(history_without_seconds(a), history_without_seconds(b));
  EXPECT_EQ(slurp(a / "best.xml"), slurp(b / "best.xml"));
  EXPECT_EQ(slurp(a / "best.json"), slurp(b / "best.json"));
  for (int g = 0; g <= 3; ++g) {
    const std::string name = "generations/gen_00" + std::to_string(g) + "_best.xml";
    EXPECT_EQ(slurp(a / name), slurp(b / name)) << name;
  }
}

TEST_F(GpEvolveCli, KilledOrInterruptedRunsResumeToTheUninterruptedResult) {
  const fs::path whole = base / "whole", killed = base / "killed", stopped = base / "stopped";
  const Finished w = run(small_run(whole));
  ASSERT_EQ(w.status, 0) << w.err;
  EXPECT_NE(w.out.find("evolve: stopped after generation 3"), std::string::npos) << w.out;
  EXPECT_TRUE(w.err.empty()) << w.err;  // --quiet

  // The run directory.
  for (const char* f : {"config.toml", "history.csv", "best.xml", "best.json", "checkpoint.json", "convergence.svg",
                        "report.html", "replay/report.html", "replay/top_view.svg"})
    EXPECT_TRUE(fs::exists(whole / f)) << f;
  const snakebot::Config config = snakebot::load_config({(whole / "config.toml").string()});
  EXPECT_EQ(config.gp.population, 16);
  EXPECT_EQ(config.gp.seed, 7);
  EXPECT_EQ(config.trial.steps, 60);
  EXPECT_EQ(history_without_seconds(whole).substr(0, 30), "generation,best,mean,median,wo");
  const std::string history = slurp(whole / "history.csv");
  EXPECT_EQ(std::count(history.begin(), history.end(), '\n'), 5);  // header + generations 0..3
  snakebot::gp::read_genome_file((whole / "best.xml").string());   // valid by the schema
  const auto best = nlohmann::json::parse(slurp(whole / "best.json"));
  for (const char* key : {"fitness", "distance", "velocity", "heading_deg", "valid", "flags", "genome"})
    EXPECT_TRUE(best.contains(key)) << key;
  EXPECT_NE(slurp(whole / "best.xml").find("seed=\"7\""), std::string::npos);

  // SIGKILL in the middle of generation 1, then resume.
  const Child k = start(small_run(killed));
  wait_for(killed / "checkpoint.json");
  ::kill(k.pid, SIGKILL);
  EXPECT_EQ(wait(k).status, -SIGKILL);
  const Finished kr = run({"--resume", killed.string(), "--threads", "1"});
  ASSERT_EQ(kr.status, 0) << kr.err;
  EXPECT_NE(kr.err.find("resuming"), std::string::npos) << kr.err;
  expect_same_run(whole, killed);

  // Ctrl-C: the current generation is finished and checkpointed, exit 130, then resume.
  stop_cleanly_and_resume(SIGINT, whole, stopped);

  // A finished run cannot be resumed, and its directory is not reused for a new run.
  const Finished again = run({"--resume", whole.string()});
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("already finished"), std::string::npos) << again.err;
  const Finished reuse = run(small_run(whole));
  EXPECT_EQ(reuse.status, 2);
  EXPECT_NE(reuse.err.find("--resume"), std::string::npos) << reuse.err;
}

TEST_F(GpEvolveCli, SigtermStopsAfterTheGenerationAndTheRunResumesToTheUninterruptedResult) {
  const fs::path whole = base / "whole", stopped = base / "stopped";
  ASSERT_EQ(run(small_run(whole)).status, 0);

  // SIGTERM (what a batch system or `kill` sends) is Ctrl-C's clean stop: exit 130 with the checkpoint of
  // the last finished generation.
  stop_cleanly_and_resume(SIGTERM, whole, stopped);
}

TEST_F(GpEvolveCli, AKillBetweenAGenerationsOutputsAndItsCheckpointResumesToTheUninterruptedResult) {
  const fs::path whole = base / "whole", killed = base / "killed";
  ASSERT_EQ(run(small_run(whole)).status, 0);

  // Killed with generation 1's outputs written and its checkpoint not: the run directory is one
  // generation ahead of its checkpoint, and the resume redoes generation 1 over those outputs.
  const Child k = start(small_run(killed), {{"SNAKEBOT_TEST_KILL_BEFORE_CHECKPOINT", "1"}});
  EXPECT_EQ(wait(k).status, -SIGKILL);
  EXPECT_TRUE(fs::exists(killed / "generations/gen_001_best.xml"));
  const std::string history = slurp(killed / "history.csv");
  EXPECT_EQ(std::count(history.begin(), history.end(), '\n'), 3);  // header + generations 0 and 1
  EXPECT_EQ(snakebot::gp::read_checkpoint((killed / "checkpoint.json").string()).state.history.size(), 1u);
  const Finished kr = run({"--resume", killed.string(), "--quiet"});
  ASSERT_EQ(kr.status, 0) << kr.err;
  expect_same_run(whole, killed);
}

// A run killed between a generation's outputs and its checkpoint, whose config.toml and checkpoint are
// then rewritten by `edit` (as an older version would have written them), resumes to the uninterrupted result.
void GpEvolveCli::expect_an_edited_run_resumes(const std::string& name,
                                               const std::function<std::string(std::string)>& edit) {
  const fs::path whole = base / "whole", older = base / name;
  if (!fs::exists(whole / "best.xml")) {
    ASSERT_EQ(run(small_run(whole)).status, 0);
  }
  const Child k = start(small_run(older), {{"SNAKEBOT_TEST_KILL_BEFORE_CHECKPOINT", "1"}});
  EXPECT_EQ(wait(k).status, -SIGKILL);
  const std::string config = edit(slurp(older / "config.toml"));  // read before the file is rewritten
  std::ofstream(older / "config.toml") << config;
  nlohmann::json checkpoint = nlohmann::json::parse(slurp(older / "checkpoint.json"));
  checkpoint["config_toml"] = edit(checkpoint.at("config_toml").get<std::string>());
  std::ofstream(older / "checkpoint.json") << checkpoint.dump();
  const Finished r = run({"--resume", older.string(), "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  expect_same_run(whole, older);
}

// A run written by a version without some config key (neither its config.toml nor its checkpoint has the
// line) resumes under one that has it, to the uninterrupted result: the key reads its default.
TEST_F(GpEvolveCli, ARunFromBeforeANewConfigKeyResumes) {
  expect_an_edited_run_resumes("older", [](std::string text) {
    const std::string line = "mode = \"limp\"\n";
    EXPECT_NE(text.find(line), std::string::npos);
    if (text.find(line) != std::string::npos) text.erase(text.find(line), line.size());
    return text;
  });
}

// An ODE run recorded while a MuJoCo default was different (the campaign's runs carry mujoco.servo =
// "explicit", the default before the constraint servo) resumes: the key was never read by its engine.
TEST_F(GpEvolveCli, AnOdeRunRecordedUnderAnOldMujocoDefaultResumes) {
  expect_an_edited_run_resumes("old_mujoco_default",
                               [](const std::string& text) { return text + "\n[mujoco]\nservo = \"explicit\"\n"; });
}

TEST_F(GpEvolveCli, ProgressLinesAndPreset) {
  const fs::path dir = base / "progress";
  const Finished f = run({"--preset", "sidewinding", "--set", "gp.population=6", "--set", "gp.generations=1", "--set",
                          "trial.steps=20", "--out", dir.string()});
  ASSERT_EQ(f.status, 0) << f.err;
  EXPECT_NE(f.err.find("gen   0/1  best "), std::string::npos) << f.err;
  EXPECT_NE(f.err.find("gen   1/1  best "), std::string::npos) << f.err;
  EXPECT_NE(f.err.find(" new + "), std::string::npos) << f.err;
  EXPECT_NE(f.err.find("eta <= "), std::string::npos) << f.err;
  EXPECT_NE(slurp(dir / "config.toml").find("task = \"any\""), std::string::npos);
}

TEST_F(GpEvolveCli, InitSerpenoidsStartTheRunWithRandomSerpenoidsTheSameOnAnyNumberOfThreads) {
  // A generation 0 of serpenoids only, through the real trial: the best is a compound serpenoid (the
  // genome of gp/serpenoid_genome.h, parameters within its box) that moves, and the run repeats itself.
  const std::vector<std::string> args = {
      "--set",          "gp.population=6", "--set", "gp.generations=0", "--set", "gp.init_serpenoids=6", "--set",
      "trial.steps=60", "--seed",          "7",     "--quiet"};
  const Finished f1 = run_on_one_and_two_threads(args, "serpenoids");
  ASSERT_EQ(f1.status, 0) << f1.err;
  const snakebot::gp::Genome best = snakebot::gp::read_genome_file((base / "serpenoids1" / "best.xml").string());
  // mul(a_h, sin(add(mul(w_t, time), mul(w_s, segment_ID)))), w_s above 2 as mul(c, Pi): 10 or 12 nodes
  ASSERT_TRUE(best.h.nodes.size() == 10u || best.h.nodes.size() == 12u) << best.h.nodes.size();
  EXPECT_EQ(best.h.nodes[0].op, snakebot::gp::Op::Mul);
  EXPECT_EQ(best.h.nodes[2].op, snakebot::gp::Op::Sin);
  const double amp_h = best.h.nodes[1].value;
  EXPECT_GE(amp_h, 0.0);
  EXPECT_LE(amp_h, 50 * 3.14159266 / 180);
  const auto score = nlohmann::json::parse(slurp(base / "serpenoids1" / "best.json"));
  EXPECT_GT(score["fitness"].get<double>(), 0.0) << score.dump();
}

TEST_F(GpEvolveCli, ACrs2MemeticStepUnderATrialBudgetStopsOnItTheSameOnAnyNumberOfThreads) {
  // Serpenoids, CRS2 on the best one's constants every generation (8 trials), and a budget of 30 trials:
  // the run stops after the generation that reaches it, says so, and repeats itself on two threads.
  const std::vector<std::string> args = {"--set",  "gp.population=6",
                                         "--set",  "gp.init_serpenoids=6",
                                         "--set",  "gp.local_search_every=1",
                                         "--set",  "gp.local_search_trials=8",
                                         "--set",  "gp.max_trials=30",
                                         "--set",  "trial.steps=60",
                                         "--set",  "gp.target_fitness=1e9",
                                         "--set",  "gp.local_search_method=\"crs2\"",
                                         "--seed", "7",
                                         "--quiet"};
  const Finished f1 = run_on_one_and_two_threads(args, "budget");
  ASSERT_EQ(f1.status, 0) << f1.err;
  EXPECT_NE(f1.out.find("(trial budget 30 spent)"), std::string::npos) << f1.out;
  const auto stopped = nlohmann::json::parse(slurp(base / "budget1" / "stopped.json"));
  EXPECT_EQ(stopped["stop"], "trial budget 30 spent");
  std::istringstream history(slurp(base / "budget1" / "history.csv"));
  std::string line;
  std::getline(history, line);  // the header; evaluations is the 8th column
  std::vector<int> evaluations;
  while (std::getline(history, line)) {
    std::stringstream row(line);
    std::string cell;
    for (int column = 0; column < 8; ++column) std::getline(row, cell, ',');
    evaluations.push_back(std::stoi(cell));
  }
  ASSERT_GE(evaluations.size(), 2u);
  EXPECT_GT(evaluations[0], 6);  // generation 0's search spent trials beyond the population's
  int spent = 0;
  for (int e : evaluations) spent += e;
  EXPECT_GE(spent, 30);
  EXPECT_LT(spent - evaluations.back(), 30);  // the generation before had not reached the budget
}

TEST_F(GpEvolveCli, BadInputIsOneLineAndStatusTwo) {
  const fs::path empty = base / "empty";
  fs::create_directories(empty);
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--resume", empty.string()}, "no checkpoint.json"},
      {{"--resume", empty.string(), "--set", "gp.population=4"}, "cannot be combined with --resume"},
      {{"--seed-genomes", (base / "missing").string(), "--out", (base / "x").string()}, "not a directory"},
      {{"--seed-genomes", empty.string(), "--out", (base / "x").string()}, "no *.xml"},
      {{"--preset", "nonsense", "--out", (base / "x").string()}, "unknown preset"},
      {{"--preset", "sidewinding", "--config", "f.toml", "--out", (base / "x").string()}, "excludes"},
      {{"--set", "gp.population=oops", "--out", (base / "x").string()}, "gp.population"},
      {{"--threads", "0", "--out", (base / "x").string()}, "--threads"},
      {{"--set", "gp.init_serpenoids=201", "--out", (base / "x").string()}, "gp.init_serpenoids (201) exceeds"},
  };
  for (const auto& [args, expected] : cases) {
    const Finished f = run(args);
    EXPECT_EQ(f.status, 2) << args[0] << " " << f.err;
    EXPECT_EQ(std::count(f.err.begin(), f.err.end(), '\n'), 1) << f.err;
    EXPECT_NE(f.err.find(expected), std::string::npos) << f.err;
  }
  EXPECT_FALSE(fs::exists(base / "x"));  // nothing is created for a run that never starts
}

}  // namespace
