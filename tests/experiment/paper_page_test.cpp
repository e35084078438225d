// Tests for experiment/paper_page.cpp: the page of a campaign from its summaries, and the error of a summary's
// number that is not one.
#include "experiment/paper_page.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/error.h"
#include "experiment/summary.h"
#include "support/scratch_dir.h"

namespace snakebot {
namespace {

namespace fs = std::filesystem;

// A section's summary.json holding one table, written for the verdicts to read.
void write_section(const fs::path& dir, const std::string& section, experiment::Table t) {
  experiment::Summary s(section);
  s.table(std::move(t));
  fs::create_directories(dir / section);
  s.write((dir / section).string());
}

// A summary's number that is not one (here "12abc", which std::stod read as 12) is one line naming the file,
// the row, the column and the text, in the verdicts and on the page alike.
TEST(PaperPage, ANumberThatIsNotOneIsOneLineNamingItsCell) {
  const test::ScratchDir dir("paper_bad_number");
  const auto write = [&](const std::string& section, experiment::Table t) { write_section(dir.path(), section, t); };
  const auto message = [&] {
    try {
      experiment::paper_page_html(dir.path().string());
    } catch (const UserError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // The head's best fitness is read by the page only (its verdict reads the elevation).
  write("head", {"runs", "", {"run", "best_fitness", "head_elevation_diameters"}, {{"runs/run_01", "12abc", "2.0"}}});
  EXPECT_EQ(message(), (dir.path() / "head").string() +
                           "/summary.json: table runs, row 1, column best_fitness: not a number: 12abc");
  // A magnitude beyond double (std::stod throws std::out_of_range for it).
  write("sidewinding", {"runs",
                        "",
                        {"run", "best_fitness", "sidewinding", "joint_spread_rad", "fitness_fine_step"},
                        {{"runs/run_01", "1e999", "yes", "0.4", "70"}}});
  EXPECT_EQ(message(),
            (dir.path() / "sidewinding").string() + "/summary.json: row 1, column best_fitness: not a number: 1e999");
}

}  // namespace
}  // namespace snakebot
