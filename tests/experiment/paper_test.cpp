// Tests for experiment/paper.cpp, experiment/paper_page.cpp, experiment/verdicts.cpp.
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

// A section's summary.json holding one table, written for the verdicts to read.
void write_section(const fs::path& dir, const std::string& section, experiment::Table t) {
  experiment::Summary s(section);
  s.table(std::move(t));
  fs::create_directories(dir / section);
  s.write((dir / section).string());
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
  // The sections' runs counts: the seed's 10 for sidewinding, forward and tunnel (and the seed's own setup and
  // the rolling-resistance arm), 4
  // for the head and per damage level.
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

TEST(PaperVerdicts, GradesAndAnEmptyDirectory) {
  EXPECT_EQ(experiment::grade_at_least(60, 60, 30), Outcome::Reproduced);
  EXPECT_EQ(experiment::grade_at_least(59.9, 60, 30), Outcome::Partly);
  EXPECT_EQ(experiment::grade_at_least(29.9, 60, 30), Outcome::Not);
  EXPECT_EQ(experiment::grade_at_most(0.5, 0.5, 1), Outcome::Reproduced);
  EXPECT_EQ(experiment::grade_at_most(0.7, 0.5, 1), Outcome::Partly);
  EXPECT_EQ(experiment::grade_at_most(1.1, 0.5, 1), Outcome::Not);
  const test::ScratchDir empty("paper_empty");
  const auto verdicts = experiment::paper_verdicts(empty.path().string());
  // 4 sidewinding (the seed's definition, ours, the helix, the loop), forward, 2 tunnel, head, 2 robustness, the
  // seed's and our adaptation row for each of 4 damage levels, the same 8 under the launch rule that forgives a
  // limp joint's hops, the seed's own setup's sidewinding, and sidewinding with rolling resistance.
  ASSERT_EQ(verdicts.size(), 28u);
  for (const auto& v : verdicts) EXPECT_EQ(v.outcome, Outcome::NotRun) << v.claim;
}

// Each rule on summaries written for it: the thresholds as docs/RESULTS.md states them.
// The drop after the tunnel is over the runs that left, both velocities of the same runs: the two that
// left here moved 0.4 and 0.6 inside and 0.1 and 0.3 after, so (0.1 + 0.3) / (0.4 + 0.6), whatever the run
// that stayed inside moved (mixing it in, 0.2 / (1.9 / 3), was the section summary's old figure).
TEST(PaperVerdicts, TheDropAfterTheTunnelIsOfTheRunsThatLeft) {
  using experiment::tunnel_drop;
  EXPECT_DOUBLE_EQ(*tunnel_drop({{0.4, 0.1}, {0.9, std::nullopt}, {0.6, 0.3}}), 0.4);
  EXPECT_FALSE(tunnel_drop({{0.5, std::nullopt}, {0.7, std::nullopt}}).has_value());  // none left
  EXPECT_FALSE(tunnel_drop({}).has_value());
  EXPECT_FALSE(tunnel_drop({{0.0, 0.2}}).has_value());  // it left without moving inside: no ratio
}

TEST(PaperVerdicts, EachRuleOnSummariesWrittenForIt) {
  const test::ScratchDir dir("paper_rules");
  const auto write = [&](const std::string& section, experiment::Table t) { write_section(dir.path(), section, t); };
  const std::vector<std::string> run_columns = {
      "run", "best_fitness", "sidewinding", "joint_spread_rad", "fitness_fine_step", "cs_loop_ratio"};
  // 9 of 10 sidewind with a wave and hold at the fine step; the 10th is a rolling arc.
  experiment::Table side{"runs", "", run_columns, {}};
  for (int i = 0; i < 10; ++i)
    side.rows.push_back({fmt::format("runs/run_{:02d}", i + 1), "80", "yes", i == 9 ? "0.01" : "0.4", "70", "0.7"});
  write("sidewinding", side);
  experiment::Table fwd{"runs", "", {"run", "best_fitness"}, {{"runs/run_01", "30"}, {"runs/run_02", "50"}}};
  write("forward", fwd);  // 40 / 80 = 0.5: much inferior
  experiment::Table tun{"runs",
                        "",
                        {"run", "best_fitness", "tunnel_inside_velocity", "tunnel_after_velocity", "tunnel_over_wall"},
                        {{"runs/run_01", "50", "0.4", "0.1", "0"},
                         {"runs/run_02", "50", "0.6", "", "0"},
                         {"runs/run_03", "50", "0.5", "", "1"}}};
  // Above forward, 50/80 >= 0.5; the one that left through the end: 0.1 / 0.4 (run 3 climbed a wall, so the task
  // gave it no velocity after the tunnel).
  write("tunnel", tun);
  write("head", {"runs", "", {"run", "best_fitness", "head_elevation_diameters"}, {{"runs/run_01", "70", "2.0"}}});
  write("robustness",
        {"robustness", "", {"gait", "mean_pct"}, {{"run_01", "50"}, {"run_02", "n/a"}, {"run_03", "80"}}});
  write("adaptation",
        {"adaptation",
         "",
         {"damaged_joints", "recovery_final_pct", "generation_reaching_100"},
         {{"1", "95", "12"}, {"2", "40", "not reached"}, {"4", "77", "not reached"}, {"8", "10", "not reached"}}});
  const auto v = experiment::paper_verdicts(dir.path().string());
  ASSERT_EQ(v.size(), 28u);
  // Counts: the exact binomial interval of 10/10 (0.69 .. 1) spans partly and reproduced, so does 9/10's.
  EXPECT_EQ(v[0].test, experiment::Test::Seed);
  EXPECT_EQ(v[0].ours, "10/10");
  EXPECT_EQ(v[0].n, 10);
  EXPECT_EQ(v[0].interval_text(), "0.69 .. 1.00");
  EXPECT_EQ(v[0].outcome, Outcome::Inconclusive);
  EXPECT_EQ(v[1].test, experiment::Test::Ours);
  EXPECT_EQ(v[1].ours, "9/10");
  EXPECT_EQ(v[1].outcome, Outcome::Inconclusive);
  EXPECT_EQ(v[2].outcome, Outcome::NotMeasured);    // a summary without gait shapes
  EXPECT_EQ(v[3].outcome, Outcome::Reproduced);     // loop 0.7 in every run: the interval is 0.7 .. 0.7
  EXPECT_EQ(v[4].interval_text(), "0.38 .. 0.62");  // forward {30, 50} over sidewinding 80
  EXPECT_EQ(v[4].outcome, Outcome::Inconclusive);
  // Tunnel {50, 50, 50} over forward {30, 50}: the resample of forward {50, 50} gives 1, so "superior" is
  // undecided.
  EXPECT_EQ(v[5].outcome, Outcome::Inconclusive);
  EXPECT_EQ(v[6].ours, "1 of 3 left through its end; after / inside = 0.25");
  EXPECT_EQ(v[6].outcome, Outcome::Reproduced);
  EXPECT_EQ(v[7].outcome, Outcome::Partly);  // 2.0 diameters
  EXPECT_EQ(v[8].ours, "65.0 %");            // n/a skipped
  EXPECT_EQ(v[8].n, 2);
  EXPECT_EQ(v[8].interval_text(), "50.0 .. 80.0");
  EXPECT_EQ(v[8].outcome, Outcome::Inconclusive);
  EXPECT_EQ(v[9].test, experiment::Test::Ours);
  EXPECT_EQ(v[9].ours, "65.0 %");  // both gaits sidewind
  // Adaptation: a summary without velocities has no seed's row; ours grades the mean alone (no per-run column).
  EXPECT_EQ(v[10].outcome, Outcome::NotMeasured);
  EXPECT_EQ(v[11].ours, "95.0 %; the mean reaches 100 %: generation 12");
  EXPECT_EQ(v[11].outcome, Outcome::Reproduced);
  EXPECT_EQ(v[13].outcome, Outcome::Not);  // 40 < 47
  EXPECT_EQ(v[15].outcome, Outcome::Reproduced);
  EXPECT_EQ(v[17].outcome, Outcome::Not);
  for (int i = 18; i < 26; ++i) EXPECT_EQ(v[i].outcome, Outcome::NotRun) << i;  // adaptation_limp_hops
}

// Where our test differs from the seed's, the two rows differ as their tests do: a gait that does not sidewind
// is in the seed's robustness sample and not in ours; the helix row counts measured helices among the
// sidewinders; adaptation's per-run recoveries give its interval; the five-line answer repeats the rows.
TEST(PaperVerdicts, TheSeedsRowsAndOursDifferWhereTheirTestsDo) {
  const test::ScratchDir dir("paper_two_tests");
  const auto write = [&](const std::string& section, experiment::Table t) { write_section(dir.path(), section, t); };
  write("sidewinding", {"runs",
                        "",
                        {"run", "best_fitness", "sidewinding", "joint_spread_rad", "fitness_fine_step", "cs_loop_ratio",
                         "gait_class", "body_shape"},
                        {{"runs/run_01", "80", "yes", "0.0", "30", "0.2", "rolling helix", "helix"},
                         {"runs/run_02", "60", "yes", "0.4", "50", "0.3", "static-contact wave", "wave"},
                         {"runs/run_03", "40", "no", "0.4", "40", "0.4", "sliding wave", "wave"}}});
  write("robustness",
        {"robustness", "", {"gait", "mean_pct"}, {{"run_01", "10"}, {"run_02", "20"}, {"run_03", "170"}}});
  write("adaptation", {"adaptation",
                       "",
                       {"damaged_joints", "recovery_final_pct", "generation_reaching_100",
                        "velocity_recovery_final_pct", "recovery_runs", "velocity_recovery_runs"},
                       {{"1", "50", "not reached", "100", "40 60 50 50", "100 110 90 100"},
                        {"2", "50", "not reached", "20", "50 50 50 50", "0 10 30 40"},
                        {"4", "50", "not reached", "50", "50 50 50 50", "50 50 50 50"},
                        {"8", "50", "not reached", "50", "50 50 50 50", "50 50 50 50"}}});
  const auto v_before = experiment::paper_answer(experiment::paper_verdicts(dir.path().string()));
  EXPECT_NE(v_before[4].find("with a limp joint's hops not a launch: not run yet."), std::string::npos) << v_before[4];
  // The adaptation section whose launch rule forgives a limp joint's hops reads its own summary.
  write("adaptation_limp_hops", {"adaptation",
                                 "",
                                 {"damaged_joints", "recovery_final_pct", "generation_reaching_100",
                                  "velocity_recovery_final_pct", "recovery_runs", "velocity_recovery_runs"},
                                 {{"1", "90", "20", "110", "90 90 90 90", "110 110 110 110"},
                                  {"2", "80", "not reached", "95", "80 80 80 80", "95 95 95 95"},
                                  {"4", "70", "not reached", "70", "70 70 70 70", "70 70 70 70"},
                                  {"8", "60", "not reached", "60", "60 60 60 60", "60 60 60 60"}}});
  EXPECT_NE(v_before[1].find("with rolling resistance (ours): not run yet."), std::string::npos) << v_before[1];
  // The rolling-resistance arm counts its own runs by the seed's definition, with their measured classes.
  write("rolling_resistance",
        {"runs",
         "",
         {"run", "best_fitness", "sidewinding", "gait_class"},
         {{"runs/run_01", "30", "yes", "sliding wave"}, {"runs/run_02", "20", "no", "rolling wave"}}});
  const auto v = experiment::paper_verdicts(dir.path().string());
  ASSERT_EQ(v.size(), 28u);
  EXPECT_EQ(v[27].source, "rolling_resistance");
  EXPECT_EQ(v[27].ours, "1/2 (measured: 1 sliding wave)");
  EXPECT_EQ(v[27].n, 2);
  EXPECT_EQ(v[18].section, "3.3 adaptation, limp hops no launch");
  EXPECT_EQ(v[18].source, "adaptation_limp_hops");
  EXPECT_EQ(v[18].ours, "110.0 %");
  EXPECT_EQ(v[18].outcome, Outcome::Reproduced);
  EXPECT_EQ(v[19].ours, "90.0 %; the mean reaches 100 %: generation 20");
  EXPECT_EQ(v[0].ours, "2/3 (measured: 1 rolling helix, 1 static-contact wave)");
  EXPECT_EQ(v[1].ours, "1/3");  // run 1 is commanded in unison and loses more than half at the fine step
  EXPECT_EQ(v[2].ours, "1/2");  // of the two sidewinders, one is a helix
  EXPECT_EQ(v[2].n, 2);
  EXPECT_EQ(v[8].ours, "66.7 %");  // the seed's sample: every gait
  EXPECT_EQ(v[9].ours, "15.0 %");  // ours: run_03 does not sidewind
  EXPECT_EQ(v[9].n, 2);
  EXPECT_EQ(v[9].outcome, Outcome::Not);  // 10 .. 20 is below 30 at both ends
  EXPECT_EQ(v[10].ours, "100.0 %");
  EXPECT_EQ(v[10].n, 4);
  EXPECT_EQ(v[10].outcome, Outcome::Reproduced);  // the interval of {100, 110, 90, 100} is above 90
  EXPECT_EQ(v[12].outcome, Outcome::Not);         // {0, 10, 30, 40}: both ends of its interval below 47
  const auto answer = experiment::paper_answer(v);
  ASSERT_EQ(answer.size(), 5u);
  EXPECT_NE(answer[1].find("2/3"), std::string::npos);
  EXPECT_NE(answer[1].find("with rolling resistance (ours): 1/2 (measured: 1 sliding wave)."), std::string::npos)
      << answer[1];
  EXPECT_NE(answer[3].find("66.7 %"), std::string::npos);
  EXPECT_NE(answer[4].find("100.0 % / 20.0 % / 50.0 % / 50.0 %"), std::string::npos);
  EXPECT_NE(answer[4].find("with a limp joint's hops not a launch: 110.0 % / 95.0 % / 70.0 % / 60.0 %."),
            std::string::npos)
      << answer[4];
}

TEST(PaperVerdicts, AnIntervalGradedTwoWaysIsInconclusive) {
  const auto grade = [](double x) { return experiment::grade_at_least(x, 60, 30); };
  EXPECT_EQ(experiment::grade_interval({61, 90}, grade), Outcome::Reproduced);
  EXPECT_EQ(experiment::grade_interval({31, 59}, grade), Outcome::Partly);
  EXPECT_EQ(experiment::grade_interval({1, 29}, grade), Outcome::Not);
  EXPECT_EQ(experiment::grade_interval({29, 61}, grade), Outcome::Inconclusive);
}

// A summary's number that is not one (here "12abc", which std::stod read as 12) is one line naming the file,
// the row, the column and the text, in the verdicts and on the page alike.
TEST(PaperPage, ANumberThatIsNotOneIsOneLineNamingItsCell) {
  const test::ScratchDir dir("paper_bad_number");
  const auto write = [&](const std::string& section, experiment::Table t) { write_section(dir.path(), section, t); };
  const auto message = [&] {
    try {
      experiment::paper_page_html(dir.path().string());
    } catch (const UserError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // The head's best fitness is read by the page only (its verdict reads the elevation).
  write("head", {"runs", "", {"run", "best_fitness", "head_elevation_diameters"}, {{"runs/run_01", "12abc", "2.0"}}});
  EXPECT_EQ(message(), (dir.path() / "head").string() +
                           "/summary.json: table runs, row 1, column best_fitness: not a number: 12abc");
  // A magnitude beyond double (std::stod throws std::out_of_range for it).
  write("sidewinding", {"runs",
                        "",
                        {"run", "best_fitness", "sidewinding", "joint_spread_rad", "fitness_fine_step"},
                        {{"runs/run_01", "1e999", "yes", "0.4", "70"}}});
  EXPECT_EQ(message(),
            (dir.path() / "sidewinding").string() + "/summary.json: row 1, column best_fitness: not a number: 1e999");
}

}  // namespace
}  // namespace snakebot
