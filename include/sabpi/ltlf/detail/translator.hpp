// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// LTLf to minimal DFA by formula progression with symbolic letters.
///
/// A DFA state is a pair (psi, acc): psi is the obligation on the rest of the trace, read on
/// non-empty continuations, and acc says whether the trace read so far satisfies the formula.
/// Reading a letter turns psi into a residue (P, L): P the obligation on the rest, L whether psi
/// holds if the trace ends at this letter (X false, WX true). The residue as a function of the
/// letter is a decision diagram over the atoms, built compositionally from the next normal form
/// (a U b == b | (a & X(a U b)), a R b == b & (a | WX(a R b))) with apply on diagrams, so that
/// no letter is enumerated; the successor is the state (P, L). This is the progression of
/// Bacchus and Kabanza (AIJ 2000) with the end-of-trace check of LTLf (De Giacomo and Vardi,
/// IJCAI 2013), made symbolic in the letters as in Spot's and lydia's BDD-based constructions.
///
/// Obligations are kept in canonical DNF over the temporal subformulas (they are monotone
/// there), with absorption and a sound syntactic implication test (b |= a U b, a R b |= b, ...),
/// which bounds the number of states and keeps semantically equal ones mostly merged. The state
/// space is then minimised by Moore's partition refinement on the decision diagrams.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <sabpi/automaton/detail/decision_diagram.hpp>
#include <sabpi/automaton/detail/dfa_data.hpp>
#include <sabpi/ltlf/formula.hpp>

namespace sabpi::ltlf {

/// How `to_dfa` translates (docs/ltlf.md, "Translation").
enum class TranslationMethod {
  /// Progression within `progression_budget` steps; beyond that, for a connective at the top,
  /// `product`; otherwise the compositional translation within `compositional_budget` steps,
  /// and beyond that progression again, bounded by `max_states` only.
  automatic,
  /// Formula progression (<sabpi/ltlf/detail/translator.hpp>) only.
  progression,
  /// Bottom-up backward automata (<sabpi/ltlf/detail/compositional.hpp>) only.
  compositional,
  /// The connectives at the top (`!`, `&`, `|`, `->`, `<->`) by products of the operands'
  /// minimal DFAs (<sabpi/ltlf/detail/boolean_product.hpp>), the operands below them by
  /// `automatic`.
  product,
};

/// Limits and method of `to_dfa`.
struct TranslationParams {
  /// The most states `to_dfa` may build: states explored by the progression, or states of one
  /// subformula's automaton or of the result in the compositional translation; beyond it
  /// `to_dfa` throws std::length_error.
  std::size_t max_states = 2'000'000;
  TranslationMethod method = TranslationMethod::automatic;
  /// In `automatic`, the elementary steps (diagram nodes built, implication tests) after which
  /// the first progression gives way (about 10 ms).
  std::size_t progression_budget = 200'000;
  /// In `automatic`, the elementary steps (diagram nodes built or visited) after which the
  /// compositional translation gives way (about a quarter of a second).
  std::size_t compositional_budget = 5'000'000;
};

}  // namespace sabpi::ltlf

namespace sabpi::ltlf::detail {

/// Thrown by a translator past its work budget (the automatic method then tries the next
/// leg of its race).
struct WorkBudgetExceeded : std::runtime_error {
  WorkBudgetExceeded() : std::runtime_error("sabpi::ltlf::to_dfa: work budget exceeded") {}
};

using Id = std::uint32_t;
inline constexpr Id no_atom = std::numeric_limits<Id>::max();

// Negation normal form with next normal form markers: `next` / `wnext` are X / WX.
enum class NOp : std::uint8_t { ff, tt, lit, nlit, next, wnext, until, release, conj, disj };

struct NNode {
  NOp op;
  Id atom;
  std::vector<Id> kids;
};

/// Hash-consed NNF formulas; ids 0 and 1 are false and true.
class FormulaStore {
 public:
  static constexpr Id ff = 0;
  static constexpr Id tt = 1;

