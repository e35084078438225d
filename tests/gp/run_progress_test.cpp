// Tests for gp/run_progress.cpp, a GP run's human-readable lines: the progress line of a generation with its
// rate, elapsed time and upper estimate of the time left, the clock format, and a finished run's summary.
#include "gp/run_progress.h"

#include <gtest/gtest.h>

#include <string>

namespace snakebot::gp {
namespace {

TEST(RunProgress, ClockTextIsMinutesAndSecondsOrHoursFromAnHourOn) {
  EXPECT_EQ(clock_text(0), "0:00");
  EXPECT_EQ(clock_text(9.4), "0:09");
  EXPECT_EQ(clock_text(9.5), "0:10");  // rounded to the nearest second
  EXPECT_EQ(clock_text(62), "1:02");
  EXPECT_EQ(clock_text(3599.4), "59:59");
  EXPECT_EQ(clock_text(3599.5), "1:00:00");
  EXPECT_EQ(clock_text(3 * 3600 + 7 * 60 + 5), "3:07:05");
  EXPECT_EQ(clock_text(-5), "0:00");  // never a negative time
}

Progress third_of_thirty() {
  Progress p;
  p.generation = 3, p.generations = 30;
  p.best = 45.214, p.best_valid = true;
  p.population = "mean 12.30";
  p.evaluations = 180, p.cache_hits = 20;
  p.seconds = 18.4;  // 180 / 18.4 = 9.78 trials a second
  p.elapsed = 62;
  p.generations_done = 4;  // generations 0..3
  return p;
}

TEST(RunProgress, TheProgressLineOfAGeneration) {
  // 27 generations remain at the mean 62 / 4 = 15.5 s so far: 418.5 s, 6:59 at most.
  EXPECT_EQ(progress_line(third_of_thirty()),
            "gen   3/30  best 45.21  mean 12.30  trials 180 new + 20 cached  9.8/s  elapsed 1:02  eta <= 6:59");
}

TEST(RunProgress, AnInvalidBestAndWhereItIsAndWhereTheTrialsRanAreSaid) {
  Progress p = third_of_thirty();
  p.best_valid = false;
  p.best_where = " (island 2)";
  p.population = "islands 40.00 45.21";
  p.rate_where = " over 2 ranks";
  EXPECT_EQ(
      progress_line(p),
      "gen   3/30  best 45.21 (invalid) (island 2)  islands 40.00 45.21  trials 180 new + 20 cached  9.8/s over 2 "
      "ranks  elapsed 1:02  eta <= 6:59");
}

TEST(RunProgress, AStoppedRunOrTheLastGenerationHasNothingLeftAndNoTimeNoRate) {
  Progress p = third_of_thirty();
  p.stopped = true;  // a rule ended the run before the limit
  EXPECT_NE(progress_line(p).find("eta <= 0:00"), std::string::npos);
  p = third_of_thirty();
  p.generation = 30;  // the limit: nothing remains (and beyond it neither)
  EXPECT_NE(progress_line(p).find("eta <= 0:00"), std::string::npos);
  p.generation = 31;
  EXPECT_NE(progress_line(p).find("eta <= 0:00"), std::string::npos);
  p = third_of_thirty();
  p.seconds = 0;  // every member cached: no trials in no time is no rate, not a division by zero
  p.evaluations = 0;
  EXPECT_NE(progress_line(p).find("trials 0 new + 20 cached  0.0/s  "), std::string::npos);
}

GenerationStats row(int generation, double best, double mean, int evaluations, int hits, double seconds) {
  GenerationStats s;
  s.generation = generation, s.best = best, s.mean = mean, s.evaluations = evaluations, s.cache_hits = hits;
  s.seconds = seconds, s.best_valid = true;
  return s;
}

TEST(RunProgress, TheProgressOfARunIsItsLastRowWithTheTimeOfEveryRow) {
  GpParams gp;
  gp.generations = 10;
  RunState state;
  state.history = {row(0, 10, 2, 100, 0, 30), row(1, 20.5, 6.25, 90, 10, 32)};
  Progress p = progress_of(gp, state);
  EXPECT_EQ(p.generation, 1);
  EXPECT_EQ(p.generations, 10);
  EXPECT_EQ(p.best, 20.5);
  EXPECT_TRUE(p.best_valid);
  EXPECT_EQ(p.population, "mean 6.25");
  EXPECT_EQ(p.evaluations, 90);
  EXPECT_EQ(p.cache_hits, 10);
  EXPECT_EQ(p.seconds, 32);
  EXPECT_EQ(p.elapsed, 62);
  EXPECT_EQ(p.generations_done, 2);
  EXPECT_FALSE(p.stopped);
  EXPECT_TRUE(p.best_where.empty());
  // 9 generations remain at 31 s each: 279 s.
  EXPECT_NE(progress_line(p).find("elapsed 1:02  eta <= 4:39"), std::string::npos);
  state.stopped = StopReason::Stagnation;
  EXPECT_TRUE(progress_of(gp, state).stopped);
}

TEST(RunProgress, TheSummaryLineSaysWhyTheRunStoppedWhatItFoundAndWhatItCost) {
  GpParams gp;
  gp.generations = 2;
  RunState state;
  state.generation = 1;
  state.history = {row(0, 10, 2, 100, 0, 30), row(1, 20.5, 6.25, 90, 10, 32.4)};
  state.stopped = StopReason::Generations;
  Individual best;
  best.result.fitness = 20.456;
  best.result.trial.valid = true;
  best.result.trial.heading_deg = 71.26;
  state.best = best;
  state.best_generation = 1;
  EXPECT_EQ(summary_line(gp, state, "runs/r1"),
            "evolve: stopped after generation 1 (generation limit 2 reached); best fitness 20.46 (valid, heading 71.3 "
            "deg) from generation 1 in runs/r1/best.xml; 190 trials, 10 cache hits, 1:02");
  state.best->result.trial.valid = false;
  EXPECT_NE(summary_line(gp, state, "d").find("(invalid, heading"), std::string::npos);
}

}  // namespace
}  // namespace snakebot::gp
