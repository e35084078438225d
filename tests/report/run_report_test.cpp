// Tests for report/run_report.cpp: a run directory's replay of best.xml under its own config.toml, its
// convergence chart and its page (the subtitle and the last generation from history.csv, the best result from
// the replay), all read and checked before anything is written, under the directory's lock.
#include "report/run_report.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "core/error.h"
#include "core/files.h"
#include "support/error_of.h"
#include "support/fixtures.h"
#include "support/lock_holder.h"
#include "support/scratch_dir.h"

namespace snakebot::report {
namespace {

namespace fs = std::filesystem;

using test::error_of;

// Three generations, the best fitness highest in the middle one; the last row has a count, a number with
// decimals, a NaN and a text cell.
constexpr const char* kHistory =
    "generation,best,mean,median,worst,evaluations,seconds,best_canonical\n"
    "3,12.5,3.1,2.0,0,200,1.5,(H 0) (V 0)\n"
    "4,40.126,6.0,4.0,0,200,3.0,(H 1) (V 0)\n"
    "5,31,9.5,nan,0,180,4.26,(H <2>) (V 0)\n";

void make_run(const fs::path& dir) {
  fs::create_directories(dir);
  std::ofstream(dir / "history.csv") << kHistory;
  std::ofstream(dir / "best.xml") << test::kMovingGenomeXml;
  std::ofstream(dir / "config.toml") << to_toml(load_config({}, {"trial.steps=20"}));
}

// The row of the last-generation table for `column`.
std::string cell(const std::string& column, const std::string& shown) {
  return "<tr><th>" + column + "</th><td class=\"num\">" + shown + "</td></tr>";
}

TEST(RunReport, ThePageTheReplayAndTheChartOfARunDirectory) {
  const test::ScratchDir scratch("run_report");
  const fs::path run = scratch.path() / "my_run";
  make_run(run);
  write_run_report(run.string());
  EXPECT_TRUE(fs::exists(run / "convergence.svg"));
  EXPECT_FALSE(fs::exists(run / ".lock"));
  // The replay is best.xml recorded under the run's config.toml (20 steps), titled by best.xml's path.
  const std::string best = (run / "best.xml").string();
  const Recording expected =
      record_trial(load_recorded_config((run / "config.toml").string()), gp::read_genome_file(best), best);
  EXPECT_EQ(expected.frames.size(), 21u);
  EXPECT_EQ(read_file((run / "replay/recording.json").string()), recording_text(expected));

  const std::string page = read_file((run / "report.html").string());
  EXPECT_NE(page.find("Snakebot run: my_run"), std::string::npos);
  // The generations first to last and the highest best of any row, not the last row's.
  EXPECT_NE(page.find("generations 3–5 · best fitness 40.13"), std::string::npos);
  // The last row as a reader needs it: fitness with 2 decimals, seconds with 1; a number written without a
  // decimal point, NaN and text as written (text escaped).
  const std::string table = page.substr(page.find(R"(id="last-generation")"));
  EXPECT_NE(table.find(cell("generation", "5")), std::string::npos);
  EXPECT_NE(table.find(cell("best", "31")), std::string::npos);
  EXPECT_NE(table.find(cell("mean", "9.50")), std::string::npos);
  EXPECT_NE(table.find(cell("median", "nan")), std::string::npos);
  EXPECT_NE(table.find(cell("evaluations", "180")), std::string::npos);
  EXPECT_NE(table.find(cell("seconds", "4.3")), std::string::npos);
  EXPECT_NE(table.find(cell("best_canonical", "(H &lt;2&gt;) (V 0)")), std::string::npos);
  // The best result is the replay's: its fitness to 2 decimals, its heading to 1, and valid.
  const double fitness = expected.result.at("fitness").get<double>();
  EXPECT_NE(page.find("<tr><th>fitness</th><td class=\"num\">" + fmt::format("{:.2f}", fitness) + "</td>"),
            std::string::npos);
  EXPECT_NE(page.find("<tr><th>heading</th><td class=\"num\">" +
                      fmt::format("{:.1f}", expected.result.at("heading_deg").get<double>()) + "</td>"),
            std::string::npos);
  EXPECT_NE(page.find(R"(<span class="badge ok">valid</span>)"), std::string::npos);
  EXPECT_NE(page.find(R"(<figure id="figure-top_view">)"), std::string::npos);
  EXPECT_NE(page.find(R"(<figure id="figure-convergence">)"), std::string::npos);
  EXPECT_EQ(page.find("@SNAKEBOT_"), std::string::npos);
}

TEST(RunReport, ARunDirectoryGivenWithATrailingSlashIsNamedAsWithout) {
  const test::ScratchDir scratch("run_report");
  const fs::path run = scratch.path() / "my_run";
  make_run(run);
  write_run_report(run.string() + "/");
  EXPECT_NE(read_file((run / "report.html").string()).find("Snakebot run: my_run<"), std::string::npos);
}

TEST(RunReport, AnIncompleteRunDirectoryIsRefusedAndNothingIsWritten) {
  const test::ScratchDir scratch("run_report");
  const fs::path run = scratch.path() / "run";
  EXPECT_EQ(error_of([&] { write_run_report(run.string()); }), run.string() + ": not a run directory");
  EXPECT_FALSE(fs::exists(run));
  for (const char* file : {"history.csv", "best.xml", "config.toml"}) {
    make_run(run);
    fs::remove(run / file);
    const auto before = test::snapshot(run);
    EXPECT_EQ(error_of([&] { write_run_report(run.string()); }),
              (run / file).string() + ": missing (a run directory holds history.csv, best.xml, config.toml)");
    EXPECT_EQ(test::snapshot(run), before) << file;
  }
  // A best.xml that is not a genome is found before the replay, the chart or the page is written.
  make_run(run);
  std::ofstream(run / "best.xml") << "<genome>";
  const auto before = test::snapshot(run);
  EXPECT_NE(error_of([&] { write_run_report(run.string()); }), "");
  EXPECT_EQ(test::snapshot(run), before);
}

TEST(RunReport, ARunAnotherProcessWritesIsRefused) {
  const test::ScratchDir scratch("run_report");
  const fs::path run = scratch.path() / "run";
  make_run(run);
  const test::LockHolder holder(run.string());
  ASSERT_TRUE(holder.held());
  const auto before = test::snapshot(run);
  EXPECT_NE(error_of([&] { write_run_report(run.string()); }).find("in use by pid " + std::to_string(holder.pid())),
            std::string::npos);
  EXPECT_EQ(test::snapshot(run), before);
}

}  // namespace
}  // namespace snakebot::report
