// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The abstract syntax of LTLf formulas (De Giacomo and Vardi, "Linear Temporal Logic and Linear
/// Dynamic Logic on Finite Traces", IJCAI 2013), as the parser builds it and the translator
/// reads it. Formulas are immutable values that share their subformulas.

#include <algorithm>
#include <cstddef>
#include <initializer_list>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_set>
#include <utility>
#include <vector>

namespace sabpi::ltlf {

/// The syntax a formula is read in. Both share every operator but `X`:
/// - `standard`: `X` is strong next (false at the last position), `WX` weak next; `X[!]` is an
///   error that names the Spot syntax.
/// - `spot`: the reading of Spot's `ltlf2dfa` and of the public LTLf synthesis datasets: a bare
///   `X` is weak next, `X[!]` strong next; `WX` is an error that names the standard syntax.
enum class Syntax { standard, spot };

/// The operator at the root of a formula.
enum class Op {
  constant_true,
  constant_false,
  atom,
  negation,     ///< `! a`
  conjunction,  ///< `a & b & ...` (n-ary, at least two operands)
  disjunction,  ///< `a | b | ...` (n-ary, at least two operands)
  implication,  ///< `a -> b`
  equivalence,  ///< `a <-> b`
  strong_next,  ///< `X a` (standard), `X[!] a` (Spot): a next position exists and satisfies a
  weak_next,    ///< `WX a` (standard), `X a` (Spot): no next position, or it satisfies a
  eventually,   ///< `F a`
  always,       ///< `G a`
  until,        ///< `a U b`
  release,      ///< `a R b`
  weak_until,   ///< `a W b`, that is `(a U b) | G a`
};

/// The number of operands an operator takes (2 stands for "two or more" for the n-ary ones).
constexpr std::size_t arity(Op op) noexcept {
  switch (op) {
    case Op::constant_true:
    case Op::constant_false:
    case Op::atom:
      return 0;
    case Op::negation:
    case Op::strong_next:
    case Op::weak_next:
    case Op::eventually:
    case Op::always:
      return 1;
    default:
      return 2;
  }
}

namespace detail {
struct FormulaNode;
}

/// \brief An LTLf formula: an immutable tree whose nodes are shared between copies.
///
/// Build one with `parse` (parser.hpp) or with the factories below. Copying is O(1).
class Formula {
 public:
  /// The formula `true`.
  Formula();

  /// The atom `name` (not checked against the lexical rules: the parser does that).
  static Formula atom(std::string name);
  /// `true` or `false`.
  static Formula constant(bool value);
  /// `op` applied to `operands`; throws std::invalid_argument if their number does not fit.
  static Formula make(Op op, std::vector<Formula> operands);
  static Formula make(Op op, std::initializer_list<Formula> operands) {
    return make(op, std::vector<Formula>(operands));
  }

  /// The operator at the root.
  Op op() const noexcept;
  /// The atom's name (empty unless `op() == Op::atom`).
  const std::string& name() const noexcept;
  /// The operands, in order.
  const std::vector<Formula>& operands() const noexcept;
  /// The length of the longest root-to-leaf path (an atom has depth 1).
  std::size_t depth() const noexcept;
  /// The number of nodes in the tree (shared subtrees counted once per occurrence).
  std::size_t size() const noexcept;

  /// The formula in the standard syntax, parenthesised so that `parse` reads it back unchanged.
  std::string to_string() const;

  /// Structural equality.
  friend bool operator==(const Formula& a, const Formula& b) noexcept;

  /// The node's address: equal for copies of one formula (a key for memo tables).
  const void* identity() const noexcept { return node_.get(); }

