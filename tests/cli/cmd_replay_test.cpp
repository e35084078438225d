// Tests for cli/cmd_replay.cpp, report/replay_directory.cpp.
// `snakebot replay GENOME --out DIR`: the six files, well-formed SVGs (xmllint), a page that carries the
// same recording as recording.json; bad input exits 2 and leaves nothing behind; an existing directory
// keeps its other files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/fixtures.h"
#include "support/run_cli.h"
#include "support/scratch_dir.h"
#include "support/svg.h"

namespace snakebot::test {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kOutputs{"recording.json", "top_view.svg",  "cs_around_cm.svg", "ground_contacts.svg",
                                        "front_view.svg", "side_view.svg", "report.html"};

// The JSON text of the page's <script type="application/json" id="snakebot-recording"> element.
std::string embedded_recording(const std::string& page) {
  const std::string open = R"(<script type="application/json" id="snakebot-recording">)";
  const std::size_t start = page.find(open);
  if (start == std::string::npos) return "";
  const std::size_t from = start + open.size();
  return page.substr(from, page.find("</script>", from) - from);
}

// Every file of `dir`, for "nothing else was written" checks.
std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

void expect_complete_replay(const fs::path& out) {
  for (const std::string& name : kOutputs) EXPECT_TRUE(fs::is_regular_file(out / name)) << name;
  for (const std::string& name : kOutputs) {
    if (name.ends_with(".svg")) {
      EXPECT_TRUE(xmllint_ok((out / name).string())) << name;
    }
  }
  const std::string page = slurp(out / "report.html");
  const nlohmann::json from_page = nlohmann::json::parse(embedded_recording(page));
  const nlohmann::json from_file = nlohmann::json::parse(slurp(out / "recording.json"));
  EXPECT_EQ(from_page, from_file);
  EXPECT_EQ(from_file.at("format"), "snakebot-recording");
  // Self-contained: three.js is inlined and nothing is fetched.
  EXPECT_NE(page.find("three.js"), std::string::npos);
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
  EXPECT_EQ(page.find("@SNAKEBOT_"), std::string::npos);  // every marker was filled
  for (const char* name : {"top_view", "cs_around_cm", "ground_contacts", "front_view", "side_view"})
    EXPECT_NE(page.find(std::string("<figure id=\"figure-") + name + "\">"), std::string::npos) << name;
}

TEST(ReportReplayCli, MotionlessGenome) {
  ScratchDir dir("replay_motionless");
  const std::string genome = std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/motionless.xml";
  const CliRun r = run_snakebot("replay '" + genome + "' --out '" + (dir / "out") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("181 frames"), std::string::npos) << r.out;
  expect_complete_replay(dir.path() / "out");
  EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"out"});  // no temporary directory left
  const nlohmann::json rec = nlohmann::json::parse(slurp(dir.path() / "out" / "recording.json"));
  EXPECT_NEAR(rec.at("result").at("fitness").get<double>(), 0.0, 1.0);
  EXPECT_EQ(rec.at("frames").size(), 181u);
}

