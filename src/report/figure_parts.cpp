#include "report/figure_parts.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace snakebot::report::parts {
namespace {

sim::Vec3 rotate(const sim::Quat& q, const sim::Vec3& v) {
  // v' = v + 2w (u x v) + 2 u x (u x v), u = (x, y, z) of the unit quaternion
  const sim::Vec3 u{q[1], q[2], q[3]};
  const auto cross = [](const sim::Vec3& a, const sim::Vec3& b) {
    return sim::Vec3{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  const sim::Vec3 t = cross(u, v), tt = cross(u, t);
  return {v[0] + 2 * (q[0] * t[0] + tt[0]), v[1] + 2 * (q[0] * t[1] + tt[1]), v[2] + 2 * (q[0] * t[2] + tt[2])};
}

using Point = std::pair<double, double>;

// Andrew's monotone chain; counter-clockwise, without collinear points.
std::vector<Point> convex_hull(std::vector<Point> p) {
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  const auto turn = [](const Point& o, const Point& a, const Point& b) {
    return (a.first - o.first) * (b.second - o.second) - (a.second - o.second) * (b.first - o.first);
  };
  std::vector<Point> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && turn(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && turn(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k - 1);
  return hull;
}

// The projected corners of every obstacle at frame `index`.
std::vector<std::vector<Point>> obstacle_corners(const Recording& r, std::size_t index, const Project& project) {
  std::vector<std::vector<Point>> out;
  for (std::size_t i = 0; i < r.obstacles.size(); ++i) {
    const sim::Vec3& size = r.obstacles[i].size;
    const sim::ObstaclePose pose = r.obstacle_pose(i, index);
    std::vector<Point> corners;
    for (int c = 0; c < 8; ++c) {
      const sim::Vec3 local{(c & 1 ? 0.5 : -0.5) * size[0], (c & 2 ? 0.5 : -0.5) * size[1],
                            (c & 4 ? 0.5 : -0.5) * size[2]};
      const sim::Vec3 d = rotate(pose.orientation, local);
      corners.push_back(project({pose.position[0] + d[0], pose.position[1] + d[1], pose.position[2] + d[2]}));
    }
    out.push_back(std::move(corners));
  }
  return out;
}

}  // namespace

std::vector<std::size_t> frames_every(const Recording& r, int every, bool with_last) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < r.frames.size(); ++i)
    if (r.frames[i].step % every == 0) out.push_back(i);
  if (with_last && (out.empty() || out.back() != r.frames.size() - 1)) out.push_back(r.frames.size() - 1);
  return out;
}

std::optional<sim::Vec3> travel_direction(const Recording& r) {
  const sim::Vec3 &a = r.frames.front().com, &b = r.frames.back().com;
  const double dx = b[0] - a[0], dy = b[1] - a[1], d = std::hypot(dx, dy);
  if (d < r.diameter()) return std::nullopt;
  return sim::Vec3{dx / d, dy / d, 0};
}

std::string figure_title(const Recording& r, const std::string& what) {
  return fmt::format("{}: {}", std::filesystem::path(r.genome).filename().string(), what);
}

std::string result_line(const Recording& r) {
  const auto number = [&](const char* key) {
    const auto it = r.result.find(key);
    return it != r.result.end() && it->is_number() ? it->get<double>() : std::nan("");
  };
  std::string line = fmt::format("fitness {:.2f} · heading {:.1f}°", number("fitness"), number("heading_deg"));
  const auto valid = r.result.find("valid");
  if (valid != r.result.end() && valid->is_boolean() && !valid->get<bool>()) {
    const auto flags = r.result.find("flags");
    line += " · INVALID";
    if (flags != r.result.end() && flags->is_array() && !flags->empty())
      line += " (" + fmt::format("{}", fmt::join(flags->get<std::vector<std::string>>(), ", ")) + ")";
  }
  return line;
}

double snapshot_opacity(std::size_t k, std::size_t n) {
  if (n <= 1 || k + 1 == n) return 1.0;
  return 0.18 + 0.5 * static_cast<double>(k) / static_cast<double>(n - 1);
}

Sheet make_sheet(const std::string& id, const svg::Bounds& bounds, const svg::Axis& x, const svg::Axis& y,
                 double diameter, const std::vector<std::string>& legend) {
  const double scale = svg::fit_scale({bounds}, kMaxPlotWidth, kMaxPlotHeight);
  svg::PlotArea area(bounds, kLeft, kTop, scale);
  const double plot_bottom = kTop + area.height() + kBottom;
  Sheet sheet{svg::Document(id, std::max(kMinWidth, kLeft + area.width() + kRight),
                            plot_bottom + kLegendLine * static_cast<double>(legend.size())),
              area};
  sheet.doc.axes(area, x, y, diameter);
  draw_legend(sheet.doc, plot_bottom, legend);
  return sheet;
}

void draw_legend(svg::Document& doc, double top, const std::vector<std::string>& lines) {
  for (std::size_t i = 0; i < lines.size(); ++i)
    doc.add(svg::text(12, top + kLegendLine * static_cast<double>(i) + 4, lines[i],
                      R"(class="legend" font-size="12" fill="#5b6474")"));
}

void draw_body(Sheet& sheet, const Recording& r, std::size_t index, const Project& project, const sim::Vec3& depth,
               double opacity, const std::string& cls) {
  const sim::Frame& f = r.frames[index];
  std::vector<int> order(f.position.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  const auto along = [&](int i) {
    return f.position[i][0] * depth[0] + f.position[i][1] * depth[1] + f.position[i][2] * depth[2];
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return along(a) > along(b); });
  std::string group = fmt::format(R"(<g class="{}" data-step="{}" opacity="{:.2f}">)", cls, f.step, opacity);
  for (int i : order) {
    const auto [u, v] = project(f.position[i]);
    const bool head = i == r.head();
    group += "\n" + svg::circle(sheet.area.x(u), sheet.area.y(v), sheet.area.length(r.radius),
                                head ? R"(fill="#c8553d" stroke="#6e2a1e" stroke-width="1")"
                                     : R"(fill="#9cc3e0" stroke="#2f4f6f" stroke-width="1")");
  }
  sheet.doc.add(group + "\n</g>");
}

void draw_obstacles(Sheet& sheet, const Recording& r, std::size_t index, const Project& project) {
  for (std::vector<Point>& corners : obstacle_corners(r, index, project)) {
    std::vector<Point> outline = convex_hull(std::move(corners));
    for (auto& [u, v] : outline) {
      u = sheet.area.x(u);
      v = sheet.area.y(v);
    }
    sheet.doc.add(svg::polygon(outline, R"(class="obstacle" fill="#cdbb9c" stroke="#7d6a4d" stroke-width="1")"));
  }
}

void add_obstacles(svg::Bounds& bounds, const Recording& r, std::size_t index, const Project& project) {
  for (const std::vector<Point>& corners : obstacle_corners(r, index, project))
    for (const auto& [u, v] : corners) bounds.add(u, v);
}

}  // namespace snakebot::report::parts
