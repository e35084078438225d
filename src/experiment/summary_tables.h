#pragma once
// The reader of the tables a section's summary.json holds (experiment/summary.h writes them): cells by column
// name, numbers checked, and a directory's sections read on demand. The paper's verdicts read nothing else.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace snakebot::experiment {

// One table of a section's summary.json, its cells by column name.
class SummaryTable {
 public:
  SummaryTable(const nlohmann::json& table, std::string where);
  std::size_t size() const { return rows_.size(); }
  bool has(const std::string& column) const { return index_.count(column) > 0; }
  // Throws snakebot::UserError naming the file and the column when the table has no such column.
  const std::string& text(std::size_t row, const std::string& column) const;
  // The cell as a number; nullopt for an empty cell or "n/a" (a figure the run does not have). Throws
  // snakebot::UserError naming the file, the row, the column and the text for a cell that is not a number.
  std::optional<double> number(std::size_t row, const std::string& column) const;

 private:
  std::string where_;
  std::map<std::string, std::size_t> index_;
  std::vector<std::vector<std::string>> rows_;
};

// The sections of one paper directory.
class SectionTables {
 public:
  explicit SectionTables(std::string dir) : dir_(std::move(dir)) {}
  // DIR/SECTION/summary.json's table NAME, or nullopt when the section has not finished (no summary.json).
  // Throws snakebot::UserError for a summary.json that is not one.
  std::optional<SummaryTable> table(const std::string& section, const std::string& name) const;

 private:
  std::string dir_;
};

}  // namespace snakebot::experiment
