#pragma once
// Fixtures that several test files share, each defined once.
#include <span>
#include <string>
#include <vector>

#include "core/config.h"
#include "gp/genome_xml.h"
#include "report/record_trial.h"
#include "sim/trial.h"

namespace snakebot::test {

// The default configuration in physics engine `name` ("ode" or "mujoco"), with `sets` (key=value) on top.
inline Config engine(const std::string& name, std::vector<std::string> sets = {}) {
  sets.push_back("physics.engine=\"" + name + "\"");
  return load_config({}, sets);
}

// The one frame counter: a sim::FrameSink that counts the frames a trial emits (the start pose and one
// per control step) and keeps the number of segments of the last one.
struct FrameCounter : sim::FrameSink {
  int frames = 0;
  int segments = 0;
  void frame(const sim::Frame& f) override {
    ++frames;
    segments = static_cast<int>(f.position.size());
  }
};

// A run's history.csv (the report and report-command tests).
// The columns `evolve` writes (and one the report does not know), three generations, and a blank line,
// which the reader skips.
inline constexpr const char* kHistory =
    "generation,best,mean,median,worst,evaluations,seconds,best_canonical\n"
    "0,12.5,3.1,2.0,0,200,1.5,(H 0) (V 0)\n"
    "1,20.25,6.0,4.0,0,200,3.0,(H 1) (V 0)\n"
    "\n"
    "2,31,9.5,7.0,0,200,4.5,(H 2) (V 0)\n";

// The moving genome of the report tests, and its recorded trial.
// A travelling-wave gait (horizontal sine, vertical cosine): valid, moves ~5 units at a heading of ~70°.
inline const char* const kMovingGenomeXml = R"(<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <GenH><mul><const value="0.3"/><sin><add><mul><const value="0.6"/><time/></mul>
    <mul><const value="0.6"/><segment_ID/></mul></add></sin></mul></GenH>
  <GenV><mul><const value="0.2"/><cos><add><mul><const value="0.6"/><time/></mul>
    <mul><const value="0.6"/><segment_ID/></mul></add></cos></mul></GenV>
</genome>
)";

inline report::Recording record_moving(const Config& config = load_config()) {
  return report::record_trial(config, gp::parse_genome_xml(kMovingGenomeXml, "moving.xml"), "moving.xml");
}

// Commands the last joint to lift the head as far as the stop allows, the other joints to stay straight.
class LiftHead : public sim::Controller {
 public:
  void desired_angles(int, std::span<double> h, std::span<double> v) override {
    for (std::size_t j = 0; j < h.size(); ++j) h[j] = v[j] = 0;
    h.back() = -0.87;
  }
};

// Keeps the last frame a trial sends.
struct LastFrame : sim::FrameSink {
  sim::Frame last;
  void frame(const sim::Frame& f) override { last = f; }
};

}  // namespace snakebot::test