  FormulaStore() {
    intern(NOp::ff, no_atom, {});
    intern(NOp::tt, no_atom, {});
  }

  const NNode& node(Id f) const { return nodes_[f]; }
  std::size_t size() const { return nodes_.size(); }

  Id literal(Id atom, bool positive) { return intern(positive ? NOp::lit : NOp::nlit, atom, {}); }

  Id next(Id f) { return f == ff ? ff : intern(NOp::next, no_atom, {f}); }
  Id wnext(Id f) { return f == tt ? tt : intern(NOp::wnext, no_atom, {f}); }

  Id until(Id a, Id b) {
    if (b == tt || b == ff) return b;
    if (a == ff) return b;
    return intern(NOp::until, no_atom, {a, b});
  }

  Id release(Id a, Id b) {
    if (b == tt || b == ff) return b;
    if (a == tt) return b;
    return intern(NOp::release, no_atom, {a, b});
  }

  Id conj(std::vector<Id> kids) { return junction(NOp::conj, std::move(kids)); }
  Id disj(std::vector<Id> kids) { return junction(NOp::disj, std::move(kids)); }

 private:
  struct KeyHash {
    std::size_t operator()(const NNode& n) const noexcept {
      std::uint64_t h = static_cast<std::uint64_t>(n.op) * 0x9E3779B97F4A7C15ull + n.atom;
      for (Id k : n.kids) h = (h ^ k) * 0xBF58476D1CE4E5B9ull + 0x94D049BB133111EBull;
      return static_cast<std::size_t>(h ^ (h >> 31));
    }
  };
  struct KeyEq {
    bool operator()(const NNode& a, const NNode& b) const noexcept {
      return a.op == b.op && a.atom == b.atom && a.kids == b.kids;
    }
  };

  Id intern(NOp op, Id atom, std::vector<Id> kids) {
    NNode n{op, atom, std::move(kids)};
    auto it = unique_.find(n);
    if (it != unique_.end()) return it->second;
    const Id id = static_cast<Id>(nodes_.size());
    nodes_.push_back(n);
    unique_.emplace(std::move(n), id);
    return id;
  }

  // n-ary and / or: flattened, sorted, deduplicated, constants absorbed, complementary
  // literals detected.
  Id junction(NOp op, std::vector<Id> kids) {
    const Id unit = op == NOp::conj ? tt : ff;
    const Id zero = op == NOp::conj ? ff : tt;
    std::vector<Id> flat;
    flat.reserve(kids.size());
    for (Id k : kids) {
      if (k == zero) return zero;
      if (k == unit) continue;
      if (nodes_[k].op == op) {
        flat.insert(flat.end(), nodes_[k].kids.begin(), nodes_[k].kids.end());
      } else {
        flat.push_back(k);
      }
    }
    std::sort(flat.begin(), flat.end());
    flat.erase(std::unique(flat.begin(), flat.end()), flat.end());
    for (Id k : flat) {
      if (nodes_[k].op != NOp::lit) continue;
      const auto it = unique_.find(NNode{NOp::nlit, nodes_[k].atom, {}});
      if (it != unique_.end() && std::binary_search(flat.begin(), flat.end(), it->second)) {
        return zero;
      }
    }
    if (flat.empty()) return unit;
    if (flat.size() == 1) return flat.front();
    return intern(op, no_atom, std::move(flat));
  }

  std::vector<NNode> nodes_;
  std::unordered_map<NNode, Id, KeyHash, KeyEq> unique_;
};

/// One translation: the store, the memo tables and the explored state space.
class Translator {
 public:
  /// `max_work` bounds the elementary steps (diagram nodes built, implication tests, states);
  /// beyond it `run` throws `WorkBudgetExceeded`. Letter bit k is `atom_order[k]`, by default
  /// `atoms(formula)`; a subformula is translated with its whole formula's atoms.
  Translator(const Formula& formula, TranslationParams params,
             std::size_t max_work = std::numeric_limits<std::size_t>::max(),
             std::vector<std::string> atom_order = {})
      : params_(params), max_work_(max_work) {
    atoms_ = atom_order.empty() ? ltlf::atoms(formula) : std::move(atom_order);
    for (std::size_t i = 0; i < atoms_.size(); ++i) atom_index_.emplace(atoms_[i], Id(i));
    root_ = nnf(formula, true);
    false_leaf_ = sabpi::detail::dd_leaf(residue(FormulaStore::ff, false));
    true_leaf_ = sabpi::detail::dd_leaf(residue(FormulaStore::tt, true));
  }

