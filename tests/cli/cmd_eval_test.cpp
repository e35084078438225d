// Tests for cli/cmd_eval.cpp.
// `snakebot eval`: the JSON of README's "Using it" (the object of best.json and recording.json), and one
// stderr line + exit status 2 for bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/config.h"
#include "gp/genome_xml.h"
#include "report/gait_measures.h"
#include "report/record_trial.h"
#include "support/run_cli.h"

namespace snakebot {
namespace {

using test::count_lines;
using test::run_snakebot;

const std::string kRoot = SNAKEBOT_SOURCE_DIR;

TEST(EvalCli, JsonHasTheContractFields) {
  auto r = run_snakebot("eval '" + kRoot + "/genomes/sidewinding.xml' --json");
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"fitness", "distance", "velocity", "heading_deg", "valid", "flags"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_TRUE(j["valid"].get<bool>());
  EXPECT_GE(j["heading_deg"].get<double>(), 60.0);
  EXPECT_TRUE(j["flags"].is_array());
}

// --loop adds the central segment's loop around the centre of mass (seed Fig. 4a) and changes nothing else.
TEST(EvalCli, LoopMeasuresTheCentralSegmentsLoopOfTheSameTrial) {
  const std::string genome = "eval '" + kRoot + "/genomes/evolved_sidewinding.xml' --json";
  const auto plain = run_snakebot(genome), looped = run_snakebot(genome + " --loop");
  ASSERT_EQ(plain.status, 0) << plain.err;
  ASSERT_EQ(looped.status, 0) << looped.err;
  auto a = nlohmann::json::parse(plain.out), b = nlohmann::json::parse(looped.out);
  EXPECT_FALSE(a.contains("cs_loop"));
  const auto loop = b.at("cs_loop");
  b.erase("cs_loop");
  EXPECT_EQ(a, b);
  // A sidewinder lifts its central segment a little and sweeps it far along the travel: a flat loop.
  EXPECT_GT(loop.at("up_diameters").get<double>(), 0.1);
  EXPECT_GT(loop.at("along_diameters").get<double>(), loop.at("up_diameters").get<double>());
  EXPECT_NEAR(loop.at("ratio").get<double>(),
              loop.at("up_diameters").get<double>() / loop.at("along_diameters").get<double>(), 1e-12);
  // The loop of the recording `replay` makes (one recorder, report::Recorder), to the last bit.
  const std::string path = kRoot + "/genomes/evolved_sidewinding.xml";
  const Config config = load_config();
  const report::LoopShape recorded = report::central_segment_loop(
      report::record_trial(config, gp::read_genome_file(path), path), config.fitness.measure_from);
  EXPECT_EQ(loop.at("up_diameters").get<double>(), recorded.up_diameters);
  EXPECT_EQ(loop.at("along_diameters").get<double>(), recorded.along_diameters);
  EXPECT_EQ(loop.at("ratio").get<double>(), recorded.ratio);
}

TEST(EvalCli, PlainOutputIsOneLine) {
  auto r = run_snakebot("eval '" + kRoot + "/genomes/motionless.xml' --set trial.steps=20");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(count_lines(r.out), 1);
  EXPECT_NE(r.out.find("fitness 0.00"), std::string::npos) << r.out;
}

void expect_user_error(const std::string& args, const std::string& fragment) {
  auto r = run_snakebot(args);
  EXPECT_EQ(r.status, 2) << args;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(EvalCli, BadInputIsOneLineAndStatusTwo) {
  const std::string g = "'" + kRoot + "/genomes/motionless.xml'";
  expect_user_error("eval " + g + " --set gp.no_such_key=1", "gp.no_such_key: unknown key");
  expect_user_error("eval " + g + " --set body.segments=0", "out of range");
  expect_user_error("eval " + g + " --config /nonexistent.toml", "/nonexistent.toml");
  expect_user_error("eval '" + kRoot + "/tests/data/genomes/adf_in_genh.xml'", "adf_in_genh.xml:");
  expect_user_error("eval /nonexistent.xml", "/nonexistent.xml");
  expect_user_error("eval", "genome");
  expect_user_error("eval " + g + " --bogus", "bogus");
}

}  // namespace
}  // namespace snakebot
