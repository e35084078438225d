#pragma once
// DIR/summary.md, DIR/summary.csv and DIR/summary.json of an experiment (docs/EXPERIMENTS.md): the figures, each with
// the seed's figure on the same row; tables of the runs behind them (also written as DIR/NAME.csv); the commands that
// reproduce them. Everything is built in memory and written atomically at the end.
#include <string>
#include <vector>

namespace snakebot::experiment {

struct Figure {
  std::string name;  // "best fitness, mean of 10 runs"
  std::string ours;  // "42.17 +- 5.02"
  std::string seed;  // the seed's figure, or "not given"
  std::string note;  // how ours was computed, where it differs
};

struct Table {
  std::string name;  // DIR/NAME.csv
  std::string caption;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;  // as many cells as columns
};

class Summary {
 public:
  explicit Summary(std::string title) : title_(std::move(title)) {}
  void paragraph(std::string text) { paragraphs_.push_back(std::move(text)); }
  void figure(Figure f) { figures_.push_back(std::move(f)); }
  void table(Table t) { tables_.push_back(std::move(t)); }
  void command(std::string c) { commands_.push_back(std::move(c)); }

  std::string markdown() const;
  std::string figures_csv() const;  // figure,ours,seed,note
  // Everything for programs (the paper page, experiment/verdicts.h): {"title", "figures": [{name, ours,
  // seed, note}], "tables": {NAME: {caption, columns, rows}}}.
  std::string json() const;
  // summary.md, summary.csv, summary.json and every table's NAME.csv in `dir`, each atomically.
  void write(const std::string& dir) const;

 private:
  std::string title_;
  std::vector<std::string> paragraphs_, commands_;
  std::vector<Figure> figures_;
  std::vector<Table> tables_;
};

// RFC 4180 quoting where a cell needs it.
std::string csv_cell(const std::string& text);
std::string csv_table(const std::vector<std::string>& columns, const std::vector<std::vector<std::string>>& rows);

// Numbers as the summaries print them.
std::string fixed(double value, int decimals = 2);
struct Stats {
  int n = 0;
  double mean = 0, sd = 0, min = 0, max = 0;  // sd: sample standard deviation (0 for n < 2)
};
Stats stats_of(const std::vector<double>& values);
std::string mean_sd(const Stats& s, int decimals = 2);        // "42.17 +- 5.02"
std::string mean_sd_range(const Stats& s, int decimals = 2);  // "42.17 +- 5.02 (31.00 .. 50.12)"

}  // namespace snakebot::experiment
