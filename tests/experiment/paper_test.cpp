// Tests for experiment/paper.cpp (and, end to end, experiment/paper_page.cpp and experiment/verdicts.cpp).
// `snakebot experiment paper` (docs/EXPERIMENTS.md "paper"): every section at a tiny budget, the verdicts
// recomputed from the runs' files, and a campaign that is killed, or carried over as light files only,
// continuing to the summary of one uninterrupted.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/error.h"
#include "experiment/paper_page.h"
#include "experiment/sections.h"
#include "experiment/summary.h"
#include "experiment/verdicts.h"
#include "support/run_cli.h"
#include "support/scratch_dir.h"

namespace snakebot {
namespace {

namespace fs = std::filesystem;
using experiment::Outcome;
using test::run_snakebot;
using test::slurp;

// Population 12: adaptation seeds it with the 10 sidewinding gaits and needs room for random genomes.
const std::string kBudget =
    "--grid-levels 1 --set gp.population=12 --set gp.generations=1 --set trial.steps=20 --set world.box_count=8 "
    "--set world.rugged_count=10";

std::string paper_command(const fs::path& dir) {
  return "experiment paper --out '" + dir.string() + "' " + kBudget + " --threads 2 --quiet";
}

nlohmann::json json_of(const fs::path& p) { return nlohmann::json::parse(slurp(p)); }

// Everything a summary says, without the wall-time row (it sums the runs' own times, which a continued run
// measures anew for the generations it redoes) and without the "Reproduce" command (it names the directory).
nlohmann::json figures_without_time(const fs::path& summary_json) {
  nlohmann::json figures = nlohmann::json::array();
  for (const auto& f : json_of(summary_json).at("figures"))
    if (f.at("name") != "wall time of the runs") figures.push_back(f);
  return figures;
}

void expect_same_campaign(const fs::path& a, const fs::path& b) {
  EXPECT_EQ(figures_without_time(a / "summary.json"), figures_without_time(b / "summary.json"));
  for (const auto& section : experiment::paper_sections())
    EXPECT_EQ(figures_without_time(a / section.name / "summary.json"),
              figures_without_time(b / section.name / "summary.json"))
        << section.name;
  for (int i = 1; i <= 10; ++i) {
    const fs::path run = fs::path("sidewinding/runs") / fmt::format("run_{:02d}", i);
    EXPECT_EQ(slurp(a / run / "best.xml"), slurp(b / run / "best.xml")) << run;
  }
}

class PaperCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = std::make_unique<test::ScratchDir>("paper");
    whole_ = scratch_->path() / "whole";
    first_ = run_snakebot(paper_command(whole_));
  }
  static void TearDownTestSuite() { scratch_.reset(); }
  static inline std::unique_ptr<test::ScratchDir> scratch_;
  static inline fs::path whole_;
  static inline test::CliRun first_;
};

