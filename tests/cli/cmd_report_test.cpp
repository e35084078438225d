// Tests for cli/cmd_report.cpp, report/run_report.cpp.
// `snakebot report RUN_DIR` writes convergence.svg, replay/ and report.html, or exits 2 and writes nothing
// for an incomplete run directory.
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
