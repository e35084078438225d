#include "report/history_csv.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "core/error.h"
#include "core/files.h"
#include "core/parse_number.h"

namespace snakebot::report {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields(1);
  for (char c : line) {
    if (c == ',')
      fields.emplace_back();
    else if (c != '\r')
      fields.back() += c;
  }
  for (std::string& f : fields) {
    const auto first = f.find_first_not_of(' '), last = f.find_last_not_of(' ');
    f = first == std::string::npos ? std::string() : f.substr(first, last - first + 1);
  }
  return fields;
}

}  // namespace

bool History::has(const std::string& column) const {
  return std::find(columns.begin(), columns.end(), column) != columns.end();
}

std::vector<double> History::numbers(const std::string& column) const {
  const auto it = std::find(columns.begin(), columns.end(), column);
  if (it == columns.end()) throw UserError(path + ": no column '" + column + "' in the header");
  const std::size_t c = static_cast<std::size_t>(it - columns.begin());
  std::vector<double> out;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::string& field = rows[r][c];
    const std::optional<double> value = parse_double(field);
    if (!value || !std::isfinite(*value))
      throw UserError(path + ":" + std::to_string(lines[r]) + ": " + column + " is not a number: '" + field + "'");
    out.push_back(*value);
  }
  return out;
}

History read_history_csv(const std::string& path) {
  const std::optional<std::string> text = try_read_file(path);
  if (!text) throw UserError(path + ": cannot read");
  std::istringstream in(*text);
  History h{path, {}, {}, {}};
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \r") == std::string::npos) continue;
    std::vector<std::string> fields = split(line);
    if (h.columns.empty()) {
      h.columns = std::move(fields);
      continue;
    }
    if (fields.size() != h.columns.size())
      throw UserError(path + ":" + std::to_string(number) + ": " + std::to_string(fields.size()) +
                      " fields, the header has " + std::to_string(h.columns.size()));
    h.rows.push_back(std::move(fields));
    h.lines.push_back(number);
  }
  if (h.columns.empty()) throw UserError(path + ": empty (no header row)");
  if (h.rows.empty()) throw UserError(path + ": no generations yet");
  return h;
}

}  // namespace snakebot::report
