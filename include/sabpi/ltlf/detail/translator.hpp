#pragma once
/// \file
/// LTLf to minimal DFA by formula progression with symbolic letters.
///
/// A DFA state is a pair (psi, acc): psi is the obligation on the rest of the trace, read on
/// non-empty continuations, and acc says whether the trace read so far satisfies the formula.
/// One step unfolds psi into its next normal form (literals of the current letter, X / WX
/// obligations on the rest); the letter's atoms are substituted one at a time in atom order,
/// which yields a decision diagram per state whose leaves are the residues r. The successor on
/// a path is (prog(r), last(r)): prog(r) drops the X / WX wrappers, last(r) is r at the last
/// position (X false, WX true). This is the progression of Bacchus and Kabanza (AIJ 2000) with
/// the end-of-trace check of LTLf (De Giacomo and Vardi, IJCAI 2013).
///
/// Successor obligations are kept in canonical DNF over the temporal subformulas (they are
/// monotone there, so the absorbed DNF is unique), which bounds the number of states. The
/// state space is then minimised by Moore's partition refinement on the decision diagrams.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <sabpi/automaton/detail/decision_diagram.hpp>
#include <sabpi/automaton/detail/dfa_data.hpp>
#include <sabpi/ltlf/formula.hpp>

namespace sabpi::ltlf {

/// Limits of `to_dfa`.
struct TranslationParams {
  /// The most (unminimised) states the progression may explore before `to_dfa` throws
  /// std::length_error.
  std::size_t max_states = 2'000'000;
};

}  // namespace sabpi::ltlf

namespace sabpi::ltlf::detail {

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
  Translator(const Formula& formula, TranslationParams params) : params_(params) {
    atoms_ = ltlf::atoms(formula);
    if (atoms_.size() > max_atoms) {
      throw std::invalid_argument("sabpi::ltlf::to_dfa: the formula has " +
                                  std::to_string(atoms_.size()) +
                                  " atoms, but a letter (sabpi::Letter, 32 bits) holds at most 32");
    }
    for (std::size_t i = 0; i < atoms_.size(); ++i) atom_index_.emplace(atoms_[i], Id(i));
    root_ = canonical(nnf(formula, true));
  }

