// Tests for report/history_csv.cpp: history.csv is read by column name, and a bad line is named.
#include "report/history_csv.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "support/fixtures.h"
#include "support/scratch_dir.h"

namespace snakebot::report {
namespace {

using test::kHistory;
using test::ScratchDir;

TEST(ReportHistory, ReadsColumnsByNameAndNamesTheBadLine) {
  ScratchDir dir("history");
  std::ofstream(dir / "history.csv") << kHistory;
  const History h = read_history_csv(dir / "history.csv");
  EXPECT_EQ(h.numbers("generation"), (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(h.numbers("best"), (std::vector<double>{12.5, 20.25, 31}));
  EXPECT_EQ(h.rows.back().back(), "(H 2) (V 0)");
  EXPECT_THROW(h.numbers("nope"), UserError);

  std::ofstream(dir / "bad.csv") << "generation,best\n0,1\n1,x\n";
  try {
    read_history_csv(dir / "bad.csv").numbers("best");
    ADD_FAILURE() << "accepted a non-number";
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()), dir / "bad.csv" + ":3: best is not a number: 'x'");
  }
  std::ofstream(dir / "short.csv") << "generation,best\n0\n";
  EXPECT_THROW(read_history_csv(dir / "short.csv"), UserError);
  std::ofstream(dir / "empty.csv") << "generation,best\n";
  EXPECT_THROW(read_history_csv(dir / "empty.csv"), UserError);
}

}  // namespace
}  // namespace snakebot::report
