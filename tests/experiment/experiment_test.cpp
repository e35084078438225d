// Tests for experiment/experiment.cpp: the list of experiments, the summary's common end, and the rules of an
// experiment's directory: a foreign --out is refused before it is locked, a new or empty one is claimed
// (experiment.json), the same settings continue it, more runs grow it, anything else is refused; paper adopts
// a directory of its sections. The runs are tiny and stopped after their first generation (Interrupted).
#include "experiment/experiment.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "core/error.h"
#include "core/files.h"
#include "experiment/summary.h"
#include "support/lock_holder.h"
#include "support/scratch_dir.h"

namespace snakebot::experiment {
namespace {

namespace fs = std::filesystem;

// The UserError message of `f`; "interrupted" when it stopped as asked, "" when it ended.
std::string outcome_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const UserError& e) {
    return e.what();
  } catch (const Interrupted&) {
    return "interrupted";
  }
  return "";
}

// One run of the head experiment on 6 genomes and 10-step trials, stopped once its first generation is done.
ExperimentOptions tiny_head(const std::string& out) {
  ExperimentOptions o;
  o.name = "head";
  o.runs = 1;
  o.seed = 5;
  o.out = out;
  o.quiet = true;
  o.overrides = {"gp.population=6", "trial.steps=10"};
  o.stop_requested = [] { return true; };
  return o;
}

nlohmann::json settings_in(const std::string& dir) {
  return nlohmann::json::parse(read_file(dir + "/experiment.json"));
}

TEST(Experiment, TheExperimentsByName) {
  EXPECT_EQ(experiment_names(), (std::vector<std::string>{"sidewinding", "forward", "tunnel", "head", "robustness",
                                                          "adaptation", "serpenoid", "transfer", "paper"}));
  EXPECT_EQ(experiment_named("tunnel").name, "tunnel");
  EXPECT_TRUE(experiment_named("tunnel").evolves);
  EXPECT_FALSE(experiment_named("robustness").takes_runs);
  EXPECT_EQ(experiment_named("robustness").from, FromDir::Required);
  EXPECT_EQ(outcome_of([] { experiment_named("Head"); }),
            "experiment Head: unknown experiment (known: sidewinding, forward, tunnel, head, robustness, adaptation, "
            "serpenoid, transfer, paper)");
  // Every experiment has its function, and only paper adopts entries.
  for (const Experiment& e : experiments()) {
    EXPECT_NE(e.run, nullptr) << e.name;
    EXPECT_EQ(e.adopts.empty(), e.name != "paper") << e.name;
  }
}

TEST(Experiment, TheOptimizerRunsForItsSearchesOnly) {
  ExperimentOptions o;
  EXPECT_FALSE(runs_optimizer(o));  // the default, grid
  o.search = "optimizer";
  EXPECT_TRUE(runs_optimizer(o));
  o.search = "both";
  EXPECT_TRUE(runs_optimizer(o));
  EXPECT_EQ(search_modes(), (std::vector<std::string>{"grid", "optimizer", "both"}));
}

TEST(Experiment, TheSummaryEndsWithTheCommandsThatReproduceIt) {
  ExperimentOptions o;
  o.name = "head";
  o.out = "results/head";
  o.command_line = "snakebot experiment head --out results/head";
  EXPECT_EQ(experiment_title(o), "Experiment `head`");
  Summary evolving(experiment_title(o));
  finish_summary(evolving, o);
  const std::string md = evolving.markdown();
  EXPECT_NE(md.find("snakebot experiment head --out results/head"), std::string::npos);
  EXPECT_NE(md.find("snakebot report results/head/runs/run_01   # one run's report again"), std::string::npos);
  // An experiment that runs no evolution has no run to report.
  o.name = "robustness";
  Summary computed(experiment_title(o));
  finish_summary(computed, o);
  EXPECT_EQ(computed.markdown().find("snakebot report"), std::string::npos);
}

TEST(Experiment, OptionsAnExperimentDoesNotTakeAreRefusedBeforeAnythingIsWritten) {
  const test::ScratchDir scratch("experiment");
  const std::string out = scratch / "out";
  ExperimentOptions o = tiny_head(out);
  o.name = "robustness";  // no runs, and a --from it needs
  EXPECT_EQ(outcome_of([&] { run_experiment(o); }),
            "experiment robustness: --runs does not apply (it runs no evolution)");
  o.runs.reset();
  EXPECT_EQ(outcome_of([&] { run_experiment(o); }),
            "experiment robustness: needs --from DIR, the directory of a sidewinding experiment (or of genomes)");
  o = tiny_head(out);
  o.runs = 0;
  EXPECT_EQ(outcome_of([&] { run_experiment(o); }), "--runs 0: must be at least 1");
  o = tiny_head(out);
  o.summarize_only = true;
  EXPECT_EQ(outcome_of([&] { run_experiment(o); }), "experiment head: --summarize-only applies to paper only");
  o.name = "paper";
  o.runs.reset();
  EXPECT_EQ(outcome_of([&] { run_experiment(o); }),
            "--out " + out + ": no paper campaign there (no experiment.json) to summarize");
  o = tiny_head(out);
  o.from = scratch.path().string();
  EXPECT_EQ(outcome_of([&] { run_experiment(o); }), "experiment head: --from does not apply");
  o = tiny_head(out);
  o.search = "optimizer";
  EXPECT_EQ(outcome_of([&] { run_experiment(o); }), "experiment head: --search does not apply (serpenoid only)");
  o = tiny_head(out);
  o.overrides.push_back("physics.engine=ode");
  o.name = "transfer";
  o.runs.reset();
  o.from = std::string(SNAKEBOT_SOURCE_DIR) + "/genomes";
  EXPECT_EQ(outcome_of([&] { run_experiment(o); }),
            "experiment transfer: --set physics.engine=ode: the experiment sets physics.engine itself");
  EXPECT_FALSE(fs::exists(out));
}

