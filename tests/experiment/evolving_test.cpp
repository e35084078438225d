// Tests for experiment/evolving.cpp, the summaries of the evolving experiments (head and forward here): the
// figures common to the four (runs, best fitness, valid gaits, generations) and each one's own, computed from
// what the run directories hold, the runs table, and forward's comparison with a baseline given by --from.
// Tiny runs: 2 of 6 genomes for 2 generations of 10-step trials.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numeric>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/files.h"
#include "core/preset.h"
#include "experiment/experiments.h"
#include "experiment/summary.h"
#include "support/scratch_dir.h"

namespace snakebot::experiment {
namespace {

namespace fs = std::filesystem;

ExperimentOptions tiny(const std::string& name, const std::string& out) {
  ExperimentOptions o;
  o.name = name;
  o.runs = 2;
  o.seed = 3;
  o.out = out;
  o.quiet = true;
  return o;
}

Config tiny_config(const std::string& preset) {
  std::vector<std::string> overrides = preset_overrides(preset);
  for (const char* o : {"gp.population=6", "gp.generations=1", "trial.steps=10"}) overrides.emplace_back(o);
  return load_config({}, overrides);
}

// "mean +- sd (min .. max)" of `v`, the sample standard deviation, computed here from its definition.
std::string mean_sd_min_max(const std::vector<double>& v, int decimals = 2) {
  const double n = static_cast<double>(v.size());
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / n;
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  const double sd = v.size() > 1 ? std::sqrt(ss / (n - 1)) : 0;
  return fmt::format("{:.{}f} +- {:.{}f} ({:.{}f} .. {:.{}f})", mean, decimals, sd, decimals,
                     *std::min_element(v.begin(), v.end()), decimals, *std::max_element(v.begin(), v.end()), decimals);
}

// The summary's figures, name -> {ours, seed, note}, and its tables.
struct Read {
  std::map<std::string, std::vector<std::string>> figures;
  nlohmann::json tables;
  std::string markdown;
};
Read read(const Summary& s) {
  Read r;
  const nlohmann::json j = nlohmann::json::parse(s.json());
  for (const auto& f : j.at("figures"))
    r.figures[f.at("name")] = {f.at("ours").get<std::string>(), f.at("seed").get<std::string>(),
                               f.at("note").get<std::string>()};
  r.tables = j.at("tables");
  r.markdown = s.markdown();
  return r;
}

nlohmann::json best_json(const fs::path& run) { return nlohmann::json::parse(read_file((run / "best.json").string())); }

class Evolving : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = std::make_unique<test::ScratchDir>("evolving");
    head_dir_ = (scratch_->path() / "head").string();
    fs::create_directories(head_dir_);
    head_ = std::make_unique<Summary>("head");
    head_experiment(tiny("head", head_dir_), tiny_config("head"), *head_);
  }
  static void TearDownTestSuite() {
    head_.reset();
    scratch_.reset();
  }
  static inline std::unique_ptr<test::ScratchDir> scratch_;
  static inline std::string head_dir_;
  static inline std::unique_ptr<Summary> head_;
};

TEST_F(Evolving, TheCommonFiguresAreThoseOfTheRunDirectories) {
  const Read s = read(*head_);
  const fs::path runs = fs::path(head_dir_) / "runs";
  std::vector<double> best, generations;
  int valid = 0;
  for (const char* run : {"run_01", "run_02"}) {
    const nlohmann::json b = best_json(runs / run);
    best.push_back(b.at("fitness").get<double>());
    valid += b.at("valid").get<bool>();
    const std::string history = read_file((runs / run / "history.csv").string());
    generations.push_back(static_cast<double>(std::count(history.begin(), history.end(), '\n') - 1));
  }
  EXPECT_EQ(generations, (std::vector<double>{2, 2}));  // generations 0 and 1
  EXPECT_EQ(s.figures.at("runs").at(0), "2");
  EXPECT_EQ(s.figures.at("runs").at(1), "not stated");  // the seed does not say how many head runs it made
  EXPECT_EQ(s.figures.at("best fitness per run").at(0), mean_sd_min_max(best));
  EXPECT_EQ(s.figures.at("valid best gaits").at(0), fmt::format("{}/2", valid));
  EXPECT_EQ(s.figures.at("generations used").at(0), "2.0 +- 0.0 (2.0 .. 2.0)");
  EXPECT_NE(s.markdown.find("2 independent GP runs (gp.seed 3 .. 4)"), std::string::npos);
  EXPECT_NE(s.markdown.find("population 6, up to 1 generations"), std::string::npos);
  EXPECT_TRUE(fs::exists(fs::path(head_dir_) / "convergence.svg"));
}

