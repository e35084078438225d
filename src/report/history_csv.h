#pragma once
// A run's history.csv (written by `snakebot evolve`): a header row of column names (generation, best,
// mean, median, ..., seconds), then one row per generation. Fields are split at commas; columns the
// report does not use may hold anything.
#include <string>
#include <vector>

namespace snakebot::report {

struct History {
  std::string path;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;  // as many fields as columns
  std::vector<int> lines;                      // the file's line number of each row, for messages

  bool has(const std::string& column) const;
  // The column as numbers; throws snakebot::UserError "PATH:LINE: ..." for a missing column or a field
  // that is not a finite number.
  std::vector<double> numbers(const std::string& column) const;
};

// Throws snakebot::UserError "PATH[:LINE]: problem" for a missing file, no header, no rows, or a row with
// the wrong number of fields.
History read_history_csv(const std::string& path);

}  // namespace snakebot::report
