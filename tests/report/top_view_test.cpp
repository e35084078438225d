// Tests for report/top_view.cpp (seed Fig. 3b/c): body snapshots seen from above, the start faint and the end
// solid, the centre-of-mass marks, the arrow of the net displacement, and the obstacles where they end up.
#include <gtest/gtest.h>

#include <string>

#include "report/figures.h"
#include "support/fixtures.h"
#include "support/svg.h"

namespace snakebot::report {
namespace {

using test::Circle;
using test::count_class;
using test::count_xpath;
using test::snapshot_circles;

// Three segments of radius 0.5 in a row along +X (the head, segment 2, in front), sliding 0.1 along +X a
// step for 60 steps; the centre of mass is the middle segment's centre.
Recording sliding_along_x() {
  Recording r;
  r.genome = "runs/slide.xml";
  r.control_hz = 20, r.segments = 3, r.radius = 0.5;
  for (int step = 0; step <= 60; ++step) {
    sim::Frame f;
    f.step = step;
    for (int s = 0; s < 3; ++s) f.position.push_back({s + 0.1 * step, 0, 0.5});
    f.orientation.assign(3, {1, 0, 0, 0});
    f.ground_contact.assign(3, true);
    f.com = f.position[1];
    r.frames.push_back(f);
  }
  return r;
}

// The layout of sliding_along_x by hand: snapshots at steps 0, 30 and 60 cover x from 0 to 8 and y = 0, padded
// by a diameter: 10 x 2 world units, so 600 / 10 = 60 px per unit, the plot's corner at (60, 52). The start's
// centre of mass (1, 0) is at pixel (60 + 2 * 60, 52 + 1 * 60) = (180, 112).
TEST(TopView, TheBodyAndTheCentreOfMassAreWhereTheyWereSeenFromAbove) {
  const std::string svg = top_view_svg(sliding_along_x());
  EXPECT_NE(svg.find(R"(id="top_view" width="678" height="252")"), std::string::npos);
  EXPECT_EQ(count_class(svg, "snapshot"), 3);
  const std::vector<Circle> start = snapshot_circles(svg, "start"), end = snapshot_circles(svg, "end");
  ASSERT_EQ(start.size(), 3u);
  ASSERT_EQ(end.size(), 3u);
  for (int s = 0; s < 3; ++s) {
    EXPECT_DOUBLE_EQ(start[s].cx, 120 + 60 * s);  // x = s
    EXPECT_DOUBLE_EQ(end[s].cx, 480 + 60 * s);    // x = s + 6
    EXPECT_DOUBLE_EQ(start[s].cy, 112);
    EXPECT_DOUBLE_EQ(start[s].r, 30);  // the radius, 0.5
    EXPECT_EQ(start[s].head, s == 2);
  }
  // The start faint, the one between at 0.18 + 0.5 / 2, the end solid.
  EXPECT_EQ(count_xpath(svg, "count(//*[@class='snapshot start'][@data-step='0'][@opacity='0.18'])"), 1);
  EXPECT_EQ(count_xpath(svg, "count(//*[@class='snapshot'][@data-step='30'][@opacity='0.43'])"), 1);
  EXPECT_EQ(count_xpath(svg, "count(//*[@class='snapshot end'][@data-step='60'][@opacity='1.00'])"), 1);
  // A mark every 10 steps: the centre of mass moves 1 (60 px) each time.
  EXPECT_EQ(count_class(svg, "com-mark"), 7);
  for (int k = 0; k <= 6; ++k)
    EXPECT_EQ(count_xpath(svg, "count(//*[@class='com-mark'][@data-step='" + std::to_string(10 * k) + "'][@cx='" +
                                   std::to_string(180 + 60 * k) + ".00'][@cy='112.00'][@r='10.50'])"),
              1)
        << k;
  // The arrow from the first to the last centre of mass, (1, 0) to (7, 0).
  EXPECT_NE(
      svg.find(R"svg(<line x1="180.00" y1="112.00" x2="540.00" y2="112.00" marker-end="url(#top_view-arrowhead)")svg"
               R"( class="direction")"),
      std::string::npos);
  EXPECT_NE(svg.find(R"(id="top_view-arrowhead")"), std::string::npos);
  // The axes count diameters from the start's centre of mass.
  EXPECT_EQ(count_xpath(svg, "count(//*[@class='axes']/*[local-name()='text'][@x='180.0'][.='0'])"), 1);
  EXPECT_EQ(count_xpath(svg, "count(//*[@class='axes']/*[local-name()='text'][@y='116.0'][.='0'])"), 1);
  EXPECT_NE(svg.find(">slide.xml: top view<"), std::string::npos);
}

TEST(TopView, TheSpacingsAreOptionsAndTheLegendSaysThem) {
  const std::string svg = top_view_svg(sliding_along_x(), {20, 5});
  EXPECT_EQ(count_class(svg, "snapshot"), 4);   // 0, 20, 40, 60
  EXPECT_EQ(count_class(svg, "com-mark"), 13);  // 0, 5, ..., 60
  EXPECT_NE(svg.find("Body every 20 steps"), std::string::npos);
  EXPECT_NE(svg.find("centre of mass every 5 steps"), std::string::npos);
  // A spacing that does not divide the trial still ends with the last pose.
  Recording r = sliding_along_x();
  EXPECT_EQ(count_class(top_view_svg(r, {25, 10}), "snapshot"), 4);  // 0, 25, 50 and 60
}

TEST(TopView, ABodyThatDidNotTravelHasNoArrow) {
  Recording still = sliding_along_x();
  for (sim::Frame& f : still.frames) f = still.frames.front();
  for (std::size_t k = 0; k < still.frames.size(); ++k) still.frames[k].step = static_cast<int>(k);
  const std::string svg = top_view_svg(still);
  EXPECT_EQ(count_class(svg, "direction"), 0);
  EXPECT_EQ(count_class(svg, "snapshot"), 3);
}

TEST(TopView, ObstaclesAreDrawnWhereTheyAreAtTheEnd) {
  Recording r = sliding_along_x();
  r.obstacles.push_back({{1, 1, 1}, {0, 0, 0.5}, {1, 0, 0, 0}, true, 1});
  for (sim::Frame& f : r.frames) f.obstacles = {{{f.step / 3.0, 0, 0.5}, {1, 0, 0, 0}}};  // pushed to x = 20
  const std::string svg = top_view_svg(r);
  EXPECT_EQ(count_class(svg, "obstacle"), 1);
  // The box ends at x 19.5 .. 20.5, y -0.5 .. 0.5: with the padding the world is x -1 .. 21.5 and y -1.5 .. 1.5,
  // 600 / 22.5 px per unit; its right side is at 60 + 21.5 * 600 / 22.5 = 633.33.
  EXPECT_NE(svg.find("633.33,"), std::string::npos);
}

TEST(TopView, AMovingGaitAt180StepsHasSevenSnapshotsAndNineteenComMarks) {
  const Recording r = test::record_moving();
  const std::string top = top_view_svg(r);
  // Steps 0, 30, ..., 180: seven snapshots, the first the start and the last the end.
  EXPECT_EQ(count_class(top, "snapshot"), 7);
  EXPECT_EQ(count_class(top, "start"), 1);
  EXPECT_EQ(count_class(top, "end"), 1);
  EXPECT_EQ(count_class(top, "com-mark"), 19);  // steps 0, 10, ..., 180
  EXPECT_EQ(count_class(top, "direction"), 1);
  // Each snapshot draws every segment.
  EXPECT_EQ(count_xpath(top, "count(" + test::with_class("snapshot") + "/*[local-name()='circle'])"), 7 * 15);
  EXPECT_EQ(count_class(top_view_svg(r, {40, 10}), "snapshot"), 6);  // 0, 40, 80, 120, 160 and 180
  EXPECT_EQ(count_class(top_view_svg(r, {30, 20}), "com-mark"), 10);
  Recording cut = r;
  cut.frames.resize(50);  // a trial that stopped early (non-finite physics) records fewer frames
  EXPECT_EQ(count_class(top_view_svg(cut), "snapshot"), 3);  // 0, 30 and 49
}

}  // namespace
}  // namespace snakebot::report