  sabpi::detail::DfaData run() {
    // The initial state's acceptance only concerns the empty trace, which the planner never
    // produces: explore both, keep the one with the smaller minimal DFA (false on a tie).
    const std::uint32_t init_false = state_of(root_, false);
    const std::uint32_t init_true = state_of(root_, true);
    while (explored_ < formulas_.size()) {
      const std::uint32_t s = static_cast<std::uint32_t>(explored_++);
      roots_.push_back(transitions(step(formulas_[s])));
    }
    const std::vector<std::uint32_t> cls = minimise();
    const std::size_t n_false = reachable_classes(cls, init_false).order.size();
    const std::size_t n_true = reachable_classes(cls, init_true).order.size();
    return quotient(cls, n_true < n_false ? init_true : init_false);
  }

 private:
  // ---- NNF of the parsed formula ----------------------------------------------------------
  Id nnf(const Formula& f, bool pos) {
    const auto key = std::make_pair(f.identity(), pos);
    if (auto it = nnf_memo_.find(key); it != nnf_memo_.end()) return it->second;
    const Id id = nnf_uncached(f, pos);
    nnf_memo_.emplace(key, id);
    return id;
  }

  Id nnf_uncached(const Formula& f, bool pos) {
    FormulaStore& s = store_;
    const auto& ops = f.operands();
    auto sub = [&](std::size_t i, bool p) { return nnf(ops[i], p); };
    switch (f.op()) {
      case Op::constant_true:
        return pos ? FormulaStore::tt : FormulaStore::ff;
      case Op::constant_false:
        return pos ? FormulaStore::ff : FormulaStore::tt;
      case Op::atom:
        return s.literal(atom_index_.at(f.name()), pos);
      case Op::negation:
        return sub(0, !pos);
      case Op::conjunction:
      case Op::disjunction: {
        std::vector<Id> kids;
        for (std::size_t i = 0; i < ops.size(); ++i) kids.push_back(sub(i, pos));
        return (f.op() == Op::conjunction) == pos ? s.conj(std::move(kids))
                                                  : s.disj(std::move(kids));
      }
      case Op::implication:
        return pos ? s.disj({sub(0, false), sub(1, true)}) : s.conj({sub(0, true), sub(1, false)});
      case Op::equivalence:
        return pos ? s.disj({s.conj({sub(0, true), sub(1, true)}),
                             s.conj({sub(0, false), sub(1, false)})})
                   : s.disj({s.conj({sub(0, true), sub(1, false)}),
                             s.conj({sub(0, false), sub(1, true)})});
      case Op::strong_next:
        return pos ? s.next(sub(0, true)) : s.wnext(sub(0, false));
      case Op::weak_next:
        return pos ? s.wnext(sub(0, true)) : s.next(sub(0, false));
      case Op::eventually:
        return pos ? s.until(FormulaStore::tt, sub(0, true))
                   : s.release(FormulaStore::ff, sub(0, false));
      case Op::always:
        return pos ? s.release(FormulaStore::ff, sub(0, true))
                   : s.until(FormulaStore::tt, sub(0, false));
      case Op::until:
        return pos ? s.until(sub(0, true), sub(1, true)) : s.release(sub(0, false), sub(1, false));
      case Op::release:
        return pos ? s.release(sub(0, true), sub(1, true)) : s.until(sub(0, false), sub(1, false));
      case Op::weak_until:
        // a W b == b R (b | a); its negation !b U (!b & !a).
        return pos ? s.release(sub(1, true), s.disj({sub(1, true), sub(0, true)}))
                   : s.until(sub(1, false), s.conj({sub(1, false), sub(0, false)}));
    }
    return FormulaStore::ff;
  }

