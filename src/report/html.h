#pragma once
// Filling the page templates (web/src/*.html, built by web/build.mjs and compiled into the binary).
#include <string>
#include <string_view>

namespace snakebot::report::html {

std::string escape(std::string_view text);  // for text and attribute values

// Replaces every occurrence of `marker`; throws std::logic_error when there is none (a template and
// its writer out of step is a build bug).
void fill(std::string& page, std::string_view marker, std::string_view content);

// An <svg> document as an element to inline in HTML: without its XML declaration and DOCTYPE.
std::string inline_svg(std::string_view svg);

}  // namespace snakebot::report::html
