// Tests for cli/cmd_validate.cpp.
// `snakebot validate`: exit status 0 and a summary for valid genomes; status 2 and exactly one stderr line
// naming the file for the first invalid one.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "support/run_cli.h"

namespace {

const std::string kFixtures = std::string(SNAKEBOT_SOURCE_DIR) + "/tests/data/genomes/";

using snakebot::test::CliRun;

CliRun validate(const std::string& args) { return snakebot::test::run_snakebot("validate " + args); }

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST(ValidateCli, ValidGenomes) {
  const std::string valid = kFixtures + "valid.xml";
  const std::string motionless = std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/motionless.xml";
  const CliRun r = validate(valid + " " + motionless);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, valid + ": valid (GenH 4 nodes depth 3, GenV 4 nodes depth 3)\n" + motionless +
                       ": valid (GenH 1 nodes depth 1, GenV 1 nodes depth 1)\n");
  EXPECT_EQ(r.err, "");
}

TEST(ValidateCli, BadGenomesExitTwoWithOneLine) {
  for (const char* name :
       {"malformed.xml", "truncated.xml", "wrong_root.xml", "missing_genv.xml", "unknown_function.xml",
        "nonnumeric_const.xml", "nan_const.xml", "adf_in_genh.xml", "empty.xml", "does_not_exist.xml"}) {
    const std::string path = kFixtures + name;
    const CliRun r = validate(path);
    EXPECT_EQ(r.status, 2) << name;
    EXPECT_EQ(lines(r.err), 1) << name << ": " << r.err;
    EXPECT_EQ(r.err.rfind("snakebot: " + path + ":", 0), 0u) << name << ": " << r.err;
    EXPECT_EQ(r.out, "") << name;
  }
}

TEST(ValidateCli, StopsAtTheFirstInvalidFile) {
  const std::string valid = kFixtures + "valid.xml", bad = kFixtures + "wrong_root.xml";
  const CliRun r = validate(valid + " " + bad + " " + valid);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_EQ(r.err, "snakebot: " + bad + ":2: not a genome: root element is 'html', expected 'genome'\n");
}

TEST(ValidateCli, NeedsAFile) {
  const CliRun r = validate("");
  EXPECT_EQ(r.status, 2);
}

}  // namespace