  // ---- one step ---------------------------------------------------------------------------
  // A residue is what a formula leaves once the current letter is known: the obligation P on
  // the rest of the trace (canonical) and L, whether the formula holds if the trace ends here.
  // Residues combine componentwise: (P1, L1) & (P2, L2) == (P1 & P2, L1 & L2), the same for |.
  std::uint32_t residue(Id obligation, bool last) {
    const std::uint64_t key = (std::uint64_t{obligation} << 1) | (last ? 1u : 0u);
    auto [it, inserted] =
        residue_ids_.try_emplace(key, static_cast<std::uint32_t>(residues_.size()));
    if (inserted) residues_.emplace_back(obligation, last);
    return it->second;
  }

  sabpi::detail::DdRef residue_leaf(Id obligation, bool last) {
    return sabpi::detail::dd_leaf(residue(canonical(obligation), last));
  }

  // u & v (conj) or u | v on diagrams whose leaves are residues.
  sabpi::detail::DdRef apply(bool conj, sabpi::detail::DdRef u, sabpi::detail::DdRef v) {
    using sabpi::detail::dd_is_leaf;
    using sabpi::detail::dd_value;
    const sabpi::detail::DdRef zero = conj ? false_leaf_ : true_leaf_;
    const sabpi::detail::DdRef unit = conj ? true_leaf_ : false_leaf_;
    if (u == zero || v == zero) return zero;
    if (u == unit || u == v) return v;
    if (v == unit) return u;
    if (u > v) std::swap(u, v);
    const std::uint64_t key = (std::uint64_t{u} << 32) | v;
    auto& memo = conj ? and_memo_ : or_memo_;
    if (auto it = memo.find(key); it != memo.end()) return it->second;
    spend(1);
    sabpi::detail::DdRef out;
    if (dd_is_leaf(u) && dd_is_leaf(v)) {
      const auto [pu, lu] = residues_[dd_value(u)];
      const auto [pv, lv] = residues_[dd_value(v)];
      out = conj ? residue_leaf(store_.conj({pu, pv}), lu && lv)
                 : residue_leaf(store_.disj({pu, pv}), lu || lv);
    } else {
      const std::uint32_t var = std::min(dd_is_leaf(u) ? no_atom : step_table_.node(u).var,
                                         dd_is_leaf(v) ? no_atom : step_table_.node(v).var);
      auto branch = [&](sabpi::detail::DdRef r, bool hi) {
        if (dd_is_leaf(r) || step_table_.node(r).var != var) return r;
        return hi ? step_table_.node(r).hi : step_table_.node(r).lo;
      };
      const sabpi::detail::DdRef lo = apply(conj, branch(u, false), branch(v, false));
      const sabpi::detail::DdRef hi = apply(conj, branch(u, true), branch(v, true));
      out = step_table_.make(var, lo, hi);
    }
    memo.emplace(key, out);
    return out;
  }

  // The formula's residue as a function of the current letter, by the next normal form
  // a U b == b | (a & X(a U b)), a R b == b & (a | WX(a R b)).
  sabpi::detail::DdRef step(Id f) {
    if (auto it = step_memo_.find(f); it != step_memo_.end()) return it->second;
    const NNode n = store_.node(f);
    sabpi::detail::DdRef out = false_leaf_;
    switch (n.op) {
      case NOp::ff:
        out = false_leaf_;
        break;
      case NOp::tt:
        out = true_leaf_;
        break;
      case NOp::lit:
        out = step_table_.make(n.atom, false_leaf_, true_leaf_);
        break;
      case NOp::nlit:
        out = step_table_.make(n.atom, true_leaf_, false_leaf_);
        break;
      case NOp::next:
        out = residue_leaf(n.kids[0], false);
        break;
      case NOp::wnext:
        out = residue_leaf(n.kids[0], true);
        break;
      case NOp::until:
        out = apply(false, step(n.kids[1]), apply(true, step(n.kids[0]), residue_leaf(f, false)));
        break;
      case NOp::release:
        out = apply(true, step(n.kids[1]), apply(false, step(n.kids[0]), residue_leaf(f, true)));
        break;
      case NOp::conj:
      case NOp::disj: {
        const bool conj = n.op == NOp::conj;
        out = conj ? true_leaf_ : false_leaf_;
        for (Id k : n.kids) out = apply(conj, out, step(k));
        break;
      }
    }
    step_memo_.emplace(f, out);
    return out;
  }

