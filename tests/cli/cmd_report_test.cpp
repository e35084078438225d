// Tests for cli/cmd_report.cpp, report/run_report.cpp.
// `snakebot report RUN_DIR` writes convergence.svg, replay/ and report.html (its numbers rounded as a
// reader needs them), or exits 2 and writes nothing for an incomplete run directory.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/fixtures.h"
#include "support/run_cli.h"
#include "support/scratch_dir.h"
#include "support/svg.h"

namespace snakebot::report {
namespace {

namespace fs = std::filesystem;
using test::kHistory;
using test::ScratchDir;

void make_run(const fs::path& dir, const std::string& history = kHistory) {
  fs::create_directories(dir);
  std::ofstream(dir / "history.csv") << history;
  std::ofstream(dir / "best.xml") << test::kMovingGenomeXml;
  std::ofstream(dir / "config.toml") << to_toml(load_config({}, {"trial.steps=60"}));
}

int count(const std::string& text, const std::string& needle) {
  int n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

TEST(ReportRunCli, WritesTheConvergenceTheReplayAndThePage) {
  ScratchDir dir("run_report");
  const fs::path run = dir.path() / "my_run";
  make_run(run);
  const test::CliRun r = test::run_snakebot("report '" + run.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_TRUE(test::xmllint_ok((run / "convergence.svg").string()));
  for (const char* f : {"report.html", "recording.json", "top_view.svg"})
    EXPECT_TRUE(fs::exists(run / "replay" / f)) << f;
  const std::string page = test::slurp(run / "report.html");
  EXPECT_NE(page.find("href=\"replay/report.html\""), std::string::npos);
  EXPECT_NE(page.find("Snakebot run: my_run"), std::string::npos);
  EXPECT_NE(page.find("generations 0–2 · best fitness 31.00"), std::string::npos);
  EXPECT_EQ(count(page, "id=\"gnuplot_plot_"), 1);  // the chart is inlined
  EXPECT_NE(page.find("<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"top_view\""), std::string::npos);
  EXPECT_EQ(page.find("@SNAKEBOT_"), std::string::npos);
  // The best gait is replayed under the run's own config (60 steps, not the default 180).
  const nlohmann::json rec = nlohmann::json::parse(test::slurp(run / "replay" / "recording.json"));
  EXPECT_EQ(rec.at("frames").size(), 61u);
}

TEST(ReportRunCli, TheLastGenerationTableShowsTheDigitsAReaderNeeds) {
  ScratchDir dir("run_report_digits");
  const fs::path run = dir.path() / "run";
  make_run(run,
           "generation,best,mean,median,worst,best_size,mean_size,evaluations,cache_hits,best_valid,best_heading_deg,"
           "seconds,ratio\n"
           "0,0.05,0.01,0.01,0,20,20,8,0,1,80,0.1,0.5\n"
           "1,0.10411903904123944,0.051234,0.04,3.6639343414265642e-06,31,27.125,8,0,1,84.31234567,0.123456,"
           "0.333333333333\n");
  const test::CliRun r = test::run_snakebot("report '" + run.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string page = test::slurp(run / "report.html");
  const std::string table = page.substr(page.find("id=\"last-generation\""));
  for (const auto& [column, shown] : std::vector<std::pair<std::string, std::string>>{{"generation", "1"},
                                                                                      {"best", "0.10"},
                                                                                      {"mean", "0.05"},
                                                                                      {"worst", "0.00"},
                                                                                      {"best_size", "31"},
                                                                                      {"mean_size", "27.1"},
                                                                                      {"evaluations", "8"},
                                                                                      {"best_heading_deg", "84.3"},
                                                                                      {"seconds", "0.1"},
                                                                                      {"ratio", "0.3333"}})
    EXPECT_NE(table.find("<tr><th>" + column + "</th><td class=\"num\">" + shown + "</td></tr>"), std::string::npos)
        << column;
  EXPECT_EQ(table.find("0.10411903904123944"), std::string::npos);
  EXPECT_EQ(table.find("e-06"), std::string::npos);
}

TEST(ReportRunCli, AnIncompleteRunDirectoryExitsTwoAndWritesNothing) {
  ScratchDir dir("run_report_bad");
  const fs::path run = dir.path() / "run";
  make_run(run);
  fs::remove(run / "best.xml");
  test::CliRun r = test::run_snakebot("report '" + run.string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(test::count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("best.xml: missing"), std::string::npos) << r.err;

  make_run(run, "generation,best\n0,abc\n");
  r = test::run_snakebot("report '" + run.string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("history.csv:2: best is not a number"), std::string::npos) << r.err;
  for (const char* written : {"report.html", "convergence.svg", "replay"}) EXPECT_FALSE(fs::exists(run / written));

  r = test::run_snakebot("report '" + (dir / "nothing_here") + "'");
  EXPECT_EQ(r.status, 2);
}

}  // namespace
}  // namespace snakebot::report