TEST(Experiment, AForeignDirectoryIsRefusedAsItIs) {
  const test::ScratchDir scratch("experiment");
  std::ofstream(scratch / "notes.txt") << "mine";
  const auto before = test::snapshot(scratch.path());
  EXPECT_EQ(outcome_of([&] { run_experiment(tiny_head(scratch.path().string())); }),
            "--out " + scratch.path().string() + ": exists and is not an experiment directory; choose another --out");
  EXPECT_EQ(test::snapshot(scratch.path()), before);  // not even a lock file
}

TEST(Experiment, ANewOrEmptyDirectoryIsClaimedAndTheSameSettingsContinueIt) {
  const test::ScratchDir scratch("experiment");
  const std::string out = scratch / "a/head";  // created, parents too
  EXPECT_EQ(outcome_of([&] { run_experiment(tiny_head(out)); }), "interrupted");
  const nlohmann::json saved = settings_in(out);
  EXPECT_EQ(saved.at("experiment"), "head");
  EXPECT_EQ(saved.at("runs"), 1);
  EXPECT_EQ(saved.at("seed"), 5);
  EXPECT_FALSE(saved.contains("search"));  // only an optimizer's directory records its settings
  // The configuration is the defaults, the head preset, then --set.
  const Config config = config_from_toml(saved.at("config").get<std::string>(), "experiment.json");
  EXPECT_EQ(config.gp.population, 6);
  EXPECT_EQ(config.trial.steps, 10);
  EXPECT_EQ(to_toml(config), to_toml(load_config({}, {"fitness.task=\"head\"", "gp.population=6", "trial.steps=10"})));
  EXPECT_TRUE(fs::exists(out + "/runs/run_01/checkpoint.json"));  // its first generation
  // The same command continues it.
  EXPECT_EQ(outcome_of([&] { run_experiment(tiny_head(out)); }), "interrupted");
  EXPECT_EQ(settings_in(out), saved);
  // An empty directory is claimed as well (the lock file the claim finds there, its own, says nothing).
  const std::string empty = scratch / "empty";
  fs::create_directory(empty);
  EXPECT_EQ(outcome_of([&] { run_experiment(tiny_head(empty)); }), "interrupted");
  EXPECT_EQ(settings_in(empty).at("experiment"), "head");
}

TEST(Experiment, OtherSettingsAreRefusedAndMoreRunsGrowTheExperiment) {
  const test::ScratchDir scratch("experiment");
  const std::string out = scratch / "head";
  ASSERT_EQ(outcome_of([&] { run_experiment(tiny_head(out)); }), "interrupted");
  const std::string saved = read_file(out + "/experiment.json");
  const std::string refused = out +
                              ": holds head experiment with other settings; the same command continues it, "
                              "anything else needs another --out";
  ExperimentOptions other_seed = tiny_head(out);
  other_seed.seed = 6;
  EXPECT_EQ(outcome_of([&] { run_experiment(other_seed); }), refused);
  ExperimentOptions other_config = tiny_head(out);
  other_config.overrides.push_back("trial.steps=11");
  EXPECT_EQ(outcome_of([&] { run_experiment(other_config); }), refused);
  ExperimentOptions other_experiment = tiny_head(out);
  other_experiment.name = "forward";
  EXPECT_EQ(outcome_of([&] { run_experiment(other_experiment); }), refused);
  ExperimentOptions more = tiny_head(out);
  more.runs = 2;
  std::ofstream(out + "/complete.json") << "{}";  // as if the one run had completed the section
  EXPECT_EQ(outcome_of([&] { run_experiment(more); }), "interrupted");
  EXPECT_EQ(settings_in(out).at("runs"), 2);
  EXPECT_FALSE(fs::exists(out + "/complete.json"));  // no longer complete
  more.runs = 1;                                     // back to one would leave a run out
  EXPECT_EQ(outcome_of([&] { run_experiment(more); }), refused);
  EXPECT_NE(read_file(out + "/experiment.json"), saved);
  EXPECT_EQ(settings_in(out).at("runs"), 2);
  // An experiment.json that is not JSON is not taken for anything.
  std::ofstream(out + "/experiment.json") << "{";
  EXPECT_EQ(outcome_of([&] { run_experiment(tiny_head(out)); }),
            out + "/experiment.json: not JSON; choose another --out");
}

TEST(Experiment, PaperAdoptsADirectoryOfItsSectionsAndNothingElse) {
  const test::ScratchDir scratch("experiment");
  const std::string out = scratch / "paper";
  fs::create_directories(out + "/sidewinding");
  std::ofstream(out + "/paper.html") << "<p>";
  // Another process holds the directory: paper gets as far as its lock, past the foreign check.
  const test::LockHolder holder(out);
  ASSERT_TRUE(holder.held());
  ExperimentOptions paper = tiny_head(out);
  paper.name = "paper";
  paper.runs.reset();
  EXPECT_NE(outcome_of([&] { run_experiment(paper); }).find("in use by pid " + std::to_string(holder.pid())),
            std::string::npos);
  // Another experiment does not adopt a paper's section, and paper adopts nothing but its sections and page.
  EXPECT_EQ(outcome_of([&] { run_experiment(tiny_head(out)); }),
            "--out " + out + ": exists and is not an experiment directory; choose another --out");
  std::ofstream(out + "/notes.txt") << "mine";
  EXPECT_EQ(outcome_of([&] { run_experiment(paper); }),
            "--out " + out + ": exists and is not an experiment directory; choose another --out");
  EXPECT_FALSE(fs::exists(out + "/experiment.json"));
}

}  // namespace
}  // namespace snakebot::experiment