  // ---- canonical DNF ----------------------------------------------------------------------
  using Term = std::vector<Id>;  // sorted ids of non-junction formulas
  using Dnf = std::vector<Term>;

  bool consistent(const Term& t) const {
    for (Id k : t) {
      const NNode& n = store_.node(k);
      if (n.op != NOp::lit) continue;
      for (Id j : t) {
        const NNode& m = store_.node(j);
        if (m.op == NOp::nlit && m.atom == n.atom) return false;
      }
    }
    return true;
  }

  // A sound, incomplete test of x |= y (on every non-empty trace), by the rules
  // b |= a U b, a R b |= b, monotonicity of U R X WX & |, and the cases of U at position 0.
  bool implies(Id x, Id y) {
    if (x == y || y == FormulaStore::tt || x == FormulaStore::ff) return true;
    const std::uint64_t key = (std::uint64_t{x} << 32) | y;
    spend(1);  // memo hits too: they are most of the calls
    if (auto it = implies_memo_.find(key); it != implies_memo_.end()) return it->second;
    implies_memo_.emplace(key, false);  // guards against cycles; overwritten below
    const NNode a = store_.node(x);
    const NNode b = store_.node(y);
    bool out = false;
    if (b.op == NOp::conj) {
      out = std::all_of(b.kids.begin(), b.kids.end(), [&](Id k) { return implies(x, k); });
    } else if (a.op == NOp::disj) {
      out = std::all_of(a.kids.begin(), a.kids.end(), [&](Id k) { return implies(k, y); });
    } else if (a.op == NOp::conj &&
               std::any_of(a.kids.begin(), a.kids.end(), [&](Id k) { return implies(k, y); })) {
      out = true;
    } else if (b.op == NOp::disj &&
               std::any_of(b.kids.begin(), b.kids.end(), [&](Id k) { return implies(x, k); })) {
      out = true;
    } else if (b.op == NOp::until && implies(x, b.kids[1])) {
      out = true;
    } else if (a.op == NOp::release && implies(a.kids[1], y)) {
      out = true;
    } else if (a.op == NOp::until && implies(a.kids[0], y) && implies(a.kids[1], y)) {
      out = true;
    } else if (b.op == NOp::release && implies(x, b.kids[0]) && implies(x, b.kids[1])) {
      out = true;
    } else if ((a.op == NOp::until && b.op == NOp::until) ||
               (a.op == NOp::release && b.op == NOp::release)) {
      out = implies(a.kids[0], b.kids[0]) && implies(a.kids[1], b.kids[1]);
    } else if ((a.op == NOp::next || a.op == NOp::wnext) && b.op == NOp::wnext) {
      out = implies(a.kids[0], b.kids[0]);
    } else if (a.op == NOp::next && b.op == NOp::next) {
      out = implies(a.kids[0], b.kids[0]);
    }
    implies_memo_[key] = out;
    return out;
  }

  // Whether term t implies term s: every conjunct of s follows from one of t.
  bool term_implies(const Term& t, const Term& s) {
    for (Id y : s) {
      if (!std::any_of(t.begin(), t.end(), [&](Id x) { return implies(x, y); })) return false;
    }
    return true;
  }

