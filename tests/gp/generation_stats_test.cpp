// Tests for src/gp/generation_stats.cpp: a generation's row of history.csv, its order and its JSON form.
#include "gp/generation_stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace snakebot::gp {
namespace {

// A member whose GenH has `h_nodes` constants and GenV one.
Individual member(double fitness, bool valid, int h_nodes, double heading_deg = 0) {
  Individual ind;
  ind.genome.h.nodes.assign(static_cast<std::size_t>(h_nodes), Node{Op::Const, 1.0});
  ind.genome.v.nodes = {Node{Op::Const, 0.5}};
  ind.result.fitness = fitness;
  ind.result.trial.valid = valid;
  ind.result.trial.heading_deg = heading_deg;
  return ind;
}

TEST(GenerationStats, ARowSummarizesThePopulationAndItsBest) {
  const std::vector<Individual> pop = {member(3, true, 1), member(9, true, 4, 87.5), member(0, false, 2),
                                       member(4, true, 3)};
  const GenerationStats s = summarize(7, pop, 1, 3);
  EXPECT_EQ(s.generation, 7);
  EXPECT_EQ(s.best, 9);
  EXPECT_EQ(s.mean, 4);      // (3 + 9 + 0 + 4) / 4
  EXPECT_EQ(s.median, 3.5);  // between 3 and 4
  EXPECT_EQ(s.worst, 0);
  EXPECT_EQ(s.best_size, 5);  // 4 nodes of GenH and 1 of GenV
  EXPECT_EQ(s.mean_size, 3.5);
  EXPECT_EQ(s.evaluations, 3);
  EXPECT_EQ(s.cache_hits, 1);  // the member that was not simulated
  EXPECT_TRUE(s.best_valid);
  EXPECT_EQ(s.best_heading_deg, 87.5);
}

TEST(GenerationStats, TheMembersOrderDoesNotChangeTheRow) {
  std::vector<double> fitness = {5, 1, 4, 2, 3};
  GenerationStats a, b;
  summarize_fitness(a, fitness);
  summarize_fitness(b, {3, 2, 5, 4, 1});
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.median, 3);  // an odd count: the middle value
  EXPECT_EQ(a.mean, 3);
  EXPECT_EQ(a.worst, 1);
}

TEST(GenerationStats, NothingToSummarizeIsRefused) {
  EXPECT_THROW(summarize(0, {}, 0, 0), std::invalid_argument);
  GenerationStats s;
  EXPECT_THROW(summarize_fitness(s, {}), std::invalid_argument);
}

TEST(GenerationStats, AValidBestBeatsAFitterInvalidOne) {
  GenerationStats valid, invalid, fitter;
  valid.best = 2, valid.best_valid = true;
  invalid.best = 50, invalid.best_valid = false;
  fitter.best = 3, fitter.best_valid = true;
  EXPECT_TRUE(better_row(valid, invalid));
  EXPECT_FALSE(better_row(invalid, valid));
  EXPECT_TRUE(better_row(fitter, valid));
  EXPECT_FALSE(better_row(valid, valid));
}

TEST(GenerationStats, TrialsSpentAreTheEvaluationsSummed) {
  std::vector<GenerationStats> history(3);
  history[0].evaluations = 300, history[1].evaluations = 120, history[2].evaluations = 7;
  history[1].cache_hits = 180;  // members taken from the cache cost no trial
  EXPECT_EQ(trials_spent(history), 427);
  EXPECT_EQ(trials_spent({}), 0);
}

TEST(GenerationStats, TheJsonFormReadsBackEveryColumnExactly) {
  GenerationStats s;
  s.generation = 12, s.best = 0.1 + 0.2, s.mean = 1.0 / 3, s.median = 2.5, s.worst = -0.0;
  s.best_size = 41, s.mean_size = 17.25, s.evaluations = 280, s.cache_hits = 20, s.seconds = 12.875;
  s.best_valid = true, s.best_heading_deg = 89.99999999999999;
  const nlohmann::ordered_json j = to_json(s);
  EXPECT_EQ(generation_stats_from_json(j), s);
  // The JSON keys are history.csv's columns, in its order.
  std::string keys;
  for (const auto& item : j.items()) keys += item.key() + ",";
  EXPECT_EQ(keys,
            "generation,best,mean,median,worst,best_size,mean_size,evaluations,cache_hits,best_valid,best_heading_deg,"
            "seconds,");
}

TEST(GenerationStats, ANanFitnessIsStoredAsNullAndReadsBackAsNan) {
  GenerationStats s;
  s.mean = std::numeric_limits<double>::quiet_NaN();
  const auto j = nlohmann::ordered_json::parse(to_json(s).dump());  // as a checkpoint stores it
  EXPECT_TRUE(j["mean"].is_null());
  EXPECT_TRUE(std::isnan(generation_stats_from_json(j).mean));
}

TEST(GenerationStats, HistoryCsvHasAHeaderAndOneExactRowPerGeneration) {
  GenerationStats s;
  s.generation = 3, s.best = 0.1 + 0.2, s.mean = 2, s.median = 1.5, s.worst = 0, s.best_size = 9, s.mean_size = 8.5;
  s.evaluations = 10, s.cache_hits = 2, s.best_valid = true, s.best_heading_deg = 45, s.seconds = 1.23456;
  EXPECT_EQ(history_csv({s}),
            "generation,best,mean,median,worst,best_size,mean_size,evaluations,cache_hits,best_valid,best_heading_deg,"
            "seconds\n"
            "3,0.30000000000000004,2,1.5,0,9,8.5,10,2,1,45,1.235\n");  // doubles read back exactly, seconds to ms
  EXPECT_EQ(history_csv({}).find('\n'), history_csv({}).size() - 1);   // no rows: the header alone
}

}  // namespace
}  // namespace snakebot::gp
