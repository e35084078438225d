// Top view (seed Fig. 3b/c): body snapshots every few steps seen from above, the start pose faint and
// the end pose solid, the centre-of-mass trail as dark circles every 10 steps, and an arrow from the
// first to the last centre of mass.
#include <fmt/format.h>

#include "report/figure_parts.h"

namespace snakebot::report {

std::string top_view_svg(const Recording& r, const FigureOptions& options) {
  const parts::Project from_above = [](const sim::Vec3& p) { return std::pair{p[0], p[1]}; };
  const std::vector<std::size_t> snapshots = parts::frames_every(r, options.snapshot_every, true);
  const std::vector<std::size_t> marks = parts::frames_every(r, options.com_every, false);

  svg::Bounds bounds;
  for (std::size_t i : snapshots)
    for (const sim::Vec3& p : r.frames[i].position) bounds.add(p[0], p[1]);
  for (const sim::Frame& f : r.frames) bounds.add(f.com[0], f.com[1]);
  parts::add_obstacles(bounds, r, r.frames.size() - 1, from_above);
  bounds.pad(2 * r.radius);

  const sim::Vec3& start = r.frames.front().com;
  parts::Sheet sheet = parts::make_sheet(
      "top_view", bounds, {"x", start[0]}, {"y", start[1]}, r.diameter(),
      {fmt::format("Body every {} steps: the start faint, the end solid, the head red.", options.snapshot_every),
       fmt::format("Dark dots: centre of mass every {} steps. Arrow: net displacement.", options.com_every)});
  sheet.doc.title(parts::figure_title(r, "top view"), parts::result_line(r));
  sheet.doc.define_arrowhead("#b8322a");
  parts::draw_obstacles(sheet, r, r.frames.size() - 1, from_above);

  for (std::size_t k = 0; k < snapshots.size(); ++k) {
    const char* role = k == 0 ? "snapshot start" : k + 1 == snapshots.size() ? "snapshot end" : "snapshot";
    parts::draw_body(sheet, r, snapshots[k], from_above, {0, 0, -1}, parts::snapshot_opacity(k, snapshots.size()),
                     role);
  }
  const svg::PlotArea& a = sheet.area;
  for (std::size_t i : marks) {
    const sim::Vec3& c = r.frames[i].com;
    sheet.doc.add(svg::circle(a.x(c[0]), a.y(c[1]), a.length(0.35 * r.radius),
                              fmt::format(R"(class="com-mark" data-step="{}" fill="#1d2330")", r.frames[i].step)));
  }
  const sim::Vec3& end = r.frames.back().com;
  if (parts::travel_direction(r))
    sheet.doc.add(svg::arrow(sheet.doc, a.x(start[0]), a.y(start[1]), a.x(end[0]), a.y(end[1]),
                             R"(class="direction" stroke="#b8322a" stroke-width="2" stroke-opacity="0.85")"));
  return sheet.doc.text();
}

}  // namespace snakebot::report