  // Drops conjuncts implied by another conjunct (x & y == x when x |= y), one at a time so
  // that each removal is justified by a conjunct still present.
  Term reduce(Term t) {
    for (std::size_t i = 0; i < t.size();) {
      bool drop = false;
      for (std::size_t j = 0; j < t.size() && !drop; ++j) drop = j != i && implies(t[j], t[i]);
      if (drop) {
        t.erase(t.begin() + std::ptrdiff_t(i));
      } else {
        ++i;
      }
    }
    return t;
  }

  // Drops terms that imply another term (x | y == y when x |= y), in a canonical order, one at
  // a time against the terms still present.
  Dnf absorb(Dnf d) {
    std::sort(d.begin(), d.end(), [](const Term& a, const Term& b) {
      return a.size() != b.size() ? a.size() < b.size() : a < b;
    });
    d.erase(std::unique(d.begin(), d.end()), d.end());
    spend(d.size() * d.size());
    std::vector<char> gone(d.size(), 0);
    for (std::size_t i = d.size(); i-- > 0;) {
      for (std::size_t j = 0; j < d.size(); ++j) {
        if (j != i && !gone[j] && term_implies(d[i], d[j])) {
          gone[i] = 1;
          break;
        }
      }
    }
    Dnf out;
    for (std::size_t i = 0; i < d.size(); ++i) {
      if (!gone[i]) out.push_back(std::move(d[i]));
    }
    return out;
  }

  // The canonical DNF of f, or null when it has more than dnf_limit terms (a conjunction of
  // disjunctions, e.g. a chain of <->, can have exponentially many).
  static constexpr std::size_t dnf_limit = 256;

  const Dnf* dnf(Id f) {
    if (auto it = dnf_memo_.find(f); it != dnf_memo_.end()) {
      return it->second.has_value() ? &*it->second : nullptr;
    }
    const NNode n = store_.node(f);
    std::optional<Dnf> out(std::in_place);
    switch (n.op) {
      case NOp::ff:
        break;
      case NOp::tt:
        out->push_back({});
        break;
      case NOp::disj:
        for (Id k : n.kids) {
          const Dnf* d = dnf(k);
          if (d == nullptr || out->size() + d->size() > 4 * dnf_limit) {
            out.reset();
            break;
          }
          out->insert(out->end(), d->begin(), d->end());
        }
        if (out) *out = absorb(std::move(*out));
        break;
      case NOp::conj:
        out->push_back({});
        for (Id k : n.kids) {
          const Dnf* d = dnf(k);
          if (d == nullptr || out->size() * d->size() > 4 * dnf_limit) {
            out.reset();
            break;
          }
          Dnf product;
          spend(out->size() * d->size());
          for (const Term& x : *out) {
            for (const Term& y : *d) {
              Term t;
              std::set_union(x.begin(), x.end(), y.begin(), y.end(), std::back_inserter(t));
              if (consistent(t)) product.push_back(reduce(std::move(t)));
            }
          }
          *out = absorb(std::move(product));
          if (out->empty()) break;
        }
        break;
      default:
        out->push_back({f});
        break;
    }
    if (out && out->size() > dnf_limit) out.reset();
    auto& slot = dnf_memo_.emplace(f, std::move(out)).first->second;
    return slot.has_value() ? &*slot : nullptr;
  }

  // The obligation in canonical form; one whose DNF is too large stays as it is (flattened,
  // sorted), which keeps the translation polynomial on such formulas at the price of possibly
  // more (unminimised) states.
  Id canonical(Id f) {
    if (auto it = canonical_memo_.find(f); it != canonical_memo_.end()) return it->second;
    const Dnf* d = dnf(f);
    Id out = f;
    if (d != nullptr) {
      std::vector<Id> terms;
      for (const Term& t : *d) terms.push_back(store_.conj(t));
      out = store_.disj(std::move(terms));
    }
    canonical_memo_.emplace(f, out);
    return out;
  }

