// Tests for report/html.cpp: filling a page template's markers, and an SVG document inlined as an element.
#include "report/html.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace snakebot::report::html {
namespace {

TEST(ReportHtml, FillReplacesEveryMarkerAndNotWhatItInserted) {
  std::string page = "<p>@X@</p><i>@X@</i>";
  fill(page, "@X@", "a@X@b");  // content holding the marker is not filled again
  EXPECT_EQ(page, "<p>a@X@b</p><i>a@X@b</i>");
  std::string empty = "[@Y@]";
  fill(empty, "@Y@", "");
  EXPECT_EQ(empty, "[]");
}

TEST(ReportHtml, ATemplateWithoutTheMarkerIsABuildBug) {
  std::string page = "<p></p>";
  try {
    fill(page, "@MISSING@", "x");
    ADD_FAILURE() << "filled a marker that is not there";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "page template has no @MISSING@");
  }
  EXPECT_EQ(page, "<p></p>");
}

TEST(ReportHtml, EscapeMakesTextSafeInElementsAndAttributes) {
  EXPECT_EQ(escape(R"(<a href="x">&'</a>)"), "&lt;a href=&quot;x&quot;&gt;&amp;&apos;&lt;/a&gt;");
  EXPECT_EQ(escape("plain text"), "plain text");
}

TEST(ReportHtml, AnInlinedSvgLosesItsPrologue) {
  EXPECT_EQ(inline_svg("<?xml version=\"1.0\"?>\n<!DOCTYPE svg>\n<svg width=\"1\"/>"), "<svg width=\"1\"/>");
  EXPECT_EQ(inline_svg("<svg/>"), "<svg/>");
  EXPECT_EQ(inline_svg("no svg here"), "no svg here");
}

}  // namespace
}  // namespace snakebot::report::html
