#pragma once
// A small SVG vocabulary for the figures: a world-to-pixel mapping with equal scale on both axes (so that
// circles stay circles and distances compare), axes ticked in body diameters, and element text.
// Figures are plain SVG 1.1 text; the page inlines them, so every id is prefixed with the figure's name.
#include <string>
#include <string_view>
#include <vector>

namespace snakebot::report::svg {

std::string escape(std::string_view text);

// A rectangle of a world plane, grown point by point.
struct Bounds {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty = true;
  void add(double x, double y);
  void pad(double margin);
  // Grows the shorter sides around the centre so that the rectangle is at least w by h.
  void at_least(double w, double h);
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
};

// Maps `world` onto the drawing with its top-left corner at (left, top) pixels, y up.
class PlotArea {
 public:
  PlotArea(const Bounds& world, double left, double top, double px_per_unit);
  double x(double u) const { return left_ + (u - world_.x0) * scale_; }
  double y(double v) const { return top_ + (world_.y1 - v) * scale_; }
  double length(double d) const { return d * scale_; }
  double left() const { return left_; }
  double top() const { return top_; }
  double width() const { return world_.width() * scale_; }
  double height() const { return world_.height() * scale_; }
  const Bounds& world() const { return world_; }

 private:
  Bounds world_;
  double left_, top_, scale_;
};

// Largest px_per_unit that fits every bounds in a max_w x max_h pixel box (one scale for all panels).
double fit_scale(const std::vector<Bounds>& panels, double max_w, double max_h);

// Ticks of an axis in body diameters, counted from `origin` (world units).
struct Axis {
  std::string label;
  double origin = 0;
};

class Document {
 public:
  // `id` prefixes every id in the document (several figures share one HTML page).
  Document(std::string id, double width, double height);

  std::string id(std::string_view local) const { return id_ + "-" + std::string(local); }
  void add(std::string element);
  // Title (bold) and one line under it.
  void title(std::string_view heading, std::string_view subheading);
  // Frame, faint grid and ticks every few diameters for both axes of `area`.
  void axes(const PlotArea& area, const Axis& x, const Axis& y, double diameter);
  // Defines the arrowhead used by arrow() (once per document).
  void define_arrowhead(std::string_view colour);
  std::string text() const;  // the <svg> element, without an XML declaration

 private:
  std::string id_;
  double width_, height_;
  std::string defs_, body_;
};

// Element text. `attrs` is inserted verbatim (e.g. R"(class="snapshot" fill="#fff")").
std::string circle(double cx, double cy, double r, std::string_view attrs);
std::string line(double x1, double y1, double x2, double y2, std::string_view attrs);
std::string polyline(const std::vector<std::pair<double, double>>& points, std::string_view attrs);
std::string polygon(const std::vector<std::pair<double, double>>& points, std::string_view attrs);
std::string text(double x, double y, std::string_view content, std::string_view attrs);
// A line ending in the document's arrowhead (Document::define_arrowhead).
std::string arrow(const Document& doc, double x1, double y1, double x2, double y2, std::string_view attrs);

// Tick spacing in diameters for a span of `span_diameters`: 1, 2 or 5 times a power of ten, giving
// about 4 to 10 ticks.
double tick_step(double span_diameters);

}  // namespace snakebot::report::svg
