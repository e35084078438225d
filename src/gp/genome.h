#pragma once
// The genotype of the seed (Section 2.2): two algebraic expressions, GenH and GenV, over
// {sin, cos, +, -, *, /} and {time, segment_ID, Pi, constant in [0,2], ADF}. ADF may appear only in
// GenV and evaluates to GenH at the same (segment, time). A tree is stored as a flat prefix-order node
// array (fast to copy, compare, hash and evaluate); XML is its file format (gp/genome_xml.h).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace snakebot::gp {

enum class Op : std::uint8_t { Sin, Cos, Add, Sub, Mul, Div, Time, SegmentId, Pi, Const, Adf };

int arity(Op op);             // 0, 1 or 2
std::string_view tag(Op op);  // XML element name: "sin", "add", "segment_ID", "ADF"...
std::optional<Op> op_from_tag(std::string_view tag);

struct Node {
  Op op = Op::Const;
  double value = 0.0;  // only for Op::Const
  bool operator==(const Node&) const = default;
};

// Which of the two expressions a node belongs to: the grammar type of every node inside it.
// GenH's type excludes ADF; GenV's includes it (seed Section 2.2).
enum class Gene : std::uint8_t { H, V };

struct Expr {
  std::vector<Node> nodes;  // prefix order: node, then its children's subtrees left to right
  bool operator==(const Expr&) const = default;
};

struct Genome {
  Expr h;  // GenH: desired angle of the horizontal actuator (axis along world X)
  Expr v;  // GenV: desired angle of the vertical actuator (axis along world Z)
  const Expr& gene(Gene g) const { return g == Gene::H ? h : v; }
  Expr& gene(Gene g) { return g == Gene::H ? h : v; }
  bool operator==(const Genome&) const = default;
};

// Index one past the end of the subtree that starts at `i`.
std::size_t subtree_end(const Expr& e, std::size_t i);
// Depth of the tree (a single terminal has depth 1) and of the subtree at i.
int depth(const Expr& e);
int subtree_depth(const Expr& e, std::size_t i);
// True when the prefix array is one complete tree and, for Gene::H, contains no ADF.
bool well_formed(const Expr& e, Gene g);

// Protected operations (docs/GENOME.md): x / y is 1 when |y| < 1e-9 (Koza's convention).
double protected_div(double x, double y);

// Evaluates e at (time, segment_ID); `adf` is the value an ADF terminal takes (GenH at the same point).
double evaluate_expression(const Expr& e, double time, double segment_id, double adf = 0.0);

// A canonical text of the genome (S-expression with exact constants), used as a cache key and in logs.
std::string canonical(const Genome& g);
std::string to_sexpr(const Expr& e);

}  // namespace snakebot::gp
