// Tests for report/recording.cpp, report/record_trial.cpp.
// The recording: a Recorder keeps every frame of a real trial, and recording.json reads back to exactly
// the same frames, world and result; files that are not recordings are refused with one clear message.
#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "report/recording.h"
#include "support/fixtures.h"
#include "support/scratch_dir.h"
#include "support/svg.h"

namespace snakebot::report {
namespace {

using test::ScratchDir;

// A real trial plus a static and a dynamic obstacle, so that the world and its poses round-trip too.
Recording sample() {
  Recording r = test::record_moving();
  r.obstacles.push_back({{0.4, 0.8, 0.2}, {1.5, -2, 0.1}, {0.92387953251128674, 0, 0, 0.38268343236508978}, false, 0});
  r.obstacles.push_back({{0.3, 0.3, 0.3}, {0, 1, 0.15}, {1, 0, 0, 0}, true, 0.5});
  for (std::size_t i = 0; i < r.frames.size(); ++i)
    r.frames[i].obstacles.push_back({{0.1 * static_cast<double>(i), 1.0 / 3.0, 0.15}, {1, 0, 0, 0}});
  return r;
}

void expect_same_frames(const std::vector<sim::Frame>& a, const std::vector<sim::Frame>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].step, b[i].step) << i;
    EXPECT_EQ(a[i].position, b[i].position) << i;  // bit for bit: the JSON keeps every digit
    EXPECT_EQ(a[i].orientation, b[i].orientation) << i;
    EXPECT_EQ(a[i].ground_contact, b[i].ground_contact) << i;
    EXPECT_EQ(a[i].com, b[i].com) << i;
    EXPECT_EQ(a[i].obstacles, b[i].obstacles) << i;
  }
}

TEST(ReportRecording, KeepsTheStartPoseAndEveryControlStep) {
  const Recording r = test::record_moving();
  const Config config = load_config();
  ASSERT_EQ(r.frames.size(), static_cast<std::size_t>(config.trial.steps + 1));
  for (std::size_t i = 0; i < r.frames.size(); ++i) {
    EXPECT_EQ(r.frames[i].step, static_cast<int>(i));
    EXPECT_EQ(r.frames[i].position.size(), 15u);
  }
  EXPECT_EQ(r.segments, 15);
  EXPECT_EQ(r.head(), 14);
  EXPECT_EQ(r.control_hz, 20.0);
  EXPECT_TRUE(r.result.at("valid").get<bool>());
  EXPECT_GT(r.result.at("distance").get<double>(), 1.0);  // it moves: the figures have something to show
}

TEST(ReportRecording, RoundTripsThroughTheFile) {
  ScratchDir dir("recording");
  const Recording r = sample();
  std::ofstream(dir / "recording.json") << recording_text(r);
  const Recording back = read_recording_file(dir / "recording.json");
  EXPECT_EQ(back.genome, r.genome);
  EXPECT_EQ(back.control_hz, r.control_hz);
  EXPECT_EQ(back.segments, r.segments);
  EXPECT_EQ(back.radius, r.radius);
  EXPECT_EQ(back.config_toml, r.config_toml);
  EXPECT_EQ(back.obstacles, r.obstacles);
  EXPECT_EQ(back.obstacle_pose(1, 7), r.frames[7].obstacles[0]);
  EXPECT_EQ(back.result, r.result);
  expect_same_frames(back.frames, r.frames);
  EXPECT_EQ(recording_text(back), recording_text(r));
}

TEST(ReportRecording, TheConfigInTheRecordingReproducesTheTrial) {
  const Recording r = test::record_moving(load_config({}, {"trial.steps=40"}));
  ScratchDir dir("recording_config");
  std::ofstream(dir / "config.toml") << r.config_toml;
  const Recording again = test::record_moving(load_config({dir / "config.toml"}));
  expect_same_frames(again.frames, r.frames);
}

TEST(ReportRecording, RefusesWhatIsNotARecording) {
  ScratchDir dir("recording_bad");
  const nlohmann::ordered_json good = to_json(sample());
  const auto refused = [&](const nlohmann::ordered_json& j, const std::string& needle) {
    std::ofstream(dir / "r.json", std::ios::trunc) << j.dump();
    try {
      read_recording_file(dir / "r.json");
    } catch (const UserError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(dir / "r.json" + ": ", 0), 0u) << message;
      EXPECT_NE(message.find(needle), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
      return;
    }
    ADD_FAILURE() << "accepted: " << needle;
  };
  nlohmann::ordered_json j = good;
  j["format"] = "something-else";
  refused(j, "not a recording");
  j = good;
  j["version"] = 2;
  refused(j, "version 2");
  j = good;
  j["frames"][3]["position"].erase(0);
  refused(j, "frames[3].position has 14 entries");
  j = good;
  j["frames"][5]["obstacles"].erase(0);
  refused(j, "frames[5].obstacles (one per dynamic obstacle) has 0 entries, expected 1");
  j = good;
  j["frames"][0]["com"] = "up";
  refused(j, "type must be");
  std::ofstream(dir / "r.json", std::ios::trunc) << "{\"format\": ";
  EXPECT_THROW(read_recording_file(dir / "r.json"), UserError);
  EXPECT_THROW(read_recording_file(dir / "missing.json"), UserError);
}

}  // namespace
}  // namespace snakebot::report
