// Tests for tasks/terminal_binding.cpp: the genome's terminals as the config's [genome] section binds them.
#include "tasks/terminal_binding.h"

#include <gtest/gtest.h>

#include "core/config.h"

namespace snakebot::tasks {
namespace {

TEST(TerminalBinding, TheDefaultsAreTheJointIndexAndTheControlStep) {
  const gp::TerminalBinding b = terminal_binding(load_config());
  EXPECT_EQ(b.segment_id_offset, 0.0);
  EXPECT_EQ(b.time_per_step, 1.0);
}

TEST(TerminalBinding, SegmentCountsFromOneAndSecondsDivideByTheControlRate) {
  const Config c = load_config({}, {"genome.segment_id=segment", "genome.time=seconds", "trial.control_hz=25"});
  const gp::TerminalBinding b = terminal_binding(c);
  EXPECT_EQ(b.segment_id_offset, 1.0);
  EXPECT_DOUBLE_EQ(b.time_per_step, 1.0 / 25);
}

}  // namespace
}  // namespace snakebot::tasks
