// Genome trees as flat prefix arrays: structure queries, evaluation and canonical text.
// Every walk here is iterative (a counter or value stack), never recursive over the array: a tree read
// from a file or grown by GP can be deep, and recursion depth would then be the program's stack size.
#include "gp/genome.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace snakebot::gp {

namespace {

constexpr std::array<std::string_view, 11> kTags = {"sin",  "cos",        "add", "sub",   "mul", "div",
                                                    "time", "segment_ID", "Pi",  "const", "ADF"};

// Counts, for every open function node on the path from the root, how many of its children are still
// to come. Feeding it the nodes of a prefix array one by one tells when each subtree is complete.
class OpenChildren {
 public:
  // Consumes one node; returns how many subtrees (this node's included) it completed.
  int push(Op op) {
    if (arity(op) > 0) {
      open_.push_back(arity(op));
      return 0;
    }
    int closed = 1;
    while (!open_.empty() && --open_.back() == 0) {
      open_.pop_back();
      ++closed;
    }
    return closed;
  }
  std::size_t depth() const { return open_.size(); }  // open ancestors of the next node
  bool empty() const { return open_.empty(); }

 private:
  std::vector<int> open_;
};

}  // namespace

int arity(Op op) {
  switch (op) {
    case Op::Sin:
    case Op::Cos: return 1;
    case Op::Add:
    case Op::Sub:
    case Op::Mul:
    case Op::Div: return 2;
    case Op::Time:
    case Op::SegmentId:
    case Op::Pi:
    case Op::Const:
    case Op::Adf: return 0;
  }
  throw std::logic_error("gp::arity: invalid Op");
}

std::string_view tag(Op op) {
  const auto i = static_cast<std::size_t>(op);
  if (i >= kTags.size()) throw std::logic_error("gp::tag: invalid Op");
  return kTags[i];
}

std::optional<Op> op_from_tag(std::string_view t) {
  const auto it = std::find(kTags.begin(), kTags.end(), t);
  if (it == kTags.end()) return std::nullopt;
  return static_cast<Op>(it - kTags.begin());
}

std::size_t subtree_end(const Expr& e, std::size_t i) {
  // `need` = nodes still owed to the subtree; each node pays one and owes its own children.
  std::size_t need = 1;
  for (; i < e.nodes.size(); ++i) {
    need += static_cast<std::size_t>(arity(e.nodes[i].op));
    if (--need == 0) return i + 1;
  }
  return e.nodes.size();  // incomplete array: the subtree runs off the end
}

int subtree_depth(const Expr& e, std::size_t i) {
  const std::size_t end = subtree_end(e, i);
  OpenChildren open;
  std::size_t deepest = 0;
  for (; i < end; ++i) {
    deepest = std::max(deepest, open.depth() + 1);
    open.push(e.nodes[i].op);
  }
  return static_cast<int>(deepest);
}

int depth(const Expr& e) { return e.nodes.empty() ? 0 : subtree_depth(e, 0); }

bool well_formed(const Expr& e, Gene g) {
  if (e.nodes.empty()) return false;
  std::size_t need = 1;
  for (const Node& n : e.nodes) {
    if (need == 0) return false;  // nodes after the tree is complete
    if (static_cast<std::size_t>(n.op) >= kTags.size()) return false;
    if (n.op == Op::Adf && g == Gene::H) return false;
    if (n.op == Op::Const && !(std::isfinite(n.value) && n.value >= 0.0 && n.value <= 2.0)) return false;
    need = need - 1 + static_cast<std::size_t>(arity(n.op));  // pays one, owes its children
  }
  return need == 0;
}

double protected_div(double x, double y) { return std::abs(y) < 1e-9 ? 1.0 : x / y; }

double evaluate_expression(const Expr& e, double time, double segment_id, double adf) {
  // Walking the prefix array backwards visits every node after its children, so a plain value stack
  // suffices; the first child's value ends up on top. Small trees use a stack buffer (no allocation in
  // the trial's inner loop), larger ones a vector.
  constexpr std::size_t kInline = 256;
  std::array<double, kInline> inline_buf;
  std::vector<double> heap_buf;
  double* stack = inline_buf.data();
  if (e.nodes.size() > kInline) {
    heap_buf.resize(e.nodes.size());
    stack = heap_buf.data();
  }
  std::size_t sp = 0;
  for (auto it = e.nodes.rbegin(); it != e.nodes.rend(); ++it) {
    const auto k = static_cast<std::size_t>(arity(it->op));
    if (sp < k) throw std::invalid_argument("gp::evaluate_expression: malformed tree");
    const double a = k >= 1 ? stack[sp - 1] : 0.0;  // first child
    const double b = k == 2 ? stack[sp - 2] : 0.0;  // second child
    sp -= k;
    double r = 0.0;
    switch (it->op) {
      case Op::Sin: r = std::sin(a); break;
      case Op::Cos: r = std::cos(a); break;
      case Op::Add: r = a + b; break;
      case Op::Sub: r = a - b; break;
      case Op::Mul: r = a * b; break;
      case Op::Div: r = protected_div(a, b); break;
      case Op::Time: r = time; break;
      case Op::SegmentId: r = segment_id; break;
      case Op::Pi: r = std::numbers::pi; break;
      case Op::Const: r = it->value; break;
      case Op::Adf: r = adf; break;
    }
    stack[sp++] = r;
  }
  if (sp != 1) throw std::invalid_argument("gp::evaluate_expression: malformed tree");
  return stack[0];
}

std::string to_sexpr(const Expr& e) {
  std::string out;
  OpenChildren open;
  for (const Node& n : e.nodes) {
    if (!open.empty()) out += ' ';
    if (arity(n.op) > 0) {
      out += '(';
      out += tag(n.op);
    } else if (n.op == Op::Const) {
      out += fmt::format("{}", n.value);  // shortest text that reads back as the same double
    } else {
      out += tag(n.op);
    }
    // A leaf closes itself (not printed) and every function subtree it completes (one ')' each).
    const int closed = open.push(n.op);
    for (int k = 1; k < closed; ++k) out += ')';
  }
  return out;
}

std::string canonical(const Genome& g) { return fmt::format("(H {}) (V {})", to_sexpr(g.h), to_sexpr(g.v)); }

}  // namespace snakebot::gp
