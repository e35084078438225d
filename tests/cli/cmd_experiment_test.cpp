// Tests for cli/cmd_experiment.cpp and the experiments of src/experiment/ it runs.
// `snakebot experiment` on tiny budgets (population 6-12, 1 generation, 20-step trials): the summaries
// exist, have the seed's figure on each row, and their numbers are the ones the run directories hold; the
// same command continues or rewrites, another one is refused; bad input is one line and exit status 2.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numeric>
#include <string>
#include <vector>

#include "support/run_cli.h"
#include "support/scratch_dir.h"

namespace snakebot {
namespace {

namespace fs = std::filesystem;
using test::run_snakebot;
using test::slurp;

const std::string kTiny = "--set gp.population=6 --set gp.generations=1 --set trial.steps=20 --threads 2 --quiet";

// RFC 4180 rows (quoted cells may hold commas).
std::vector<std::vector<std::string>> read_csv(const fs::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(slurp(path));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"')
        cells.back() += '"', ++i;
      else if (c == '"')
        quoted = !quoted;
      else if (c == ',' && !quoted)
        cells.emplace_back();
      else
        cells.back() += c;
    }
    rows.push_back(cells);
  }
  return rows;
}

// summary.csv as figure -> {ours, seed}.
std::map<std::string, std::pair<std::string, std::string>> figures(const fs::path& dir) {
  const auto rows = read_csv(dir / "summary.csv");
  EXPECT_EQ(rows.at(0), (std::vector<std::string>{"figure", "ours", "seed", "note"}));
  std::map<std::string, std::pair<std::string, std::string>> out;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].size(), 4u) << dir;
    EXPECT_FALSE(rows[i].at(2).empty()) << "no seed figure on row " << rows[i].at(0);
    out[rows[i].at(0)] = {rows[i].at(1), rows[i].at(2)};
  }
  return out;
}

nlohmann::json best_json(const fs::path& run) { return nlohmann::json::parse(slurp(run / "best.json")); }

std::string two(double v) { return fmt::format("{:.2f}", v); }

class ExperimentCli : public ::testing::Test {
 protected:
  // One tiny sidewinding experiment for the whole suite: the others start from it.
  static void SetUpTestSuite() {
    scratch_ = std::make_unique<test::ScratchDir>("experiment");
    sidewinding_ = scratch_->path() / "sidewinding";
    command_ =
        "experiment sidewinding --runs 2 --seed 3 --grid-levels 1 --out '" + sidewinding_.string() + "' " + kTiny;
    first_ = run_snakebot(command_);
  }
  static void TearDownTestSuite() { scratch_.reset(); }
  static inline std::unique_ptr<test::ScratchDir> scratch_;
  static inline fs::path sidewinding_;
  static inline std::string command_;
  static inline test::CliRun first_;
};

TEST_F(ExperimentCli, SidewindingSummaryIsComputedFromItsRuns) {
  ASSERT_EQ(first_.status, 0) << first_.err;
  for (const char* f : {"summary.md", "summary.csv", "runs.csv", "convergence.svg", "experiment.json",
                        "serpenoid/grid.csv", "serpenoid/best.xml", "runs/run_01/report.html", "runs/run_02/best.xml"})
    EXPECT_TRUE(fs::exists(sidewinding_ / f)) << f;
  std::vector<double> best;
  int sidewinders = 0;
  for (const char* run : {"runs/run_01", "runs/run_02"}) {
    const auto j = best_json(sidewinding_ / run);
    best.push_back(j.at("fitness").get<double>());
    sidewinders += j.at("heading_deg").get<double>() >= 60;
  }
  const auto fig = figures(sidewinding_);
  const double mean = (best[0] + best[1]) / 2;
  EXPECT_EQ(fig.at("best fitness per run").first.substr(0, two(mean).size()), two(mean));
  EXPECT_EQ(fig.at("runs whose best sidewinds (heading_deg >= 60)").first, fmt::format("{}/2", sidewinders));
  EXPECT_EQ(fig.at("runs whose best sidewinds (heading_deg >= 60)").second, "10/10 (Sec. 3.1)");
  EXPECT_EQ(fig.at("runs").first, "2");
  // The runs use seeds 3 and 4, and the per-run table says what their best.json files say.
  const auto runs = read_csv(sidewinding_ / "runs.csv");
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[1][1], "3");
  EXPECT_EQ(runs[2][1], "4");
  EXPECT_EQ(runs[1][2], fmt::format("{:.3f}", best[0]));
  // The tuned serpenoid's best.xml scores what the summary says.
  const auto tuned =
      run_snakebot("eval '" + (sidewinding_ / "serpenoid/best.xml").string() + "' --json --set trial.steps=20");
  ASSERT_EQ(tuned.status, 0) << tuned.err;
  EXPECT_EQ(fig.at("tuned serpenoid fitness (best human design)").first,
            two(nlohmann::json::parse(tuned.out).at("fitness").get<double>()));
  EXPECT_NE(slurp(sidewinding_ / "summary.md").find("snakebot experiment sidewinding --runs 2 --seed 3"),
            std::string::npos);
}

