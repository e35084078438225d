#include "report/html.h"

#include <stdexcept>

#include "report/svg.h"

namespace snakebot::report::html {

std::string escape(std::string_view text) { return svg::escape(text); }

void fill(std::string& page, std::string_view marker, std::string_view content) {
  std::size_t at = page.find(marker);
  if (at == std::string::npos) throw std::logic_error("page template has no " + std::string(marker));
  for (; at != std::string::npos; at = page.find(marker, at + content.size())) page.replace(at, marker.size(), content);
}

std::string inline_svg(std::string_view svg) {
  const std::size_t start = svg.find("<svg");
  return std::string(start == std::string_view::npos ? svg : svg.substr(start));
}

}  // namespace snakebot::report::html