 private:
  explicit Formula(std::shared_ptr<const detail::FormulaNode> node) : node_(std::move(node)) {}
  std::shared_ptr<const detail::FormulaNode> node_;
};

namespace detail {

struct FormulaNode {
  Op op = Op::constant_true;
  std::string name;
  std::vector<Formula> operands;
  std::size_t depth = 1;
  std::size_t size = 1;
};

inline const FormulaNode& true_node() {
  static const FormulaNode node{};
  return node;
}

// Binding strength in the standard syntax, tightest highest; used to parenthesise output.
inline int precedence(Op op) noexcept {
  switch (op) {
    case Op::equivalence:
      return 1;
    case Op::implication:
      return 2;
    case Op::disjunction:
      return 3;
    case Op::conjunction:
      return 4;
    case Op::until:
    case Op::release:
    case Op::weak_until:
      return 5;
    case Op::negation:
    case Op::strong_next:
    case Op::weak_next:
    case Op::eventually:
    case Op::always:
      return 6;
    default:
      return 7;
  }
}

inline const char* symbol(Op op) noexcept {
  switch (op) {
    case Op::constant_true:
      return "true";
    case Op::constant_false:
      return "false";
    case Op::negation:
      return "!";
    case Op::conjunction:
      return "&";
    case Op::disjunction:
      return "|";
    case Op::implication:
      return "->";
    case Op::equivalence:
      return "<->";
    case Op::strong_next:
      return "X";
    case Op::weak_next:
      return "WX";
    case Op::eventually:
      return "F";
    case Op::always:
      return "G";
    case Op::until:
      return "U";
    case Op::release:
      return "R";
    case Op::weak_until:
      return "W";
    default:
      return "";
  }
}

inline void append_formula(std::string& out, const Formula& f) {
  const Op op = f.op();
  if (op == Op::atom) {
    out += f.name();
    return;
  }
  if (arity(op) == 0) {
    out += symbol(op);
    return;
  }
  if (arity(op) == 1) {
    out += symbol(op);
    out += ' ';
    const Formula& sub = f.operands()[0];
    const bool paren = precedence(sub.op()) < precedence(op);
    if (paren) out += '(';
    append_formula(out, sub);
    if (paren) out += ')';
    return;
  }
  // Binary and n-ary operators: every operand that is itself binary is parenthesised, which is
  // unambiguous whatever the associativity.
  bool first = true;
  for (const Formula& sub : f.operands()) {
    if (!first) {
      out += ' ';
      out += symbol(op);
      out += ' ';
    }
    first = false;
    const bool paren = arity(sub.op()) == 2;
    if (paren) out += '(';
    append_formula(out, sub);
    if (paren) out += ')';
  }
}

}  // namespace detail

inline Formula::Formula()
    : node_(std::shared_ptr<const detail::FormulaNode>(std::shared_ptr<void>{},
                                                       &detail::true_node())) {}

inline Formula Formula::atom(std::string name) {
  auto node = std::make_shared<detail::FormulaNode>();
  node->op = Op::atom;
  node->name = std::move(name);
  return Formula(std::move(node));
}

inline Formula Formula::constant(bool value) {
  if (value) return Formula();
  auto node = std::make_shared<detail::FormulaNode>();
  node->op = Op::constant_false;
  return Formula(std::move(node));
}

inline Formula Formula::make(Op op, std::vector<Formula> operands) {
  const std::size_t want = arity(op);
  const bool nary = op == Op::conjunction || op == Op::disjunction;
  if (op == Op::atom || (nary ? operands.size() < 2 : operands.size() != want)) {
    throw std::invalid_argument("sabpi::ltlf::Formula::make: wrong number of operands for '" +
                                std::string(detail::symbol(op)) + "'");
  }
  if (want == 0) return op == Op::constant_true ? Formula() : constant(false);
  auto node = std::make_shared<detail::FormulaNode>();
  node->op = op;
  std::size_t depth = 0;
  std::size_t size = 1;
  for (const Formula& sub : operands) {
    depth = std::max(depth, sub.depth());
    size += sub.size();
  }
  node->depth = depth + 1;
  node->size = size;
  node->operands = std::move(operands);
  return Formula(std::move(node));
}

inline Op Formula::op() const noexcept {
  return node_->op;
}
inline const std::string& Formula::name() const noexcept {
  return node_->name;
}
inline const std::vector<Formula>& Formula::operands() const noexcept {
  return node_->operands;
}
inline std::size_t Formula::depth() const noexcept {
  return node_->depth;
}
inline std::size_t Formula::size() const noexcept {
  return node_->size;
}

inline std::string Formula::to_string() const {
  std::string out;
  detail::append_formula(out, *this);
  return out;
}

inline bool operator==(const Formula& a, const Formula& b) noexcept {
  if (a.node_ == b.node_) return true;
  if (a.op() != b.op() || a.name() != b.name() || a.operands().size() != b.operands().size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.operands().size(); ++i) {
    if (!(a.operands()[i] == b.operands()[i])) return false;
  }
  return true;
}

/// The formula's atoms in order of first appearance (left to right in the text): the order in
/// which `to_dfa` assigns them letter bits.
inline std::vector<std::string> atoms(const Formula& f) {
  std::vector<std::string> out;
  std::unordered_set<std::string> seen;
  std::vector<const Formula*> stack{&f};
  while (!stack.empty()) {
    const Formula* g = stack.back();
    stack.pop_back();
    if (g->op() == Op::atom) {
      if (seen.insert(g->name()).second) out.push_back(g->name());
      continue;
    }
    for (auto it = g->operands().rbegin(); it != g->operands().rend(); ++it) stack.push_back(&*it);
  }
  return out;
}

}  // namespace sabpi::ltlf
