#include "experiment/summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numeric>
#include <stdexcept>

#include "core/files.h"

namespace snakebot::experiment {
namespace {

// Markdown table cells cannot hold a raw '|' or a line break.
std::string md_cell(std::string text) {
  std::string out;
  for (char c : text) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  return out;
}

void md_table(std::string& out, const std::vector<std::string>& columns,
              const std::vector<std::vector<std::string>>& rows) {
  out += "|";
  for (const auto& c : columns) out += " " + md_cell(c) + " |";
  out += "\n|";
  for (std::size_t i = 0; i < columns.size(); ++i) out += " --- |";
  out += "\n";
  for (const auto& row : rows) {
    if (row.size() != columns.size()) throw std::logic_error("summary table: a row has the wrong number of cells");
    out += "|";
    for (const auto& c : row) out += " " + md_cell(c) + " |";
    out += "\n";
  }
}

}  // namespace

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string csv_table(const std::vector<std::string>& columns, const std::vector<std::vector<std::string>>& rows) {
  auto line = [](const std::vector<std::string>& cells) {
    std::string out;
    for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + csv_cell(cells[i]);
    return out + "\n";
  };
  std::string out = line(columns);
  for (const auto& row : rows) {
    if (row.size() != columns.size()) throw std::logic_error("csv table: a row has the wrong number of cells");
    out += line(row);
  }
  return out;
}

std::string Summary::markdown() const {
  std::string out = "# " + title_ + "\n\n";
  for (const auto& p : paragraphs_) out += p + "\n\n";
  out += "## Figures\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& f : figures_) rows.push_back({f.name, f.ours, f.seed, f.note});
  md_table(out, {"figure", "ours", "seed", "note"}, rows);
  for (const auto& t : tables_) {
    out += "\n## " + t.caption + "\n\n";
    md_table(out, t.columns, t.rows);
    out += fmt::format("\n(also {}.csv)\n", t.name);
  }
  out += "\n## Reproduce\n\n```\n";
  for (const auto& c : commands_) out += c + "\n";
  out += "```\n";
  return out;
}

std::string Summary::figures_csv() const {
  std::vector<std::vector<std::string>> rows;
  for (const auto& f : figures_) rows.push_back({f.name, f.ours, f.seed, f.note});
  return csv_table({"figure", "ours", "seed", "note"}, rows);
}

std::string Summary::json() const {
  nlohmann::ordered_json j = {
      {"title", title_}, {"figures", nlohmann::json::array()}, {"tables", nlohmann::json::object()}};
  for (const Figure& f : figures_)
    j["figures"].push_back({{"name", f.name}, {"ours", f.ours}, {"seed", f.seed}, {"note", f.note}});
  for (const Table& t : tables_)
    j["tables"][t.name] = {{"caption", t.caption}, {"columns", t.columns}, {"rows", t.rows}};
  return j.dump(1) + "\n";
}

void Summary::write(const std::string& dir) const {
  // built (and checked) before anything is written
  const std::string md = markdown(), csv = figures_csv(), as_json = json();
  for (const auto& t : tables_) write_file_atomically(dir + "/" + t.name + ".csv", csv_table(t.columns, t.rows));
  write_file_atomically(dir + "/summary.csv", csv);
  write_file_atomically(dir + "/summary.json", as_json);
  write_file_atomically(dir + "/summary.md", md);
}

std::string fixed(double value, int decimals) { return fmt::format("{:.{}f}", value, decimals); }

Stats stats_of(const std::vector<double>& values) {
  Stats s;
  s.n = static_cast<int>(values.size());
  if (values.empty()) return s;
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / s.n;
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  if (s.n > 1) {
    double ss = 0;
    for (double v : values) ss += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(ss / (s.n - 1));
  }
  return s;
}

std::string mean_sd(const Stats& s, int decimals) {
  if (s.n == 0) return "n/a";
  return fmt::format("{:.{}f} +- {:.{}f}", s.mean, decimals, s.sd, decimals);
}

std::string mean_sd_range(const Stats& s, int decimals) {
  if (s.n == 0) return "n/a";
  return fmt::format("{} ({:.{}f} .. {:.{}f})", mean_sd(s, decimals), s.min, decimals, s.max, decimals);
}

}  // namespace snakebot::experiment