TEST_F(PaperCli, RunsEverySectionAndWritesThePageWithVerdictsRecomputedFromTheRunsFiles) {
  ASSERT_EQ(first_.status, 0) << first_.err;
  for (const auto& section : experiment::paper_sections())
    EXPECT_TRUE(fs::exists(whole_ / section.name / "summary.json")) << section.name;
  const std::string page = slurp(whole_ / "paper.html");
  for (const auto& section : experiment::paper_sections())
    EXPECT_NE(page.find("id=\"section-" + section.name + "\""), std::string::npos) << section.name;
  EXPECT_EQ(page.find("Not run yet"), std::string::npos);
  // Each best gait says how to write the replay and report a campaign kept in git lacks, naming its run.
  const std::string report_command = "<code>snakebot report ";
  std::size_t gaits_with_command = 0;
  for (std::size_t at = page.find(report_command); at != std::string::npos; at = page.find(report_command, at + 1)) {
    const std::size_t from = at + report_command.size();
    const fs::path run = page.substr(from, page.find("</code>", from) - from);
    EXPECT_TRUE(fs::exists(run / "best.xml")) << run;
    ++gaits_with_command;
  }
  EXPECT_GT(gaits_with_command, 0u);
  // The paper's own summary: one row per verdict, each graded.
  const auto verdicts = experiment::paper_verdicts(whole_.string());
  const auto figures = json_of(whole_ / "summary.json").at("figures");
  ASSERT_EQ(figures.size(), verdicts.size());
  for (std::size_t i = 0; i < verdicts.size(); ++i) {
    EXPECT_NE(verdicts[i].outcome, Outcome::NotRun) << verdicts[i].claim;
    EXPECT_EQ(figures[i].at("ours"), verdicts[i].ours);
    EXPECT_EQ(figures[i].at("note").get<std::string>().rfind(experiment::outcome_name(verdicts[i].outcome), 0), 0u);
  }
  // The sections' runs counts: the seed's 10 for sidewinding, forward and tunnel (and the seed's own setup and the
  // rolling-resistance arm), 4 for the head and per damage level.
  for (const char* s : {"sidewinding", "forward", "tunnel", "seed_literal", "rolling_resistance"})
    EXPECT_EQ(json_of(whole_ / s / "summary.json").at("tables").at("runs").at("rows").size(), 10u) << s;
  EXPECT_EQ(json_of(whole_ / "head/summary.json").at("tables").at("runs").at("rows").size(), 4u);
  EXPECT_TRUE(fs::exists(whole_ / "adaptation/k8/run_04/best.json"));

  // The verdicts' figures, recomputed here from the runs' own files (best.json, robustness.csv) rather than
  // from the summaries the verdicts read.
  const auto mean_best = [](const fs::path& runs, int count) {
    double sum = 0;
    for (int i = 1; i <= count; ++i)
      sum += json_of(runs / fmt::format("run_{:02d}", i) / "best.json").at("fitness").get<double>();
    return sum / count;
  };
  const double side = mean_best(whole_ / "sidewinding/runs", 10), forward = mean_best(whole_ / "forward/runs", 10);
  double head = 0;
  for (int i = 1; i <= 4; ++i)
    head = std::max(head, json_of(whole_ / fmt::format("head/runs/run_{:02d}/best.json", i))
                              .at("extra")
                              .at("head_elevation_diameters")
                              .get<double>());
  const auto find = [&](const std::string& section) -> const experiment::Verdict& {
    for (const auto& v : verdicts)
      if (v.section == section) return v;
    throw std::runtime_error("no verdict " + section);
  };
  EXPECT_EQ(find("3.1 forward").ours, fmt::format("{} / {} = {}", experiment::fixed(forward), experiment::fixed(side),
                                                  experiment::fixed(forward / side, 2)));
  // Graded by the one rule, on an interval that holds the figure.
  const experiment::Verdict& fwd = find("3.1 forward");
  ASSERT_TRUE(fwd.interval.has_value());
  EXPECT_LE(fwd.interval->low, forward / side + 1e-12);
  EXPECT_GE(fwd.interval->high, forward / side - 1e-12);
  EXPECT_EQ(fwd.outcome, experiment::grade_interval(*fwd.interval, [](double r) {
              return r <= 0.5 ? Outcome::Reproduced : r < 1 ? Outcome::Partly : Outcome::Not;
            }));
  EXPECT_EQ(find("3.1 head").ours, fmt::format("{} diameters", experiment::fixed(head)));
  // Robustness: the mean over the gaits of robustness.csv's mean_pct.
  std::istringstream csv(slurp(whole_ / "robustness/robustness.csv"));
  std::string line, header;
  std::getline(csv, header);
  std::vector<std::string> columns;
  for (std::istringstream h(header); std::getline(h, line, ',');) columns.push_back(line);
  const auto mean_col = std::find(columns.begin(), columns.end(), "mean_pct") - columns.begin();
  double kept = 0;
  int gaits = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> cells;
    for (std::istringstream r(line); std::getline(r, header, ',');) cells.push_back(header);
    if (cells.at(mean_col) == "n/a") continue;
    kept += std::stod(cells.at(mean_col)), ++gaits;
  }
  ASSERT_GT(gaits, 0);
  EXPECT_EQ(find("3.2 robustness").ours, fmt::format("{} %", experiment::fixed(kept / gaits, 1)));
}

