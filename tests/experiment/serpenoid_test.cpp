// Tests for experiment/serpenoid.cpp: the grid of the human design (the optimizer's box:
// serpenoid_optimizer_test.cpp; the serpenoid's genome: tests/gp/serpenoid_genome_test.cpp).
#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <vector>

#include "core/config.h"
#include "experiment/serpenoid.h"
#include "gp/genome_xml.h"

namespace snakebot::experiment {
namespace {

TEST(ExperimentSerpenoid, TheGridSpansTheRangesAndOneLevelIsTheMiddle) {
  EXPECT_EQ(serpenoid_grid(3).size(), 243u);
  const auto one = serpenoid_grid(1);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_DOUBLE_EQ(one[0].amp_h, 0.475);
  EXPECT_DOUBLE_EQ(one[0].omega_t, (0.1 + std::numbers::pi / 2) / 2);
  EXPECT_DOUBLE_EQ(one[0].omega_s, (0.4 + std::numbers::pi) / 2);
  EXPECT_DOUBLE_EQ(one[0].phase, std::numbers::pi / 2);
  const auto two = serpenoid_grid(2);
  EXPECT_DOUBLE_EQ(two.front().amp_h, 0.1);
  EXPECT_DOUBLE_EQ(two.back().amp_h, 0.85);
  EXPECT_DOUBLE_EQ(two.back().omega_s, std::numbers::pi);
  EXPECT_DOUBLE_EQ(two.back().phase, std::numbers::pi);
  // The tuned point of the grid before (amp 0.8, omega_t 0.7, omega_s 2.0, on four of its upper bounds)
  // is inside this one.
  const double mid_t = (0.1 + std::numbers::pi / 2) / 2, mid_s = (0.4 + std::numbers::pi) / 2;
  EXPECT_TRUE(on_grid_edge({0.475, 0.475, mid_t, mid_s, std::numbers::pi / 2}, 3).empty());
  EXPECT_EQ(on_grid_edge({0.1, 0.475, std::numbers::pi / 2, mid_s, 0}, 3),
            (std::vector<std::string>{"amp_h", "omega_t", "phase"}));
  for (const auto& p : serpenoid_grid(3)) gp::parse_genome_xml(gp::serpenoid_genome_xml(p), "grid");  // schema-valid
  EXPECT_TRUE(on_grid_edge(one[0], 1).empty());
}

}  // namespace
}  // namespace snakebot::experiment
