// Tests for src/sim/trial_json.cpp: a trial's result in JSON, its keys in their order, NaN as null, and the
// inverse that refuses what it does not know.
#include "sim/trial_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace snakebot::sim {
namespace {

TrialResult sample() {
  TrialResult r;
  r.distance = 1.5;
  r.velocity = 0.25;
  r.heading_deg = 80;
  r.valid = false;
  r.flags = {"launch", "flat:launch"};
  r.com_start = {0, 2.8, 0.2};
  r.com_end = {1.5, 2.8, 0.25};
  r.max_com_rise = 0.05;
  r.max_airborne_s = 0.1;
  r.head_height_final = 0.3;
  r.nonfinite_outputs = 3;
  return r;
}

TEST(TrialJson, WritesEveryFieldInItsOrder) {
  const auto j = to_json(sample());
  EXPECT_EQ(j.dump(),
            R"({"distance":1.5,"velocity":0.25,"heading_deg":80.0,"valid":false,"flags":["launch","flat:launch"],)"
            R"("com_start":[0.0,2.8,0.2],"com_end":[1.5,2.8,0.25],"max_com_rise":0.05,"max_airborne_s":0.1,)"
            R"("head_height_final":0.3,"nonfinite_outputs":3})");
}

TEST(TrialJson, ReadsBackWhatItWrote) {
  const TrialResult r = trial_result_from_json(to_json(sample()));
  const TrialResult s = sample();
  EXPECT_EQ(r.distance, s.distance);
  EXPECT_EQ(r.velocity, s.velocity);
  EXPECT_EQ(r.heading_deg, s.heading_deg);
  EXPECT_EQ(r.valid, s.valid);
  EXPECT_EQ(r.flags, s.flags);
  EXPECT_EQ(r.com_start, s.com_start);
  EXPECT_EQ(r.com_end, s.com_end);
  EXPECT_EQ(r.max_com_rise, s.max_com_rise);
  EXPECT_EQ(r.max_airborne_s, s.max_airborne_s);
  EXPECT_EQ(r.head_height_final, s.head_height_final);
  EXPECT_EQ(r.nonfinite_outputs, s.nonfinite_outputs);
}

TEST(TrialJson, NanIsWrittenAsNullAndReadBackAsNan) {
  TrialResult r = sample();
  r.heading_deg = std::numeric_limits<double>::quiet_NaN();
  r.com_end[1] = std::numeric_limits<double>::quiet_NaN();
  const auto j = nlohmann::ordered_json::parse(to_json(r).dump());  // through the text, as a file holds it
  EXPECT_TRUE(j.at("heading_deg").is_null());
  EXPECT_TRUE(j.at("com_end").at(1).is_null());
  const TrialResult back = trial_result_from_json(j);
  EXPECT_TRUE(std::isnan(back.heading_deg));
  EXPECT_TRUE(std::isnan(back.com_end[1]));
  EXPECT_EQ(back.com_end[0], 1.5);
}

TEST(TrialJson, AnUnknownOrMissingFieldIsAnError) {
  auto j = to_json(sample());
  j["speed"] = 1;
  try {
    trial_result_from_json(j);
    ADD_FAILURE() << "accepted an unknown field";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown trial result field \"speed\"");
  }
  auto missing = to_json(sample());
  missing.erase("velocity");
  EXPECT_THROW(trial_result_from_json(missing), nlohmann::json::exception);
  auto wrong = to_json(sample());
  wrong["valid"] = "yes";
  EXPECT_THROW(trial_result_from_json(wrong), nlohmann::json::exception);
}

}  // namespace
}  // namespace snakebot::sim
