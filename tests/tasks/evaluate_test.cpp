// Tests for src/tasks/evaluate.cpp: a first trial run step by step by the caller (sim::TrialStepper, the
// Python environment's) is scored as scored_trial scores the same commands.
#include <gtest/gtest.h>

#include <memory>
#include <numbers>
#include <span>
#include <vector>

#include "core/config.h"
#include "gp/genome_controller.h"
#include "gp/genome_xml.h"
#include "gp/serpenoid_genome.h"
#include "sim/trial.h"
#include "support/fixtures.h"
#include "tasks/evaluate.h"
#include "tasks/task.h"
#include "tasks/terminal_binding.h"

namespace snakebot {
namespace {

// The genome's commands, remembered as they are given (the replay the caller keeps).
struct Commands : sim::Controller {
  std::vector<std::vector<double>> h, v;
  void desired_angles(int t, std::span<double> out_h, std::span<double> out_v) override {
    std::copy(h.at(t).begin(), h.at(t).end(), out_h.begin());
    std::copy(v.at(t).begin(), v.at(t).end(), out_v.begin());
  }
};

gp::Score stepped(const Config& config, const gp::Genome& genome) {
  std::unique_ptr<tasks::Task> task = tasks::make_task(config);
  sim::TrialStepper trial(config, task.get(), tasks::first_trial_options(config));
  gp::GenomeController controller(genome, tasks::terminal_binding(config));
  Commands commands;
  std::vector<double> h(trial.joints()), v(trial.joints());
  while (!trial.done()) {
    controller.desired_angles(trial.steps_taken(), h, v);
    commands.h.push_back(h);
    commands.v.push_back(v);
    trial.step(h, v);
  }
  return tasks::score_first_trial(config, commands, *task, trial.result());
}

void expect_same(const gp::Score& a, const gp::Score& b) {
  EXPECT_EQ(a.fitness, b.fitness);
  EXPECT_EQ(a.extra, b.extra);
  EXPECT_EQ(a.trial.valid, b.trial.valid);
  EXPECT_EQ(a.trial.flags, b.trial.flags);
  EXPECT_EQ(a.trial.com_end, b.trial.com_end);
  EXPECT_EQ(a.trial.velocity, b.trial.velocity);
}

TEST(ScoreFirstTrial, IsScoredTrialWithItsConfirmingTrial) {
  const Config config = load_config({}, {"trial.steps=40"});
  const gp::Genome genome = gp::parse_genome_xml(test::kMovingGenomeXml, "moving.xml");
  const gp::Score expected = tasks::scored_trial(config, genome);
  ASSERT_TRUE(expected.extra.contains("fitness_confirm"));  // the confirming trial ran: it is compared too
  expect_same(stepped(config, genome), expected);
}

TEST(ScoreFirstTrial, JudgesTheLaunchOnFlatGroundInAnObstacleWorld) {
  // Every joint bent to the stop lifts the body: with a centre of mass allowed to rise by 0.05 diameters
  // only, that is a launch, which the boxes world leaves to a trial on flat ground.
  const Config config =
      load_config({}, {"trial.steps=20", "validity.max_com_rise_diameters=0.05"}, {{"--world", "world.name", "boxes"}});
  const gp::Genome genome = gp::parse_genome_xml(
      "<genome><GenH><sub><const value=\"0\"/><const value=\"0.87\"/></sub></GenH>"
      "<GenV><const value=\"0\"/></GenV></genome>",
      "lift.xml");
  const gp::Score expected = tasks::scored_trial(config, genome);
  EXPECT_EQ(expected.trial.flags, std::vector<std::string>{"flat:launch"});
  expect_same(stepped(config, genome), expected);
}

TEST(ScoreFirstTrial, JudgesALimpBodysLaunchByItsCause) {
  // The bounding wave of docs/MODEL.md "Validity" flies with its limp joints frozen too: frozen:launch.
  const Config config = load_config({}, {"trial.steps=60", "damage.spec=\"k:2\"", "validity.launch_damage=controller"});
  const gp::Genome genome = gp::serpenoid_genome({0.8, 0.0, 2 * std::numbers::pi * 1.6 * 0.05, 0.8, 0.0});
  const gp::Score expected = tasks::scored_trial(config, genome);
  EXPECT_EQ(expected.trial.flags, std::vector<std::string>{"frozen:launch"});
  expect_same(stepped(config, genome), expected);
}

}  // namespace
}  // namespace snakebot