  // ---- exploration ------------------------------------------------------------------------
  std::uint32_t state_of(Id obligation, bool acc) {
    const std::uint64_t key = (std::uint64_t{obligation} << 1) | (acc ? 1u : 0u);
    auto [it, inserted] = states_.try_emplace(key, static_cast<std::uint32_t>(formulas_.size()));
    if (inserted) {
      if (formulas_.size() >= params_.max_states) {
        throw std::length_error("sabpi::ltlf::to_dfa: more than " +
                                std::to_string(params_.max_states) +
                                " states explored (TranslationParams::max_states)");
      }
      formulas_.push_back(obligation);
      accepting_.push_back(acc ? 1 : 0);
    }
    return it->second;
  }

  // A state's transition diagram: its step diagram with residues replaced by states.
  sabpi::detail::DdRef transitions(sabpi::detail::DdRef r) {
    if (sabpi::detail::dd_is_leaf(r)) {
      const auto [obligation, last] = residues_[sabpi::detail::dd_value(r)];
      return sabpi::detail::dd_leaf(state_of(obligation, last));
    }
    if (auto it = transitions_memo_.find(r); it != transitions_memo_.end()) return it->second;
    const sabpi::detail::DdNode node = step_table_.node(r);
    const sabpi::detail::DdRef lo = transitions(node.lo);
    const sabpi::detail::DdRef hi = transitions(node.hi);
    const sabpi::detail::DdRef out = table_.make(node.var, lo, hi);
    transitions_memo_.emplace(r, out);
    return out;
  }

  // ---- minimisation -----------------------------------------------------------------------
  static constexpr sabpi::detail::DdRef no_ref = 0xFFFFFFFFu;  // a leaf value never used

  // Moore's refinement: the class of a state is (acceptance, its diagram with leaves replaced
  // by their classes); the unique table makes equal diagrams equal references.
  std::vector<std::uint32_t> minimise() const {
    const std::size_t n = formulas_.size();
    std::vector<std::uint32_t> cls(n);
    std::size_t count = 0;
    {
      bool seen[2] = {false, false};
      for (std::size_t s = 0; s < n; ++s) {
        cls[s] = accepting_[s];
        seen[accepting_[s]] = true;
      }
      count = std::size_t{seen[0]} + std::size_t{seen[1]};
      if (count == 1) std::fill(cls.begin(), cls.end(), 0);
    }
    std::vector<sabpi::detail::DdRef> memo;
    while (true) {
      sabpi::detail::DdTable sig;
      memo.assign(table_.size(), no_ref);
      std::unordered_map<std::uint64_t, std::uint32_t> ids;
      std::vector<std::uint32_t> next(n);
      for (std::size_t s = 0; s < n; ++s) {
        const sabpi::detail::DdRef r = relabel(roots_[s], cls, sig, memo);
        const std::uint64_t key = (std::uint64_t{cls[s]} << 32) | r;
        next[s] = ids.try_emplace(key, static_cast<std::uint32_t>(ids.size())).first->second;
      }
      const std::size_t new_count = ids.size();
      cls = std::move(next);
      if (new_count == count) return cls;
      count = new_count;
    }
  }

  sabpi::detail::DdRef relabel(sabpi::detail::DdRef r, const std::vector<std::uint32_t>& map,
                               sabpi::detail::DdTable& out,
                               std::vector<sabpi::detail::DdRef>& memo) const {
    return sabpi::detail::dd_relabel(table_, r, map, out, memo);
  }

  // Classes reachable from `start`'s class, in breadth-first order of discovery (successors
  // in diagram order, low branch first).
  struct Reachable {
    std::vector<std::uint32_t> order;            // classes, in order of discovery
    std::vector<std::uint32_t> representatives;  // a state of each
  };

