// Tests for experiment/verdicts.cpp: the grades, and each verdict's rule on summaries written for it (the
// thresholds as docs/RESULTS.md states them), read through experiment/sections.h's paper_verdicts.
#include "experiment/verdicts.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "experiment/sections.h"
#include "experiment/summary.h"
#include "support/scratch_dir.h"

namespace snakebot {
namespace {

using experiment::Outcome;

namespace fs = std::filesystem;

// A section's summary.json holding one table, written for the verdicts to read.
void write_section(const fs::path& dir, const std::string& section, experiment::Table t) {
  experiment::Summary s(section);
  s.table(std::move(t));
  fs::create_directories(dir / section);
  s.write((dir / section).string());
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

}  // namespace
}  // namespace snakebot
