#pragma once
// What the gait figures share: which frames to draw, the direction of travel, titles, the page
// layout around one plot area, and drawing the body and the obstacles in a projection.
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "report/figures.h"
#include "report/svg.h"

namespace snakebot::report::parts {

// Pixel margins around a plot area (room for the title, the tick labels and the axis labels).
inline constexpr double kLeft = 60, kTop = 52, kRight = 18, kBottom = 48;
inline constexpr double kMaxPlotWidth = 600, kMaxPlotHeight = 460;
inline constexpr double kMinWidth = 560;  // so that titles and legends fit beside a narrow plot
inline constexpr double kLegendLine = 16;

// A world point seen in a figure's plane: (horizontal, vertical) in world units.
using Project = std::function<std::pair<double, double>(const sim::Vec3&)>;

// Frames whose step is a multiple of `every`, plus the last frame (the end pose) for snapshots.
std::vector<std::size_t> frames_every(const Recording& r, int every, bool with_last);

// Unit horizontal vector from the first to the last centre of mass; none when the body moved less than
// one diameter (a posture rather than a gait).
std::optional<sim::Vec3> travel_direction(const Recording& r);

// "NAME: WHAT" and "fitness 42.25 · heading 69.7° · valid" for figure titles.
std::string figure_title(const Recording& r, const std::string& what);
std::string result_line(const Recording& r);

// Opacity of snapshot k of n: the start pose faint, the end pose solid.
double snapshot_opacity(std::size_t k, std::size_t n);

// The document around one plot area of `bounds`: axes in diameters, and the legend lines under the plot.
struct Sheet {
  svg::Document doc;
  svg::PlotArea area;
};
Sheet make_sheet(const std::string& id, const svg::Bounds& bounds, const svg::Axis& x, const svg::Axis& y,
                 double diameter, const std::vector<std::string>& legend);
// Legend lines starting at pixel height `top`.
void draw_legend(svg::Document& doc, double top, const std::vector<std::string>& lines);

// Every segment of frame `index` as a circle of the body's radius, farthest first along `depth`
// (a world direction pointing away from the viewer), in a group of class `cls`.
void draw_body(Sheet& sheet, const Recording& r, std::size_t index, const Project& project, const sim::Vec3& depth,
               double opacity, const std::string& cls);

// Outlines of the obstacles (static boxes, and moving boxes at frame `index`) in the projection:
// the convex hull of each box's projected corners.
void draw_obstacles(Sheet& sheet, const Recording& r, std::size_t index, const Project& project);
// Adds the projected corners of every obstacle to `bounds` (so that figures show them).
void add_obstacles(svg::Bounds& bounds, const Recording& r, std::size_t index, const Project& project);

}  // namespace snakebot::report::parts