// Killed in the middle of its first sidewinding run (generation 1's outputs written, its checkpoint not),
// the same command continues the campaign to the summary of the uninterrupted one; so does a campaign
// carried over as its light files only.
TEST_F(PaperCli, AKilledCampaignAndItsLightFilesContinueToTheUninterruptedSummary) {
  ASSERT_EQ(first_.status, 0) << first_.err;
  const fs::path killed = scratch_->path() / "killed";
  ::setenv("SNAKEBOT_TEST_KILL_BEFORE_CHECKPOINT", "1", 1);
  const auto k = run_snakebot(paper_command(killed));
  ::unsetenv("SNAKEBOT_TEST_KILL_BEFORE_CHECKPOINT");
  EXPECT_NE(k.status, 0);
  ASSERT_TRUE(fs::exists(killed / "paper.html"));  // the page of what there was: nothing yet
  EXPECT_NE(slurp(killed / "paper.html").find("Not run yet"), std::string::npos);
  const auto again = run_snakebot(paper_command(killed));
  ASSERT_EQ(again.status, 0) << again.err;
  expect_same_campaign(whole_, killed);

  // What a campaign keeps in git (no replays, no run report pages, no checkpoints of finished runs), plus a
  // section started by hand before the paper command existed: the paper command adopts it and gives the
  // same summary.
  const fs::path light = scratch_->path() / "light";
  fs::create_directories(light);
  fs::copy(whole_ / "sidewinding", light / "sidewinding", fs::copy_options::recursive);
  for (auto it = fs::recursive_directory_iterator(light); it != fs::recursive_directory_iterator(); ++it) {
    const fs::path p = it->path();
    if (p.filename() == "replay" || p.filename() == "report.html") {
      fs::remove_all(p);
      it.disable_recursion_pending();
    }
  }
  // Its completion record removed, the section is summarized again from its runs' light files.
  fs::remove(light / "sidewinding/complete.json");
  // A finished run keeps its stopped record instead of its checkpoint (megabytes of population and cache).
  for (int i = 1; i <= 10; ++i) {
    const fs::path run = light / "sidewinding/runs" / fmt::format("run_{:02d}", i);
    ASSERT_TRUE(fs::exists(run / "stopped.json")) << run;
    fs::remove(run / "checkpoint.json");
  }
  ASSERT_FALSE(fs::exists(light / "sidewinding/runs/run_01/replay"));
  ASSERT_FALSE(
      fs::exists(light / "experiment.json"));  // as if `experiment sidewinding --out DIR/sidewinding` alone ran
  const auto r = run_snakebot(paper_command(light));
  ASSERT_EQ(r.status, 0) << r.err;
  expect_same_campaign(whole_, light);
  EXPECT_TRUE(fs::exists(light / "sidewinding/runs/run_01/replay/report.html"));  // rebuilt for the page's links
}

