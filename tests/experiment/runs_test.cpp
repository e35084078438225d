// Tests for experiment/runs.cpp: the joint spread that tells a travelling wave from joints in unison.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/config.h"
#include "experiment/runs.h"
#include "support/scratch_dir.h"

namespace snakebot::experiment {
namespace {

namespace fs = std::filesystem;

TEST(ExperimentRuns, JointSpreadTellsATravellingWaveFromJointsInUnison) {
  const test::ScratchDir scratch("spread");
  const fs::path& dir = scratch.path();
  // An evolved rolling gait (sidewinding experiment, seed 9): every joint the same angles.
  std::ofstream(dir / "unison.xml")
      << "<genome><GenH><cos><time/></cos></GenH><GenV><sin><add><Pi/><time/></add></sin></GenV></genome>";
  const Config config = load_config();
  EXPECT_LT(joint_spread(config, (dir / "unison.xml").string()), 1e-12);
  // The shipped serpenoid: a wave of 0.8 rad per joint, amplitude 0.3 -> spread close to 2 x 0.3.
  const double wave = joint_spread(config, std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/sidewinding.xml");
  EXPECT_GT(wave, 0.5);
  EXPECT_LE(wave, 0.6 + 1e-12);
}

}  // namespace
}  // namespace snakebot::experiment