TEST(ReportReplayCli, MovingGenomeWithConfigOverrides) {
  ScratchDir dir("replay_moving");
  std::ofstream(dir / "moving.xml") << kMovingGenomeXml;
  const CliRun r =
      run_snakebot("replay '" + (dir / "moving.xml") + "' --set trial.steps=60 --out '" + (dir / "nested/out") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  expect_complete_replay(dir.path() / "nested" / "out");
  const nlohmann::json rec = nlohmann::json::parse(slurp(dir.path() / "nested" / "out" / "recording.json"));
  EXPECT_EQ(rec.at("frames").size(), 61u);
  EXPECT_GT(rec.at("result").at("distance").get<double>(), 0.5);
  EXPECT_NE(rec.at("config").get<std::string>().find("steps = 60"), std::string::npos);
}

TEST(ReportReplayCli, AWorldWithObstaclesIsRecordedWithTheirPoses) {
  ScratchDir dir("replay_world");
  const std::string genome = std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/sidewinding.xml";
  const CliRun r =
      run_snakebot("replay '" + genome + "' --world boxes --set trial.steps=20 --out '" + (dir / "out") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  expect_complete_replay(dir.path() / "out");
  const nlohmann::json rec = nlohmann::json::parse(slurp(dir.path() / "out" / "recording.json"));
  const nlohmann::json& obstacles = rec.at("world").at("obstacles");
  ASSERT_FALSE(obstacles.empty());
  std::size_t dynamic = 0;
  for (const nlohmann::json& o : obstacles) dynamic += o.at("dynamic").get<bool>() ? 1 : 0;
  EXPECT_GT(dynamic, 0u);  // the pile of boxes is pushed around
  for (const nlohmann::json& f : rec.at("frames")) EXPECT_EQ(f.at("obstacles").size(), dynamic);
  // Every box is drawn in the ground views.
  EXPECT_EQ(count_class(slurp(dir.path() / "out" / "top_view.svg"), "obstacle"), static_cast<int>(obstacles.size()));
  EXPECT_NE(rec.at("config").get<std::string>().find("name = \"boxes\""), std::string::npos);
}

TEST(ReportReplayCli, BadGenomeExitsTwoAndWritesNothing) {
  ScratchDir dir("replay_bad");
  for (const char* name : {"malformed.xml", "adf_in_genh.xml", "does_not_exist.xml"}) {
    const std::string genome = std::string(SNAKEBOT_SOURCE_DIR) + "/tests/data/genomes/" + name;
    const CliRun r = run_snakebot("replay '" + genome + "' --out '" + (dir / "out") + "'");
    EXPECT_EQ(r.status, 2) << name;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("snakebot: " + genome, 0), 0u) << r.err;
    EXPECT_TRUE(listing(dir.path()).empty()) << name;
  }
  const CliRun bad_config = run_snakebot("replay '" + std::string(SNAKEBOT_SOURCE_DIR) +
                                         "/genomes/motionless.xml' --set trial.stepz=3 --out '" + (dir / "out") + "'");
  EXPECT_EQ(bad_config.status, 2);
  EXPECT_TRUE(listing(dir.path()).empty());
  const CliRun bad_world = run_snakebot("replay '" + std::string(SNAKEBOT_SOURCE_DIR) +
                                        "/genomes/motionless.xml' --world moon --out '" + (dir / "out") + "'");
  EXPECT_EQ(bad_world.status, 2);
  EXPECT_NE(bad_world.err.find("--world"), std::string::npos) << bad_world.err;
  EXPECT_TRUE(listing(dir.path()).empty());
  const CliRun no_out = run_snakebot("replay '" + std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/motionless.xml'");
  EXPECT_EQ(no_out.status, 2);
}

TEST(ReportReplayCli, UnwritableOutExitsTwoAndLeavesNoTemporaries) {
  ScratchDir dir("replay_unwritable");
  std::ofstream(dir / "a_file") << "not a directory\n";
  const std::string genome = std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/motionless.xml";
  for (const std::string& out : std::vector<std::string>{dir / "a_file", dir / "a_file/out"}) {
    const CliRun r = run_snakebot("replay '" + genome + "' --out '" + out + "'");
    EXPECT_EQ(r.status, 2) << out;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("cannot write"), std::string::npos) << r.err;
    EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"a_file"});
  }
}

TEST(ReportReplayCli, ReplayingIntoAnExistingDirectoryReplacesOnlyItsOwnFiles) {
  ScratchDir dir("replay_existing");
  std::ofstream(dir / "notes.txt") << "mine\n";
  std::ofstream(dir / "report.html") << "old\n";
  const std::string genome = std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/motionless.xml";
  const CliRun r = run_snakebot("replay '" + genome + "' --out '" + dir.path().string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  expect_complete_replay(dir.path());
  EXPECT_EQ(slurp(dir.path() / "notes.txt"), "mine\n");
  EXPECT_EQ(listing(dir.path()).size(), kOutputs.size() + 1);  // no temporaries
}

}  // namespace
}  // namespace snakebot::test
