// Tests for experiment/runs.cpp: the joint spread of a best gait's file (tasks/joint_spread.cpp measures it);
// the guarded configuration a run made without our guards is scored again under.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/config.h"
#include "experiment/runs.h"
#include "gp/genome_xml.h"
#include "support/scratch_dir.h"
#include "tasks/evaluate.h"
#include "tasks/joint_spread.h"

namespace snakebot::experiment {
namespace {

namespace fs = std::filesystem;

TEST(ExperimentRuns, JointSpreadOfAFileIsTheCommandedSpreadOfItsGenome) {
  const test::ScratchDir scratch("spread");
  const fs::path& dir = scratch.path();
  // An evolved rolling gait (sidewinding experiment, seed 9): every joint the same angles.
  std::ofstream(dir / "unison.xml")
      << "<genome><GenH><cos><time/></cos></GenH><GenV><sin><add><Pi/><time/></add></sin></GenV></genome>";
  const Config config = load_config();
  EXPECT_LT(joint_spread(config, (dir / "unison.xml").string()), 1e-12);
  const std::string serpenoid = std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/sidewinding.xml";
  EXPECT_EQ(joint_spread(config, serpenoid), tasks::commanded_joint_spread(config, gp::read_genome_file(serpenoid)));
}

TEST(ExperimentRuns, TheGuardedConfigIsTheRunsOwnWithTheDefaultsGuards) {
  // seed_literal's settings: the whole trial, one trial, no launch rule; and a world and damage of its own.
  const Config literal =
      load_config({}, {"fitness.measure_from=0", "fitness.confirm_finer=0", "validity.max_airborne_s=1000000",
                       "validity.max_com_rise_diameters=1000000", "physics.substeps=7", "damage.spec=\"k:2\""});
  const Config defaults = load_config();
  const Config guarded = guarded_config(literal);
  EXPECT_EQ(guarded.fitness.measure_from, defaults.fitness.measure_from);
  EXPECT_EQ(guarded.fitness.confirm_finer, defaults.fitness.confirm_finer);
  EXPECT_EQ(guarded.validity.max_airborne_s, defaults.validity.max_airborne_s);
  EXPECT_EQ(guarded.validity.max_com_rise_diameters, defaults.validity.max_com_rise_diameters);
  EXPECT_EQ(guarded.validity.launch_damage, defaults.validity.launch_damage);
  EXPECT_EQ(guarded.physics.substeps, 7);  // what is not a guard stays the run's
  EXPECT_EQ(guarded.damage.spec, "k:2");
  // A run made under the guards scores as it did.
  EXPECT_EQ(to_toml(guarded_config(defaults)), to_toml(defaults));
  // The shipped serpenoid scores one way under the seed's plain fitness and another under ours; scored again
  // under the guarded config of a plain-fitness run, it scores as under ours.
  const gp::Genome wave = gp::read_genome_file(std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/sidewinding.xml");
  const gp::Score plain =
      tasks::scored_trial(load_config({}, {"fitness.measure_from=0", "fitness.confirm_finer=0"}), wave);
  const gp::Score again =
      tasks::scored_trial(guarded_config(load_config({}, {"fitness.measure_from=0", "fitness.confirm_finer=0"})), wave);
  const gp::Score ours = tasks::scored_trial(defaults, wave);
  EXPECT_NE(plain.fitness, ours.fitness);
  EXPECT_EQ(again.fitness, ours.fitness);
}

}  // namespace
}  // namespace snakebot::experiment
