// Tests for experiment/runs.cpp: the joint spread of a best gait's file (tasks/joint_spread.cpp measures it).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/config.h"
#include "experiment/runs.h"
#include "gp/genome_xml.h"
#include "support/scratch_dir.h"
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

}  // namespace
}  // namespace snakebot::experiment
