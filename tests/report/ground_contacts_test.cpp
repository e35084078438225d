// Tests for report/ground_contacts.cpp (seed Fig. 4b): a dot under every segment touching the ground in a
// control step, light early and dark late, none for the resting start pose; rings for the centre of mass.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "report/figures.h"
#include "support/fixtures.h"
#include "support/svg.h"

namespace snakebot::report {
namespace {

using test::count_class;
using test::count_xpath;

// Three segments of radius 0.5 at x = 0, 1, 2 (y = 0), the centre of mass at the origin, steps 0..4 with the
// contacts below; at step 0, the start pose, segment 2 is far away at x = 50 and every segment touches.
Recording stepping() {
  Recording r;
  r.genome = "runs/steps.xml";
  r.control_hz = 20, r.segments = 3, r.radius = 0.5;
  const std::vector<std::vector<bool>> contacts{
      {true, true, true}, {true, false, false}, {true, true, false}, {false, false, false}, {false, true, true}};
  for (int step = 0; step <= 4; ++step) {
    sim::Frame f;
    f.step = step;
    f.position = {{0, 0, 0.5}, {1, 0, 0.5}, {step == 0 ? 50.0 : 2.0, 0, 0.5}};
    f.orientation.assign(3, {1, 0, 0, 0});
    f.ground_contact = contacts[step];
    f.com = {0, 0, 0.5};
    r.frames.push_back(f);
  }
  return r;
}

// The layout by hand: the centre of mass (0, 0) and the contacts of steps 1..4 (x 0 .. 2, y 0), padded by a
// diameter: x -1 .. 3, y -1 .. 1; 600 / 4 = 150 px per unit from the corner (60, 52). A dot at (x, 0) is at
// pixel (60 + (x + 1) 150, 52 + 150) = (.., 202), radius 0.22 * 0.5 * 150 = 16.5.
TEST(GroundContacts, EveryContactOfAControlStepIsADotAndTheStartPoseLeavesNone) {
  const std::string svg = ground_contacts_svg(stepping());
  EXPECT_EQ(count_class(svg, "contact"), 5);  // 1 + 2 + 0 + 2; not the three of step 0
  // Segment 2 far away at step 0 neither leaves a dot nor widens the figure.
  EXPECT_NE(svg.find(R"(id="ground_contacts" width="678")"), std::string::npos);
  // Step 4 is the last: the darkest blue; segment 1 is at pixel x 60 + 2 * 150.
  EXPECT_NE(svg.find(R"(<circle cx="360.00" cy="202.00" r="16.50" class="contact" fill="#0b3d66"/>)"),
            std::string::npos);
  EXPECT_NE(svg.find(R"(<circle cx="510.00" cy="202.00" r="16.50" class="contact" fill="#0b3d66"/>)"),
            std::string::npos);
  // Lighter earlier: the blend from #b5d3ea at 0 to #0b3d66 at 1, at t = step / 4, each channel a + (b - a) t
  // rounded half up. Step 1 (t = 0.25): 181 - 42.5 -> 139 = 8b; 211 - 37.5 -> 174 = ae; 234 - 33 = 201 = c9.
  EXPECT_EQ(count_xpath(svg, "count(//*[@class='contact'][@fill='#8baec9'])"), 1);
  // Step 2 (t = 0.5): 181 - 85 = 96 = 60; 211 - 75 = 136 = 88; 234 - 66 = 168 = a8.
  EXPECT_EQ(count_xpath(svg, "count(//*[@class='contact'][@fill='#6088a8'][@cx='210.00'])"), 1);
  EXPECT_EQ(count_xpath(svg, "count(//*[@class='contact'][@fill='#6088a8'][@cx='360.00'])"), 1);
  // The centre of mass every 10 steps: step 0 only; every 2 steps: 0, 2 and 4.
  EXPECT_EQ(count_class(svg, "com-mark"), 1);
  EXPECT_EQ(count_class(ground_contacts_svg(stepping(), {30, 2}), "com-mark"), 3);
  EXPECT_NE(ground_contacts_svg(stepping(), {30, 2}).find("Rings: centre of mass every 2 steps."), std::string::npos);
  EXPECT_NE(svg.find(">steps.xml: traces of ground contacts<"), std::string::npos);
}

TEST(GroundContacts, ARecordingOfOnlyTheStartPoseHasNoDots) {
  Recording r = stepping();
  r.frames.resize(1);
  const std::string svg = ground_contacts_svg(r);
  EXPECT_EQ(count_class(svg, "contact"), 0);
  EXPECT_EQ(count_class(svg, "com-mark"), 1);
}

TEST(GroundContacts, ObstaclesAreDrawnWhereTheyAreAtTheEnd) {
  Recording r = stepping();
  r.obstacles.push_back({{0.4, 3, 0.4}, {2, 0, 0.2}, {1, 0, 0, 0}, false, 0});
  r.obstacles.push_back({{0.4, 0.4, 0.4}, {-1, 1, 0.2}, {1, 0, 0, 0}, true, 1});
  for (sim::Frame& f : r.frames) f.obstacles.push_back({{-1, 1 + 0.01 * f.step, 0.2}, {1, 0, 0, 0}});
  EXPECT_EQ(count_class(ground_contacts_svg(r), "obstacle"), 2);
}

TEST(GroundContacts, AMovingGaitLeavesADotForEveryContactAfterTheStart) {
  const Recording r = test::record_moving();
  int after_start = 0;
  for (const sim::Frame& f : r.frames)
    if (f.step > 0) after_start += static_cast<int>(std::count(f.ground_contact.begin(), f.ground_contact.end(), true));
  EXPECT_GT(after_start, 100);
  const std::string svg = ground_contacts_svg(r);
  EXPECT_EQ(count_class(svg, "contact"), after_start);
  EXPECT_EQ(count_class(svg, "com-mark"), 19);
  EXPECT_EQ(count_class(svg, "obstacle"), 0);
}

}  // namespace
}  // namespace snakebot::report
