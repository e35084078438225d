// Traces of the ground contacts (seed Fig. 4b): every control step, a dot on the ground under each
// segment that touched a support during the step, lighter early and darker late. Sidewinding leaves a
// series of parallel diagonal lines. Frame 0 (the resting start pose) is not a step and leaves no trace.
#include <fmt/format.h>

#include "report/figure_parts.h"

namespace snakebot::report {
namespace {

// Linear blend from light blue (t = 0) to dark blue (t = 1).
std::string time_colour(double t) {
  const auto mix = [t](int a, int b) { return static_cast<int>(a + (b - a) * t + 0.5); };
  return fmt::format("#{:02x}{:02x}{:02x}", mix(0xb5, 0x0b), mix(0xd3, 0x3d), mix(0xea, 0x66));
}

}  // namespace

std::string ground_contacts_svg(const Recording& r, const FigureOptions& options) {
  const parts::Project from_above = [](const sim::Vec3& p) { return std::pair{p[0], p[1]}; };
  svg::Bounds bounds;
  for (const sim::Frame& f : r.frames) {
    bounds.add(f.com[0], f.com[1]);
    for (std::size_t i = 0; i < f.position.size(); ++i)
      if (f.step > 0 && f.ground_contact[i]) bounds.add(f.position[i][0], f.position[i][1]);
  }
  parts::add_obstacles(bounds, r, r.frames.size() - 1, from_above);
  bounds.pad(2 * r.radius);

  const sim::Vec3& start = r.frames.front().com;
  parts::Sheet sheet =
      parts::make_sheet("ground_contacts", bounds, {"x", start[0]}, {"y", start[1]}, r.diameter(),
                        {"A dot for every segment touching the ground in a control step: light early, dark late.",
                         fmt::format("Rings: centre of mass every {} steps.", options.com_every)});
  sheet.doc.title(parts::figure_title(r, "traces of ground contacts"), parts::result_line(r));
  parts::draw_obstacles(sheet, r, r.frames.size() - 1, from_above);
  const svg::PlotArea& a = sheet.area;
  const double last_step = std::max(1, r.frames.back().step);
  for (const sim::Frame& f : r.frames) {
    if (f.step == 0) continue;
    const std::string attrs = fmt::format(R"(class="contact" fill="{}")", time_colour(f.step / last_step));
    for (std::size_t i = 0; i < f.position.size(); ++i)
      if (f.ground_contact[i])
        sheet.doc.add(svg::circle(a.x(f.position[i][0]), a.y(f.position[i][1]), a.length(0.22 * r.radius), attrs));
  }
  for (std::size_t i : parts::frames_every(r, options.com_every, false)) {
    const sim::Vec3& c = r.frames[i].com;
    sheet.doc.add(svg::circle(a.x(c[0]), a.y(c[1]), a.length(0.3 * r.radius),
                              R"(class="com-mark" fill="none" stroke="#1d2330" stroke-width="1")"));
  }
  return sheet.doc.text();
}

}  // namespace snakebot::report