TEST_F(Evolving, HeadShowsTheElevationOfItsBestGaits) {
  const Read s = read(*head_);
  const fs::path runs = fs::path(head_dir_) / "runs";
  std::vector<double> diameters, percent;
  for (const char* run : {"run_01", "run_02"}) {
    const nlohmann::json extra = best_json(runs / run).at("extra");
    diameters.push_back(extra.at("head_elevation_diameters").get<double>());
    percent.push_back(extra.at("head_elevation_pct_length").get<double>());
  }
  EXPECT_EQ(s.figures.at("head elevation, best run (diameters)").at(0),
            fmt::format("{:.2f}", std::max(diameters[0], diameters[1])));
  EXPECT_EQ(s.figures.at("head elevation per run (diameters)").at(0), mean_sd_min_max(diameters));
  EXPECT_EQ(s.figures.at("head elevation, best run (% of length)").at(0),
            fmt::format("{:.1f}", std::max(percent[0], percent[1])));
}

TEST_F(Evolving, TheRunsTableHasARowPerRunWithItsSeedAndBest) {
  const Read s = read(*head_);
  const nlohmann::json& t = s.tables.at("runs");
  const std::vector<std::string> columns = t.at("columns");
  const auto at = [&](std::size_t row, const std::string& column) {
    const auto c = std::find(columns.begin(), columns.end(), column);
    EXPECT_NE(c, columns.end()) << column;
    return t.at("rows").at(row).at(c - columns.begin()).get<std::string>();
  };
  ASSERT_EQ(t.at("rows").size(), 2u);
  const fs::path runs = fs::path(head_dir_) / "runs";
  for (std::size_t i = 0; i < 2; ++i) {
    const std::string run = fmt::format("runs/run_{:02d}", i + 1);
    const nlohmann::json b = best_json(fs::path(head_dir_) / run);
    EXPECT_EQ(at(i, "run"), run);
    EXPECT_EQ(at(i, "seed"), std::to_string(3 + i));
    EXPECT_EQ(at(i, "best_fitness"), fmt::format("{:.3f}", b.at("fitness").get<double>()));
    EXPECT_EQ(at(i, "best_generation"), std::to_string(b.at("generation").get<int>()));
    EXPECT_EQ(at(i, "generations"), "2");
    EXPECT_EQ(at(i, "valid"), b.at("valid").get<bool>() ? "yes" : "no");
    // The task's own figures get a column each.
    EXPECT_EQ(at(i, "head_elevation_diameters"),
              fmt::format("{:.3f}", b.at("extra").at("head_elevation_diameters").get<double>()));
  }
}

TEST_F(Evolving, ForwardIsComparedWithTheBaselineOfFromOrSaysWhereToGetOne) {
  const std::string out = (scratch_->path() / "forward").string();
  fs::create_directories(out);
  ExperimentOptions o = tiny("forward", out);
  Summary alone("forward");
  forward_experiment(o, tiny_config("forward"), alone);
  const Read without = read(alone);
  EXPECT_EQ(without.figures.at("mean best / sidewinding mean best").at(0), "n/a");
  EXPECT_EQ(without.figures.at("mean best / sidewinding mean best").at(2),
            "give --from DIR of a sidewinding experiment");
  std::vector<double> forward_best, headings;
  for (const char* run : {"run_01", "run_02"}) {
    const nlohmann::json b = best_json(fs::path(out) / "runs" / run);
    forward_best.push_back(b.at("fitness").get<double>());
    headings.push_back(b.at("heading_deg").get<double>());
  }
  EXPECT_EQ(without.figures.at("heading_deg of the best gaits").at(0), mean_sd_min_max(headings, 1));

  // With --from the head experiment's directory as the baseline (its runs are finished: the forward runs are
  // read again, not run again).
  o.from = head_dir_;
  Summary compared("forward");
  forward_experiment(o, tiny_config("forward"), compared);
  const Read with = read(compared);
  std::vector<double> baseline;
  for (const char* run : {"run_01", "run_02"})
    baseline.push_back(best_json(fs::path(head_dir_) / "runs" / run).at("fitness").get<double>());
  EXPECT_EQ(with.figures.at("sidewinding mean best fitness (--from)").at(0), mean_sd_min_max(baseline));
  EXPECT_EQ(with.figures.at("sidewinding mean best fitness (--from)").at(2), head_dir_);
  const double ratio = (forward_best[0] + forward_best[1]) / (baseline[0] + baseline[1]);
  EXPECT_EQ(with.figures.at("mean best / sidewinding mean best").at(0), fmt::format("{:.3f}", ratio));
  EXPECT_EQ(with.figures.at("best fitness per run"), without.figures.at("best fitness per run"));
}

}  // namespace
}  // namespace snakebot::experiment
