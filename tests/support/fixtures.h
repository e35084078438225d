#pragma once
// Fixtures that several test files share, each defined once.
#include "sim/trial.h"

namespace snakebot::test {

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

}  // namespace snakebot::test
