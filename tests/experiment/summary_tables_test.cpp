// Tests for experiment/summary_tables.cpp, the reader of a section's summary.json tables: cells by column name,
// numbers checked (an empty cell or "n/a" is no number, other text an error naming the place), and a section
// that has not finished read as no table.
#include "experiment/summary_tables.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "core/error.h"
#include "experiment/summary.h"
#include "support/error_of.h"
#include "support/scratch_dir.h"

namespace snakebot::experiment {
namespace {

namespace fs = std::filesystem;

using test::error_of;

SummaryTable runs_table() {
  return SummaryTable(nlohmann::json::parse(R"({"caption": "c", "columns": ["run", "fitness", "note"],
      "rows": [["1", "42.5", "x"], ["2", "", "n/a"], ["3", "n/a", "12abc"], ["4", "-1e-3", " 7"]]})"),
                      "sec/summary.json");
}

TEST(SummaryTables, CellsAreFoundByColumnName) {
  const SummaryTable t = runs_table();
  EXPECT_EQ(t.size(), 4u);
  EXPECT_TRUE(t.has("fitness"));
  EXPECT_FALSE(t.has("Fitness"));
  EXPECT_EQ(t.text(0, "note"), "x");
  EXPECT_EQ(t.text(3, "run"), "4");
  EXPECT_EQ(error_of([&] { t.text(0, "heading"); }), "sec/summary.json: no column heading");
}

TEST(SummaryTables, NumbersAreCheckedAndEmptyOrNaIsNone) {
  const SummaryTable t = runs_table();
  EXPECT_EQ(t.number(0, "fitness"), 42.5);
  EXPECT_EQ(t.number(3, "fitness"), -0.001);
  EXPECT_EQ(t.number(1, "fitness"), std::nullopt);  // empty
  EXPECT_EQ(t.number(2, "fitness"), std::nullopt);  // "n/a"
  EXPECT_EQ(t.number(1, "note"), std::nullopt);
  // Rows are counted from 1 in the message, as a reader of the table counts them.
  EXPECT_EQ(error_of([&] { t.number(2, "note"); }), "sec/summary.json: row 3, column note: not a number: 12abc");
  EXPECT_EQ(error_of([&] { t.number(3, "note"); }), "sec/summary.json: row 4, column note: not a number:  7");
  EXPECT_EQ(error_of([&] { t.number(0, "nope"); }), "sec/summary.json: no column nope");
}

TEST(SummaryTables, ASectionsTablesAreReadFromItsSummaryJson) {
  const test::ScratchDir dir("summary_tables");
  fs::create_directory(dir.path() / "forward");
  Summary summary("Experiment `forward`");
  summary.table({"runs", "The runs.", {"run", "fitness"}, {{"1", "3.25"}, {"2", "n/a"}}});
  summary.table({"other", "Another.", {"a"}, {}});
  summary.write((dir.path() / "forward").string());

  const SectionTables sections(dir.path().string());
  const std::optional<SummaryTable> runs = sections.table("forward", "runs");
  ASSERT_TRUE(runs.has_value());
  EXPECT_EQ(runs->size(), 2u);
  EXPECT_EQ(runs->number(0, "fitness"), 3.25);
  EXPECT_EQ(runs->number(1, "fitness"), std::nullopt);
  EXPECT_EQ(sections.table("forward", "other")->size(), 0u);
  // A section that has not finished has no summary.json: no table, and no error.
  EXPECT_EQ(sections.table("tunnel", "runs"), std::nullopt);
  // A finished section without the table is an error naming the file and the table.
  const std::string path = (dir.path() / "forward/summary.json").string();
  const std::string missing = error_of([&] { sections.table("forward", "verdicts"); });
  EXPECT_EQ(missing.rfind(path + ": not a summary with a table verdicts: ", 0), 0u) << missing;
  // The error of a cell names the file it came from.
  EXPECT_EQ(error_of([&] { runs->text(0, "x"); }), path + ": no column x");
}

TEST(SummaryTables, ASummaryJsonThatIsNotOneIsAnError) {
  const test::ScratchDir dir("summary_tables");
  fs::create_directory(dir.path() / "head");
  const std::string path = (dir.path() / "head/summary.json").string();
  const SectionTables sections(dir.path().string());
  for (const char* text : {"not json", R"({"tables": {"runs": {"columns": ["a"]}}})",
                           R"({"tables": {"runs": {"columns": ["a"], "rows": [[1]]}}})"}) {
    std::ofstream(path) << text;
    const std::string error = error_of([&] { sections.table("head", "runs"); });
    EXPECT_EQ(error.rfind(path + ": not a summary with a table runs: ", 0), 0u) << text << ": " << error;
  }
}

}  // namespace
}  // namespace snakebot::experiment
