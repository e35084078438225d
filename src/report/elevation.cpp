#include "report/elevation.h"

#include <fmt/format.h>

#include <algorithm>

#include "report/figure_parts.h"

namespace snakebot::report::parts {

std::string elevation_svg(const Recording& r, const FigureOptions& options, const Elevation& e) {
  // Looking along `look` with Z up, the screen's right is look x Z.
  const sim::Vec3 right{e.look[1], -e.look[0], 0};
  const sim::Vec3& start = r.frames.front().com;
  const Project project = [&](const sim::Vec3& p) {
    return std::pair{(p[0] - start[0]) * right[0] + (p[1] - start[1]) * right[1], p[2]};
  };
  const std::vector<std::size_t> snapshots = frames_every(r, options.snapshot_every, true);

  svg::Bounds bounds;
  bounds.add(0, 0);
  for (std::size_t i : snapshots)
    for (const sim::Vec3& p : r.frames[i].position) {
      const auto [u, v] = project(p);
      bounds.add(u, v);
    }
  add_obstacles(bounds, r, r.frames.size() - 1, project);
  bounds.pad(2 * r.radius);
  bounds.at_least(0, 5 * r.diameter());
  // The ground sits at the bottom, with a strip of it showing.
  bounds.y1 += std::max(0.0, -r.diameter() / 2 - bounds.y0);
  bounds.y0 = -r.diameter() / 2;

  Sheet sheet = make_sheet(e.id, bounds, {e.horizontal_axis, 0}, {"height", 0}, r.diameter(), e.legend);
  sheet.doc.title(figure_title(r, e.what), result_line(r));
  const svg::PlotArea& a = sheet.area;
  sheet.doc.add(
      fmt::format(R"(<rect class="ground" x="{:.2f}" y="{:.2f}" width="{:.2f}" height="{:.2f}" fill="#ece6d6"/>)",
                  a.left(), a.y(0), a.width(), a.y(bounds.y0) - a.y(0)));
  sheet.doc.add(svg::line(a.left(), a.y(0), a.left() + a.width(), a.y(0), R"(stroke="#7d6a4d" stroke-width="1.5")"));
  draw_obstacles(sheet, r, r.frames.size() - 1, project);
  for (std::size_t k = 0; k < snapshots.size(); ++k) {
    const char* role = k == 0 ? "snapshot start" : k + 1 == snapshots.size() ? "snapshot end" : "snapshot";
    draw_body(sheet, r, snapshots[k], project, e.look, snapshot_opacity(k, snapshots.size()), role);
  }
  return sheet.doc.text();
}

}  // namespace snakebot::report::parts