// Run again on a finished campaign, every section is kept as it is: those computed whole (robustness,
// serpenoid) and those whose runs all finished (their summaries, fine-step re-checks and the sidewinding
// section's grid are not computed again), the run reports a campaign in git does not keep rewritten for the
// page's links. Robustness is computed again once one of its gaits differs.
TEST_F(PaperCli, AFinishedSectionIsKeptUntilItsGaitsChange) {
  ASSERT_EQ(first_.status, 0) << first_.err;
  // (Each test runs in a process of its own, with its own campaign: this one may change it.)
  for (const auto& s : experiment::paper_sections())
    ASSERT_TRUE(fs::exists(whole_ / s.name / "complete.json")) << s.name;
  std::map<std::string, fs::file_time_type> summary_times;
  for (const auto& s : experiment::paper_sections())
    summary_times[s.name] = fs::last_write_time(whole_ / s.name / "summary.json");
  const auto robustness_time = fs::last_write_time(whole_ / "robustness/robustness.csv");
  const auto grid_time = fs::last_write_time(whole_ / "serpenoid/grid.csv");
  const auto side_grid_time = fs::last_write_time(whole_ / "sidewinding/serpenoid/grid.csv");
  const auto robustness_figures = figures_without_time(whole_ / "robustness/summary.json");
  fs::remove_all(whole_ / "adaptation/k2/run_03/replay");
  fs::remove(whole_ / "adaptation/k2/run_03/report.html");
  const auto r = run_snakebot(paper_command(whole_));
  ASSERT_EQ(r.status, 0) << r.err;
  for (const auto& s : experiment::paper_sections())
    EXPECT_EQ(fs::last_write_time(whole_ / s.name / "summary.json"), summary_times[s.name]) << s.name;
  EXPECT_EQ(fs::last_write_time(whole_ / "robustness/robustness.csv"), robustness_time);
  EXPECT_EQ(fs::last_write_time(whole_ / "serpenoid/grid.csv"), grid_time);
  EXPECT_EQ(fs::last_write_time(whole_ / "sidewinding/serpenoid/grid.csv"), side_grid_time);
  EXPECT_EQ(figures_without_time(whole_ / "robustness/summary.json"), robustness_figures);
  EXPECT_TRUE(fs::exists(whole_ / "adaptation/k2/run_03/replay/report.html"));

  // Run 1's best gait replaced by run 2's: robustness measures the gaits anew, and its record says so.
  fs::copy_file(whole_ / "sidewinding/runs/run_02/best.xml", whole_ / "sidewinding/runs/run_01/best.xml",
                fs::copy_options::overwrite_existing);
  const std::string before = slurp(whole_ / "robustness/complete.json");
  const std::string grid_record = slurp(whole_ / "serpenoid/complete.json");
  const auto changed = run_snakebot(paper_command(whole_));
  ASSERT_EQ(changed.status, 0) << changed.err;
  EXPECT_NE(slurp(whole_ / "robustness/complete.json"), before);
  EXPECT_NE(fs::last_write_time(whole_ / "robustness/robustness.csv"), robustness_time);
  EXPECT_EQ(fs::last_write_time(whole_ / "serpenoid/grid.csv"), grid_time);
  EXPECT_EQ(slurp(whole_ / "serpenoid/complete.json"), grid_record);
  const auto record = json_of(whole_ / "robustness/complete.json").at("gaits");
  EXPECT_EQ(record.at("run_01"), record.at("run_02"));
}

// --summarize-only writes the page and the summary from the files there and computes nothing: what a
// campaign committed mid-way (or pulled from elsewhere) needs.
TEST_F(PaperCli, SummarizeOnlyWritesThePageAndTheSummaryFromTheFilesAndRunsNothing) {
  ASSERT_EQ(first_.status, 0) << first_.err;
  const fs::path copy = scratch_->path() / "summarize";
  fs::copy(whole_, copy, fs::copy_options::recursive);
  const std::string page = slurp(copy / "paper.html"), summary = slurp(copy / "summary.json");
  const std::string command = "experiment paper --summarize-only --out '" + copy.string() + "' " + kBudget + " --quiet";
  fs::remove(copy / "paper.html");
  const auto same = run_snakebot(command);
  ASSERT_EQ(same.status, 0) << same.err;
  // The page from the same files again is the same page, and it has every section's figures (a copy's page
  // differs from the original's only where it names its own directory).
  const std::string again = slurp(copy / "paper.html");
  fs::remove(copy / "paper.html");
  ASSERT_EQ(run_snakebot(command).status, 0);
  EXPECT_TRUE(slurp(copy / "paper.html") == again);
  EXPECT_EQ(again.size() > page.size() / 2, true);
  for (const auto& section : experiment::paper_sections())
    EXPECT_NE(again.find("id=\"section-" + section.name + "\""), std::string::npos) << section.name;
  EXPECT_EQ(json_of(copy / "summary.json").at("figures"), nlohmann::json::parse(summary).at("figures"));
  fs::remove_all(copy / "head");  // a section not there: not run yet, and not run now
  const auto r = run_snakebot(command);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(copy / "head"));
  EXPECT_NE(slurp(copy / "paper.html").find("Not run yet"), std::string::npos);
  EXPECT_NE(json_of(copy / "summary.json").at("figures"), nlohmann::json::parse(summary).at("figures"));
  // Elsewhere it is refused, in one line.
  const auto other = run_snakebot("experiment sidewinding --summarize-only --out '" + copy.string() + "/x' --quiet");
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.err.find("applies to paper only"), std::string::npos) << other.err;
  const auto none = run_snakebot("experiment paper --summarize-only --out '" + copy.string() + "/none' --quiet");
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("no paper campaign there"), std::string::npos) << none.err;
}

}  // namespace
}  // namespace snakebot
