// Tests for report/cs_around_cm.cpp (seed Fig. 4a): the path of the central segment relative to the centre of
// mass, in the vertical plane of travel and from above, two panels at one scale, marks every few steps.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "report/figures.h"
#include "support/fixtures.h"
#include "support/svg.h"

namespace snakebot::report {
namespace {

using test::count_class;
using test::count_xpath;
using Points = std::vector<std::pair<double, double>>;

// The points of the cs-path polyline of panel `panel` ("side" or "top").
Points path_of(const std::string& svg, const std::string& panel) {
  std::smatch m;
  const std::regex re(R"re(<polyline points="([^"]*)" fill="none" class="cs-path" data-panel=")re" + panel + "\"");
  if (!std::regex_search(svg, m, re)) return {};
  Points out;
  std::istringstream in(m[1].str());
  double x = 0, y = 0;
  char comma = 0;
  while (in >> x >> comma >> y) out.emplace_back(x, y);
  return out;
}

// Three segments of radius 0.5 (the central one is #1), steps 0..20, the centre of mass moving 0.1 a step
// along +X; the central segment turns one circle of radius 0.5 around it in the plane of travel, 0.3 to its
// left (+Y).
Recording rolling() {
  Recording r;
  r.genome = "runs/roll.xml";
  r.control_hz = 20, r.segments = 3, r.radius = 0.5;
  for (int step = 0; step <= 20; ++step) {
    sim::Frame f;
    f.step = step;
    f.com = {0.1 * step, 0, 0.5};
    const double a = 2 * std::numbers::pi * step / 20;
    f.position = {f.com, {f.com[0] + 0.5 * std::cos(a), 0.3, 0.5 + 0.5 * std::sin(a)}, f.com};
    f.orientation.assign(3, {1, 0, 0, 0});
    f.ground_contact.assign(3, true);
    r.frames.push_back(f);
  }
  return r;
}

// The layout of rolling() by hand. The side panel holds the circle, u and v in -0.5 .. 0.5, and the cm (0, 0),
// padded by a radius to -1 .. 1 and grown to three diameters: -1.5 .. 1.5 both ways. The top panel holds
// dx in -0.5 .. 0.5 at dy = 0.3 and (0, 0): padded to x -1 .. 1, y -0.5 .. 0.8, grown to x -1.5 .. 1.5,
// y -1.35 .. 1.65. Both 3 x 3 in a 330 x 380 box: 110 px per unit. The panels' tops are at 52 + 20; the
// side panel's left at 60, the top panel's at 60 + 330 + 60 + 60 = 510.
TEST(CsAroundCm, TheCentralSegmentsPathIsDrawnRelativeToTheCentreOfMass) {
  const std::string svg = cs_around_cm_svg(rolling());
  EXPECT_NE(svg.find(R"(id="cs_around_cm" width="858" height="466")"), std::string::npos);  // 60+330+60+60+330+18
  EXPECT_NE(svg.find(">roll.xml: central segment (#1) around the centre of mass<"), std::string::npos);
  const Points side = path_of(svg, "side"), top = path_of(svg, "top");
  ASSERT_EQ(side.size(), 21u);
  ASSERT_EQ(top.size(), 21u);
  // Side: pixel (60 + (u + 1.5) 110, 72 + (1.5 - v) 110); the cm at (225, 237).
  EXPECT_NEAR(side[0].first, 280, 0.006);
  EXPECT_NEAR(side[0].second, 237, 0.006);  // u = 0.5, v = 0
  EXPECT_NEAR(side[5].first, 225, 0.006);
  EXPECT_NEAR(side[5].second, 182, 0.006);  // a quarter turn: up
  EXPECT_NEAR(side[10].first, 170, 0.006);
  EXPECT_NEAR(side[10].second, 237, 0.006);  // half a turn: behind
  // Top: pixel (510 + (dx + 1.5) 110, 72 + (1.65 - dy) 110), dy = 0.3 always.
  EXPECT_NEAR(top[0].first, 730, 0.006);
  EXPECT_NEAR(top[5].first, 675, 0.006);
  for (const auto& [x, y] : top) EXPECT_NEAR(y, 220.5, 0.006);
  // The start and the end of the path, and a mark every 10 steps in each panel (steps 0, 10, 20).
  EXPECT_EQ(count_class(svg, "cs-mark"), 2 * 3);
  EXPECT_EQ(count_xpath(svg, "count(//*[@class='cs-mark'][@data-step='10'][@cx='170.00'][@cy='237.00'])"), 1);
  EXPECT_EQ(count_class(svg, "cs-start"), 2);
  EXPECT_EQ(count_class(svg, "cs-end"), 2);
  EXPECT_EQ(count_xpath(svg, "count(//*[@class='cs-start'][@cx='280.00'][@cy='237.00'])"), 1);
  EXPECT_EQ(count_class(cs_around_cm_svg(rolling(), {30, 5}), "cs-mark"), 2 * 5);
}

TEST(CsAroundCm, AlongIsTheDirectionOfTravelOrPlusXForAPosture) {
  // The central segment 0.4 ahead of the cm in x and 0.7 to its side in y, not moving: "along" is +X, so the
  // side panel's path is at u = 0.4, not 0.7.
  Recording r = rolling();
  for (sim::Frame& f : r.frames) {
    f.com = {0, 0, 0.5};
    f.position = {f.com, {0.4, 0.7, 0.5}, f.com};
  }
  // Side: u 0.4 and (0, 0) padded to -0.5 .. 0.9, grown to -1.3 .. 1.7; v -1.5 .. 1.5. Top: x -1.3 .. 1.7,
  // y -0.5 .. 1.2 grown to -1.15 .. 1.85. Every panel 3 x 3: 110 px per unit again.
  const Points side = path_of(cs_around_cm_svg(r), "side");
  ASSERT_FALSE(side.empty());
  EXPECT_NEAR(side[0].first, 60 + (0.4 + 1.3) * 110, 0.006);  // 247
  // Travelling along +Y instead, "along" is +Y: the same segment is 0.7 ahead.
  for (sim::Frame& f : r.frames) {
    f.com = {0, 0.2 * f.step, 0.5};
    f.position = {f.com, {0.4, f.com[1] + 0.7, 0.5}, f.com};
  }
  const Points travelling = path_of(cs_around_cm_svg(r), "side");
  ASSERT_FALSE(travelling.empty());
  // u 0.7 and 0: -0.5 .. 1.2, grown to -1.15 .. 1.85 (the top panel is as before, 3 x 3).
  EXPECT_NEAR(travelling[0].first, 60 + (0.7 + 1.15) * 110, 0.006);  // 263.5
}

TEST(CsAroundCm, AMovingGaitHasBothPanelsAndAMarkEveryTenSteps) {
  const std::string cs = cs_around_cm_svg(test::record_moving());
  EXPECT_EQ(count_class(cs, "cs-path"), 2);  // the plane of travel and the view from above
  EXPECT_EQ(count_class(cs, "cs-mark"), 2 * 19);
  EXPECT_EQ(path_of(cs, "side").size(), 181u);  // every frame, steps 0 .. 180
}

}  // namespace
}  // namespace snakebot::report
