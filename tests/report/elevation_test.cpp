// Tests for report/elevation.cpp, the horizontal views the front and the side view share: a raised head at the
// end of a straight body stands at the body's end and above it seen from the side, where seen along the body
// every segment is in one column; the obstacles are drawn.
#include <gtest/gtest.h>

#include <algorithm>

#include "report/figures.h"
#include "support/fixtures.h"
#include "support/svg.h"

namespace snakebot::report {
namespace {

using test::Circle;
using test::snapshot_circles;

double spread(const std::vector<Circle>& circles, double Circle::*coordinate) {
  const auto [lo, hi] = std::minmax_element(
      circles.begin(), circles.end(), [&](const Circle& a, const Circle& b) { return a.*coordinate < b.*coordinate; });
  return (*hi).*coordinate - (*lo).*coordinate;
}

// Five segments of radius 0.5 along +Y on the ground, the last (the head) lifted to height 2.5, held still.
Recording raised_head_posture() {
  Recording r;
  r.genome = "posture";
  r.control_hz = 20, r.segments = 5, r.radius = 0.5;
  for (int step : {0, 30}) {
    sim::Frame f;
    f.step = step;
    for (int s = 0; s < 4; ++s) f.position.push_back({0, s - 2.0, 0.5});
    f.position.push_back({0, 1.5, 2.5});
    f.orientation.assign(5, {1, 0, 0, 0});
    f.ground_contact = {true, true, true, true, false};
    f.com = {0, -0.1, 0.9};
    r.frames.push_back(f);
  }
  return r;
}

TEST(Elevation, ARaisedHeadStandsAboveTheBodysEndWhereTheFrontViewStacksEverySegment) {
  const Recording r = raised_head_posture();
  const std::vector<Circle> side = snapshot_circles(side_view_svg(r), "end");
  ASSERT_EQ(side.size(), 5u);
  const auto head = std::find_if(side.begin(), side.end(), [](const Circle& c) { return c.head; });
  ASSERT_NE(head, side.end());
  for (const Circle& c : side) {
    if (c.head) continue;
    EXPECT_LT(head->cy, c.cy);  // higher on the screen: smaller pixel y
    EXPECT_GT(head->cx, c.cx);  // +Y to the right, and the head is at the +Y end
  }
  // The body lying along +Y spreads across the figure; every segment on the ground at one height.
  EXPECT_GT(spread(side, &Circle::cx), 1.0);
  std::vector<Circle> lying(side);
  std::erase_if(lying, [](const Circle& c) { return c.head; });
  EXPECT_NEAR(spread(lying, &Circle::cy), 0, 1e-9);

  // Seen along +Y every segment is in one column.
  const std::vector<Circle> front = snapshot_circles(front_view_svg(r), "end");
  ASSERT_EQ(front.size(), 5u);
  EXPECT_NEAR(spread(front, &Circle::cx), 0, 1e-9);
  EXPECT_GT(spread(front, &Circle::cy), 1.0);
}

TEST(Elevation, ObstaclesAreDrawn) {
  Recording r = test::record_moving();
  r.obstacles.push_back({{0.4, 3, 0.4}, {2, 0, 0.2}, {1, 0, 0, 0}, false, 0});
  EXPECT_EQ(test::count_class(side_view_svg(r), "obstacle"), 1);
}

}  // namespace
}  // namespace snakebot::report
