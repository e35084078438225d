#include "report/run_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include "core/config.h"
#include "core/dir_lock.h"
#include "core/error.h"
#include "core/files.h"
#include "core/parse_number.h"
#include "gp/genome_xml.h"
#include "report/convergence.h"
#include "report/figures.h"
#include "report/history_csv.h"
#include "report/html.h"
#include "report/record_trial.h"
#include "report/replay_directory.h"
#include "run_page_html.h"
#include "tasks/task.h"

namespace snakebot::report {
namespace {

namespace fs = std::filesystem;

// Written just before by write_convergence_svg; an empty figure rather than no page if it is gone.
std::string read_svg(const fs::path& path) { return try_read_file(path.string()).value_or(""); }

std::string figure(const std::string& id, const std::string& svg, const std::string& caption) {
  return fmt::format("<figure id=\"{}\">\n{}<figcaption>{}</figcaption>\n</figure>\n", id, html::inline_svg(svg),
                     html::escape(caption));
}

// A history.csv cell as the rest of the page shows such a number: fitness with 2 decimals (as the best
// result's table), headings with 1, sizes and seconds with 1; counts as written. The file keeps every
// digit (17 significant for a double) for the programs that read it; a reader needs these.
std::string shown_cell(const std::string& column, const std::string& text) {
  const std::optional<double> value = parse_double(text);
  if (!value || !std::isfinite(*value) || text.find_first_of(".eE") == std::string::npos) return text;
  static const std::map<std::string, int> kDecimals = {
      {"best", 2}, {"mean", 2}, {"median", 2}, {"worst", 2}, {"mean_size", 1}, {"best_heading_deg", 1}, {"seconds", 1}};
  const auto it = kDecimals.find(column);
  return it != kDecimals.end() ? fmt::format("{:.{}f}", *value, it->second) : fmt::format("{:.4g}", *value);
}

// The last generation's row, every column.
std::string last_generation_table(const History& h) {
  std::string rows;
  for (std::size_t c = 0; c < h.columns.size(); ++c)
    rows += fmt::format("<tr><th>{}</th><td class=\"num\">{}</td></tr>\n", html::escape(h.columns[c]),
                        html::escape(shown_cell(h.columns[c], h.rows.back()[c])));
  return "<table class=\"facts\" id=\"last-generation\">\n<caption>The last generation (history.csv)</caption>\n" +
         rows + "</table>\n";
}

std::string result_table(const nlohmann::ordered_json& result, const std::string& fitness_scope) {
  const auto number = [&](const char* key, int decimals) {
    return result.contains(key) ? fmt::format("{:.{}f}", result[key].get<double>(), decimals) : std::string("?");
  };
  const bool valid = result.value("valid", false);
  const std::vector<std::string> flags = result.value("flags", std::vector<std::string>{});
  return fmt::format(
      "<table class=\"facts\" id=\"best-result\">\n"
      "<tr><th>fitness</th><td class=\"num\">{}</td><td class=\"hint\">100 = 2 body lengths per trial; {}</td></tr>\n"
      "<tr><th>velocity</th><td class=\"num\">{}</td><td class=\"hint\">units/s of the centre of mass, the whole "
      "trial</td></tr>\n"
      "<tr><th>heading</th><td class=\"num\">{}</td><td class=\"hint\">degrees to the initial axis; 90 = "
      "sidewinding</td></tr>\n"
      "<tr><th>valid</th><td><span class=\"badge {}\">{}</span></td><td class=\"hint\">{}</td></tr>\n"
      "</table>\n",
      number("fitness", 2), html::escape(fitness_scope), number("velocity", 3), number("heading_deg", 1),
      valid ? "ok" : "bad", valid ? "valid" : "invalid",
      html::escape(flags.empty() ? "" : fmt::format("{}", fmt::join(flags, ", "))));
}

}  // namespace

void write_run_report(const std::string& run_dir) {
  const fs::path dir(run_dir);
  if (!fs::is_directory(dir)) throw UserError(run_dir + ": not a run directory");
  const DirLock lock(run_dir);  // `report` rewrites the run's files: one writer at a time (shared by evolve's own)
  const std::string history_path = (dir / "history.csv").string(), best_path = (dir / "best.xml").string(),
                    config_path = (dir / "config.toml").string();
  for (const std::string& p : {history_path, best_path, config_path})
    if (!fs::exists(p)) throw UserError(p + ": missing (a run directory holds history.csv, best.xml, config.toml)");

  const History history = read_history_csv(history_path);
  const std::vector<double> best = history.numbers("best"), generation = history.numbers("generation");
  const Config config = load_recorded_config(config_path);
  const gp::Genome genome = gp::read_genome_file(best_path);

  const Recording recording = record_trial(config, genome, best_path);
  write_replay(recording, (dir / "replay").string());
  fs::path named = fs::absolute(dir).lexically_normal();
  if (!named.has_filename()) named = named.parent_path();  // "RUN_DIR/" (as a shell completes it) names RUN_DIR
  const std::string run_name = named.filename().string();
  write_convergence_svg({history_path}, (dir / "convergence.svg").string(),
                        {fmt::format("Fitness convergence: {}", run_name), {run_name}});

  std::string page = embedded::run_page_html;
  html::fill(page, "<!--@SNAKEBOT_TITLE@-->", html::escape("Snakebot run: " + run_name));
  html::fill(page, "<!--@SNAKEBOT_SUBTITLE@-->",
             html::escape(fmt::format("generations {}–{} · best fitness {:.2f}", generation.front(), generation.back(),
                                      *std::max_element(best.begin(), best.end()))));
  html::fill(
      page, "<!--@SNAKEBOT_CONVERGENCE@-->",
      figure("figure-convergence", read_svg(dir / "convergence.svg"), "Best fitness per generation (seed Fig. 3a).") +
          last_generation_table(history));
  html::fill(page, "<!--@SNAKEBOT_BEST@-->",
             result_table(recording.result, tasks::fitness_scope(config)) + "<div class=\"figures\">\n" +
                 figure("figure-top_view", top_view_svg(recording), "The best gait from above (seed Fig. 3b/c).") +
                 "</div>\n");
  write_file_atomically((dir / "report.html").string(), page);
}

}  // namespace snakebot::report
