#include "report/replay_page.h"

#include <fmt/format.h>

#include "replay_page_html.h"
#include "report/html.h"

namespace snakebot::report {

std::string json_for_script(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (char c : json) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

std::string replay_page_html(const Recording& recording, const std::vector<Figure>& figures) {
  std::string figure_html;
  for (const Figure& f : figures)
    figure_html += fmt::format("<figure id=\"figure-{}\">\n{}<figcaption>{}</figcaption>\n</figure>\n", f.name,
                               html::inline_svg(f.svg), html::escape(f.caption));
  std::string page = embedded::replay_page_html;
  // What is inserted cannot contain a marker: SVG text is XML-escaped and the JSON has no '<'.
  html::fill(page, "<!--@SNAKEBOT_FIGURES@-->", figure_html);
  html::fill(page, "<!--@SNAKEBOT_RECORDING@-->", json_for_script(to_json(recording).dump()));
  return page;
}

}  // namespace snakebot::report
