// Tests for report/convergence.cpp: the convergence chart (gnuplot) overlays one line per run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "report/convergence.h"
#include "report/history_csv.h"
#include "support/fixtures.h"
#include "support/run_cli.h"
#include "support/scratch_dir.h"
#include "support/svg.h"

namespace snakebot::report {
namespace {

namespace fs = std::filesystem;
using test::kHistory;
using test::ScratchDir;

int count(const std::string& text, const std::string& needle) {
  int n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

TEST(ReportConvergence, OneLinePerRunWithItsLabel) {
  ScratchDir dir("convergence");
  std::vector<std::string> paths;
  for (const char* run : {"run_1", "run_2", "run_3"}) {
    fs::create_directories(dir.path() / run);
    std::ofstream(dir.path() / run / "history.csv") << kHistory;
    paths.push_back((dir.path() / run / "history.csv").string());
  }
  write_convergence_svg(paths, dir / "all.svg", {"Ten runs & more", {}});
  ASSERT_TRUE(test::xmllint_ok(dir / "all.svg"));
  const std::string svg = test::slurp(dir.path() / "all.svg");
  EXPECT_EQ(count(svg, "id=\"gnuplot_plot_"), 3);  // gnuplot groups each plotted line
  for (const char* run : {"run_1", "run_2", "run_3"}) EXPECT_NE(svg.find(run), std::string::npos) << run;
  EXPECT_NE(svg.find("Ten runs &amp; more"), std::string::npos);
  for (const auto& e : fs::directory_iterator(dir.path()))  // no script or temporary svg left behind
    EXPECT_TRUE(e.is_directory() || e.path().filename() == "all.svg") << e.path();

  write_convergence_svg({paths[0]}, dir / "one.svg", {"One", {"it's mine"}});
  const std::string one = test::slurp(dir.path() / "one.svg");
  EXPECT_EQ(count(one, "id=\"gnuplot_plot_"), 1);
  EXPECT_NE(one.find("it's mine"), std::string::npos);
  EXPECT_THROW(write_convergence_svg({}, dir / "none.svg"), UserError);
}

}  // namespace
}  // namespace snakebot::report
