#pragma once
// A recorded trial: every frame the simulator emits (sim::FrameSink), the world it ran in, and its result.
// It is what `snakebot replay` writes as recording.json and what the figures and the page are drawn from.
// The file format is documented in docs/RECORDING.md.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/config.h"
#include "gp/score.h"
#include "sim/obstacle.h"
#include "sim/trial.h"

namespace snakebot::report {

struct Recording {
  std::string genome;     // where the genome came from (a path), for titles
  double control_hz = 0;  // frames are this many per second of simulated time
  int segments = 0;
  double radius = 0;
  std::string config_toml;  // every config value of the trial, so that it can be re-run
  // The world's boxes, static and dynamic (the latter at their start pose), besides the ground plane.
  std::vector<sim::Obstacle> obstacles;
  nlohmann::ordered_json result;  // the trial's result as `eval --json` prints it
  // Frame 0 = the start pose, then one per control step; frames[k].obstacles holds the poses of the
  // dynamic obstacles, in their order in `obstacles`.
  std::vector<sim::Frame> frames;

  // The pose of obstacle `i` at frame `k`: its own for a static box, the recorded one for a dynamic box.
  sim::ObstaclePose obstacle_pose(std::size_t i, std::size_t k) const;

  int head() const { return segments - 1; }  // the last segment is the head
  double diameter() const { return 2 * radius; }
};

// The one recorder: attached to a trial run under `config` (the sink sees the trial; it changes nothing), it
// keeps the obstacles and every frame, and finish() makes them, with the config and the trial's result, the
// Recording. `snakebot replay`, the reports and `eval --loop` all record through it.
class Recorder : public sim::FrameSink {
 public:
  // `genome_name` (usually the file's path) titles the figures and the page.
  Recorder(const Config& config, std::string genome_name);
  void obstacles(const std::vector<sim::Obstacle>& all) override { recording_.obstacles = all; }
  void frame(const sim::Frame& f) override { recording_.frames.push_back(f); }
  // The recording of the trial scored `result`; the frames move into it, so call it once.
  Recording finish(const gp::Score& result);

 private:
  Recording recording_;
};

nlohmann::ordered_json to_json(const Recording& recording);
// Throws snakebot::UserError "SOURCE: problem" when `j` is not a recording of this format version.
Recording recording_from_json(const nlohmann::ordered_json& j, const std::string& source);

// recording.json in text; parse_recording and read_recording_file throw snakebot::UserError "SOURCE: problem"
// for text that is not JSON or not a recording, and for a file that cannot be read.
std::string recording_text(const Recording& recording);
Recording parse_recording(const std::string& text, const std::string& source);
Recording read_recording_file(const std::string& path);

}  // namespace snakebot::report