TEST_F(ExperimentCli, TheSameCommandKeepsFinishedRunsAndAnotherIsRefused) {
  ASSERT_EQ(first_.status, 0) << first_.err;
  const auto history = slurp(sidewinding_ / "runs/run_01/history.csv");
  const auto time = fs::last_write_time(sidewinding_ / "runs/run_01/history.csv");
  const auto summary = slurp(sidewinding_ / "summary.csv");
  const auto again = run_snakebot(command_);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(fs::last_write_time(sidewinding_ / "runs/run_01/history.csv"), time);  // not run again
  EXPECT_EQ(slurp(sidewinding_ / "runs/run_01/history.csv"), history);
  // Same figures (the wall-time row is the sum of the runs' own times, also unchanged).
  EXPECT_EQ(slurp(sidewinding_ / "summary.csv"), summary);

  const auto other = run_snakebot("experiment sidewinding --runs 2 --seed 5 --grid-levels 1 --out '" +
                                  sidewinding_.string() + "' " + kTiny);
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.err.find("other settings"), std::string::npos) << other.err;
  EXPECT_EQ(std::count(other.err.begin(), other.err.end(), '\n'), 1) << other.err;
  const auto fewer = run_snakebot("experiment sidewinding --runs 1 --seed 3 --grid-levels 1 --out '" +
                                  sidewinding_.string() + "' " + kTiny);
  EXPECT_EQ(fewer.status, 2) << fewer.err;  // fewer runs would leave a finished run out of the summary
}

// More runs of the same experiment continue it, as the seed's ten forward runs after a campaign's four: the
// finished runs are kept as they are and the new ones get the next seeds.
TEST_F(ExperimentCli, MoreRunsOfTheSameExperimentAddToItsFinishedOnes) {
  ASSERT_EQ(first_.status, 0) << first_.err;
  const fs::path copy = scratch_->path() / "more";
  fs::copy(sidewinding_, copy, fs::copy_options::recursive);
  const auto history = slurp(copy / "runs/run_02/history.csv");
  const auto time = fs::last_write_time(copy / "runs/run_02/history.csv");
  const auto more =
      run_snakebot("experiment sidewinding --runs 3 --seed 3 --grid-levels 1 --out '" + copy.string() + "' " + kTiny);
  ASSERT_EQ(more.status, 0) << more.err;
  EXPECT_EQ(fs::last_write_time(copy / "runs/run_02/history.csv"), time);
  EXPECT_EQ(slurp(copy / "runs/run_02/history.csv"), history);
  ASSERT_TRUE(fs::exists(copy / "runs/run_03/best.xml"));
  EXPECT_EQ(read_csv(copy / "runs.csv").size(), 4u);  // a header and three runs
  EXPECT_EQ(nlohmann::json::parse(slurp(copy / "experiment.json")).at("runs"), 3);
}

// A directory made by a version without some config key (its experiment.json lacks the line) is continued
// by the same command, not refused: the key reads its default.
TEST_F(ExperimentCli, ADirectoryFromBeforeANewKeyIsContinued) {
  ASSERT_EQ(first_.status, 0) << first_.err;
  const fs::path copy = scratch_->path() / "older";
  fs::copy(sidewinding_, copy, fs::copy_options::recursive);
  const fs::path settings = copy / "experiment.json";
  nlohmann::ordered_json saved = nlohmann::ordered_json::parse(slurp(settings));
  std::string config = saved.at("config").get<std::string>();
  const std::string line = "confirm_top = 1.0\n";
  ASSERT_NE(config.find(line), std::string::npos);
  saved["config"] = config.erase(config.find(line), line.size());
  std::ofstream(settings) << saved.dump(2) << "\n";
  std::string command = command_;
  command.replace(command.find(sidewinding_.string()), sidewinding_.string().size(), copy.string());
  const auto again = run_snakebot(command);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(slurp(copy / "summary.csv"), slurp(sidewinding_ / "summary.csv"));
}

