#include "report/convergence.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "core/error.h"
#include "core/files.h"
#include "report/gnuplot.h"
#include "report/history_csv.h"
#include "report/svg.h"

namespace snakebot::report {
namespace {

std::string default_label(const std::string& history_path) {
  const std::filesystem::path dir = std::filesystem::path(history_path).parent_path();
  const std::string name = std::filesystem::absolute(dir).lexically_normal().filename().string();
  return name.empty() ? history_path : name;
}

}  // namespace

void write_convergence_svg(const std::vector<std::string>& history_csv_paths, const std::string& out_svg,
                           const ConvergenceOptions& options) {
  if (history_csv_paths.empty()) throw UserError(out_svg + ": no run histories to plot");
  if (!options.labels.empty() && options.labels.size() != history_csv_paths.size())
    throw std::invalid_argument("write_convergence_svg: one label per history");

  // The data go into the script as gnuplot datablocks, so no data files are needed.
  std::string data, plots;
  double last_generation = 0;
  for (std::size_t i = 0; i < history_csv_paths.size(); ++i) {
    const History h = read_history_csv(history_csv_paths[i]);
    const std::vector<double> generation = h.numbers("generation"), best = h.numbers("best");
    data += fmt::format("$run{} << EOD\n", i);
    for (std::size_t k = 0; k < best.size(); ++k) {
      data += fmt::format("{} {}\n", generation[k], best[k]);
      last_generation = std::max(last_generation, generation[k]);
    }
    data += "EOD\n";
    const std::string label = options.labels.empty() ? default_label(history_csv_paths[i]) : options.labels[i];
    plots += fmt::format("{}$run{} using 1:2 with linespoints pointtype 7 pointsize 0.5 linewidth 1.5 title {}",
                         i ? ", " : "", i, gnuplot_quote(label));
  }
  // gnuplot writes a file of its own, core's temporary beside out_svg, put in place once gnuplot succeeded.
  TemporaryFile svg(out_svg, ".svg");
  const std::string script = fmt::format(
      "set terminal svg size 720,440 noenhanced font 'Helvetica,12' background rgb 'white'\n"
      "set output {}\n"
      "set title {}\n"
      "set xlabel 'generation'\n"
      "set ylabel 'best fitness (100 = 2 body lengths per trial)'\n"
      "set key {}\n"
      "set grid lc rgb '#dddddd'\n"
      "set yrange [0:*]\n"
      "set xrange [0:{}]\n"
      "set xtics 0, {}\n"  // generations are whole numbers: whole ticks
      "{}plot {}\n",
      gnuplot_quote(svg.path()), gnuplot_quote(options.title),
      // A few curves leave room for their legend inside; many would hide under it.
      history_csv_paths.size() > 4 ? "outside right top" : "bottom right", std::max(1.0, last_generation),
      std::max(1.0, svg::tick_step(last_generation)), data, plots);
  run_gnuplot(script, out_svg);
  if (!std::filesystem::exists(svg.path())) throw UserError(out_svg + ": gnuplot wrote nothing");
  svg.put_in_place();
}

}  // namespace snakebot::report
