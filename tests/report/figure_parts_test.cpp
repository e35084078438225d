// Tests for report/figure_parts.cpp, what the gait figures share: which frames are drawn, the direction of
// travel, the titles, the sheet around a plot area, the body drawn farthest first, and the obstacles' outlines.
#include "report/figure_parts.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "support/svg.h"

namespace snakebot::report::parts {
namespace {

using test::Circle;
using test::count_xpath;
using test::snapshot_circles;

// Frames of the given steps, `segments` segments of radius 0.5 in a row along +X, the centre of mass at `com`
// in every frame but the last, where it is at `end_com`.
Recording recording(const std::vector<int>& steps, int segments = 3, sim::Vec3 com = {0, 0, 0.5},
                    sim::Vec3 end_com = {0, 0, 0.5}) {
  Recording r;
  r.genome = "some/dir/gait.xml";
  r.segments = segments, r.radius = 0.5, r.control_hz = 20;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    sim::Frame f;
    f.step = steps[k];
    for (int s = 0; s < segments; ++s) f.position.push_back({static_cast<double>(s), 0, 0.5});
    f.orientation.assign(segments, {1, 0, 0, 0});
    f.ground_contact.assign(segments, true);
    f.com = k + 1 == steps.size() ? end_com : com;
    r.frames.push_back(f);
  }
  return r;
}

svg::Bounds rect(double x0, double y0, double x1, double y1) {
  svg::Bounds b;
  b.add(x0, y0);
  b.add(x1, y1);
  return b;
}

const Project kFromAbove = [](const sim::Vec3& p) { return std::pair{p[0], p[1]}; };
const Project kFromTheSide = [](const sim::Vec3& p) { return std::pair{p[0], p[2]}; };

TEST(FigureParts, FramesEveryPicksTheStepsThatAreMultiplesAndTheLastFrameForSnapshots) {
  const Recording r = recording({0, 1, 2, 3, 4, 5, 6, 7});
  EXPECT_EQ(frames_every(r, 3, false), (std::vector<std::size_t>{0, 3, 6}));
  EXPECT_EQ(frames_every(r, 3, true), (std::vector<std::size_t>{0, 3, 6, 7}));
  EXPECT_EQ(frames_every(r, 7, true), (std::vector<std::size_t>{0, 7}));  // the last is a multiple: once
  EXPECT_EQ(frames_every(r, 1, false).size(), 8u);
  // The steps decide, not the indices: a recording whose frames are steps 0, 5, 10, 15.
  EXPECT_EQ(frames_every(recording({0, 5, 10, 15}), 10, false), (std::vector<std::size_t>{0, 2}));
}

TEST(FigureParts, TheDirectionOfTravelIsTheUnitHorizontalNetDisplacement) {
  const std::optional<sim::Vec3> d = travel_direction(recording({0, 1, 2}, 3, {1, 1, 0.5}, {4, 5, 3}));
  ASSERT_TRUE(d.has_value());
  EXPECT_DOUBLE_EQ((*d)[0], 0.6);  // (3, 4) / 5; the height does not count
  EXPECT_DOUBLE_EQ((*d)[1], 0.8);
  EXPECT_EQ((*d)[2], 0);
  // Less than one diameter (1) horizontally is a posture, however far it rose.
  EXPECT_FALSE(travel_direction(recording({0, 1}, 3, {0, 0, 0}, {0.6, 0.7, 9})).has_value());  // 0.92
  EXPECT_TRUE(travel_direction(recording({0, 1}, 3, {0, 0, 0}, {0, -1, 0})).has_value());      // exactly 1
}

TEST(FigureParts, TheTitleNamesTheGenomeFileAndTheResultLineItsFitnessAndHeading) {
  Recording r = recording({0});
  EXPECT_EQ(figure_title(r, "top view"), "gait.xml: top view");
  r.result = {{"fitness", 42.254}, {"heading_deg", 69.66}, {"valid", true}};
  EXPECT_EQ(result_line(r), "fitness 42.25 · heading 69.7°");
  r.result["valid"] = false;
  EXPECT_EQ(result_line(r), "fitness 42.25 · heading 69.7° · INVALID");
  r.result["flags"] = {"self_collision", "flipped"};
  EXPECT_EQ(result_line(r), "fitness 42.25 · heading 69.7° · INVALID (self_collision, flipped)");
  r.result = nlohmann::ordered_json::object();  // a result without numbers says so rather than inventing them
  EXPECT_EQ(result_line(r), "fitness nan · heading nan°");
}

TEST(FigureParts, SnapshotsFadeInFromTheStartAndTheEndIsSolid) {
  EXPECT_DOUBLE_EQ(snapshot_opacity(0, 1), 1.0);  // a single snapshot is the end
  EXPECT_DOUBLE_EQ(snapshot_opacity(0, 5), 0.18);
  EXPECT_DOUBLE_EQ(snapshot_opacity(2, 5), 0.18 + 0.5 * 2 / 4);
  EXPECT_DOUBLE_EQ(snapshot_opacity(3, 5), 0.18 + 0.5 * 3 / 4);
  EXPECT_DOUBLE_EQ(snapshot_opacity(4, 5), 1.0);
}

TEST(FigureParts, ASheetFitsThePlotInItsBoxAndPutsTheLegendUnderIt) {
  // 10 x 2 world units: 600 / 10 = 60 px per unit (460 / 2 would allow more), a 600 x 120 plot.
  const Sheet wide = make_sheet("f", rect(0, 0, 10, 2), {"x", 0}, {"y", 0}, 1, {"first", "second"});
  EXPECT_DOUBLE_EQ(wide.area.length(1), 60);
  EXPECT_DOUBLE_EQ(wide.area.left(), kLeft);
  EXPECT_DOUBLE_EQ(wide.area.top(), kTop);
  const std::string text = wide.doc.text();
  // Width 60 + 600 + 18; height 52 + 120 + 48 and a legend line of 16 for each of the two lines.
  EXPECT_NE(text.find(R"(width="678" height="252")"), std::string::npos);
  EXPECT_EQ(count_xpath(text, "count(//*[@class='legend'][@y='224.0'][.='first'])"), 1);
  EXPECT_EQ(count_xpath(text, "count(//*[@class='legend'][@y='240.0'][.='second'])"), 1);
  EXPECT_EQ(count_xpath(text, "count(//*[@class='axes'])"), 1);
  // A narrow plot (460 / 10 = 46 px per unit, 46 px wide) still leaves room for the titles.
  const Sheet narrow = make_sheet("f", rect(0, 0, 1, 10), {"x", 0}, {"y", 0}, 1, {});
  EXPECT_DOUBLE_EQ(narrow.area.length(1), 46);
  EXPECT_NE(narrow.doc.text().find(R"(width="560" height="560")"), std::string::npos);  // 52 + 460 + 48
}

TEST(FigureParts, TheBodyIsDrawnFarthestFirstWithTheHeadInItsOwnColour) {
  Recording r = recording({0, 40});
  r.frames[1].position = {{0, 0, 0}, {1, 0, 2}, {2, 1, 1}};  // the middle segment highest, the head (2) next
  Sheet sheet{svg::Document("t", 100, 100), svg::PlotArea(rect(0, -1, 2, 1), 0, 0, 10)};
  draw_body(sheet, r, 1, kFromAbove, {0, 0, -1}, 0.5, "snapshot end");  // looking down: the lowest is farthest
  const std::string text = sheet.doc.text();
  EXPECT_EQ(count_xpath(text, "count(//*[@class='snapshot end'][@data-step='40'][@opacity='0.50'])"), 1);
  const std::vector<Circle> c = snapshot_circles(text, "end");
  ASSERT_EQ(c.size(), 3u);
  // Segment 0 (height 0), then the head (1), then segment 1 (2); pixels x = 10 u, y = 10 (1 - v), r = 5.
  EXPECT_EQ(c[0].cx, 0);
  EXPECT_EQ(c[0].cy, 10);
  EXPECT_FALSE(c[0].head);
  EXPECT_EQ(c[1].cx, 20);
  EXPECT_EQ(c[1].cy, 0);
  EXPECT_TRUE(c[1].head);
  EXPECT_EQ(c[2].cx, 10);
  EXPECT_EQ(c[2].cy, 10);
  EXPECT_FALSE(c[2].head);
  for (const Circle& circle : c) EXPECT_EQ(circle.r, 5);
  // Looking up instead, the order is reversed.
  Sheet below{svg::Document("t", 100, 100), svg::PlotArea(rect(0, -1, 2, 1), 0, 0, 10)};
  draw_body(below, r, 1, kFromAbove, {0, 0, 1}, 1, "snapshot");
  const std::vector<Circle> up = snapshot_circles(below.doc.text(), "snapshot");
  ASSERT_EQ(up.size(), 3u);
  EXPECT_EQ(up[0].cx, 10);
  EXPECT_EQ(up[1].cx, 20);
  EXPECT_EQ(up[2].cx, 0);
}

TEST(FigureParts, AnObstacleIsTheOutlineOfItsProjectedBox) {
  Recording r = recording({0});
  r.obstacles.push_back({{2, 1, 1}, {0, 0, 0.5}, {1, 0, 0, 0}, false, 0});
  Sheet sheet{svg::Document("t", 100, 100), svg::PlotArea(rect(-2, -2, 2, 2), 0, 0, 10)};
  draw_obstacles(sheet, r, 0, kFromAbove);
  // Eight corners seen from above are four points: x = 10 (u + 2), y = 10 (2 - v); counter-clockwise in the
  // world from the smallest (u, v).
  EXPECT_NE(sheet.doc.text().find(R"(<polygon points="10.00,25.00 30.00,25.00 30.00,15.00 10.00,15.00" )"
                                  R"(class="obstacle")"),
            std::string::npos);
  svg::Bounds side;
  add_obstacles(side, r, 0, kFromTheSide);  // x from -1 to 1, the box standing on the ground up to 1
  EXPECT_DOUBLE_EQ(side.x0, -1);
  EXPECT_DOUBLE_EQ(side.x1, 1);
  EXPECT_DOUBLE_EQ(side.y0, 0);
  EXPECT_DOUBLE_EQ(side.y1, 1);
}

TEST(FigureParts, ObstaclesAreTurnedByTheirOrientation) {
  Recording r = recording({0});
  // A 2 x 2 x 1 box turned 45° about z: from above a diamond reaching sqrt(2) along both axes.
  const double h = std::numbers::pi / 8;
  r.obstacles.push_back({{2, 2, 1}, {0, 0, 0}, {std::cos(h), 0, 0, std::sin(h)}, false, 0});
  svg::Bounds above;
  add_obstacles(above, r, 0, kFromAbove);
  EXPECT_NEAR(above.x0, -std::sqrt(2), 1e-12);
  EXPECT_NEAR(above.x1, std::sqrt(2), 1e-12);
  EXPECT_NEAR(above.y0, -std::sqrt(2), 1e-12);
  EXPECT_NEAR(above.y1, std::sqrt(2), 1e-12);
  Sheet sheet{svg::Document("t", 100, 100), svg::PlotArea(rect(-2, -2, 2, 2), 0, 0, 10)};
  draw_obstacles(sheet, r, 0, kFromAbove);
  EXPECT_EQ(count_xpath(sheet.doc.text(), "count(//*[local-name()='polygon'])"), 1);
  // A 2 x 1 x 3 box turned 90° about x: its 3 along z now lies along y, its 1 along y stands up.
  r.obstacles = {{{2, 1, 3}, {0, 0, 0}, {std::cos(2 * h), std::sin(2 * h), 0, 0}, false, 0}};
  svg::Bounds turned;
  add_obstacles(turned, r, 0, kFromAbove);
  EXPECT_NEAR(turned.x1, 1, 1e-12);
  EXPECT_NEAR(turned.y1, 1.5, 1e-12);
  svg::Bounds standing;
  add_obstacles(standing, r, 0, kFromTheSide);
  EXPECT_NEAR(standing.y0, -0.5, 1e-12);
  EXPECT_NEAR(standing.y1, 0.5, 1e-12);
}

TEST(FigureParts, ADynamicObstacleIsDrawnWhereItIsAtTheFrame) {
  Recording r = recording({0, 1});
  r.obstacles.push_back({{1, 1, 1}, {0, 0, 0.5}, {1, 0, 0, 0}, true, 1});
  r.frames[0].obstacles = {{{0, 0, 0.5}, {1, 0, 0, 0}}};
  r.frames[1].obstacles = {{{3, 0, 0.5}, {1, 0, 0, 0}}};  // pushed 3 along x
  svg::Bounds start, end;
  add_obstacles(start, r, 0, kFromAbove);
  add_obstacles(end, r, 1, kFromAbove);
  EXPECT_DOUBLE_EQ(start.x0, -0.5);
  EXPECT_DOUBLE_EQ(start.x1, 0.5);
  EXPECT_DOUBLE_EQ(end.x0, 2.5);
  EXPECT_DOUBLE_EQ(end.x1, 3.5);
}

}  // namespace
}  // namespace snakebot::report::parts
