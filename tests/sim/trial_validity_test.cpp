// Tests for the validity rules of sim/trial.cpp and tasks/evaluate.cpp on the real simulator
// (docs/MODEL.md "Validity"): each launch rule fires on its own and names its flag; a launched trial ends
// where it was decided with the result it would have had at full length; in obstacle worlds the launch
// rule is judged on flat ground; the confirming trial's flags come back as confirm:FLAG.
#include <gtest/gtest.h>

#include <limits>
#include <numbers>

#include "core/config.h"
#include "gp/genome_xml.h"
#include "sim/reference_gaits.h"
#include "sim/trial.h"
#include "support/fixtures.h"
#include "tasks/evaluate.h"

namespace snakebot {
namespace {

const std::string kGenomes = std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/";

// The bounding gait of docs/MODEL.md "Validity": a vertical travelling wave (GenH only, A = 0.8, 1.6 Hz)
// that goes forward in ballistic hops of 0.12-0.16 s.
sim::SerpenoidController bounding_wave() {
  return sim::SerpenoidController({0.8, 0.0, 2 * std::numbers::pi * 1.6 * 0.05, 0.8, 0.0});
}

TEST(TrialValidity, TheBoundingWaveIsALaunchOnFlatGround) {
  auto wave = bounding_wave();
  const auto r = tasks::scored_trial(load_config(), wave);
  EXPECT_FALSE(r.trial.valid);
  EXPECT_EQ(r.trial.flags, std::vector<std::string>{"launch"});
  EXPECT_EQ(r.fitness, 0.0);
}

TEST(TrialValidity, TheAirborneRuleAloneFlagsALaunch) {
  auto wave = bounding_wave();
  const auto r = sim::run_trial(load_config({}, {"validity.max_com_rise_diameters=1000"}), wave);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.flags, std::vector<std::string>{"launch"});
  EXPECT_GT(r.max_airborne_s, 0.05);
  EXPECT_LT(r.max_com_rise, 1.5 * 0.4);
}

TEST(TrialValidity, TheAirborneBoundIsOneControlStepAtEveryNumberOfSubSteps) {
  // 0.05 s is one control step: all n of its sub-steps may be airborne, not n + 1, whatever n is (a sum of
  // n steps of dt lands a hair above or below 0.05 depending on n).
  const double control_dt = load_config().trial.control_dt();
  for (int n : {1, 2, 3, 5, 7, 10, 20, 30, 40, 80, 160, 1000})
    EXPECT_EQ(sim::airborne_substeps_allowed(0.05, control_dt / n), n) << n << " sub-steps";
  EXPECT_EQ(sim::airborne_substeps_allowed(0.12, 0.01), 12);
  EXPECT_EQ(sim::airborne_substeps_allowed(0.0549, 0.005), 10);  // a bound between sub-steps rounds down
  EXPECT_EQ(sim::airborne_substeps_allowed(0.0, 0.01), 0);
  EXPECT_EQ(sim::airborne_substeps_allowed(1e6, 1e-12), std::numeric_limits<int>::max());
}

TEST(TrialValidity, ABodyAirborneForExactlyOneControlStepIsValidAtTwentyAndFortySubSteps) {
  // A real trial on the bound: with the sum of dt it was a launch at 20 and 40 sub-steps (0.05000000000000001
  // > 0.05) and valid at 5 and 10, so the fine-step re-check judged it by a stricter rule.
  const gp::Genome hop =
      gp::read_genome_file(std::string(SNAKEBOT_SOURCE_DIR) + "/tests/data/one_control_step_hop.xml");
  for (const char* substeps : {"physics.substeps=20", "physics.substeps=40"}) {
    const sim::TrialResult r = tasks::first_trial(load_config({}, {substeps}), hop).trial;
    EXPECT_TRUE(r.valid) << substeps;
    EXPECT_EQ(r.max_airborne_s, 0.05) << substeps;
    EXPECT_GT(r.distance, 10.0) << substeps;
    const sim::TrialResult launched =
        tasks::first_trial(load_config({}, {substeps, "validity.max_airborne_s=0.049"}), hop).trial;
    EXPECT_FALSE(launched.valid) << substeps;
    EXPECT_EQ(launched.flags, std::vector<std::string>{"launch"}) << substeps;
  }
}

TEST(TrialValidity, TheRiseRuleAloneFlagsALaunch) {
  // The same wave under a low rise bound and no airborne bound: only the rise rule can fire.
  auto wave = bounding_wave();
  const auto r =
      sim::run_trial(load_config({}, {"validity.max_airborne_s=1000", "validity.max_com_rise_diameters=0.5"}), wave);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.flags, std::vector<std::string>{"launch"});
  EXPECT_GT(r.max_com_rise, 0.5 * 0.4);
  EXPECT_LE(r.max_airborne_s, 1000.0);
  // Without either bound the same trial is valid: nothing else made it invalid.
  const auto free =
      sim::run_trial(load_config({}, {"validity.max_airborne_s=1000", "validity.max_com_rise_diameters=1000"}), wave);
  EXPECT_TRUE(free.valid);
}

