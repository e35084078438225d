// Tests for report/gnuplot.cpp: a script run by gnuplot from a temporary file that is removed however the run
// ends, gnuplot's own messages in the error when it fails or cannot start, and gnuplot's string quoting.
#include "report/gnuplot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/files.h"
#include "support/scratch_dir.h"

namespace snakebot::report {
namespace {

namespace fs = std::filesystem;

// The names in `dir`.
std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// The runtime_error `f` throws ("" when none).
std::string failure_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(Gnuplot, QuotingDoublesQuotesAndDropsLineBreaks) {
  EXPECT_EQ(gnuplot_quote("plain"), "'plain'");
  EXPECT_EQ(gnuplot_quote("it's"), "'it''s'");
  EXPECT_EQ(gnuplot_quote("two\nlines\r"), "'twolines'");
  EXPECT_EQ(gnuplot_quote(R"(a "b" \n $c)"), R"('a "b" \n $c')");  // nothing else is special in '...'
  EXPECT_EQ(gnuplot_quote(""), "''");
}

TEST(Gnuplot, AScriptRunsAndItsTemporaryFileIsRemoved) {
  const test::ScratchDir scratch("gnuplot");
  const std::string svg = scratch / "chart.svg";
  run_gnuplot("set terminal svg\nset output " + gnuplot_quote(svg) + "\nset title " + gnuplot_quote("Joe's run") +
                  "\nplot x\nset output\n",
              svg);
  EXPECT_EQ(names_in(scratch.path()), std::vector<std::string>{"chart.svg"});
  const std::string text = read_file(svg);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find(">Joe's run<"), std::string::npos);  // the quote survived the quoting
}

TEST(Gnuplot, AFailingScriptThrowsWithGnuplotsMessageAndLeavesNothing) {
  const test::ScratchDir scratch("gnuplot");
  const std::string error = failure_of([&] { run_gnuplot("plot no_such_function_xyz(x)\n", scratch / "chart.svg"); });
  EXPECT_EQ(error.rfind("gnuplot failed: ", 0), 0u) << error;
  EXPECT_NE(error.find("no_such_function_xyz"), std::string::npos) << error;  // gnuplot's own words
  EXPECT_TRUE(names_in(scratch.path()).empty());
}

TEST(Gnuplot, AMissingGnuplotSaysWhatToInstall) {
  const test::ScratchDir scratch("gnuplot");
  const char* path = std::getenv("PATH");
  const std::optional<std::string> saved = path ? std::optional<std::string>(path) : std::nullopt;
  ::setenv("PATH", scratch.path().c_str(), 1);  // an empty directory: no gnuplot on it
  const std::string error = failure_of([&] { run_gnuplot("plot x\n", scratch / "chart.svg"); });
  if (saved)
    ::setenv("PATH", saved->c_str(), 1);
  else
    ::unsetenv("PATH");
  EXPECT_EQ(error.rfind("cannot run gnuplot (install the Debian package gnuplot-nox): ", 0), 0u) << error;
  EXPECT_TRUE(names_in(scratch.path()).empty());
}

TEST(Gnuplot, AScriptThatCannotBeWrittenIsAnError) {
  const test::ScratchDir scratch("gnuplot");
  const std::string error = failure_of([&] { run_gnuplot("plot x\n", scratch / "missing/chart.svg"); });
  EXPECT_NE(error.find(": cannot write the gnuplot script"), std::string::npos) << error;
}

}  // namespace
}  // namespace snakebot::report
