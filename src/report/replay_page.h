#pragma once
// report.html of a replay: the page template (web/src/replay_page.html with three.js and the replay
// script inlined at build time) filled with the recording and the figures. One self-contained file.
#include <string>
#include <vector>

#include "report/figures.h"
#include "report/recording.h"

namespace snakebot::report {

std::string replay_page_html(const Recording& recording, const std::vector<Figure>& figures);

// The recording as the text of a <script type="application/json"> element: every '<' is written as
// \u003c (still the same JSON), so no text in it can end the element.
std::string json_for_script(const std::string& json);

}  // namespace snakebot::report