  sabpi::detail::DfaData run() {
    // The initial state's acceptance only concerns the empty trace, which the planner never
    // produces: explore both, keep the one with the smaller minimal DFA (false on a tie).
    const std::uint32_t init_false = state_of(root_, false);
    const std::uint32_t init_true = state_of(root_, true);
    while (explored_ < formulas_.size()) {
      const std::uint32_t s = static_cast<std::uint32_t>(explored_++);
      roots_.push_back(build(xnf(formulas_[s])));
    }
    const std::vector<std::uint32_t> cls = minimise();
    const std::size_t n_false = reachable_classes(cls, init_false).size();
    const std::size_t n_true = reachable_classes(cls, init_true).size();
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
  template <class T>
  static T* lookup(std::vector<T>& memo, Id f, T none) {
    if (memo.size() <= f) memo.resize(std::size_t{f} + 1, none);
    return &memo[f];
  }

  // Next normal form: a U b == b | (a & X(a U b)), a R b == b & (a | WX(a R b)).
  Id xnf(Id f) {
    if (Id* m = lookup(xnf_memo_, f, no_atom); *m != no_atom) return *m;
    const NNode n = store_.node(f);
    Id out = f;
    switch (n.op) {
      case NOp::until:
        out = store_.disj({xnf(n.kids[1]), store_.conj({xnf(n.kids[0]), store_.next(f)})});
        break;
      case NOp::release:
        out = store_.conj({xnf(n.kids[1]), store_.disj({xnf(n.kids[0]), store_.wnext(f)})});
        break;
      case NOp::conj:
      case NOp::disj: {
        std::vector<Id> kids;
        for (Id k : n.kids) kids.push_back(xnf(k));
        out = n.op == NOp::conj ? store_.conj(std::move(kids)) : store_.disj(std::move(kids));
        break;
      }
      default:
        break;
    }
    *lookup(xnf_memo_, f, no_atom) = out;
    return out;
  }

  // The smallest atom read at the current position (literals outside X / WX).
  Id top_atom(Id f) {
    if (Id* m = lookup(top_memo_, f, no_atom - 1); *m != no_atom - 1) return *m;
    const NNode& n = store_.node(f);
    Id out = no_atom;
    if (n.op == NOp::lit || n.op == NOp::nlit) {
      out = n.atom;
    } else if (n.op == NOp::conj || n.op == NOp::disj) {
      const std::vector<Id> kids = n.kids;
      for (Id k : kids) out = std::min(out, top_atom(k));
    }
    *lookup(top_memo_, f, no_atom - 1) = out;
    return out;
  }

  // f with its smallest current atom v set to `value` (v occurs in f).
  Id cofactor(Id f, bool value) {
    const std::uint64_t key = (std::uint64_t{f} << 1) | (value ? 1u : 0u);
    if (auto it = cofactor_memo_.find(key); it != cofactor_memo_.end()) return it->second;
    const Id v = top_atom(f);
    const NNode n = store_.node(f);
    Id out = f;
    switch (n.op) {
      case NOp::lit:
        out = value ? FormulaStore::tt : FormulaStore::ff;
        break;
      case NOp::nlit:
        out = value ? FormulaStore::ff : FormulaStore::tt;
        break;
      case NOp::conj:
      case NOp::disj: {
        std::vector<Id> kids;
        for (Id k : n.kids) kids.push_back(top_atom(k) == v ? cofactor(k, value) : k);
        out = n.op == NOp::conj ? store_.conj(std::move(kids)) : store_.disj(std::move(kids));
        break;
      }
      default:
        break;
    }
    cofactor_memo_.emplace(key, out);
    return out;
  }

  // A residue r (no current literal left) at the last position: X false, WX true.
  bool last(Id r) {
    const NNode& n = store_.node(r);
    switch (n.op) {
      case NOp::tt:
      case NOp::wnext:
        return true;
      case NOp::conj:
        for (Id k : n.kids) {
          if (!last(k)) return false;
        }
        return true;
      case NOp::disj:
        for (Id k : n.kids) {
          if (last(k)) return true;
        }
        return false;
      default:
        return false;
    }
  }

  // A residue's obligation on the rest of the trace: the X / WX wrappers dropped.
  Id prog(Id r) {
    const NNode n = store_.node(r);
    switch (n.op) {
      case NOp::next:
      case NOp::wnext:
        return n.kids[0];
      case NOp::conj:
      case NOp::disj: {
        std::vector<Id> kids;
        for (Id k : n.kids) kids.push_back(prog(k));
        return n.op == NOp::conj ? store_.conj(std::move(kids)) : store_.disj(std::move(kids));
      }
      default:
        return r;
    }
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

  // Keeps the minimal terms (absorption x | (x & y) == x), in a canonical order.
  static Dnf absorb(Dnf d) {
    std::sort(d.begin(), d.end(), [](const Term& a, const Term& b) {
      return a.size() != b.size() ? a.size() < b.size() : a < b;
    });
    d.erase(std::unique(d.begin(), d.end()), d.end());
    Dnf out;
    for (Term& t : d) {
      bool absorbed = false;
      for (const Term& u : out) {
        if (std::includes(t.begin(), t.end(), u.begin(), u.end())) {
          absorbed = true;
          break;
        }
      }
      if (!absorbed) out.push_back(std::move(t));
    }
    return out;
  }

  const Dnf& dnf(Id f) {
    if (auto it = dnf_memo_.find(f); it != dnf_memo_.end()) return it->second;
    const NNode n = store_.node(f);
    Dnf out;
    switch (n.op) {
      case NOp::ff:
        break;
      case NOp::tt:
        out.push_back({});
        break;
      case NOp::disj:
        for (Id k : n.kids) {
          const Dnf& d = dnf(k);
          out.insert(out.end(), d.begin(), d.end());
        }
        out = absorb(std::move(out));
        break;
      case NOp::conj:
        out.push_back({});
        for (Id k : n.kids) {
          const Dnf d = dnf(k);
          Dnf product;
          for (const Term& a : out) {
            for (const Term& b : d) {
              Term t;
              std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(t));
              if (consistent(t)) product.push_back(std::move(t));
            }
          }
          out = absorb(std::move(product));
          if (out.empty()) break;
        }
        break;
      default:
        out.push_back({f});
        break;
    }
    return dnf_memo_.emplace(f, std::move(out)).first->second;
  }

  Id canonical(Id f) {
    if (auto it = canonical_memo_.find(f); it != canonical_memo_.end()) return it->second;
    const Dnf d = dnf(f);
    std::vector<Id> terms;
    for (const Term& t : d) terms.push_back(store_.conj(t));
    const Id out = store_.disj(std::move(terms));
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

  // The decision diagram of a next-normal-form formula; leaves are states.
  sabpi::detail::DdRef build(Id f) {
    if (auto it = build_memo_.find(f); it != build_memo_.end()) return it->second;
    sabpi::detail::DdRef out;
    const Id v = top_atom(f);
    if (v == no_atom) {
      out = sabpi::detail::dd_leaf(state_of(canonical(prog(f)), last(f)));
    } else {
      const sabpi::detail::DdRef lo = build(cofactor(f, false));
      const sabpi::detail::DdRef hi = build(cofactor(f, true));
      out = table_.make(v, lo, hi);
    }
    build_memo_.emplace(f, out);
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
    if (sabpi::detail::dd_is_leaf(r))
      return sabpi::detail::dd_leaf(map[sabpi::detail::dd_value(r)]);
    if (memo[r] != no_ref) return memo[r];
    const sabpi::detail::DdNode node = table_.node(r);
    const sabpi::detail::DdRef lo = relabel(node.lo, map, out, memo);
    const sabpi::detail::DdRef hi = relabel(node.hi, map, out, memo);
    return memo[r] = out.make(node.var, lo, hi);
  }

  // Classes reachable from `start`'s class, in breadth-first order of discovery (successors
  // in diagram order, low branch first).
  std::vector<std::uint32_t> reachable_classes(const std::vector<std::uint32_t>& cls,
                                               std::uint32_t start) const {
    std::vector<std::uint32_t> rep;  // class -> representative state, or none
    std::vector<std::uint32_t> order;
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
      stack.assign(1, roots_[rep[i]]);
      while (!stack.empty()) {
        const sabpi::detail::DdRef r = stack.back();
        stack.pop_back();
        if (sabpi::detail::dd_is_leaf(r)) {
          visit(sabpi::detail::dd_value(r));
          continue;
        }
        const sabpi::detail::DdNode& node = table_.node(r);
        stack.push_back(node.hi);
        stack.push_back(node.lo);
      }
    }
    representatives_ = std::move(rep);
    return order;
  }

  sabpi::detail::DfaData quotient(const std::vector<std::uint32_t>& cls, std::uint32_t start) {
    const std::vector<std::uint32_t> order = reachable_classes(cls, start);
    const std::vector<std::uint32_t> rep = representatives_;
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

  TranslationParams params_;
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
  std::vector<Id> xnf_memo_;
  std::vector<Id> top_memo_;
  std::unordered_map<std::uint64_t, Id> cofactor_memo_;
  std::unordered_map<Id, Dnf> dnf_memo_;
  std::unordered_map<Id, Id> canonical_memo_;
  std::unordered_map<Id, sabpi::detail::DdRef> build_memo_;

  std::unordered_map<std::uint64_t, std::uint32_t> states_;
  std::vector<Id> formulas_;
  std::vector<std::uint8_t> accepting_;
  std::vector<sabpi::detail::DdRef> roots_;
  std::size_t explored_ = 0;
  sabpi::detail::DdTable table_;
  mutable std::vector<std::uint32_t> representatives_;
};

}  // namespace sabpi::ltlf::detail