TEST_F(ExperimentCli, RobustnessKeepsTheFlatFitnessOfEachRunAndAveragesTheWorlds) {
  ASSERT_EQ(first_.status, 0) << first_.err;
  const fs::path out = scratch_->path() / "robustness";
  const auto r = run_snakebot("experiment robustness --world-seeds 1 --from '" + sidewinding_.string() + "' --out '" +
                              out.string() + "' --threads 2 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = read_csv(out / "robustness.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0],
            (std::vector<std::string>{"gait", "flat_velocity", "flat_fitness", "boxes_pct", "burial_pct", "rugged_pct",
                                      "pen_pct", "mean_pct", "boxes_fitness_pct", "burial_fitness_pct",
                                      "rugged_fitness_pct", "pen_fitness_pct", "mean_fitness_pct"}));
  // Each gait is re-evaluated on flat ground under its own run's configuration: its evolved fitness and
  // velocity.
  const auto best = best_json(sidewinding_ / "runs/run_01");
  EXPECT_EQ(rows[1][2], fmt::format("{:.3f}", best.at("fitness").get<double>()));
  EXPECT_EQ(rows[1][1], fmt::format("{:.4f}", best.at("velocity").get<double>()));
  double sum = 0, fitness_sum = 0;
  for (int w = 3; w <= 6; ++w) sum += std::stod(rows[1][w]);
  for (int w = 8; w <= 11; ++w) fitness_sum += std::stod(rows[1][w]);
  EXPECT_NEAR(std::stod(rows[1][7]), sum / 4, 0.06);
  EXPECT_NEAR(std::stod(rows[1][12]), fitness_sum / 4, 0.06);
  const auto fig = figures(out);
  EXPECT_EQ(fig.at("velocity kept, mean of the four worlds (%)").second,
            "60-80 % of the flat-ground velocity, on average (Sec. 3.2)");
  EXPECT_NEAR(std::stod(fig.at("velocity kept, mean of the four worlds (%)").first),
              (std::stod(rows[1][7]) + std::stod(rows[2][7])) / 2, 0.1);
  EXPECT_NEAR(std::stod(fig.at("fitness kept, mean of the four worlds (%)").first),
              (std::stod(rows[1][12]) + std::stod(rows[2][12])) / 2, 0.1);
}

TEST_F(ExperimentCli, AdaptationRecoveryIsTheDamagedBestOverTheHealthyBest) {
  ASSERT_EQ(first_.status, 0) << first_.err;
  const fs::path out = scratch_->path() / "adaptation";
  const auto r = run_snakebot("experiment adaptation --runs 1 --from '" + sidewinding_.string() + "' --out '" +
                              out.string() + "' " + kTiny);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = read_csv(out / "adaptation.csv");
  ASSERT_EQ(rows.size(), 5u);  // k = 1, 2, 4, 8
  EXPECT_EQ(rows[1][0], "1");
  EXPECT_EQ(rows[1][1], "7");  // the middle joint
  EXPECT_EQ(rows[4][1], "1 2 4 6 7 9 11 12");
  EXPECT_EQ(rows[3][7], "77 %");
  // Healthy best = the better seeded gait under this configuration = the better run's best.
  const nlohmann::json a = best_json(sidewinding_ / "runs/run_01"), b = best_json(sidewinding_ / "runs/run_02");
  const nlohmann::json& fittest = a.at("fitness").get<double>() >= b.at("fitness").get<double>() ? a : b;
  const double healthy = fittest.at("fitness").get<double>();
  const nlohmann::json damaged = best_json(out / "k2/run_01");
  EXPECT_EQ(rows[2][3], fmt::format("{:.1f}", 100 * damaged.at("fitness").get<double>() / healthy));
  // The seed's measure beside it: the velocities of the same two gaits.
  EXPECT_EQ(rows[2][6],
            fmt::format("{:.1f}", 100 * damaged.at("velocity").get<double>() / fittest.at("velocity").get<double>()));
  EXPECT_TRUE(fs::exists(out / "recovery.svg"));
  EXPECT_TRUE(fs::exists(out / "seeds/gait_02.xml"));
  EXPECT_EQ(read_csv(out / "recovery_k2.csv").size(), 3u);  // header + generations 0 and 1
}

