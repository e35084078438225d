// Tests for report/svg.cpp, the figures' SVG vocabulary: text escaped, world rectangles grown and mapped onto
// pixels with y up and one scale, ticks at round numbers of diameters, ids prefixed, and elements as text.
#include "report/svg.h"

#include <gtest/gtest.h>

#include <string>

#include "support/svg.h"

namespace snakebot::report::svg {
namespace {

using test::count_xpath;

Bounds rect(double x0, double y0, double x1, double y1) {
  Bounds b;
  b.add(x0, y0);
  b.add(x1, y1);
  return b;
}

TEST(Svg, EscapeReplacesTheFiveXmlSpecialCharactersAndNothingElse) {
  EXPECT_EQ(escape(R"(a<b>&"c"'d')"), "a&lt;b&gt;&amp;&quot;c&quot;&apos;d&apos;");
  EXPECT_EQ(escape("plain · text 42°"), "plain · text 42°");
  EXPECT_EQ(escape("&amp;"), "&amp;amp;");  // escaped again: the input is text, not markup
  EXPECT_EQ(escape(""), "");
}

TEST(Svg, BoundsStartAtTheFirstPointAndGrowToHoldEveryPoint) {
  Bounds b;
  EXPECT_TRUE(b.empty);
  b.add(3, -2);
  EXPECT_FALSE(b.empty);
  EXPECT_EQ(b.x0, 3);
  EXPECT_EQ(b.x1, 3);
  EXPECT_EQ(b.y0, -2);
  EXPECT_EQ(b.y1, -2);  // not stretched to (0, 0)
  b.add(-1, 5);
  b.add(2, 1);  // inside: changes nothing
  EXPECT_EQ(b.x0, -1);
  EXPECT_EQ(b.x1, 3);
  EXPECT_EQ(b.y0, -2);
  EXPECT_EQ(b.y1, 5);
  EXPECT_EQ(b.width(), 4);
  EXPECT_EQ(b.height(), 7);
}

TEST(Svg, PadGrowsEverySideAndAtLeastGrowsOnlyTheShortSidesAboutTheCentre) {
  Bounds b = rect(0, 0, 4, 1);
  b.pad(0.5);
  EXPECT_EQ(b.x0, -0.5);
  EXPECT_EQ(b.x1, 4.5);
  EXPECT_EQ(b.y0, -0.5);
  EXPECT_EQ(b.y1, 1.5);
  b.at_least(3, 6);  // width 5 is already at least 3; height 2 grows by 2 on each side
  EXPECT_EQ(b.x0, -0.5);
  EXPECT_EQ(b.x1, 4.5);
  EXPECT_EQ(b.y0, -2.5);
  EXPECT_EQ(b.y1, 3.5);
  b.at_least(9, 1);  // width 5 grows by 2 on each side
  EXPECT_EQ(b.x0, -2.5);
  EXPECT_EQ(b.x1, 6.5);
  EXPECT_EQ(b.height(), 6);
}

TEST(Svg, APlotAreaMapsTheWorldWithYUpFromItsTopLeftCorner) {
  const PlotArea a(rect(-1, 2, 3, 4), 60, 50, 10);  // 4 x 2 world units at 10 px each
  EXPECT_EQ(a.x(-1), 60);                           // the left edge
  EXPECT_EQ(a.x(3), 100);
  EXPECT_EQ(a.y(4), 50);  // the top edge is the world's largest y
  EXPECT_EQ(a.y(2), 70);
  EXPECT_EQ(a.x(0.5), 75);
  EXPECT_EQ(a.y(3.5), 55);
  EXPECT_EQ(a.length(0.3), 3);
  EXPECT_EQ(a.width(), 40);
  EXPECT_EQ(a.height(), 20);
  EXPECT_EQ(a.left(), 60);
  EXPECT_EQ(a.top(), 50);
}

TEST(Svg, FitScaleIsTheLargestScaleAtWhichEveryPanelFits) {
  // 600 / 10 = 60 px per unit across, 460 / 2 = 230 up: the width decides.
  EXPECT_DOUBLE_EQ(fit_scale({rect(0, 0, 10, 2)}, 600, 460), 60);
  // The tall panel decides for both: 460 / 23 = 20.
  EXPECT_DOUBLE_EQ(fit_scale({rect(0, 0, 10, 2), rect(0, 0, 1, 23)}, 600, 460), 20);
}

TEST(Svg, TicksAreOneTwoOrFiveTimesAPowerOfTenForAboutSixTicks) {
  EXPECT_DOUBLE_EQ(tick_step(6), 1);    // 6 / 6 = 1
  EXPECT_DOUBLE_EQ(tick_step(7), 2);    // 1.17: the next round step up
  EXPECT_DOUBLE_EQ(tick_step(11), 2);   // 1.83
  EXPECT_DOUBLE_EQ(tick_step(12), 2);   // 2 exactly
  EXPECT_DOUBLE_EQ(tick_step(25), 5);   // 4.17
  EXPECT_DOUBLE_EQ(tick_step(31), 10);  // 5.17: above 5, so ten
  EXPECT_DOUBLE_EQ(tick_step(60), 10);
  EXPECT_DOUBLE_EQ(tick_step(0.9), 0.2);  // 0.15
  EXPECT_DOUBLE_EQ(tick_step(600), 100);
}

TEST(Svg, ADocumentIsOneSvgElementWhoseIdsCarryItsName) {
  Document doc("fig", 320.4, 200);
  EXPECT_EQ(doc.id("arrowhead"), "fig-arrowhead");
  doc.define_arrowhead("#123456");
  doc.add(arrow(doc, 1, 2, 3, 4, R"(class="direction")"));
  doc.title("A <b> title", "sub & line");
  const std::string text = doc.text();
  EXPECT_EQ(text.rfind(R"(<svg xmlns="http://www.w3.org/2000/svg" id="fig" width="320" height="200" )", 0), 0u);
  EXPECT_NE(text.find(R"(viewBox="0 0 320 200")"), std::string::npos);
  EXPECT_EQ(text.find("<?xml"), std::string::npos);
  EXPECT_EQ(count_xpath(text, "count(//*[local-name()='marker'][@id='fig-arrowhead'])"), 1);
  EXPECT_EQ(count_xpath(text, "count(//*[local-name()='line'][@marker-end='url(#fig-arrowhead)'])"), 1);
  EXPECT_EQ(count_xpath(text, "count(//*[@class='title'][.='A <b> title'])"), 1);  // escaped, so read back as text
  EXPECT_EQ(count_xpath(text, "count(//*[@class='subtitle'][.='sub & line'])"), 1);
}

// The tick labels of the axes of `svg`: the horizontal axis's are centred, the vertical axis's end-anchored.
int tick_labels(const std::string& svg, const std::string& anchor, const std::string& predicate = "") {
  return count_xpath(svg, "count(//*[@class='axes']/*[local-name()='text'][@font-size='11'][@text-anchor='" + anchor +
                              "']" + predicate + ")");
}

TEST(Svg, AxesTickEveryStepOfDiametersFromTheOriginInsideTheArea) {
  // 10 x 4 world units, diameter 1: the step is tick_step(max(10 / 2, 4)) = 1 diameter.
  const PlotArea area(rect(0, 0, 10, 4), 60, 50, 10);
  Document doc("fig", 400, 200);
  doc.axes(area, {"x", 2.5}, {"up", 0}, 1);
  const std::string text = doc.text();
  // Across: 2.5 + k for k = -2 .. 7 (0.5 to 9.5), labelled -2 .. 7, the first at pixel 60 + 0.5 * 10.
  EXPECT_EQ(tick_labels(text, "middle"), 10);
  EXPECT_EQ(tick_labels(text, "middle", "[@x='65.0'][.='-2']"), 1);
  EXPECT_EQ(tick_labels(text, "middle", "[@x='85.0'][.='0']"), 1);
  EXPECT_EQ(tick_labels(text, "middle", "[@x='155.0'][.='7']"), 1);
  // Up: 0 .. 4 at both edges included, 0 at the bottom (pixel 50 + 40, the label 4 px lower).
  EXPECT_EQ(tick_labels(text, "end"), 5);
  EXPECT_EQ(tick_labels(text, "end", "[@y='94.0'][.='0']"), 1);
  EXPECT_EQ(tick_labels(text, "end", "[@y='54.0'][.='4']"), 1);
  EXPECT_EQ(count_xpath(text, "count(//*[@class='axes']/*[local-name()='text'][.='x (body diameters)'])"), 1);
  EXPECT_EQ(count_xpath(text, "count(//*[@class='axes']/*[local-name()='text'][.='up (body diameters)'])"), 1);
}

TEST(Svg, TheTickAtTheOriginIsZeroNeverMinusZero) {
  // Origin 0.5 in an area from 0: the first tick's k is ceil(-0.5), a negative zero.
  const PlotArea area(rect(0, 0, 10, 4), 60, 50, 10);
  Document doc("fig", 400, 200);
  doc.axes(area, {"x", 0.5}, {"y", 0.5}, 1);
  const std::string text = doc.text();
  EXPECT_EQ(tick_labels(text, "middle", "[.='0']"), 1);
  EXPECT_EQ(tick_labels(text, "end", "[.='0']"), 1);
  EXPECT_EQ(text.find(">-0<"), std::string::npos);
}

TEST(Svg, ElementsAreTextWithTheirAttributesVerbatimAndTheirContentEscaped) {
  EXPECT_EQ(circle(1, 2.346, 0.5, R"(class="c")"), R"(<circle cx="1.00" cy="2.35" r="0.50" class="c"/>)");
  EXPECT_EQ(line(0, 1, 2, 3, R"(stroke="#000")"), R"(<line x1="0.00" y1="1.00" x2="2.00" y2="3.00" stroke="#000"/>)");
  EXPECT_EQ(polyline({{0, 1}, {2.5, 3}}, R"(class="p")"),
            R"(<polyline points="0.00,1.00 2.50,3.00" fill="none" class="p"/>)");
  EXPECT_EQ(polygon({{0, 0}, {1, 0}, {0, 1}}, ""), R"(<polygon points="0.00,0.00 1.00,0.00 0.00,1.00" />)");
  EXPECT_EQ(text(3, 4.26, "a < b", R"(font-size="11")"), R"(<text x="3.0" y="4.3" font-size="11">a &lt; b</text>)");
  const Document doc("d", 10, 10);
  EXPECT_EQ(arrow(doc, 1, 2, 3, 4, R"(class="a")"),
            R"svg(<line x1="1.00" y1="2.00" x2="3.00" y2="4.00" marker-end="url(#d-arrowhead)" class="a"/>)svg");
}

}  // namespace
}  // namespace snakebot::report::svg
