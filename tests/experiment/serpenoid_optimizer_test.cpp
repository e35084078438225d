// Tests for experiment/serpenoid_optimizer.cpp: the optimizer's box around the grid of the human design,
// within the joints' stops, the parameters on its bounds, and its default budget.
#include "experiment/serpenoid_optimizer.h"

#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <vector>

#include "core/config.h"
#include "experiment/serpenoid.h"
#include "gp/genome_xml.h"

namespace snakebot::experiment {
namespace {

TEST(ExperimentSerpenoid, TheOptimizersBoxHoldsTheGridAndStaysWithinTheJointStops) {
  const Config config = load_config();
  const auto box = optimizer_bounds(config);
  ASSERT_EQ(box.size(), serpenoid_ranges().size());
  for (std::size_t i = 0; i < box.size(); ++i) {
    EXPECT_STREQ(box[i].name, serpenoid_ranges()[i].name);
    EXPECT_LE(box[i].lo, serpenoid_ranges()[i].lo) << box[i].name;
    EXPECT_GE(box[i].hi, serpenoid_ranges()[i].hi) << box[i].name;
  }
  EXPECT_DOUBLE_EQ(box[0].hi, 50 * std::numbers::pi / 180);  // Table 2's +-50 deg stops
  EXPECT_DOUBLE_EQ(box[1].hi, 50 * std::numbers::pi / 180);
  // The whole box is genomes the schema takes (constants within [-2, 2]; the phase is a multiple of Pi).
  gp::parse_genome_xml(gp::serpenoid_genome_xml({box[0].hi, box[1].hi, box[2].hi, box[3].hi, box[4].hi}), "test");
  gp::parse_genome_xml(gp::serpenoid_genome_xml({box[0].lo, box[1].lo, box[2].lo, box[3].lo, box[4].lo}), "test");
  EXPECT_TRUE(on_bound({0.4, 0.4, 0.5, 1.0, 1.5}, box).empty());
  EXPECT_EQ(on_bound({0.001, 0.4, 1.57, 1.0, std::numbers::pi}, box),
            (std::vector<std::string>{"amp_h=lo", "omega_t=hi", "phase=hi"}));
  // One GP run's evaluations: Table 1's 200 x 31.
  EXPECT_EQ(default_optimizer_trials(config), 6200);
}

}  // namespace
}  // namespace snakebot::experiment