// transfer: each gait is scored in the engine it was evolved in (its fitness as `eval` gives it, under its
// run's configuration) and in the other; kept = other / home; gaits evolved in MuJoCo are read as such.
TEST_F(ExperimentCli, TransferScoresEachGaitInItsOwnEngineAndInTheOther) {
  ASSERT_EQ(first_.status, 0) << first_.err;
  const fs::path out = scratch_->path() / "transfer";
  const auto r = run_snakebot("experiment transfer --from '" + sidewinding_.string() + "' --out '" + out.string() +
                              "' --threads 2 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = read_csv(out / "transfer.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0],
            (std::vector<std::string>{"gait", "home", "home_fitness", "other_fitness", "kept_pct", "home_velocity",
                                      "other_velocity", "home_heading_deg", "other_heading_deg", "heading_change_deg",
                                      "home_kind", "other_kind", "joint_spread_rad", "lower_of_both"}));
  std::vector<double> kept;
  for (int i : {1, 2}) {
    const fs::path run = sidewinding_ / fmt::format("runs/run_0{}", i);
    EXPECT_EQ(rows[i][1], "ode");
    EXPECT_EQ(rows[i][2], fmt::format("{:.3f}", best_json(run).at("fitness").get<double>()));
    // The other engine's score is eval's, under the run's configuration, in MuJoCo.
    const auto eval = run_snakebot("eval '" + (run / "best.xml").string() + "' --config '" +
                                   (run / "config.toml").string() + "' --set physics.engine=mujoco --json");
    ASSERT_EQ(eval.status, 0) << eval.err;
    EXPECT_EQ(rows[i][3], fmt::format("{:.3f}", nlohmann::json::parse(eval.out).at("fitness").get<double>()));
    EXPECT_EQ(rows[i][13], fmt::format("{:.3f}", std::min(std::stod(rows[i][2]), std::stod(rows[i][3]))));
    if (rows[i][4] != "n/a") {
      EXPECT_NEAR(std::stod(rows[i][4]), 100 * std::stod(rows[i][3]) / std::stod(rows[i][2]), 0.1);
      kept.push_back(std::stod(rows[i][4]));
    }
  }
  ASSERT_FALSE(kept.empty());
  const auto fig = figures(out);
  EXPECT_EQ(fig.at("fitness kept in the other engine (%)").second, "not measured (ODE only)");
  EXPECT_NEAR(std::stod(fig.at("fitness kept in the other engine (%)").first),
              std::accumulate(kept.begin(), kept.end(), 0.0) / kept.size(), 0.1);

  // The other way round: a gait whose run was evolved in MuJoCo has MuJoCo as its home.
  const fs::path mujoco_runs = scratch_->path() / "mujoco_genomes";
  fs::create_directories(mujoco_runs / "runs/run_01");
  fs::copy_file(sidewinding_ / "runs/run_01/best.xml", mujoco_runs / "runs/run_01/best.xml");
  std::string config = slurp(sidewinding_ / "runs/run_01/config.toml");
  const std::string ode = "engine = \"ode\"";
  ASSERT_NE(config.find(ode), std::string::npos);
  config.replace(config.find(ode), ode.size(), "engine = \"mujoco\"");
  std::ofstream(mujoco_runs / "runs/run_01/config.toml") << config;
  const fs::path back = scratch_->path() / "transfer_back";
  const auto rb = run_snakebot("experiment transfer --from '" + mujoco_runs.string() + "' --out '" + back.string() +
                               "' --threads 2 --quiet");
  ASSERT_EQ(rb.status, 0) << rb.err;
  const auto back_rows = read_csv(back / "transfer.csv");
  ASSERT_EQ(back_rows.size(), 2u);
  EXPECT_EQ(back_rows[1][1], "mujoco");
  EXPECT_EQ(back_rows[1][2], rows[1][3]);  // its home score is the first experiment's other-engine score
  EXPECT_EQ(back_rows[1][3], rows[1][2]);
}

