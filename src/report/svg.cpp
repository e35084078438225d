#include "report/svg.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace snakebot::report::svg {

std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

void Bounds::add(double x, double y) {
  if (empty) {
    x0 = x1 = x;
    y0 = y1 = y;
    empty = false;
    return;
  }
  x0 = std::min(x0, x);
  x1 = std::max(x1, x);
  y0 = std::min(y0, y);
  y1 = std::max(y1, y);
}

void Bounds::pad(double margin) {
  x0 -= margin;
  y0 -= margin;
  x1 += margin;
  y1 += margin;
}

void Bounds::at_least(double w, double h) {
  if (width() < w) {
    const double grow = (w - width()) / 2;
    x0 -= grow;
    x1 += grow;
  }
  if (height() < h) {
    const double grow = (h - height()) / 2;
    y0 -= grow;
    y1 += grow;
  }
}

PlotArea::PlotArea(const Bounds& world, double left, double top, double px_per_unit)
    : world_(world), left_(left), top_(top), scale_(px_per_unit) {}

double fit_scale(const std::vector<Bounds>& panels, double max_w, double max_h) {
  double scale = 1e9;
  for (const Bounds& b : panels) scale = std::min({scale, max_w / b.width(), max_h / b.height()});
  return scale;
}

double tick_step(double span_diameters) {
  const double raw = span_diameters / 6;
  const double power = std::pow(10.0, std::floor(std::log10(std::max(raw, 1e-9))));
  for (double m : {1.0, 2.0, 5.0})
    if (m * power >= raw) return m * power;
  return 10 * power;
}

Document::Document(std::string id, double width, double height) : id_(std::move(id)), width_(width), height_(height) {}

void Document::add(std::string element) {
  body_ += element;
  body_ += '\n';
}

void Document::title(std::string_view heading, std::string_view subheading) {
  add(svg::text(12, 20, heading, R"(class="title" font-size="15" font-weight="bold")"));
  add(svg::text(12, 38, subheading, R"(class="subtitle" font-size="12" fill="#5b6474")"));
}

void Document::axes(const PlotArea& area, const Axis& x, const Axis& y, double diameter) {
  const Bounds& w = area.world();
  // One step for both axes (they share a scale); a wide, flat plot still gets a few ticks upwards.
  const double longer = std::max(w.width(), w.height()), shorter = std::min(w.width(), w.height());
  const double step = tick_step(std::max(longer / 2, shorter) / diameter);
  const double left = area.left(), top = area.top(), right = left + area.width(), bottom = top + area.height();
  std::string ticks;
  // Ticks at origin + k * step diameters that fall inside the area.
  const auto each_tick = [&](double lo, double hi, double origin, auto&& draw) {
    const double unit = step * diameter;
    for (double k = std::ceil((lo - origin) / unit); origin + k * unit <= hi; ++k)
      draw(origin + k * unit, k == 0 ? 0.0 : k * step);  // never "-0"
  };
  each_tick(w.x0, w.x1, x.origin, [&](double u, double label) {
    const double px = area.x(u);
    ticks += line(px, top, px, bottom, R"(stroke="#e3e6eb" stroke-width="0.8")") + "\n";
    ticks += line(px, bottom, px, bottom + 4, R"(stroke="#5b6474")") + "\n";
    ticks += svg::text(px, bottom + 16, fmt::format("{:g}", label),
                       R"(font-size="11" text-anchor="middle" fill="#5b6474")") +
             "\n";
  });
  each_tick(w.y0, w.y1, y.origin, [&](double v, double label) {
    const double py = area.y(v);
    ticks += line(left, py, right, py, R"(stroke="#e3e6eb" stroke-width="0.8")") + "\n";
    ticks += line(left - 4, py, left, py, R"(stroke="#5b6474")") + "\n";
    ticks +=
        svg::text(left - 7, py + 4, fmt::format("{:g}", label), R"(font-size="11" text-anchor="end" fill="#5b6474")") +
        "\n";
  });
  add(fmt::format(
      R"(<g class="axes">)"
      "\n{}"
      R"(<rect x="{:.1f}" y="{:.1f}" width="{:.1f}" height="{:.1f}" fill="none" stroke="#8a929e"/>)"
      "\n{}\n{}\n</g>",
      ticks, left, top, area.width(), area.height(),
      svg::text((left + right) / 2, bottom + 32, x.label + " (body diameters)",
                R"(font-size="12" text-anchor="middle" fill="#1d2330")"),
      fmt::format(R"svg(<text x="0" y="0" transform="translate({:.1f} {:.1f}) rotate(-90)" font-size="12" )svg"
                  R"(text-anchor="middle" fill="#1d2330">{} (body diameters)</text>)",
                  left - 34, (top + bottom) / 2, escape(y.label))));
}

void Document::define_arrowhead(std::string_view colour) {
  defs_ += fmt::format(R"(<marker id="{}" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" markerHeight="7" )"
                       R"(orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" fill="{}"/></marker>)",
                       id("arrowhead"), colour);
}

std::string Document::text() const {
  return fmt::format(R"(<svg xmlns="http://www.w3.org/2000/svg" id="{}" width="{:.0f}" height="{:.0f}" )"
                     R"(viewBox="0 0 {:.0f} {:.0f}" font-family="Helvetica, Arial, sans-serif">)"
                     "\n<defs>{}</defs>\n"
                     R"(<rect width="100%" height="100%" fill="#ffffff"/>)"
                     "\n{}</svg>\n",
                     id_, width_, height_, width_, height_, defs_, body_);
}

std::string circle(double cx, double cy, double r, std::string_view attrs) {
  return fmt::format(R"(<circle cx="{:.2f}" cy="{:.2f}" r="{:.2f}" {}/>)", cx, cy, r, attrs);
}

std::string line(double x1, double y1, double x2, double y2, std::string_view attrs) {
  return fmt::format(R"(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}" {}/>)", x1, y1, x2, y2, attrs);
}

namespace {
std::string points_attr(const std::vector<std::pair<double, double>>& points) {
  std::string out;
  for (const auto& [x, y] : points) out += fmt::format("{}{:.2f},{:.2f}", out.empty() ? "" : " ", x, y);
  return out;
}
}  // namespace

std::string polyline(const std::vector<std::pair<double, double>>& points, std::string_view attrs) {
  return fmt::format(R"(<polyline points="{}" fill="none" {}/>)", points_attr(points), attrs);
}

std::string polygon(const std::vector<std::pair<double, double>>& points, std::string_view attrs) {
  return fmt::format(R"(<polygon points="{}" {}/>)", points_attr(points), attrs);
}

std::string text(double x, double y, std::string_view content, std::string_view attrs) {
  return fmt::format(R"(<text x="{:.1f}" y="{:.1f}" {}>{}</text>)", x, y, attrs, escape(content));
}

std::string arrow(const Document& doc, double x1, double y1, double x2, double y2, std::string_view attrs) {
  return fmt::format(R"svg(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}" marker-end="url(#{})" {}/>)svg", x1,
                     y1, x2, y2, doc.id("arrowhead"), attrs);
}

}  // namespace snakebot::report::svg
