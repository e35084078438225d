#include "experiment/summary_tables.h"

#include <fmt/format.h>

#include "core/error.h"
#include "core/files.h"
#include "core/parse_number.h"

namespace snakebot::experiment {

SummaryTable::SummaryTable(const nlohmann::json& table, std::string where) : where_(std::move(where)) {
  const auto& columns = table.at("columns");
  for (std::size_t i = 0; i < columns.size(); ++i) index_[columns[i].get<std::string>()] = i;
  for (const auto& row : table.at("rows")) rows_.push_back(row.get<std::vector<std::string>>());
}

const std::string& SummaryTable::text(std::size_t row, const std::string& column) const {
  const auto it = index_.find(column);
  if (it == index_.end()) throw UserError(fmt::format("{}: no column {}", where_, column));
  return rows_.at(row).at(it->second);
}

std::optional<double> SummaryTable::number(std::size_t row, const std::string& column) const {
  const std::string& t = text(row, column);
  if (t.empty() || t == "n/a") return std::nullopt;
  const std::optional<double> value = parse_double(t);
  if (!value) throw UserError(fmt::format("{}: row {}, column {}: not a number: {}", where_, row + 1, column, t));
  return value;
}

std::optional<SummaryTable> SectionTables::table(const std::string& section, const std::string& name) const {
  const std::string path = fmt::format("{}/{}/summary.json", dir_, section);
  const std::optional<std::string> text = try_read_file(path);
  if (!text) return std::nullopt;
  try {
    return SummaryTable(nlohmann::json::parse(*text).at("tables").at(name), path);
  } catch (const nlohmann::json::exception& e) {
    throw UserError(fmt::format("{}: not a summary with a table {}: {}", path, name, e.what()));
  }
}

}  // namespace snakebot::experiment