TEST(ExperimentCliInput, BadInputIsOneLineAndStatusTwo) {
  const std::string genomes = std::string(SNAKEBOT_SOURCE_DIR) + "/genomes";
  const test::ScratchDir scratch("bad_experiment");
  const fs::path missing = scratch.path() / "no_such_dir";
  const fs::path out = scratch.path() / "out";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"experiment nonsense", "unknown experiment"},
      {"experiment robustness", "needs --from"},
      {"experiment robustness --runs 3 --from '" + genomes + "'", "--runs does not apply"},
      {"experiment adaptation --from '" + missing.string() + "'", "not a directory"},
      {"experiment head --from '" + genomes + "'", "--from does not apply"},
      {"experiment tunnel --world flat", "sets world.name itself"},
      {"experiment sidewinding --runs 0", "at least 1"},
      {"experiment sidewinding --set gp.population=x", "gp.population"},
      {"experiment serpenoid --search optimizer --trials 0", "--trials 0: must be at least 1"},
      {"experiment serpenoid --search optimizer --optimizer-seeds 0", "--optimizer-seeds 0: must be"},
      {"experiment serpenoid --search optimizer --optimizer-seeds -1", "--optimizer-seeds -1: must be"},
      {"experiment serpenoid --search optimizer --seed -1", "--seed"},
      {"experiment serpenoid --search optimizer --algorithm bobyqa", "unknown algorithm"},
      {"experiment serpenoid --search simplex", "--search simplex: unknown search"},
      {"experiment serpenoid --trials 30", "--trials applies to --search optimizer or both"},
      {"experiment sidewinding --search optimizer", "--search does not apply"},
      {"experiment paper --search both", "--search does not apply"},
      {"experiment transfer", "needs --from"},
      {"experiment transfer --from '" + genomes + "' --set physics.engine=mujoco", "sets physics.engine itself"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = run_snakebot(args + " --out '" + out.string() + "'");
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST(ExperimentCliSerpenoid, TheGridHasEveryPointAndTheTunedGaitIsOneOfTheTenFittest) {
  const test::ScratchDir scratch("serpenoid");
  const fs::path out = scratch.path() / "grid";
  const auto r = run_snakebot("experiment serpenoid --grid-levels 2 --out '" + out.string() +
                              "' --set trial.steps=20 --threads 2 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto grid = read_csv(out / "grid.csv");
  ASSERT_EQ(grid.size(), 1u + 32);  // 2^5 points
  int rechecked = 0;
  for (std::size_t i = 1; i < grid.size(); ++i) rechecked += !grid[i][8].empty();
  EXPECT_EQ(rechecked, 10);
  const auto fig = figures(out);
  EXPECT_EQ(fig.at("grid points (valid)").first.substr(0, 2), "32");
}

// The optimizer on a tiny budget (20-step trials, 2 seeds x 30 trials), run with 1 thread, again with 1
// thread in the same directory, and with 2 threads in another.
class ExperimentCliSerpenoidOptimizer : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = std::make_unique<test::ScratchDir>("serpenoid_optimizer");
    for (const char* threads : {"1", "2"}) {
      const fs::path out = scratch_->path() / (std::string("threads") + threads);
      runs_.push_back(run_snakebot(command(out, threads)));
      files_.push_back(light_files(out));
    }
    runs_.push_back(run_snakebot(command(scratch_->path() / "threads1", "1")));  // the same command again
    files_.push_back(light_files(scratch_->path() / "threads1"));
  }
  static void TearDownTestSuite() { scratch_.reset(); }
  static std::string command(const fs::path& out, const char* threads) {
    return fmt::format(
        "experiment serpenoid --search optimizer --trials 30 --optimizer-seeds 2 --seed 5 --out '{}' "
        "--set trial.steps=20 --threads {} --quiet",
        out.string(), threads);
  }
  static std::map<std::string, std::string> light_files(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const char* f : {"optimizer_curve.csv", "optimizer_seeds.csv", "optimizer_best.xml", "best.xml", "summary.csv",
                          "summary.json"})
      files[f] = slurp(dir / f);
    return files;
  }
  static fs::path dir() { return scratch_->path() / "threads1"; }
  static inline std::unique_ptr<test::ScratchDir> scratch_;
  static inline std::vector<test::CliRun> runs_;
  static inline std::vector<std::map<std::string, std::string>> files_;
};

