// Tests for report/figures.cpp: gait_figures gives the five figures in order, each named as its SVG's id, with the
// options passed on; the text is escaped and the ids prefixed per figure so that one page inlines them all.
// (Each view has its own tests: top_view_test.cpp, cs_around_cm_test.cpp, ground_contacts_test.cpp,
// front_view_test.cpp, side_view_test.cpp, elevation_test.cpp.)
#include "report/figures.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/fixtures.h"
#include "support/svg.h"

namespace snakebot::report {
namespace {

using test::count_class;

// The moving gait's recording, recorded once for both tests.
const Recording& moving() {
  static const Recording r = test::record_moving();
  return r;
}

TEST(ReportFigures, GaitFiguresAreTheFiveViewsInOrderWithTheOptionsPassedOn) {
  const Recording& r = moving();
  const FigureOptions options{60, 20};
  const std::vector<Figure> figures = gait_figures(r, options);
  ASSERT_EQ(figures.size(), 5u);
  const std::vector<std::pair<std::string, std::string>> expected{
      {"top_view", top_view_svg(r, options)},
      {"cs_around_cm", cs_around_cm_svg(r, options)},
      {"ground_contacts", ground_contacts_svg(r, options)},
      {"front_view", front_view_svg(r, options)},
      {"side_view", side_view_svg(r, options)},
  };
  for (std::size_t i = 0; i < figures.size(); ++i) {
    EXPECT_EQ(figures[i].name, expected[i].first);
    EXPECT_EQ(figures[i].svg, expected[i].second) << figures[i].name;
    EXPECT_FALSE(figures[i].caption.empty()) << figures[i].name;
    EXPECT_NE(figures[i].svg.find("id=\"" + figures[i].name + "\""), std::string::npos) << figures[i].name;
  }
  EXPECT_EQ(count_class(figures[0].svg, "snapshot"), 4);  // 0, 60, 120, 180: the options reached the view
  EXPECT_NE(gait_figures(r)[0].svg, figures[0].svg);      // and the defaults differ
}

TEST(ReportFigures, TextIsEscapedAndIdsArePrefixedPerFigure) {
  Recording r = moving();
  r.genome = "dir/<odd> & \"name\".xml";
  for (const Figure& f : gait_figures(r)) {
    EXPECT_GE(count_class(f.svg, "legend"), 1) << f.name;  // parses, so the name was escaped
    EXPECT_NE(f.svg.find("&lt;odd&gt; &amp; &quot;name&quot;.xml"), std::string::npos) << f.name;
    EXPECT_EQ(f.svg.find("dir/"), std::string::npos) << f.name;  // the file's name, not its directory
    EXPECT_NE(f.svg.find("id=\"" + f.name + "\""), std::string::npos) << f.name;
    EXPECT_EQ(f.svg.find("<?xml"), std::string::npos) << f.name;  // inlinable in HTML as it is
  }
  EXPECT_NE(top_view_svg(r).find("id=\"top_view-arrowhead\""), std::string::npos);
}

}  // namespace
}  // namespace snakebot::report
