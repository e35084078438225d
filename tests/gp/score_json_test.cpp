// Tests for gp/score_json.cpp: a score's JSON (the contract of `eval --json` and best.json): the fitness, then
// the trial's fields, then the task's figures; and its inverse.
#include "gp/score_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace snakebot::gp {
namespace {

Score sample() {
  Score s;
  s.fitness = 42.5;
  s.trial.distance = 2;
  s.trial.velocity = 0.5;
  s.extra = {{"fitness_first", 50}, {"fitness_confirm", 42.5}};
  return s;
}

TEST(ScoreJson, TheFitnessComesFirstThenTheTrialThenExtra) {
  const auto j = to_json(sample());
  std::vector<std::string> keys;
  for (const auto& item : j.items()) keys.push_back(item.key());
  ASSERT_GE(keys.size(), 3u);
  EXPECT_EQ(keys.front(), "fitness");
  EXPECT_EQ(keys[1], "distance");
  EXPECT_EQ(keys.back(), "extra");
  EXPECT_EQ(j.at("fitness"), 42.5);
  EXPECT_EQ(j.at("extra").dump(), R"({"fitness_confirm":42.5,"fitness_first":50.0})");  // in name order
  EXPECT_EQ(to_json(Score{}).at("extra").dump(), "{}");
}

TEST(ScoreJson, ReadsBackWhatItWrote) {
  const Score s = score_from_json(to_json(sample()));
  EXPECT_EQ(s.fitness, 42.5);
  EXPECT_EQ(s.trial.distance, 2);
  EXPECT_EQ(s.trial.velocity, 0.5);
  EXPECT_EQ(s.extra, sample().extra);
}

TEST(ScoreJson, NullFiguresReadBackAsNan) {
  auto j = to_json(sample());
  j["extra"]["tunnel_exit_s"] = nullptr;
  j["fitness"] = nullptr;
  const Score s = score_from_json(j);
  EXPECT_TRUE(std::isnan(s.extra.at("tunnel_exit_s")));
  EXPECT_TRUE(std::isnan(s.fitness));
}

TEST(ScoreJson, AnUnknownOrMissingKeyIsAnError) {
  auto j = to_json(sample());
  j["bonus"] = 1;
  EXPECT_THROW(score_from_json(j), std::invalid_argument);
  auto missing = to_json(sample());
  missing.erase("fitness");
  EXPECT_THROW(score_from_json(missing), nlohmann::json::exception);
  auto no_extra = to_json(sample());
  no_extra.erase("extra");
  EXPECT_THROW(score_from_json(no_extra), nlohmann::json::exception);
}

}  // namespace
}  // namespace snakebot::gp
