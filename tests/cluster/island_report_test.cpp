// Tests for src/cluster/island_report.cpp: an island's report survives the trip to the other ranks (every
// field, NaN as JSON null read back as NaN, the stop reason or none, the arrivals in their order), a text
// that is not a report throws, and better_best orders islands' bests like gp::better (valid first).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "cluster/island_report.h"

namespace snakebot::cluster {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

IslandReport full_report() {
  IslandReport r;
  r.row.generation = 4;
  r.row.best = 12.5;
  r.row.mean = 1.0 / 3.0;  // no short decimal: the text must carry every bit
  r.row.median = 2;
  r.row.worst = 0;
  r.row.evaluations = 9;
  r.row.cache_hits = 3;
  r.row.seconds = 0.75;
  r.row.best_valid = true;
  r.row.best_heading_deg = -30.25;
  r.fitness = {12.5, 0.1 + 0.2, 0};
  r.best_valid = true;
  r.best_fitness = 14.0 + 1.0 / 7.0;
  r.best_heading_deg = 170.5;
  r.best_generation = 2;
  r.best_xml = "<?xml version=\"1.0\"?>\n<genome island=\"1\">\n  <GenH><time/></GenH>\n</genome>\n";
  r.stopped = gp::StopReason::Generations;
  r.arrivals = {{4, 0, 1, true, ""}, {4, 2, 1, false, "line 3: \"GenV\" missing\ttabbed"}};
  r.history_csv = "generation,best\n0,1.5\n";
  return r;
}

TEST(IslandReport, EveryFieldSurvivesTheRoundTrip) {
  const IslandReport sent = full_report();
  const IslandReport got = island_report_from_text(to_text(sent));
  EXPECT_EQ(got.row, sent.row);
  EXPECT_EQ(got.fitness, sent.fitness);
  EXPECT_EQ(got.best_valid, sent.best_valid);
  EXPECT_EQ(got.best_fitness, sent.best_fitness);
  EXPECT_EQ(got.best_heading_deg, sent.best_heading_deg);
  EXPECT_EQ(got.best_generation, sent.best_generation);
  EXPECT_EQ(got.best_xml, sent.best_xml);
  EXPECT_EQ(got.stopped, sent.stopped);
  EXPECT_EQ(got.arrivals, sent.arrivals);  // both, in their order, the reason's quotes and tab intact
  EXPECT_EQ(got.history_csv, sent.history_csv);
}

TEST(IslandReport, NaNTravelsAsNullAndReadsBackAsNaN) {
  // A snake that did not move has no heading; a member's fitness may be NaN too.
  IslandReport sent = full_report();
  sent.best_heading_deg = kNaN;
  sent.best_fitness = kNaN;
  sent.fitness = {1, kNaN, 2};
  sent.row.best_heading_deg = kNaN;
  const std::string text = to_text(sent);
  const nlohmann::json j = nlohmann::json::parse(text);  // valid JSON: no bare NaN in it
  EXPECT_TRUE(j.at("best_heading_deg").is_null());
  EXPECT_TRUE(j.at("best_fitness").is_null());
  EXPECT_TRUE(j.at("fitness").at(1).is_null());
  const IslandReport got = island_report_from_text(text);
  EXPECT_TRUE(std::isnan(got.best_heading_deg));
  EXPECT_TRUE(std::isnan(got.best_fitness));
  ASSERT_EQ(got.fitness.size(), 3u);
  EXPECT_EQ(got.fitness[0], 1);
  EXPECT_TRUE(std::isnan(got.fitness[1]));
  EXPECT_EQ(got.fitness[2], 2);
  EXPECT_TRUE(std::isnan(got.row.best_heading_deg));
}

TEST(IslandReport, EveryStopReasonAndNoneComeBackAsSent) {
  for (const gp::StopReason reason :
       {gp::StopReason::Target, gp::StopReason::Generations, gp::StopReason::Trials, gp::StopReason::Stagnation}) {
    IslandReport sent = full_report();
    sent.stopped = reason;
    const std::string text = to_text(sent);
    EXPECT_EQ(nlohmann::json::parse(text).at("stopped"), std::string(gp::name(reason)));
    EXPECT_EQ(island_report_from_text(text).stopped, reason);
  }
  IslandReport running = full_report();
  running.stopped.reset();
  EXPECT_TRUE(nlohmann::json::parse(to_text(running)).at("stopped").is_null());
  EXPECT_FALSE(island_report_from_text(to_text(running)).stopped.has_value());
}

TEST(IslandReport, AnEmptyReportSurvivesTheRoundTrip) {
  const IslandReport got = island_report_from_text(to_text(IslandReport{}));
  EXPECT_EQ(got.row, gp::GenerationStats{});
  EXPECT_TRUE(got.fitness.empty());
  EXPECT_FALSE(got.best_valid);
  EXPECT_TRUE(got.best_xml.empty());
  EXPECT_FALSE(got.stopped.has_value());
  EXPECT_TRUE(got.arrivals.empty());
  EXPECT_TRUE(got.history_csv.empty());
}

// Reports come from this same program on another rank: a text that is not one is a bug, not bad input.
TEST(IslandReport, ATextThatIsNotAReportThrowsTheJsonError) {
  EXPECT_THROW(island_report_from_text("not json"), nlohmann::json::exception);
  EXPECT_THROW(island_report_from_text("{}"), nlohmann::json::exception);
  nlohmann::json no_history = nlohmann::json::parse(to_text(full_report()));
  no_history.erase("history_csv");
  EXPECT_THROW(island_report_from_text(no_history.dump()), nlohmann::json::exception);
}

IslandReport best(bool valid, double fitness) {
  IslandReport r;
  r.best_valid = valid;
  r.best_fitness = fitness;
  return r;
}

TEST(IslandReport, AValidBestBeatsAFitterInvalidOne) {
  EXPECT_TRUE(better_best(best(true, 1), best(false, 90)));
  EXPECT_FALSE(better_best(best(false, 90), best(true, 1)));
}

TEST(IslandReport, AmongBestsOfOneValidityTheFitterWinsAndEqualsDoNot) {
  EXPECT_TRUE(better_best(best(true, 20), best(true, 10)));
  EXPECT_FALSE(better_best(best(true, 10), best(true, 20)));
  EXPECT_TRUE(better_best(best(false, 20), best(false, 10)));
  EXPECT_FALSE(better_best(best(true, 10), best(true, 10)));  // strict: the first of equals stays the best
}

}  // namespace
}  // namespace snakebot::cluster
