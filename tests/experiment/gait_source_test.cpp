// Tests for experiment/gait_source.cpp: where --from finds its gaits (an experiment, a run, a genome
// directory), and one UserError for a place without any.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "experiment/gait_source.h"
#include "support/scratch_dir.h"

namespace snakebot::experiment {
namespace {

namespace fs = std::filesystem;

TEST(ExperimentGaits, FromAnExperimentARunOrAGenomeDirectory) {
  const test::ScratchDir scratch("gaits");
  const fs::path& base = scratch.path();
  for (const char* run : {"exp/runs/run_02", "exp/runs/run_01"}) {
    fs::create_directories(base / run);
    std::ofstream(base / run / "best.xml") << "<genome/>";
    std::ofstream(base / run / "config.toml") << "";
  }
  const auto from_experiment = gaits_from((base / "exp").string());
  ASSERT_EQ(from_experiment.size(), 2u);
  EXPECT_EQ(from_experiment[0].name, "run_01");  // in name order
  EXPECT_TRUE(from_experiment[0].config.has_value());
  EXPECT_EQ(gaits_from((base / "exp/runs/run_02").string()).size(), 1u);
  const auto genomes = gaits_from(std::string(SNAKEBOT_SOURCE_DIR) + "/genomes");
  EXPECT_GE(genomes.size(), 4u);
  EXPECT_FALSE(genomes[0].config.has_value());
  fs::create_directories(base / "empty");
  EXPECT_THROW(gaits_from((base / "empty").string()), UserError);
  EXPECT_THROW(gaits_from((base / "missing").string()), UserError);
  EXPECT_THROW(gaits_from(""), UserError);
}

}  // namespace
}  // namespace snakebot::experiment
