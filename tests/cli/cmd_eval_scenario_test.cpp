// Tests for cli/cmd_eval.cpp, cli/scenario_options.cpp.
// `snakebot eval --world/--damage/--task`: the task's figures in the output, one stderr line and exit
// status 2 for a bad name.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/run_cli.h"

namespace snakebot {
namespace {

using test::count_lines;
using test::run_snakebot;

const std::string kGenome = "'" + std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/sidewinding.xml'";

void expect_user_error(const std::string& args, const std::string& message) {
  auto r = run_snakebot("eval " + kGenome + " " + args);
  EXPECT_EQ(r.status, 2) << args;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(EvalCliScenario, BadWorldDamageOrTaskIsOneLineAndStatusTwo) {
  expect_user_error("--world bogus", "--world bogus: world.name: \"bogus\" is not one of");
  expect_user_error("--damage 99", "--damage 99: damage.spec: joint 99 is out of range");
  expect_user_error("--damage k:x", "--damage k:x: damage.spec:");
  expect_user_error("--task bogus", "--task bogus: fitness.task: \"bogus\" is not one of");
  expect_user_error("--task tunnel", "needs world.name \"tunnel\"");
}

TEST(EvalCliScenario, TheTasksFiguresArePrinted) {
  auto r = run_snakebot("eval " + kGenome + " --world tunnel --task tunnel --damage k:2 --set trial.steps=20 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["valid"].get<bool>());
  EXPECT_TRUE(j["extra"].contains("tunnel_inside_velocity")) << r.out;
  auto line = run_snakebot("eval " + kGenome + " --world tunnel --task tunnel --set trial.steps=20");
  ASSERT_EQ(line.status, 0) << line.err;
  EXPECT_EQ(count_lines(line.out), 1);
  EXPECT_NE(line.out.find("tunnel_inside_velocity"), std::string::npos) << line.out;
}

}  // namespace
}  // namespace snakebot
