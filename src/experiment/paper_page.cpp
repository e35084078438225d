#include "experiment/paper_page.h"

#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/config.h"
#include "core/error.h"
#include "core/files.h"
#include "core/parse_number.h"
#include "experiment/sections.h"
#include "experiment/verdicts.h"
#include "gp/genome_xml.h"
#include "paper_page_html.h"
#include "report/figures.h"
#include "report/html.h"
#include "report/record_trial.h"

namespace fs = std::filesystem;

namespace snakebot::experiment {
namespace {

namespace html = report::html;

std::optional<nlohmann::json> read_summary(const std::string& dir, const std::string& section) {
  const std::string path = fmt::format("{}/{}/summary.json", dir, section);
  const std::optional<std::string> text = try_read_file(path);
  if (!text) return std::nullopt;
  try {
    return nlohmann::json::parse(*text);
  } catch (const nlohmann::json::exception& e) {
    throw UserError(fmt::format("{}: not JSON: {}", path, e.what()));
  }
}

std::string badge(Outcome o) {
  const char* cls = o == Outcome::Reproduced     ? "ok"
                    : o == Outcome::Partly       ? "partly"
                    : o == Outcome::Not          ? "bad"
                    : o == Outcome::Inconclusive ? "partly"
                                                 : "pending";
  return fmt::format("<span class=\"badge {}\">{}</span>", cls, outcome_name(o));
}

std::string verdict_table(const std::vector<Verdict>& verdicts) {
  std::string rows;
  for (const Verdict& v : verdicts) {
    rows += fmt::format(
        "<tr class=\"verdict\" data-outcome=\"{}\" data-test=\"{}\"><td>{}</td><td>{}</td><td>{}</td><td "
        "class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td>{}<br><span "
        "class=\"hint\">{}</span></td></tr>\n",
        outcome_name(v.outcome), test_name(v.test), html::escape(v.section), html::escape(v.claim), test_name(v.test),
        html::escape(v.ours.empty() ? "—" : v.ours), v.n > 0 ? fmt::format("{}", v.n) : "—",
        v.interval ? html::escape(v.interval_text()) : "—", badge(v.outcome), html::escape(v.rule));
  }
  if (rows.empty()) return "";
  return "<table class=\"facts verdicts\">\n<tr><th>section</th><th>the seed</th><th>test</th><th>ours</th><th>n</th>"
         "<th>95 % interval</th><th>verdict (its rule)</th></tr>\n" +
         rows + "</table>\n";
}

std::string figures_table(const nlohmann::json& summary) {
  std::string rows;
  for (const auto& f : summary.at("figures"))
    rows += fmt::format("<tr><th>{}</th><td class=\"num\">{}</td><td>{}</td><td class=\"hint\">{}</td></tr>\n",
                        html::escape(f.at("name").get<std::string>()), html::escape(f.at("ours").get<std::string>()),
                        html::escape(f.at("seed").get<std::string>()), html::escape(f.at("note").get<std::string>()));
  return "<table class=\"facts figures-table\">\n<tr><th>figure</th><th>ours</th><th>the "
         "seed</th><th>note</th></tr>\n" +
         rows + "</table>\n";
}

// An inline SVG with every id it defines and references prefixed, so that several figures of one kind
// (and gnuplot's fixed ids) can share the page.
std::string unique_svg(const std::string& svg, const std::string& prefix) {
  std::string out = html::inline_svg(svg);
  for (const std::string from : {" id=\"", " id='", "url(#", "href=\"#", "href='#"}) {
    const std::string to = from + prefix + "-";
    for (std::size_t at = out.find(from); at != std::string::npos; at = out.find(from, at + to.size()))
      out.replace(at, from.size(), to);
  }
  return out;
}

std::string figure(const std::string& id, const std::string& svg, const std::string& caption) {
  return fmt::format("<figure id=\"{}\">\n{}<figcaption>{}</figcaption>\n</figure>\n", id, svg, html::escape(caption));
}

// The index of a summary table's column `name`, if it has one.
std::optional<std::size_t> column_index(const nlohmann::json& columns, const char* name) {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  return std::nullopt;
}

// The run of the section's runs table with the highest best fitness: DIR/NAME/<its run column>. A best
// fitness that is not a number is a UserError naming the file, the row and the text.
std::optional<std::string> best_run(const std::string& dir, const Section& s, const nlohmann::json& summary) {
  const auto& tables = summary.at("tables");
  if (!tables.contains("runs")) return std::nullopt;
  const auto& columns = tables["runs"].at("columns");
  const auto run_col = column_index(columns, "run"), best_col = column_index(columns, "best_fitness");
  if (!run_col || !best_col) return std::nullopt;
  std::optional<std::string> run;
  double best = -1;
  std::size_t number = 0;
  for (const auto& row : tables["runs"].at("rows")) {
    ++number;
    const std::string text = row.at(*best_col).get<std::string>();
    const std::optional<double> f = parse_double(text);
    if (!f)
      throw UserError(fmt::format("{}/{}/summary.json: table runs, row {}, column best_fitness: not a number: {}", dir,
                                  s.name, number, text));
    if (*f > best) best = *f, run = fmt::format("{}/{}/{}", dir, s.name, row.at(*run_col).get<std::string>());
  }
  return run;
}

std::string best_gait_block(const std::string& dir, const Section& s, const nlohmann::json& summary) {
  if (s.gait_figures.empty()) return "";
  const std::optional<std::string> run = best_run(dir, s, summary);
  if (!run || !fs::exists(*run + "/best.xml")) return "";
  const Config config = load_recorded_config(*run + "/config.toml");
  const report::Recording recording =
      report::record_trial(config, gp::read_genome_file(*run + "/best.xml"), *run + "/best.xml");
  std::string figures;
  for (const report::Figure& f : report::gait_figures(recording)) {
    if (std::find(s.gait_figures.begin(), s.gait_figures.end(), f.name) == s.gait_figures.end()) continue;
    figures += figure(fmt::format("figure-{}-{}", s.name, f.name), unique_svg(f.svg, s.name), f.caption);
  }
  const std::string relative = fs::relative(*run, dir).generic_string();
  return fmt::format(
      "<h3>The best gait: {}</h3>\n<p><a class=\"replay\" href=\"{}/replay/report.html\">Open its 3D replay</a> · "
      "<a href=\"{}/best.xml\">best.xml</a> · <a href=\"{}/report.html\">its run's report</a></p>\n"
      // A campaign kept in git has neither page (bulky, rebuilt from the run's files), so say how to get them.
      "<p class=\"note\">A campaign kept in git has no replays or run reports: <code>snakebot report {}</code> "
      "writes both (as does the paper command, run again with the same --out).</p>\n"
      "<div class=\"figures\">\n{}</div>\n",
      html::escape(relative), html::escape(relative), html::escape(relative), html::escape(relative),
      html::escape(*run), figures);
}

// The fittest sidewinding gait in each of the section's worlds (world seed 1, as the robustness section's
// first), from above with the obstacles at the end of the trial: the seed's Figs. 8-11.
std::string world_figures_block(const std::string& dir, const Section& s) {
  if (s.world_figures.empty()) return "";
  const std::optional<nlohmann::json> sidewinding = read_summary(dir, "sidewinding");
  if (!sidewinding) return "";
  const Section& side = *std::find_if(paper_sections().begin(), paper_sections().end(),
                                      [](const Section& x) { return x.name == "sidewinding"; });
  const std::optional<std::string> run = best_run(dir, side, *sidewinding);
  if (!run || !fs::exists(*run + "/best.xml")) return "";
  const gp::Genome genome = gp::read_genome_file(*run + "/best.xml");
  std::string figures;
  for (const WorldKind world : s.world_figures) {
    Config config = load_recorded_config(*run + "/config.toml");
    config.world.name = world;
    config.world.seed = 1;
    const report::Recording recording = report::record_trial(config, genome, *run + "/best.xml");
    figures += figure(fmt::format("figure-{}-{}", s.name, world),
                      unique_svg(report::top_view_svg(recording), fmt::format("{}-{}", s.name, world)),
                      fmt::format("The fittest sidewinding gait in {} (world seed 1), from above, the obstacles "
                                  "where the trial left them (the seed's Figs. 8-11)",
                                  world));
  }
  const std::string relative = fs::relative(*run, dir).generic_string();
  return fmt::format(
      "<h3>The worlds, with the fittest sidewinding gait in them: {}</h3>\n<div class=\"figures\">\n{}</div>\n",
      html::escape(relative), figures);
}

// Every run's best gait's ground tracks, small, captioned with its measured class (the runs table's gait_class
// and track_angle_deg): whether the headline's gaits leave the seed's "series of diagonal lines" (Fig. 4b).
std::string tracks_block(const std::string& dir, const Section& s, const nlohmann::json& summary) {
  if (!s.tracks_per_run || !summary.at("tables").contains("runs")) return "";
  const auto& table = summary.at("tables").at("runs");
  const auto& columns = table.at("columns");
  const auto run_col = column_index(columns, "run"), class_col = column_index(columns, "gait_class"),
             angle_col = column_index(columns, "track_angle_deg");
  if (!run_col) return "";
  std::string figures;
  for (const auto& row : table.at("rows")) {
    const std::string run_name = row.at(*run_col).get<std::string>();
    const std::string run = fmt::format("{}/{}/{}", dir, s.name, run_name);
    if (!fs::exists(run + "/best.xml")) continue;
    const Config config = load_recorded_config(run + "/config.toml");
    const report::Recording recording =
        report::record_trial(config, gp::read_genome_file(run + "/best.xml"), run + "/best.xml");
    const std::string id = fmt::format("{}-tracks-{}", s.name, fs::path(run_name).filename().string());
    std::string caption = run_name;
    if (class_col) caption += ": " + row.at(*class_col).get<std::string>();
    if (angle_col) caption += fmt::format(", tracks at {} deg to the travel", row.at(*angle_col).get<std::string>());
    figures += figure("figure-" + id, unique_svg(report::ground_contacts_svg(recording), id), caption);
  }
  return "<h3>The ground tracks of every run's best gait (the seed's Fig. 4b)</h3>\n<div class=\"figures small\">\n" +
         figures + "</div>\n";
}

std::string section_html(const std::string& dir, const Section& s, const std::vector<Verdict>& verdicts) {
  std::string body =
      fmt::format("<section id=\"section-{}\" class=\"paper-section\">\n<h2>{}</h2>\n<p class=\"claim\">{}</p>\n",
                  s.name, html::escape(s.heading), html::escape(s.claim));
  std::vector<Verdict> mine;  // the rows its files give
  for (const Verdict& v : verdicts)
    if (v.source == s.name) mine.push_back(v);
  body += verdict_table(mine);
  const std::optional<nlohmann::json> summary = read_summary(dir, s.name);
  if (!summary) {
    body +=
        "<p class=\"pending\">Not run yet: <code>snakebot experiment paper</code> with the same --out runs (or "
        "continues) it.</p>\n</section>\n";
    return body;
  }
  try {
    body += figures_table(*summary);
  } catch (const nlohmann::json::exception& e) {
    throw UserError(fmt::format("{}/{}/summary.json: not a summary: {}", dir, s.name, e.what()));
  }
  if (!s.plot.empty()) {
    const std::optional<std::string> svg = try_read_file(fmt::format("{}/{}/{}", dir, s.name, s.plot));
    if (svg)
      body += "<div class=\"figures\">\n" +
              figure(fmt::format("figure-{}-plot", s.name), unique_svg(*svg, fmt::format("{}-plot", s.name)),
                     s.plot_figure.empty() ? fmt::format("{}/{} (no such plot in the seed)", s.name, s.plot)
                                           : fmt::format("{}/{} (the seed's Fig. {})", s.name, s.plot, s.plot_figure)) +
              "</div>\n";
  }
  try {
    body += world_figures_block(dir, s);
    body += best_gait_block(dir, s, *summary);
    body += tracks_block(dir, s, *summary);
  } catch (const nlohmann::json::exception& e) {
    throw UserError(fmt::format("{}/{}/summary.json: not a summary with a runs table: {}", dir, s.name, e.what()));
  }
  body += fmt::format(
      "<p class=\"hint\">All of this section: <a href=\"{0}/summary.md\">{0}/summary.md</a>.</p>\n</section>\n",
      s.name);
  return body;
}

}  // namespace

static std::string answer_items(const std::vector<Verdict>& verdicts) {
  std::string items;
  for (const std::string& line : paper_answer(verdicts)) items += "<li>" + html::escape(line) + "</li>\n";
  return items;
}

std::string paper_page_html(const std::string& dir) {
  const std::vector<Verdict> verdicts = paper_verdicts(dir);
  int done = 0;
  for (const Section& s : paper_sections()) done += fs::exists(fmt::format("{}/{}/summary.json", dir, s.name));
  std::string sections =
      "<section id=\"answer\">\n<h2>The answer</h2>\n<ul class=\"answer\">\n" + answer_items(verdicts) +
      "</ul>\n</section>\n"
      "<section id=\"verdicts\">\n<h2>The seed's claims, and ours</h2>\n"
      "<p>Each claim of the seed's Section 3 with our figure, its n, its 95 % interval (exact binomial for a "
      "count, bootstrap over runs otherwise) and a plain verdict. Where our test differs from the seed's, both "
      "have a row: \"the seed's\" takes its words literally, \"ours\" is stricter or quantified. The thresholds "
      "are ours (the seed states its claims in words or single numbers); a verdict is the grade both ends of "
      "the interval get, or \"inconclusive\" when they get two; docs/EXPERIMENTS.md \"Verdicts\" states the "
      "rules and docs/MODEL.md every place where our model departs from the seed's.</p>\n" +
      verdict_table(verdicts) + "</section>\n";
  for (const Section& s : paper_sections()) sections += section_html(dir, s, verdicts);
  std::string page = embedded::paper_page_html;
  std::string subtitle = fmt::format("{} of {} sections finished", done, paper_sections().size());
  if (const auto config = try_read_file(dir + "/sidewinding/runs/run_01/config.toml")) {
    const Config c = config_from_toml(*config, dir + "/sidewinding/runs/run_01/config.toml");
    subtitle += fmt::format(" · population {}, generations 0–{}, {} physics sub-steps", c.gp.population,
                            c.gp.generations, c.physics.substeps);
  }
  html::fill(page, "<!--@SNAKEBOT_SUBTITLE@-->", html::escape(subtitle));
  html::fill(page, "<!--@SNAKEBOT_SECTIONS@-->", sections);
  return page;
}

void write_paper_page(const std::string& dir) { write_file_atomically(dir + "/paper.html", paper_page_html(dir)); }

}  // namespace snakebot::experiment
