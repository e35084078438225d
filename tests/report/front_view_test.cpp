// Tests for report/front_view.cpp (seed Fig. 12b/c): the body seen along the direction of travel, or, for a
// posture that did not travel, along +Y; the legend says which.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "report/figures.h"
#include "support/fixtures.h"
#include "support/svg.h"

namespace snakebot::report {
namespace {

using test::Circle;
using test::count_class;
using test::snapshot_circles;

// Three segments of radius 0.5 lying along +Y at x = `x0` + `dx` * step (the head, segment 2, at y = 2), steps 0
// to 60, the centre of mass the middle segment's centre.
Recording across_y(double dx) {
  Recording r;
  r.genome = "runs/broadside.xml";
  r.control_hz = 20, r.segments = 3, r.radius = 0.5;
  for (int step = 0; step <= 60; ++step) {
    sim::Frame f;
    f.step = step;
    for (int s = 0; s < 3; ++s) f.position.push_back({dx * step, static_cast<double>(s), 0.5});
    f.orientation.assign(3, {1, 0, 0, 0});
    f.ground_contact.assign(3, true);
    f.com = f.position[1];
    r.frames.push_back(f);
  }
  return r;
}

TEST(FrontView, ABodyTravellingSidewaysIsSeenAlongItsTravelWithItsLeftOnTheLeft) {
  // Travelling along +X, the viewer's right is -Y: the head (y = 2) is the leftmost, one diameter between
  // neighbours, all at one height.
  const std::string svg = front_view_svg(across_y(0.1));
  EXPECT_NE(svg.find("Seen along the direction of travel"), std::string::npos);
  EXPECT_NE(svg.find(R"(id="front_view")"), std::string::npos);
  EXPECT_NE(svg.find(">broadside.xml: front view<"), std::string::npos);
  EXPECT_NE(svg.find(">across (body diameters)<"), std::string::npos);
  EXPECT_EQ(count_class(svg, "snapshot"), 3);  // steps 0, 30, 60
  std::vector<Circle> end = snapshot_circles(svg, "end");
  ASSERT_EQ(end.size(), 3u);
  std::sort(end.begin(), end.end(), [](const Circle& a, const Circle& b) { return a.cx < b.cx; });
  EXPECT_TRUE(end[0].head);
  EXPECT_NEAR(end[1].cx - end[0].cx, 2 * end[0].r, 1e-9);
  EXPECT_NEAR(end[2].cx - end[1].cx, 2 * end[0].r, 1e-9);
  EXPECT_EQ(end[0].cy, end[2].cy);
}

TEST(FrontView, ABodyTravellingAlongItsAxisIsOneColumn) {
  Recording r = across_y(0);
  for (sim::Frame& f : r.frames)
    for (sim::Vec3& p : f.position) p[1] += 0.1 * f.step;  // along +Y, 6 units in all
  for (sim::Frame& f : r.frames) f.com = f.position[1];
  const std::string svg = front_view_svg(r);
  EXPECT_NE(svg.find("Seen along the direction of travel"), std::string::npos);
  const std::vector<Circle> end = snapshot_circles(svg, "end");
  ASSERT_EQ(end.size(), 3u);
  for (const Circle& c : end) EXPECT_NEAR(c.cx, end[0].cx, 1e-9);
}

TEST(FrontView, APostureIsSeenAlongPlusY) {
  // The same body not moving: seen along +Y, every segment is in one column, and the legend says why.
  const std::string svg = front_view_svg(across_y(0));
  EXPECT_NE(svg.find("Seen along +Y, the body&apos;s initial axis (it did not travel)"), std::string::npos);
  const std::vector<Circle> end = snapshot_circles(svg, "end");
  ASSERT_EQ(end.size(), 3u);
  for (const Circle& c : end) EXPECT_NEAR(c.cx, end[0].cx, 1e-9);
}

TEST(FrontView, AMovingGaitIsSeenAlongItsTravelAndAShortRecordingEndsAtItsLastFrame) {
  const Recording r = test::record_moving();
  const std::string front = front_view_svg(r);
  EXPECT_EQ(count_class(front, "snapshot"), 7);
  EXPECT_NE(front.find("along the direction of travel"), std::string::npos);
  Recording cut = r;
  cut.frames.resize(50);
  EXPECT_EQ(count_class(front_view_svg(cut), "snapshot"), 3);          // 0, 30 and 49
  EXPECT_EQ(count_class(front_view_svg(r, {60, 10}), "snapshot"), 4);  // 0, 60, 120, 180
  EXPECT_NE(front_view_svg(r, {60, 10}).find("Body every 60 steps"), std::string::npos);
}

TEST(FrontView, ObstaclesAreDrawn) {
  Recording r = across_y(0.1);
  r.obstacles.push_back({{0.4, 3, 0.4}, {2, 0, 0.2}, {1, 0, 0, 0}, false, 0});
  r.obstacles.push_back({{0.4, 0.4, 0.4}, {-1, 1, 0.2}, {1, 0, 0, 0}, true, 1});
  for (sim::Frame& f : r.frames) f.obstacles.push_back({{-1, 1 + 0.01 * f.step, 0.2}, {1, 0, 0, 0}});
  EXPECT_EQ(count_class(front_view_svg(r), "obstacle"), 2);
}

}  // namespace
}  // namespace snakebot::report