  Reachable reachable_classes(const std::vector<std::uint32_t>& cls, std::uint32_t start) const {
    std::vector<std::uint32_t> rep;
    std::vector<std::uint32_t> order;
    std::vector<std::uint32_t> seen(table_.size(), 0);
    std::vector<std::uint32_t> index(cls.size(), std::numeric_limits<std::uint32_t>::max());
    auto visit = [&](std::uint32_t s) {
      const std::uint32_t c = cls[s];
      if (index[c] != std::numeric_limits<std::uint32_t>::max()) return;
      index[c] = static_cast<std::uint32_t>(order.size());
      order.push_back(c);
      rep.push_back(s);
    };
    visit(start);
    std::vector<sabpi::detail::DdRef> stack;
    for (std::size_t i = 0; i < order.size(); ++i) {
      const auto stamp = static_cast<std::uint32_t>(i + 1);
      stack.assign(1, roots_[rep[i]]);
      while (!stack.empty()) {
        const sabpi::detail::DdRef r = stack.back();
        stack.pop_back();
        if (sabpi::detail::dd_is_leaf(r)) {
          visit(sabpi::detail::dd_value(r));
          continue;
        }
        if (seen[r] == stamp) continue;
        seen[r] = stamp;
        const sabpi::detail::DdNode& node = table_.node(r);
        stack.push_back(node.hi);
        stack.push_back(node.lo);
      }
    }
    return Reachable{std::move(order), std::move(rep)};
  }

  sabpi::detail::DfaData quotient(const std::vector<std::uint32_t>& cls, std::uint32_t start) {
    const auto [order, rep] = reachable_classes(cls, start);
    std::vector<std::uint32_t> number(cls.size(), 0);
    for (std::size_t i = 0; i < order.size(); ++i) number[order[i]] = static_cast<std::uint32_t>(i);
    std::vector<std::uint32_t> state_number(cls.size());
    for (std::size_t s = 0; s < cls.size(); ++s) state_number[s] = number[cls[s]];
    sabpi::detail::DfaData out;
    out.atoms = atoms_;
    out.initial = 0;
    std::vector<sabpi::detail::DdRef> memo(table_.size(), no_ref);
    for (std::size_t i = 0; i < order.size(); ++i) {
      out.accepting.push_back(accepting_[rep[i]]);
      out.roots.push_back(relabel(roots_[rep[i]], state_number, out.table, memo));
    }
    return out;
  }

  void spend(std::size_t steps) {
    work_ += steps;
    if (work_ > max_work_) throw WorkBudgetExceeded();
  }

  TranslationParams params_;
  std::size_t max_work_;
  std::size_t work_ = 0;
  std::vector<std::string> atoms_;
  std::unordered_map<std::string, Id> atom_index_;
  FormulaStore store_;
  Id root_ = FormulaStore::tt;

  struct PairHash {
    std::size_t operator()(const std::pair<const void*, bool>& k) const noexcept {
      return std::hash<const void*>{}(k.first) * 2 + (k.second ? 1 : 0);
    }
  };
  std::unordered_map<std::pair<const void*, bool>, Id, PairHash> nnf_memo_;
  std::vector<std::pair<Id, bool>> residues_;
  std::unordered_map<std::uint64_t, std::uint32_t> residue_ids_;
  sabpi::detail::DdRef false_leaf_ = 0;
  sabpi::detail::DdRef true_leaf_ = 0;
  sabpi::detail::DdTable step_table_;
  std::unordered_map<std::uint64_t, sabpi::detail::DdRef> and_memo_;
  std::unordered_map<std::uint64_t, sabpi::detail::DdRef> or_memo_;
  std::unordered_map<Id, sabpi::detail::DdRef> step_memo_;
  std::unordered_map<sabpi::detail::DdRef, sabpi::detail::DdRef> transitions_memo_;
  std::unordered_map<Id, std::optional<Dnf>> dnf_memo_;
  std::unordered_map<Id, Id> canonical_memo_;
  std::unordered_map<std::uint64_t, bool> implies_memo_;

  std::unordered_map<std::uint64_t, std::uint32_t> states_;
  std::vector<Id> formulas_;
  std::vector<std::uint8_t> accepting_;
  std::vector<sabpi::detail::DdRef> roots_;
  std::size_t explored_ = 0;
  sabpi::detail::DdTable table_;
};

}  // namespace sabpi::ltlf::detail