TEST(TrialValidity, ALaunchedTrialEndsWhereItWasDecidedWithItsFullLengthResult) {
  const Config config = load_config();
  auto early = bounding_wave(), whole = bounding_wave();
  test::FrameCounter seen_early, seen_whole;
  const auto a = sim::run_trial(config, early, &seen_early);
  const auto b = sim::run_trial(config, whole, &seen_whole, {.to_full_length = true});
  EXPECT_EQ(a.flags, std::vector<std::string>{"launch"});
  EXPECT_EQ(a.flags, b.flags);
  EXPECT_EQ(a.valid, b.valid);
  EXPECT_EQ(a.com_end, b.com_end);
  EXPECT_EQ(a.heading_deg, b.heading_deg);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.max_airborne_s, b.max_airborne_s);
  EXPECT_EQ(seen_whole.frames, config.trial.steps + 1);  // a replay still sees the whole trial
  EXPECT_LT(seen_early.frames, seen_whole.frames / 2);   // the launch comes early: most of the trial is saved
}

// The evolved sidewinder (valid on flat ground) falls off the piles of boxes world 1 and hops off the
// wall of pen world 1 (docs/WORLDS.md), at the 10 sub-steps it was evolved and found flagged at: with the
// launch rule judged in the trial it is flagged, judged on flat ground it is not.
TEST(TrialValidity, InObstacleWorldsTheLaunchRuleIsJudgedOnFlatGround) {
  const gp::Genome g = gp::read_genome_file(kGenomes + "evolved_sidewinding.xml");
  for (const char* world : {"world.name=boxes", "world.name=pen"}) {
    const auto flat = tasks::scored_trial(load_config({}, {world, "physics.substeps=10"}), g);
    const auto in_trial =
        tasks::scored_trial(load_config({}, {world, "physics.substeps=10", "validity.launch_world=trial"}), g);
    EXPECT_TRUE(flat.trial.valid) << world;
    EXPECT_GT(flat.fitness, 0.0) << world;
    EXPECT_FALSE(in_trial.trial.valid) << world;
    EXPECT_EQ(in_trial.trial.flags, std::vector<std::string>{"launch"}) << world;
  }
}

TEST(TrialValidity, AGaitThatLaunchesOnFlatGroundIsInvalidInEveryObstacleWorld) {
  for (const char* world : {"world.name=burial", "world.name=rugged"}) {
    auto wave = bounding_wave();
    const auto r = tasks::scored_trial(load_config({}, {world}), wave);
    EXPECT_FALSE(r.trial.valid) << world;
    EXPECT_EQ(r.fitness, 0.0) << world;
    EXPECT_EQ(r.trial.flags, std::vector<std::string>{"flat:launch"}) << world;
  }
}

TEST(TrialValidity, AnInvalidConfirmingTrialIsFlaggedConfirmFlag) {
  // Rugged world 2 with the launch rule in the trial, at 10 sub-steps: the evolved sidewinder's first
  // trial is valid, its confirming trial at 2x sub-steps launches.
  const auto r = tasks::scored_trial(
      load_config({}, {"world.name=rugged", "world.seed=2", "physics.substeps=10", "validity.launch_world=trial"}),
      gp::read_genome_file(kGenomes + "evolved_sidewinding.xml"));
  EXPECT_FALSE(r.trial.valid);
  EXPECT_EQ(r.fitness, 0.0);
  EXPECT_EQ(r.trial.flags, std::vector<std::string>{"confirm:launch"});
  EXPECT_GT(r.extra.at("fitness_first"), 0.0);
}

}  // namespace
}  // namespace snakebot
