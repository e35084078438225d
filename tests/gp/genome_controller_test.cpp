// Tests for gp/genome_controller.cpp: the controller of Fig. 2 evaluated at a step and joint, with hand-computed
// values, its terminal bindings and its guard against non-finite outputs.
#include "gp/genome_controller.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "gp/genome.h"

namespace snakebot::gp {
namespace {

Node n(Op op) { return Node{op}; }
Node c(double value) { return Node{Op::Const, value}; }
Expr ex(std::vector<Node> nodes) { return Expr{std::move(nodes)}; }

// (mul e e) applied `times` times to the constant 2: 2^(2^times), inf from times = 10 on.
Expr repeated_square(int times) {
  Expr e = ex({c(2.0)});
  for (int k = 0; k < times; ++k) {
    Expr sq = ex({n(Op::Mul)});
    sq.nodes.insert(sq.nodes.end(), e.nodes.begin(), e.nodes.end());
    sq.nodes.insert(sq.nodes.end(), e.nodes.begin(), e.nodes.end());
    e = std::move(sq);
  }
  return e;
}

TEST(GenomeController, EvaluatesFig2AtStepAndJointWithAdfFromGenH) {
  Genome g;
  g.h = ex({n(Op::Mul), n(Op::Time), n(Op::SegmentId)});  // t * j
  g.v = ex({n(Op::Add), n(Op::Adf), c(1.0)});             // GenH + 1
  GenomeController ctl(g);
  std::vector<double> h(14), v(14);
  ctl.desired_angles(3, h, v);
  for (int j = 0; j < 14; ++j) {
    EXPECT_EQ(h[j], 3.0 * j) << j;
    EXPECT_EQ(v[j], 3.0 * j + 1.0) << j;
  }
  EXPECT_EQ(ctl.nonfinite_count(), 0);
}

// The sensitivity study's other bindings ([genome] segment_id = "segment", time = "seconds"): segment_ID
// is the index of the segment the joint turns (j + 1), time the step's start in seconds.
TEST(GenomeController, OtherTerminalBindingsShiftSegmentIdAndScaleTime) {
  Genome g;
  g.h = ex({n(Op::Mul), n(Op::Time), n(Op::SegmentId)});
  g.v = ex({n(Op::SegmentId)});
  GenomeController ctl(g, {.segment_id_offset = 1, .time_per_step = 1.0 / 20});
  std::vector<double> h(14), v(14);
  ctl.desired_angles(40, h, v);
  for (int j = 0; j < 14; ++j) {
    EXPECT_DOUBLE_EQ(h[j], 2.0 * (j + 1)) << j;
    EXPECT_EQ(v[j], j + 1.0) << j;
  }
}

TEST(GenomeController, NonFiniteOutputsBecomeZeroAndAreCounted) {
  Genome g;
  g.h = repeated_square(11);           // inf at every joint
  g.v = ex({n(Op::Cos), n(Op::Adf)});  // cos(inf) = NaN
  GenomeController ctl(g);
  std::vector<double> h(14, 9.0), v(14, 9.0);
  ctl.desired_angles(0, h, v);
  for (int j = 0; j < 14; ++j) {
    EXPECT_EQ(h[j], 0.0);
    EXPECT_EQ(v[j], 0.0);
  }
  EXPECT_EQ(ctl.nonfinite_count(), 28);
  ctl.desired_angles(1, h, v);
  EXPECT_EQ(ctl.nonfinite_count(), 56);
}

TEST(GenomeController, AdfSeesGenHBeforeTheNonFiniteGuard) {
  Genome g;
  g.h = repeated_square(11);                   // inf
  g.v = ex({n(Op::Div), c(1.0), n(Op::Adf)});  // 1 / inf = 0; it would be 1 / 0 -> 1 if ADF saw the guarded 0
  GenomeController ctl(g);
  std::vector<double> h(2), v(2);
  ctl.desired_angles(0, h, v);
  EXPECT_EQ(v[0], 0.0);
  EXPECT_EQ(ctl.nonfinite_count(), 2);  // only the two GenH values
}

TEST(GenomeController, RejectsMalformedGenome) {
  Genome g;
  g.h = ex({n(Op::Adf)});
  g.v = ex({n(Op::Time)});
  EXPECT_THROW(GenomeController{g}, std::invalid_argument);
}

}  // namespace
}  // namespace snakebot::gp