TEST_F(ExperimentCliSerpenoidOptimizer, EverySeedSpendsItsBudgetAndItsBestSoFarNeverFalls) {
  for (const auto& r : runs_) ASSERT_EQ(r.status, 0) << r.err;
  const auto curve = read_csv(dir() / "optimizer_curve.csv");
  ASSERT_EQ(curve.at(0), (std::vector<std::string>{"seed", "trial", "fitness", "best_so_far"}));
  ASSERT_EQ(curve.size(), 1u + 2 * 30);
  std::map<std::string, double> best_of;
  for (std::size_t i = 1; i < curve.size(); ++i) {
    const std::string seed = curve[i][0];
    EXPECT_EQ(seed, i <= 30 ? "5" : "6");  // seeds --seed .. --seed + 1
    EXPECT_EQ(curve[i][1], fmt::format("{}", (i - 1) % 30 + 1));
    const double fitness = std::stod(curve[i][2]), best = std::stod(curve[i][3]);
    const double before = best_of.count(seed) ? best_of[seed] : fitness;
    EXPECT_EQ(best, std::max(before, fitness)) << "row " << i;  // the running maximum, never falling
    best_of[seed] = best;
  }
  // Each seed's best in the table is its curve's maximum; the tuned gait the better of the two.
  const auto seeds = read_csv(dir() / "optimizer_seeds.csv");
  ASSERT_EQ(seeds.size(), 3u);
  EXPECT_EQ(seeds[1][0], "5");
  EXPECT_EQ(fmt::format("{:.4f}", std::stod(seeds[1][1])), fmt::format("{:.4f}", best_of["5"]));
  EXPECT_EQ(fmt::format("{:.4f}", std::stod(seeds[2][1])), fmt::format("{:.4f}", best_of["6"]));
  const auto fig = figures(dir());
  EXPECT_EQ(fig.at("optimizer").first, "NLopt GN_CRS2_LM, 2 seeds (5 .. 6) x 30 trials");
  for (const char* f : {"optimizer best fitness per seed", "optimizer best per seed at the fine step",
                        "optimizer tuned serpenoid heading_deg", "optimizer tuned serpenoid parameters",
                        "optimizer tuned serpenoid on a bound in"})
    EXPECT_TRUE(fig.count(f)) << f;
  EXPECT_FALSE(fs::exists(dir() / "grid.csv"));  // --search optimizer: no grid
}

TEST_F(ExperimentCliSerpenoidOptimizer, ItsTunedGaitIsScoredAsEvalScoresAGenome) {
  ASSERT_EQ(runs_.at(0).status, 0) << runs_.at(0).err;
  EXPECT_EQ(files_[0].at("best.xml"), files_[0].at("optimizer_best.xml"));
  const auto fig = figures(dir());
  for (const char* steps : {"20", "20 --set physics.substeps=40 --set fitness.confirm_finer=0"}) {
    const auto tuned = run_snakebot("eval '" + (dir() / "best.xml").string() + "' --json --set trial.steps=" + steps);
    ASSERT_EQ(tuned.status, 0) << tuned.err;
    const std::string figure = std::string(steps) == "20" ? "optimizer tuned serpenoid fitness"
                                                          : "optimizer tuned serpenoid fitness at the fine step";
    EXPECT_EQ(fig.at(figure).first, two(nlohmann::json::parse(tuned.out).at("fitness").get<double>())) << figure;
  }
}

TEST_F(ExperimentCliSerpenoidOptimizer, TheSameSeedsGiveTheSameBytesWhateverTheThreadsAndOnASecondRun) {
  for (const auto& r : runs_) ASSERT_EQ(r.status, 0) << r.err;
  for (const auto& [name, bytes] : files_[0]) {
    EXPECT_FALSE(bytes.empty()) << name;
    EXPECT_EQ(files_[1].at(name), bytes) << name << ": --threads 2";
    EXPECT_EQ(files_[2].at(name), bytes) << name << ": the second run";
  }
}

TEST(ExperimentCliSerpenoid, BothSearchesKeepTheGridsFilesAndCompareTheTwo) {
  const test::ScratchDir scratch("serpenoid_both");
  const fs::path out = scratch.path() / "both";
  const auto r = run_snakebot(
      "experiment serpenoid --search both --grid-levels 1 --trials 12 --optimizer-seeds 1 "
      "--out '" +
      out.string() + "' --set trial.steps=20 --threads 2 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_csv(out / "grid.csv").size(), 2u);
  EXPECT_EQ(read_csv(out / "optimizer_curve.csv").size(), 1u + 12);
  // best.xml stays the grid's tuned gait; the optimizer's is optimizer_best.xml.
  EXPECT_NE(slurp(out / "best.xml"), slurp(out / "optimizer_best.xml"));
  const auto fig = figures(out);
  EXPECT_TRUE(fig.count("tuned serpenoid fitness"));
  EXPECT_TRUE(fig.count("optimizer tuned / grid tuned (min of fitness and fine step)"));
  EXPECT_NE(slurp(out / "summary.md").find("--search both --trials 12 --optimizer-seeds 1"), std::string::npos);
}

}  // namespace
}  // namespace snakebot
