#include "report/recording.h"

#include <fmt/format.h>

#include <optional>

#include "core/error.h"
#include "core/files.h"
#include "core/limits.h"
#include "gp/score_json.h"

namespace snakebot::report {
namespace {

constexpr const char* kFormat = "snakebot-recording";
constexpr int kVersion = 1;

using ordered = nlohmann::ordered_json;

ordered pose_json(const sim::ObstaclePose& p) { return {{"position", p.position}, {"orientation", p.orientation}}; }

ordered obstacle_json(const sim::Obstacle& o) {
  return {{"size", o.size},
          {"position", o.position},
          {"orientation", o.orientation},
          {"dynamic", o.dynamic},
          {"mass", o.mass}};
}

ordered frame_json(const sim::Frame& f) {
  ordered poses = ordered::array();
  for (const sim::ObstaclePose& p : f.obstacles) poses.push_back(pose_json(p));
  return {{"step", f.step},
          {"com", f.com},
          {"position", f.position},
          {"orientation", f.orientation},
          {"contact", f.ground_contact},
          {"obstacles", poses}};
}

// Throws with a message naming the entry; the caller adds the file.
void check_size(std::size_t actual, std::size_t expected, const std::string& what) {
  if (actual != expected)
    throw UserError(what + " has " + std::to_string(actual) + " entries, expected " + std::to_string(expected));
}

sim::Frame read_frame(const ordered& j, std::size_t segments, std::size_t dynamic, std::size_t index) {
  sim::Frame f;
  f.step = j.at("step").get<int>();
  f.com = j.at("com").get<sim::Vec3>();
  f.position = j.at("position").get<std::vector<sim::Vec3>>();
  f.orientation = j.at("orientation").get<std::vector<sim::Quat>>();
  f.ground_contact = j.at("contact").get<std::vector<bool>>();
  for (const ordered& p : j.at("obstacles"))
    f.obstacles.push_back({p.at("position").get<sim::Vec3>(), p.at("orientation").get<sim::Quat>()});
  const std::string name = "frames[" + std::to_string(index) + "].";
  check_size(f.position.size(), segments, name + "position");
  check_size(f.orientation.size(), segments, name + "orientation");
  check_size(f.ground_contact.size(), segments, name + "contact");
  check_size(f.obstacles.size(), dynamic, name + "obstacles (one per dynamic obstacle)");
  return f;
}

sim::Obstacle read_obstacle(const ordered& j) {
  sim::Obstacle o;
  o.size = j.at("size").get<sim::Vec3>();
  o.position = j.at("position").get<sim::Vec3>();
  o.orientation = j.at("orientation").get<sim::Quat>();
  o.dynamic = j.at("dynamic").get<bool>();
  o.mass = j.at("mass").get<double>();
  return o;
}

}  // namespace

Recorder::Recorder(const Config& config, std::string genome_name) {
  recording_.genome = std::move(genome_name);
  recording_.control_hz = config.trial.control_hz;
  recording_.segments = config.body.segments;
  recording_.radius = config.body.radius;
  recording_.config_toml = to_toml(config);
}

Recording Recorder::finish(const gp::Score& result) {
  recording_.result = gp::to_json(result);  // the same object `eval --json` prints
  return std::move(recording_);
}

sim::ObstaclePose Recording::obstacle_pose(std::size_t i, std::size_t k) const {
  if (!obstacles[i].dynamic) return {obstacles[i].position, obstacles[i].orientation};
  std::size_t dynamic_before = 0;
  for (std::size_t j = 0; j < i; ++j) dynamic_before += obstacles[j].dynamic ? 1 : 0;
  return frames[k].obstacles[dynamic_before];
}

nlohmann::ordered_json to_json(const Recording& r) {
  ordered obstacles = ordered::array(), frames = ordered::array();
  for (const sim::Obstacle& o : r.obstacles) obstacles.push_back(obstacle_json(o));
  for (const sim::Frame& f : r.frames) frames.push_back(frame_json(f));
  return {{"format", kFormat},
          {"version", kVersion},
          {"genome", r.genome},
          {"control_hz", r.control_hz},
          {"body", {{"segments", r.segments}, {"radius", r.radius}, {"head", r.head()}}},
          {"config", r.config_toml},
          {"world", {{"obstacles", obstacles}}},
          {"result", r.result},
          {"frames", frames}};
}

Recording recording_from_json(const ordered& j, const std::string& source) {
  try {
    if (!j.is_object() || j.value("format", "") != kFormat)
      throw UserError(std::string("not a recording: \"format\" is not \"") + kFormat + "\"");
    if (j.at("version").get<int>() != kVersion)
      throw UserError("recording version " + j.at("version").dump() + " is not supported (this program reads " +
                      std::to_string(kVersion) + ")");
    Recording r;
    r.genome = j.at("genome").get<std::string>();
    r.control_hz = j.at("control_hz").get<double>();
    r.segments = j.at("body").at("segments").get<int>();
    r.radius = j.at("body").at("radius").get<double>();
    r.config_toml = j.at("config").get<std::string>();
    r.result = j.at("result");
    if (r.segments < 2 || r.segments > kMaxSegments || !(r.radius > 0) || !(r.control_hz > 0))
      throw UserError(
          fmt::format("body.segments must be in [2, {}], body.radius and control_hz positive", kMaxSegments));
    std::size_t dynamic = 0;
    for (const ordered& o : j.at("world").at("obstacles")) {
      r.obstacles.push_back(read_obstacle(o));
      dynamic += r.obstacles.back().dynamic ? 1 : 0;
    }
    const ordered& frames = j.at("frames");
    if (!frames.is_array() || frames.empty()) throw UserError("\"frames\" must be a non-empty array");
    for (std::size_t i = 0; i < frames.size(); ++i)
      r.frames.push_back(read_frame(frames[i], static_cast<std::size_t>(r.segments), dynamic, i));
    return r;
  } catch (const ordered::exception& e) {
    throw UserError(source + ": " + e.what());
  } catch (const UserError& e) {
    throw UserError(source + ": " + e.what());
  }
}

std::string recording_text(const Recording& recording) { return to_json(recording).dump() + "\n"; }

Recording parse_recording(const std::string& text, const std::string& source) {
  const ordered j = ordered::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) throw UserError(source + ": not valid JSON");
  return recording_from_json(j, source);
}

Recording read_recording_file(const std::string& path) { return parse_recording(read_file(path), path); }

}  // namespace snakebot::report
