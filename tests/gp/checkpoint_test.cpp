// Tests for gp/checkpoint.cpp.
// The checkpoint holds a run's whole state: what goes in comes back equal (real trial results included,
// down to the last bit of every double), and a damaged or foreign file is one clear UserError.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/config.h"
#include "core/error.h"
#include "gp/checkpoint.h"
#include "gp/genome_xml.h"
#include "gp/score_json.h"
#include "tasks/evaluate.h"

namespace snakebot::gp {
namespace {

// A short real trial, so that every field of Score and its TrialResult carries a realistic value.
Score real_trial(const Genome& g) {
  const Config config = load_config({}, {"trial.steps=40"});
  return tasks::scored_trial(config, g);
}

RunState sample_state() {
  GpParams gp = load_config().gp;
  gp.population = 6;
  RunState s = new_run(gp);
  s.generation = 3;
  s.stale = 2;
  s.stopped = std::nullopt;
  for (int k = 0; k < 17; ++k) s.rng.next();
  Individual best{s.population[0], canonical(s.population[0]), real_trial(s.population[0])};
  s.cache[best.key] = best.result;
  s.best = best;
  s.best_generation = 1;
  Score odd;
  odd.trial.valid = false;
  odd.trial.flags = {"launch", "explosion"};
  odd.trial.distance = std::numeric_limits<double>::quiet_NaN();  // JSON null
  odd.trial.com_end = {0.1, 1.0 / 3.0, 5e-324};
  odd.trial.nonfinite_outputs = 12;
  odd.extra = {{"tunnel_inside_velocity", 0.25}, {"undefined", std::numeric_limits<double>::quiet_NaN()}};
  s.cache[canonical(s.population[1])] = odd;
  GenerationStats row;
  row.generation = 0;
  row.best = 1.0 / 3.0;
  row.mean = 0.1;
  row.seconds = 1.25;
  row.best_heading_deg = 89.99;
  row.evaluations = 5;
  row.cache_hits = 1;
  s.history = {row, row};
  s.history[1].generation = 1;
  return s;
}

void expect_same_result(const Score& a, const Score& b) { EXPECT_EQ(to_json(a).dump(), to_json(b).dump()); }

TEST(GpCheckpoint, RoundTripsTheWholeState) {
  const RunState s = sample_state();
  const Checkpoint c = parse_checkpoint(checkpoint_json("[gp]\npopulation = 6\n", s), "test");
  EXPECT_EQ(c.config_toml, "[gp]\npopulation = 6\n");
  const RunState& r = c.state;
  EXPECT_EQ(r.generation, 3);
  EXPECT_EQ(r.stale, 2);
  EXPECT_FALSE(r.stopped);
  EXPECT_EQ(r.rng, s.rng);
  EXPECT_EQ(r.population, s.population);
  EXPECT_EQ(r.history, s.history);
  ASSERT_TRUE(r.best);
  EXPECT_EQ(r.best->genome, s.best->genome);
  EXPECT_EQ(r.best->key, s.best->key);
  EXPECT_EQ(r.best_generation, 1);
  expect_same_result(r.best->result, s.best->result);
  ASSERT_EQ(r.cache.size(), s.cache.size());
  for (const auto& [key, result] : s.cache) {
    ASSERT_TRUE(r.cache.contains(key));
    expect_same_result(r.cache.at(key), result);
  }
  EXPECT_TRUE(std::isnan(r.cache.at(canonical(s.population[1])).trial.distance));
  EXPECT_EQ(r.cache.at(canonical(s.population[1])).trial.com_end[2], 5e-324);
  // And the text is a fixed point: writing what was read gives the same file.
  EXPECT_EQ(checkpoint_json(c.config_toml, r), checkpoint_json(c.config_toml, s));
}

TEST(GpCheckpoint, StoppedRunsSayWhy) {
  RunState s = sample_state();
  s.stopped = StopReason::Stagnation;
  EXPECT_EQ(parse_checkpoint(checkpoint_json("", s), "test").state.stopped, StopReason::Stagnation);
}

TEST(GpCheckpoint, DamagedOrForeignFilesAreUserErrors) {
  const std::string good = checkpoint_json("", sample_state());
  const auto rejects = [](const std::string& text, const std::string& expected) {
    try {
      parse_checkpoint(text, "run/checkpoint.json");
      ADD_FAILURE() << "accepted: " << text.substr(0, 80);
    } catch (const UserError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("run/checkpoint.json: not a usable checkpoint: ", 0), 0u) << what;
      EXPECT_NE(what.find(expected), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  };
  rejects(good.substr(0, good.size() / 2), "parse error");  // truncated
  rejects("{}", "format");
  rejects("[1, 2]", "format");
  std::string other = good;
  other.replace(other.find("\"version\": 1"), 12, "\"version\": 99");
  rejects(other, "version 99");
  std::string bad_rng = good;
  bad_rng.replace(bad_rng.find("xoshiro256** "), 13, "xoshiro256++ ");
  rejects(bad_rng, "RNG state");
  std::string unknown_field = good;
  unknown_field.replace(unknown_field.find("\"max_com_rise\""), 14, "\"max_com_lift\"");
  rejects(unknown_field, "unknown trial result field \"max_com_lift\"");
  EXPECT_THROW(read_checkpoint("/nonexistent/checkpoint.json"), UserError);
}

}  // namespace
}  // namespace snakebot::gp
