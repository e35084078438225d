// Tests for experiment/summary.cpp: CSV cells and tables, the sample statistics, and a summary's Markdown
// with the seed's figure beside each of ours.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "experiment/summary.h"

namespace snakebot::experiment {
namespace {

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

}  // namespace
}  // namespace snakebot::experiment
