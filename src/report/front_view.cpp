// Front view (seed Fig. 12b/c, Fig. 7 left): the body seen along the direction of travel, so that the
// lifted parts of a sidewinding body stand out above the ground line. A posture that does not travel
// (less than one diameter) is seen along the body's initial long axis +Y instead. The same snapshots as
// the top view, the start faint and the end solid.
#include <fmt/format.h>

#include <algorithm>

#include "report/figure_parts.h"

namespace snakebot::report {

std::string front_view_svg(const Recording& r, const FigureOptions& options) {
  const std::optional<sim::Vec3> travel = parts::travel_direction(r);
  const sim::Vec3 forward = travel.value_or(sim::Vec3{0, 1, 0});
  // Looking along `forward` with Z up, the screen's right is forward x Z.
  const sim::Vec3 right{forward[1], -forward[0], 0};
  const sim::Vec3& start = r.frames.front().com;
  const parts::Project project = [&](const sim::Vec3& p) {
    return std::pair{(p[0] - start[0]) * right[0] + (p[1] - start[1]) * right[1], p[2]};
  };
  const std::vector<std::size_t> snapshots = parts::frames_every(r, options.snapshot_every, true);

  svg::Bounds bounds;
  bounds.add(0, 0);
  for (std::size_t i : snapshots)
    for (const sim::Vec3& p : r.frames[i].position) {
      const auto [u, v] = project(p);
      bounds.add(u, v);
    }
  parts::add_obstacles(bounds, r, r.frames.size() - 1, project);
  bounds.pad(2 * r.radius);
  bounds.at_least(0, 5 * r.diameter());
  // The ground sits at the bottom, with a strip of it showing.
  bounds.y1 += std::max(0.0, -r.diameter() / 2 - bounds.y0);
  bounds.y0 = -r.diameter() / 2;

  parts::Sheet sheet = parts::make_sheet(
      "front_view", bounds, {"across", 0}, {"height", 0}, r.diameter(),
      {fmt::format("Body every {} steps: the start faint, the end solid, the head red.", options.snapshot_every),
       travel ? "Seen along the direction of travel; the ground is at height 0."
              : "Seen along +Y, the body's initial axis (it did not travel); the ground is at height 0."});
  sheet.doc.title(parts::figure_title(r, "front view"), parts::result_line(r));
  const svg::PlotArea& a = sheet.area;
  sheet.doc.add(
      fmt::format(R"(<rect class="ground" x="{:.2f}" y="{:.2f}" width="{:.2f}" height="{:.2f}" fill="#ece6d6"/>)",
                  a.left(), a.y(0), a.width(), a.y(bounds.y0) - a.y(0)));
  sheet.doc.add(svg::line(a.left(), a.y(0), a.left() + a.width(), a.y(0), R"(stroke="#7d6a4d" stroke-width="1.5")"));
  parts::draw_obstacles(sheet, r, r.frames.size() - 1, project);
  for (std::size_t k = 0; k < snapshots.size(); ++k) {
    const char* role = k == 0 ? "snapshot start" : k + 1 == snapshots.size() ? "snapshot end" : "snapshot";
    parts::draw_body(sheet, r, snapshots[k], project, forward, parts::snapshot_opacity(k, snapshots.size()), role);
  }
  return sheet.doc.text();
}

}  // namespace snakebot::report
