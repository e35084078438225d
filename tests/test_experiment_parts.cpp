// The pieces of src/experiment/ on their own: summary tables and statistics, the serpenoid grid and its
// genomes, where --from finds its gaits.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/config.h"
#include "core/error.h"
#include "experiment/gait_source.h"
#include "experiment/runs.h"
#include "experiment/serpenoid.h"
#include "experiment/serpenoid_optimizer.h"
#include "experiment/summary.h"
#include "gp/genome_controller.h"
#include "gp/genome_xml.h"
#include "sim/reference_gaits.h"
#include "support/scratch_dir.h"

namespace snakebot::experiment {
namespace {

namespace fs = std::filesystem;

TEST(ExperimentSummary, CsvQuotesOnlyWhatNeedsIt) {
  EXPECT_EQ(csv_cell("plain 1.5"), "plain 1.5");
  EXPECT_EQ(csv_cell("a, b"), "\"a, b\"");
  EXPECT_EQ(csv_cell("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_table({"x", "y"}, {{"1", "a,b"}}), "x,y\n1,\"a,b\"\n");
  EXPECT_THROW(csv_table({"x", "y"}, {{"1"}}), std::logic_error);
}

TEST(ExperimentSummary, StatisticsAreTheSampleOnes) {
  const Stats s = stats_of({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_EQ(s.n, 8);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.sd, std::sqrt(32.0 / 7), 1e-12);  // n - 1 in the denominator
  EXPECT_EQ(s.min, 2);
  EXPECT_EQ(s.max, 9);
  EXPECT_EQ(mean_sd_range(s), "5.00 +- 2.14 (2.00 .. 9.00)");
  EXPECT_EQ(stats_of({3}).sd, 0.0);
  EXPECT_EQ(mean_sd(stats_of({})), "n/a");
}

TEST(ExperimentSummary, MarkdownHasEveryFigureWithTheSeedsBesideIt) {
  Summary s("Experiment `x`");
  s.paragraph("What ran.");
  s.figure({"best | fitness", "1.00", "10/10", "note"});
  s.table({"runs", "Runs", {"run", "best"}, {{"run_01", "1.0"}}});
  s.command("snakebot experiment x");
  const std::string md = s.markdown();
  EXPECT_NE(md.find("# Experiment `x`"), std::string::npos);
  EXPECT_NE(md.find("| best \\| fitness | 1.00 | 10/10 | note |"), std::string::npos);  // '|' escaped
  EXPECT_NE(md.find("| run_01 | 1.0 |"), std::string::npos);
  EXPECT_NE(md.find("snakebot experiment x"), std::string::npos);
  EXPECT_EQ(s.figures_csv(), "figure,ours,seed,note\nbest | fitness,1.00,10/10,note\n");
}

TEST(ExperimentSerpenoid, TheGridSpansTheRangesAndOneLevelIsTheMiddle) {
  EXPECT_EQ(serpenoid_grid(3).size(), 243u);
  const auto one = serpenoid_grid(1);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_DOUBLE_EQ(one[0].amp_h, 0.45);
  EXPECT_DOUBLE_EQ(one[0].omega_t, 0.4);
  EXPECT_DOUBLE_EQ(one[0].omega_s, 1.2);
  EXPECT_DOUBLE_EQ(one[0].phase, std::numbers::pi / 2);
  const auto two = serpenoid_grid(2);
  EXPECT_DOUBLE_EQ(two.front().amp_h, 0.1);
  EXPECT_DOUBLE_EQ(two.back().amp_h, 0.8);
  EXPECT_DOUBLE_EQ(two.back().phase, std::numbers::pi);
  // The old grid's tuned point (amp_v 0.6, omega_t 0.4, omega_s 1.2 on its upper bounds) is inside this one.
  EXPECT_TRUE(on_grid_edge({0.45, 0.45, 0.4, 1.2, std::numbers::pi / 2}, 3).empty());
  EXPECT_EQ(on_grid_edge({0.1, 0.45, 0.7, 1.2, 0}, 3), (std::vector<std::string>{"amp_h", "omega_t", "phase"}));
  EXPECT_TRUE(on_grid_edge(one[0], 1).empty());
}

TEST(ExperimentSerpenoid, ItsGenomeGivesTheSerpenoidsAngles) {
  const sim::SerpenoidParams p{0.45, 0.2, 0.15, 1.1, 2.0};
  const gp::Genome g = gp::parse_genome_xml(serpenoid_genome_xml(p), "test");  // schema-valid
  gp::GenomeController genome(g);
  sim::SerpenoidController reference(p);
  std::vector<double> h1(14), v1(14), h2(14), v2(14);
  for (int t : {0, 7, 179}) {
    genome.desired_angles(t, h1, v1);
    reference.desired_angles(t, h2, v2);
    for (int j = 0; j < 14; ++j) {
      EXPECT_NEAR(h1[j], h2[j], 1e-12);
      EXPECT_NEAR(v1[j], v2[j], 1e-12);
    }
  }
}

TEST(ExperimentSerpenoid, TheOptimizersBoxHoldsTheGridAndStaysWithinTheJointStops) {
  const Config config = load_config();
  const auto box = optimizer_bounds(config);
  ASSERT_EQ(box.size(), serpenoid_ranges().size());
  for (std::size_t i = 0; i < box.size(); ++i) {
    EXPECT_STREQ(box[i].name, serpenoid_ranges()[i].name);
    EXPECT_LE(box[i].lo, serpenoid_ranges()[i].lo) << box[i].name;
    EXPECT_GE(box[i].hi, serpenoid_ranges()[i].hi) << box[i].name;
  }
  EXPECT_DOUBLE_EQ(box[0].hi, 50 * std::numbers::pi / 180);  // Table 2's +-50 deg stops
  EXPECT_DOUBLE_EQ(box[1].hi, 50 * std::numbers::pi / 180);
  // The whole box is genomes the schema takes (constants within [-2, 2]; the phase is a multiple of Pi).
  gp::parse_genome_xml(serpenoid_genome_xml({box[0].hi, box[1].hi, box[2].hi, box[3].hi, box[4].hi}), "test");
  gp::parse_genome_xml(serpenoid_genome_xml({box[0].lo, box[1].lo, box[2].lo, box[3].lo, box[4].lo}), "test");
  EXPECT_TRUE(on_bound({0.4, 0.4, 0.5, 1.0, 1.5}, box).empty());
  EXPECT_EQ(on_bound({0.001, 0.4, 0.995, 1.0, std::numbers::pi}, box),
            (std::vector<std::string>{"amp_h=lo", "omega_t=hi", "phase=hi"}));
  // One GP run's evaluations: Table 1's 200 x 31.
  EXPECT_EQ(default_optimizer_trials(config), 6200);
}

TEST(ExperimentRuns, JointSpreadTellsATravellingWaveFromJointsInUnison) {
  const test::ScratchDir scratch("spread");
  const fs::path& dir = scratch.path();
  // An evolved rolling gait (sidewinding experiment, seed 9): every joint the same angles.
  std::ofstream(dir / "unison.xml") << "<genome><GenH><cos><time/></cos></GenH><GenV><sin><add><Pi/><time/></add></sin></GenV></genome>";
  const Config config = load_config();
  EXPECT_LT(joint_spread(config, (dir / "unison.xml").string()), 1e-12);
  // The shipped serpenoid: a wave of 0.8 rad per joint, amplitude 0.3 -> spread close to 2 x 0.3.
  const double wave = joint_spread(config, std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/sidewinding.xml");
  EXPECT_GT(wave, 0.5);
  EXPECT_LE(wave, 0.6 + 1e-12);
}

TEST(ExperimentGaits, FromAnExperimentARunOrAGenomeDirectory) {
  const test::ScratchDir scratch("gaits");
  const fs::path& base = scratch.path();
  for (const char* run : {"exp/runs/run_02", "exp/runs/run_01"}) {
    fs::create_directories(base / run);
    std::ofstream(base / run / "best.xml") << "<genome/>";
    std::ofstream(base / run / "config.toml") << "";
  }
  const auto from_experiment = gaits_from((base / "exp").string());
  ASSERT_EQ(from_experiment.size(), 2u);
  EXPECT_EQ(from_experiment[0].name, "run_01");  // in name order
  EXPECT_TRUE(from_experiment[0].config.has_value());
  EXPECT_EQ(gaits_from((base / "exp/runs/run_02").string()).size(), 1u);
  const auto genomes = gaits_from(std::string(SNAKEBOT_SOURCE_DIR) + "/genomes");
  EXPECT_GE(genomes.size(), 4u);
  EXPECT_FALSE(genomes[0].config.has_value());
  fs::create_directories(base / "empty");
  EXPECT_THROW(gaits_from((base / "empty").string()), UserError);
  EXPECT_THROW(gaits_from((base / "missing").string()), UserError);
  EXPECT_THROW(gaits_from(""), UserError);
}

}  // namespace
}  // namespace snakebot::experiment
