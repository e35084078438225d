// Tests for report/side_view.cpp (and report/elevation.cpp, which it shares with front_view.cpp).
// The side view puts the direction of travel (or, for a posture, +Y) to the right and height up: a head
// raised at the end of a straight body stands at the body's end and above it, where the front view
// stacks every segment in one column; a travelling gait ends to the right of where it started.
#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/xpath.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "report/figures.h"
#include "support/fixtures.h"
#include "support/svg.h"

namespace snakebot::report {
namespace {

constexpr const char* kHeadFill = "#c8553d";

// The centre (cx, cy in pixels) of every segment circle of the snapshot group of class `cls`, and which
// of them is the head.
struct Circle {
  double cx = 0, cy = 0, r = 0;
  bool head = false;
};
std::vector<Circle> snapshot_circles(const std::string& svg, const std::string& cls) {
  std::vector<Circle> out;
  xmlDocPtr doc = xmlReadMemory(svg.data(), static_cast<int>(svg.size()), "figure.svg", nullptr,
                                XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
  if (!doc) return out;
  xmlXPathContextPtr ctx = xmlXPathNewContext(doc);
  const std::string expr = test::with_class(cls) + "/*[local-name()='circle']";
  xmlXPathObjectPtr found = xmlXPathEvalExpression(reinterpret_cast<const xmlChar*>(expr.c_str()), ctx);
  const auto attribute = [](xmlNodePtr node, const char* name) {
    xmlChar* value = xmlGetProp(node, reinterpret_cast<const xmlChar*>(name));
    std::string text = value ? reinterpret_cast<const char*>(value) : "";
    xmlFree(value);
    return text;
  };
  if (found && found->nodesetval)
    for (int i = 0; i < found->nodesetval->nodeNr; ++i) {
      xmlNodePtr node = found->nodesetval->nodeTab[i];
      out.push_back({std::stod(attribute(node, "cx")), std::stod(attribute(node, "cy")),
                     std::stod(attribute(node, "r")), attribute(node, "fill") == kHeadFill});
    }
  xmlXPathFreeObject(found);
  xmlXPathFreeContext(ctx);
  xmlFreeDoc(doc);
  return out;
}

double spread(const std::vector<Circle>& circles, double Circle::*coordinate) {
  const auto [lo, hi] = std::minmax_element(
      circles.begin(), circles.end(), [&](const Circle& a, const Circle& b) { return a.*coordinate < b.*coordinate; });
  return (*hi).*coordinate - (*lo).*coordinate;
}

double mean_x(const std::vector<Circle>& circles) {
  return std::accumulate(circles.begin(), circles.end(), 0.0, [](double s, const Circle& c) { return s + c.cx; }) /
         static_cast<double>(circles.size());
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

TEST(SideView, ARaisedHeadStandsAboveTheBodysEndWhereTheFrontViewStacksEverySegment) {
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

TEST(SideView, APostureIsSeenAcrossItsInitialAxis) {
  const std::string svg = side_view_svg(raised_head_posture());
  EXPECT_NE(svg.find("Seen across +Y"), std::string::npos);
  EXPECT_NE(svg.find("along +Y"), std::string::npos);  // the horizontal axis
  EXPECT_NE(svg.find(R"(id="side_view")"), std::string::npos);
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

TEST(SideView, ObstaclesAreDrawn) {
  Recording r = test::record_moving();
  r.obstacles.push_back({{0.4, 3, 0.4}, {2, 0, 0.2}, {1, 0, 0, 0}, false, 0});
  EXPECT_EQ(test::count_class(side_view_svg(r), "obstacle"), 1);
}

}  // namespace
}  // namespace snakebot::report
