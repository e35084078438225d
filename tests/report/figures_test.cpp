// Tests for report/figures.cpp (top_view.cpp, cs_around_cm.cpp, ground_contacts.cpp, front_view.cpp).
// The gait figures: well-formed SVG with the expected number of snapshots, centre-of-mass marks,
// contact dots and obstacles, for a moving gait, a posture that does not travel and a short recording.
#include <gtest/gtest.h>

#include <algorithm>

#include "report/figures.h"
#include "report/svg.h"
#include "support/fixtures.h"
#include "support/svg.h"

namespace snakebot::report {
namespace {

using test::count_class;

int contacts_after_start(const Recording& r) {
  int n = 0;
  for (const sim::Frame& f : r.frames)
    if (f.step > 0) n += static_cast<int>(std::count(f.ground_contact.begin(), f.ground_contact.end(), true));
  return n;
}

TEST(ReportFigures, MovingGaitAt180StepsHasSevenSnapshotsAndNineteenComMarks) {
  const Recording r = test::record_moving();
  const std::string top = top_view_svg(r), front = front_view_svg(r);
  // Steps 0, 30, ..., 180: seven snapshots, the first the start and the last the end.
  EXPECT_EQ(count_class(top, "snapshot"), 7);
  EXPECT_EQ(count_class(top, "start"), 1);
  EXPECT_EQ(count_class(top, "end"), 1);
  EXPECT_EQ(count_class(top, "com-mark"), 19);  // steps 0, 10, ..., 180
  EXPECT_EQ(count_class(top, "direction"), 1);
  EXPECT_EQ(count_class(front, "snapshot"), 7);
  EXPECT_NE(front.find("along the direction of travel"), std::string::npos);
  // Each snapshot draws every segment.
  EXPECT_EQ(test::count_xpath(top, "count(" + test::with_class("snapshot") + "/*[local-name()='circle'])"), 7 * 15);

  const std::string cs = cs_around_cm_svg(r);
  EXPECT_EQ(count_class(cs, "cs-path"), 2);  // the plane of travel and the view from above
  EXPECT_EQ(count_class(cs, "cs-mark"), 2 * 19);

  const std::string contacts = ground_contacts_svg(r);
  EXPECT_GT(contacts_after_start(r), 100);
  EXPECT_EQ(count_class(contacts, "contact"), contacts_after_start(r));
  EXPECT_EQ(count_class(contacts, "obstacle"), 0);
}

TEST(ReportFigures, SnapshotSpacingIsAnOptionAndTheEndIsAlwaysDrawn) {
  const Recording r = test::record_moving();
  EXPECT_EQ(count_class(top_view_svg(r, {40, 10}), "snapshot"), 6);  // 0, 40, 80, 120, 160 and 180
  EXPECT_EQ(count_class(top_view_svg(r, {30, 20}), "com-mark"), 10);
  Recording cut = r;
  cut.frames.resize(50);  // a trial that stopped early (non-finite physics) records fewer frames
  EXPECT_EQ(count_class(top_view_svg(cut), "snapshot"), 3);  // 0, 30 and 49
  EXPECT_EQ(count_class(front_view_svg(cut), "snapshot"), 3);
}

TEST(ReportFigures, APostureIsSeenAlongTheBodyAndHasNoDirectionArrow) {
  const Config config = load_config();
  const Recording still = report::record_trial(
      config, gp::read_genome_file(std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/motionless.xml"), "motionless.xml");
  EXPECT_EQ(count_class(top_view_svg(still), "direction"), 0);
  EXPECT_NE(front_view_svg(still).find("Seen along +Y"), std::string::npos);
  EXPECT_EQ(count_class(top_view_svg(still), "snapshot"), 7);
  EXPECT_GE(count_class(cs_around_cm_svg(still), "cs-path"), 2);
}

TEST(ReportFigures, ObstaclesAreDrawnInEveryViewOfTheGround) {
  Recording r = test::record_moving();
  r.obstacles.push_back({{0.4, 3, 0.4}, {2, 0, 0.2}, {1, 0, 0, 0}, false, 0});
  r.obstacles.push_back({{0.4, 0.4, 0.4}, {-1, 1, 0.2}, {1, 0, 0, 0}, true, 1});
  for (sim::Frame& f : r.frames) f.obstacles.push_back({{-1, 1 + 0.01 * f.step, 0.2}, {1, 0, 0, 0}});
  for (const std::string& svg : {top_view_svg(r), front_view_svg(r), ground_contacts_svg(r)})
    EXPECT_EQ(count_class(svg, "obstacle"), 2);
}

TEST(ReportFigures, TextIsEscapedAndIdsArePrefixedPerFigure) {
  Recording r = test::record_moving();
  r.genome = "dir/<odd> & \"name\".xml";
  for (const Figure& f : gait_figures(r)) {
    EXPECT_GE(count_class(f.svg, "legend"), 1) << f.name;  // parses, so the name was escaped
    EXPECT_NE(f.svg.find("&lt;odd&gt; &amp; &quot;name&quot;.xml"), std::string::npos) << f.name;
    EXPECT_NE(f.svg.find("id=\"" + f.name + "\""), std::string::npos) << f.name;
    EXPECT_EQ(f.svg.find("<?xml"), std::string::npos) << f.name;  // inlinable in HTML as it is
  }
  const std::string top = top_view_svg(r);
  EXPECT_NE(top.find("id=\"top_view-arrowhead\""), std::string::npos);
}

TEST(ReportFigures, TicksAreRoundNumbersOfDiameters) {
  EXPECT_DOUBLE_EQ(svg::tick_step(6), 1);
  EXPECT_DOUBLE_EQ(svg::tick_step(11), 2);
  EXPECT_DOUBLE_EQ(svg::tick_step(25), 5);
  EXPECT_DOUBLE_EQ(svg::tick_step(60), 10);
  EXPECT_DOUBLE_EQ(svg::tick_step(0.9), 0.2);
}

}  // namespace
}  // namespace snakebot::report
