// Tests for report/side_view.cpp: the direction of travel (or, for a posture, +Y) to the right and height up,
// so that a posture is seen across its initial axis and a travelling gait ends to the right of where it started.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "report/figures.h"
#include "support/fixtures.h"
#include "support/svg.h"

namespace snakebot::report {
namespace {

using test::Circle;
using test::snapshot_circles;

double mean_x(const std::vector<Circle>& circles) {
  return std::accumulate(circles.begin(), circles.end(), 0.0, [](double s, const Circle& c) { return s + c.cx; }) /
         static_cast<double>(circles.size());
}

TEST(SideView, APostureIsSeenAcrossItsInitialAxis) {
  const Recording still =
      record_trial(load_config(), gp::read_genome_file(std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/motionless.xml"),
                   "motionless.xml");
  const std::string svg = side_view_svg(still);
  EXPECT_NE(svg.find("Seen across +Y"), std::string::npos);
  EXPECT_NE(svg.find("along +Y"), std::string::npos);  // the horizontal axis
  EXPECT_NE(svg.find(R"(id="side_view")"), std::string::npos);
  // +Y is the screen's horizontal: the body's extent along Y, in radii, is the circles' extent in pixel radii.
  const std::vector<Circle> end = snapshot_circles(svg, "end");
  ASSERT_EQ(end.size(), 15u);
  const auto [lo, hi] =
      std::minmax_element(end.begin(), end.end(), [](const Circle& a, const Circle& b) { return a.cx < b.cx; });
  double y_lo = 1e9, y_hi = -1e9;
  for (const sim::Vec3& p : still.frames.back().position) y_lo = std::min(y_lo, p[1]), y_hi = std::max(y_hi, p[1]);
  const double expected = (y_hi - y_lo) / still.radius;
  EXPECT_GT(expected, 20);  // a straight body of 15 segments: 28 radii
  EXPECT_NEAR((hi->cx - lo->cx) / end.front().r, expected, 0.01 * expected);
}

TEST(SideView, ATravellingGaitEndsToTheRightOfWhereItStarted) {
  const Recording r = test::record_moving();
  const std::string svg = side_view_svg(r);
  EXPECT_NE(svg.find("across the direction of travel"), std::string::npos);
  EXPECT_EQ(test::count_class(svg, "snapshot"), 7);  // steps 0, 30, ..., 180, as in the other views
  const std::vector<Circle> start = snapshot_circles(svg, "start"), end = snapshot_circles(svg, "end");
  ASSERT_EQ(start.size(), 15u);
  ASSERT_EQ(end.size(), 15u);
  // The body's mean moves right by its travel: in world units, the mean segment's displacement along the
  // horizontal direction from the first to the last centre of mass; in pixels, that over the radius's pixels.
  const sim::Vec3 &a = r.frames.front().com, &b = r.frames.back().com;
  const double dx = b[0] - a[0], dy = b[1] - a[1], length = std::hypot(dx, dy);
  ASSERT_GT(length, 1.0);
  double along = 0;
  for (int s = 0; s < r.segments; ++s) {
    const sim::Vec3 &p0 = r.frames.front().position[s], &p1 = r.frames.back().position[s];
    along += ((p1[0] - p0[0]) * dx + (p1[1] - p0[1]) * dy) / length / r.segments;
  }
  EXPECT_GT(along, 1.0);
  EXPECT_NEAR((mean_x(end) - mean_x(start)) / end.front().r, along / r.radius, 0.01 * along / r.radius);
}

}  // namespace
}  // namespace snakebot::report
