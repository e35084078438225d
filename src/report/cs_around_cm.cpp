// Path of the central segment (cs) around the centre of mass (cm), seed Fig. 4a. In sidewinding the
// segments circle the centre of mass: the body is a rolling helix. Two panels at one scale: the vertical
// plane of travel (along the direction of travel, up) and the view from above. A body that did not
// travel uses +X (across its initial axis) as "along".
#include <fmt/format.h>

#include "report/figure_parts.h"

namespace snakebot::report {
namespace {

using Point = std::pair<double, double>;

struct Panel {
  std::string x_label, y_label;
  std::vector<Point> path;  // world units, relative to the centre of mass
  svg::Bounds bounds;
};

void draw_panel(svg::Document& doc, const svg::PlotArea& a, const Panel& p, const Recording& r,
                const std::vector<std::size_t>& marks, const std::string& name) {
  doc.axes(a, {p.x_label, 0}, {p.y_label, 0}, r.diameter());
  doc.add(svg::line(a.x(0) - 6, a.y(0), a.x(0) + 6, a.y(0), R"(stroke="#1d2330" stroke-width="1.5")"));
  doc.add(svg::line(a.x(0), a.y(0) - 6, a.x(0), a.y(0) + 6, R"(stroke="#1d2330" stroke-width="1.5")"));
  doc.add(svg::text(a.x(0) + 6, a.y(0) - 6, "cm", R"(font-size="12" fill="#1d2330")"));
  std::vector<Point> pixels;
  for (const auto& [u, v] : p.path) pixels.emplace_back(a.x(u), a.y(v));
  doc.add(svg::polyline(pixels,
                        fmt::format(R"(class="cs-path" data-panel="{}" stroke="#2f6f9f" stroke-width="1.4")", name)));
  for (std::size_t i : marks)
    doc.add(svg::circle(pixels[i].first, pixels[i].second, 2.6,
                        fmt::format(R"(class="cs-mark" data-step="{}" fill="#2f6f9f")", r.frames[i].step)));
  doc.add(svg::circle(pixels.front().first, pixels.front().second, 4.5,
                      R"(class="cs-start" fill="#ffffff" stroke="#2f6f9f" stroke-width="1.5")"));
  doc.add(svg::circle(pixels.back().first, pixels.back().second, 4.5, R"(class="cs-end" fill="#b8322a")"));
}

}  // namespace

std::string cs_around_cm_svg(const Recording& r, const FigureOptions& options) {
  const sim::Vec3 along = parts::travel_direction(r).value_or(sim::Vec3{1, 0, 0});
  const int cs = r.segments / 2;
  Panel side{"along the travel", "up", {}, {}}, top{"x", "y", {}, {}};
  for (const sim::Frame& f : r.frames) {
    const sim::Vec3& p = f.position[cs];
    const double dx = p[0] - f.com[0], dy = p[1] - f.com[1], dz = p[2] - f.com[2];
    side.path.emplace_back(dx * along[0] + dy * along[1], dz);
    top.path.emplace_back(dx, dy);
  }
  for (Panel* p : {&side, &top}) {
    p->bounds.add(0, 0);
    for (const auto& [u, v] : p->path) p->bounds.add(u, v);
    p->bounds.pad(r.radius);
    p->bounds.at_least(3 * r.diameter(), 3 * r.diameter());
  }
  const double gap = 60;
  const double scale = svg::fit_scale({side.bounds, top.bounds}, 330, 380);
  const double w1 = side.bounds.width() * scale, w2 = top.bounds.width() * scale;
  const double h = std::max(side.bounds.height(), top.bounds.height()) * scale;
  const std::vector<std::string> legend{fmt::format(
      "Relative to the centre of mass (cm): open circle start, red end, dots every {} steps.", options.com_every)};
  const double plot_bottom = parts::kTop + 20 + h + parts::kBottom;
  svg::Document doc("cs_around_cm", parts::kLeft + w1 + gap + parts::kLeft + w2 + parts::kRight,
                    plot_bottom + parts::kLegendLine * static_cast<double>(legend.size()));
  doc.title(parts::figure_title(r, fmt::format("central segment (#{}) around the centre of mass", cs)),
            parts::result_line(r));
  const double panel_top = parts::kTop + 20;
  const svg::PlotArea left(side.bounds, parts::kLeft, panel_top, scale);
  const svg::PlotArea right(top.bounds, parts::kLeft + w1 + gap + parts::kLeft, panel_top, scale);
  doc.add(
      svg::text(left.left(), panel_top - 6, "in the vertical plane of travel", R"(font-size="12" font-weight="bold")"));
  doc.add(svg::text(right.left(), panel_top - 6, "from above", R"(font-size="12" font-weight="bold")"));
  const std::vector<std::size_t> marks = parts::frames_every(r, options.com_every, false);
  draw_panel(doc, left, side, r, marks, "side");
  draw_panel(doc, right, top, r, marks, "top");
  parts::draw_legend(doc, plot_bottom, legend);
  return doc.text();
}

}  // namespace snakebot::report
