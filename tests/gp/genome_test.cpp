// Tests for gp/genome.cpp.
// Genome trees: evaluation against hand-computed values, the controller of Fig. 2, structure queries and
// the canonical text.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "gp/genome.h"

namespace snakebot::gp {
namespace {

constexpr double kPi = std::numbers::pi;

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

TEST(GenomeEval, Terminals) {
  EXPECT_EQ(evaluate_expression(ex({n(Op::Time)}), 7.0, 3.0), 7.0);
  EXPECT_EQ(evaluate_expression(ex({n(Op::SegmentId)}), 7.0, 3.0), 3.0);
  EXPECT_EQ(evaluate_expression(ex({n(Op::Pi)}), 7.0, 3.0), kPi);
  EXPECT_EQ(evaluate_expression(ex({c(1.25)}), 7.0, 3.0), 1.25);
  EXPECT_EQ(evaluate_expression(ex({n(Op::Adf)}), 7.0, 3.0, -0.75), -0.75);
}

TEST(GenomeEval, EachFunctionWithOperandOrder) {
  // time = 6, segment_ID = 4: the first child is the left operand.
  EXPECT_DOUBLE_EQ(evaluate_expression(ex({n(Op::Sin), n(Op::Time)}), 6, 4), std::sin(6.0));
  EXPECT_DOUBLE_EQ(evaluate_expression(ex({n(Op::Cos), n(Op::SegmentId)}), 6, 4), std::cos(4.0));
  EXPECT_EQ(evaluate_expression(ex({n(Op::Add), n(Op::Time), n(Op::SegmentId)}), 6, 4), 10.0);
  EXPECT_EQ(evaluate_expression(ex({n(Op::Sub), n(Op::Time), n(Op::SegmentId)}), 6, 4), 2.0);
  EXPECT_EQ(evaluate_expression(ex({n(Op::Mul), n(Op::Time), n(Op::SegmentId)}), 6, 4), 24.0);
  EXPECT_EQ(evaluate_expression(ex({n(Op::Div), n(Op::Time), n(Op::SegmentId)}), 6, 4), 1.5);
}

TEST(GenomeEval, ProtectedDivision) {
  EXPECT_EQ(protected_div(5.0, 0.0), 1.0);
  EXPECT_EQ(protected_div(5.0, 1e-12), 1.0);
  EXPECT_EQ(protected_div(5.0, -1e-12), 1.0);
  EXPECT_EQ(protected_div(5.0, 1e-9), 5.0 / 1e-9);  // the threshold itself divides
  EXPECT_EQ(protected_div(5.0, 2.0), 2.5);
  // time / segment_ID at segment 0: the divisor is exactly 0.
  EXPECT_EQ(evaluate_expression(ex({n(Op::Div), n(Op::Time), n(Op::SegmentId)}), 6, 0), 1.0);
}

TEST(GenomeEval, NestedExample) {
  // sin(time * Pi / segment_ID) at time = 3, segment 4 = sin(3 pi / 4).
  const Expr e = ex({n(Op::Sin), n(Op::Div), n(Op::Mul), n(Op::Time), n(Op::Pi), n(Op::SegmentId)});
  EXPECT_DOUBLE_EQ(evaluate_expression(e, 3, 4), std::sin(3 * kPi / 4));
  // (add (sin time) 0.5) - (mul ADF (cos segment_ID)) at time 1, segment 2, ADF 0.5.
  const Expr f = ex(
      {n(Op::Sub), n(Op::Add), n(Op::Sin), n(Op::Time), c(0.5), n(Op::Mul), n(Op::Adf), n(Op::Cos), n(Op::SegmentId)});
  EXPECT_DOUBLE_EQ(evaluate_expression(f, 1, 2, 0.5), std::sin(1.0) + 0.5 - 0.5 * std::cos(2.0));
}

TEST(GenomeEval, DeepAndWideTreesNeedNoRecursion) {
  Expr chain;  // sin(sin(...sin(time)...)), 100000 deep
  chain.nodes.assign(100000, n(Op::Sin));
  chain.nodes.push_back(n(Op::Time));
  double expected = 0.5;
  for (int k = 0; k < 100000; ++k) expected = std::sin(expected);
  EXPECT_DOUBLE_EQ(evaluate_expression(chain, 0.5, 0), expected);

  Expr comb;  // (add (add ... 1 1) 1): evaluated backwards, the value stack holds every leaf at once
  const int adds = 5000;
  comb.nodes.assign(adds, n(Op::Add));
  comb.nodes.insert(comb.nodes.end(), adds + 1, c(1.0));
  EXPECT_EQ(evaluate_expression(comb, 0, 0), adds + 1.0);
}

TEST(GenomeEval, MalformedTreeIsAnErrorNotUndefinedBehaviour) {
  EXPECT_THROW(evaluate_expression(ex({n(Op::Add), n(Op::Time)}), 0, 0), std::invalid_argument);
  EXPECT_THROW(evaluate_expression(ex({n(Op::Time), n(Op::Time)}), 0, 0), std::invalid_argument);
  EXPECT_THROW(evaluate_expression(Expr{}, 0, 0), std::invalid_argument);
}

TEST(GenomeEval, NonFiniteValuesAreReturnedAsTheyAre) {
  EXPECT_TRUE(std::isinf(evaluate_expression(repeated_square(11), 0, 0)));
  Expr cos_inf = ex({n(Op::Cos)});
  const Expr inf = repeated_square(11);
  cos_inf.nodes.insert(cos_inf.nodes.end(), inf.nodes.begin(), inf.nodes.end());
  EXPECT_TRUE(std::isnan(evaluate_expression(cos_inf, 0, 0)));
}

TEST(GenomeStructure, DepthAndSubtreeEnd) {
  // (add (sin time) (mul Pi (cos 0.5)))
  const Expr e = ex({n(Op::Add), n(Op::Sin), n(Op::Time), n(Op::Mul), n(Op::Pi), n(Op::Cos), c(0.5)});
  EXPECT_EQ(subtree_end(e, 0), 7u);
  EXPECT_EQ(subtree_end(e, 1), 3u);
  EXPECT_EQ(subtree_end(e, 2), 3u);
  EXPECT_EQ(subtree_end(e, 3), 7u);
  EXPECT_EQ(subtree_end(e, 5), 7u);
  EXPECT_EQ(depth(e), 4);
  EXPECT_EQ(subtree_depth(e, 1), 2);
  EXPECT_EQ(subtree_depth(e, 3), 3);
  EXPECT_EQ(subtree_depth(e, 4), 1);
  EXPECT_EQ(depth(ex({n(Op::Time)})), 1);
  EXPECT_EQ(depth(Expr{}), 0);
  EXPECT_EQ(subtree_end(ex({n(Op::Add), n(Op::Time)}), 0), 2u);  // incomplete: runs to the end
}

TEST(GenomeStructure, WellFormed) {
  EXPECT_TRUE(well_formed(ex({n(Op::Add), n(Op::Time), c(2.0)}), Gene::H));
  EXPECT_TRUE(well_formed(ex({n(Op::Sin), n(Op::Adf)}), Gene::V));
  EXPECT_FALSE(well_formed(ex({n(Op::Sin), n(Op::Adf)}), Gene::H));  // ADF only in GenV
  EXPECT_FALSE(well_formed(Expr{}, Gene::V));
  EXPECT_FALSE(well_formed(ex({n(Op::Add), n(Op::Time)}), Gene::V));  // incomplete
  EXPECT_FALSE(well_formed(ex({n(Op::Time), n(Op::Pi)}), Gene::V));   // extra node
  EXPECT_FALSE(well_formed(ex({c(2.5)}), Gene::V));                   // out of [0, 2]
  EXPECT_FALSE(well_formed(ex({c(-0.1)}), Gene::V));
  EXPECT_FALSE(well_formed(ex({c(std::nan(""))}), Gene::V));
  EXPECT_FALSE(well_formed(ex({c(INFINITY)}), Gene::V));
  EXPECT_TRUE(well_formed(ex({c(0.0)}), Gene::H));
}

TEST(GenomeText, TagsRoundTrip) {
  for (const Op op :
       {Op::Sin, Op::Cos, Op::Add, Op::Sub, Op::Mul, Op::Div, Op::Time, Op::SegmentId, Op::Pi, Op::Const, Op::Adf}) {
    EXPECT_EQ(op_from_tag(tag(op)), op);
  }
  EXPECT_EQ(tag(Op::SegmentId), "segment_ID");
  EXPECT_EQ(op_from_tag("tan"), std::nullopt);
  EXPECT_EQ(op_from_tag("SIN"), std::nullopt);
}

TEST(GenomeText, Canonical) {
  Genome g;
  g.h = ex({n(Op::Add), n(Op::Sin), n(Op::Time), c(0.5)});
  g.v = ex({n(Op::Mul), n(Op::Adf), n(Op::Cos), n(Op::SegmentId)});
  EXPECT_EQ(canonical(g), "(H (add (sin time) 0.5)) (V (mul ADF (cos segment_ID)))");
  EXPECT_EQ(to_sexpr(ex({c(2.0)})), "2");
  EXPECT_EQ(to_sexpr(ex({n(Op::Div), n(Op::Pi), c(0.1)})), "(div Pi 0.1)");

  Genome other = g;
  other.h.nodes[3].value = std::nextafter(0.5, 1.0);  // one bit apart
  EXPECT_NE(canonical(g), canonical(other));
}

}  // namespace
}  // namespace snakebot::gp
