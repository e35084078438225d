// Tests for report/replay_page.cpp.
// report.html as text: the recording is embedded as JSON that cannot end its <script> element early,
// and the figures are inlined.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "report/replay_page.h"
#include "support/fixtures.h"

namespace snakebot::report {
namespace {

TEST(ReportPage, JsonForScriptCannotCloseTheElementAndStaysTheSameJson) {
  const nlohmann::json j{{"genome", "a</script><script>alert(1)</script><!--"}};
  const std::string text = json_for_script(j.dump());
  EXPECT_EQ(text.find('<'), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(text), j);
}

TEST(ReportPage, EmbedsTheRecordingAndTheFigures) {
  Recording r = test::record_moving();
  r.genome = "</script>.xml";
  const std::string page = replay_page_html(r, gait_figures(r));
  EXPECT_EQ(page.find("@SNAKEBOT_"), std::string::npos);
  const std::string open = R"(<script type="application/json" id="snakebot-recording">)";
  const std::size_t from = page.find(open) + open.size();
  const std::string json = page.substr(from, page.find("</script>", from) - from);
  EXPECT_EQ(nlohmann::ordered_json::parse(json), to_json(r));
  std::size_t figures = 0;
  for (std::size_t at = page.find("<figure id=\"figure-"); at != std::string::npos;
       at = page.find("<figure id=\"figure-", at + 1))
    ++figures;
  EXPECT_EQ(figures, 5u);                            // the five gait figures, top view to side view
  EXPECT_EQ(page.find("<?xml"), std::string::npos);  // SVGs are inlined without their declaration
}

}  // namespace
}  // namespace snakebot::report
