// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// LTLf to minimal DFA compositionally, through backward automata.
///
/// A backward automaton of a subformula phi reads a trace from its last letter to its first and,
/// after reading w[n-1] ... w[i], its state says whether w, i |= phi (the state's output). Its
/// state 0 is the start (nothing read yet, position n) and has no incoming transition. Every
/// LTLf operator is then a deterministic product, with no subset construction:
///   - ! & | -> <->: the product of the operands' automata, the output combined;
///   - X phi, WX phi: phi's automaton and the output it had one letter earlier (or "at the end"
///     while that was the start);
///   - a U b == b | (a & X[!](a U b)), a R b == b & (a | X(a R b)): the operands' automata and
///     one bit, the value at the position just read, computed from the bit one letter earlier.
/// Each automaton is minimised (Moore's refinement on decision diagrams over the atoms) before
/// it is used, which keeps the products small: this is the bottom-up, minimise-every-subformula
/// scheme of MONA (Klarlund and Moller, 2001) and lydia (De Giacomo and Favorito, ICAPS 2021),
/// done on past-time (backward) automata so that no operator needs determinisation.
///
/// The forward DFA is the determinisation of the reverse of the formula's backward automaton: by
/// Brzozowski's theorem (1962) the subset construction of the reverse of an accessible DFA is
/// the minimal DFA of the reversed language, so no final minimisation is needed. A forward state
/// is the set of backward states from which the letters read so far, read backwards, lead to
/// acceptance; it accepts iff it holds the start state.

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
#include <sabpi/ltlf/detail/translator.hpp>
#include <sabpi/ltlf/formula.hpp>

namespace sabpi::ltlf::detail {

/// A backward automaton: state 0 the start, one diagram over the atoms per state (leaves are
/// states), one output bit per state (0 for the start, whose output is never read).
struct BackwardDfa {
  sabpi::detail::DdTable table;
  std::vector<sabpi::detail::DdRef> roots;
  std::vector<std::uint8_t> out;
  std::size_t size() const { return roots.size(); }
};

/// Renumbers `data` breadth-first from `start` (successors in diagram order, low branch
/// first) and drops unreachable states: the canonical numbering both translators output.
inline sabpi::detail::DfaData canonical_numbering(const sabpi::detail::DfaData& in,
                                                  std::uint32_t start) {
  using sabpi::detail::DdRef;
  constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  const std::size_t n = in.roots.size();
  std::vector<std::uint32_t> number(n, none);
  std::vector<std::uint32_t> order;
  auto visit = [&](std::uint32_t s) {
    if (number[s] != none) return;
    number[s] = static_cast<std::uint32_t>(order.size());
    order.push_back(s);
  };
  visit(start);
  sabpi::detail::DdLeafWalk walk(in.table);
  for (std::size_t i = 0; i < order.size(); ++i, walk.next_round())
    walk.for_each_leaf(in.roots[order[i]], visit);
  sabpi::detail::DfaData out;
  out.atoms = in.atoms;
  out.initial = 0;
  std::vector<DdRef> memo(in.table.size(), sabpi::detail::dd_no_ref);
  for (std::uint32_t s : order) {
    out.accepting.push_back(in.accepting[s]);
    out.roots.push_back(sabpi::detail::dd_relabel(in.table, in.roots[s], number, out.table, memo));
  }
  return out;
}

/// One compositional translation.
class CompositionalTranslator {
 public:
  /// `max_work` bounds the elementary steps (diagram nodes built or visited, about 10 ns to
  /// 100 ns each); beyond it `run` throws `WorkBudgetExceeded`.
  CompositionalTranslator(const Formula& formula, std::vector<std::string> atoms,
                          std::size_t max_states,
                          std::size_t max_work = std::numeric_limits<std::size_t>::max())
      : formula_(formula), atoms_(std::move(atoms)), max_states_(max_states), max_work_(max_work) {
    for (std::size_t i = 0; i < atoms_.size(); ++i) {
      atom_index_.emplace(atoms_[i], static_cast<std::uint32_t>(i));
    }
  }

  sabpi::detail::DfaData run() {
    const std::uint32_t root = build(formula_);
    return forward(machines_[root]);
  }

 private:
  using DdRef = sabpi::detail::DdRef;
  static constexpr DdRef none = std::numeric_limits<DdRef>::max();

  // ---- machines of subformulas, hash-consed by (operator, atom, operand machines) ----------
  std::uint32_t build(const Formula& f) {
    if (auto it = by_identity_.find(f.identity()); it != by_identity_.end()) return it->second;
    std::vector<std::uint32_t> kids;
    for (const Formula& g : f.operands()) kids.push_back(build(g));
    std::string key = std::to_string(static_cast<int>(f.op())) + ':' + f.name();
    for (std::uint32_t k : kids) key += ',' + std::to_string(k);
    std::uint32_t id = 0;
    if (auto it = by_structure_.find(key); it != by_structure_.end()) {
      id = it->second;
    } else {
      BackwardDfa m = make(f, kids);
      id = static_cast<std::uint32_t>(machines_.size());
      machines_.push_back(std::move(m));
      by_structure_.emplace(std::move(key), id);
    }
    by_identity_.emplace(f.identity(), id);
    return id;
  }

  BackwardDfa constant(bool value) const {
    BackwardDfa m;
    m.roots = {sabpi::detail::dd_leaf(1), sabpi::detail::dd_leaf(1)};
    m.out = {0, value ? std::uint8_t{1} : std::uint8_t{0}};
    return m;
  }

  // A one-state automaton that stays put: the missing operand of unary operators.
  static const BackwardDfa& unit() {
    static const BackwardDfa m = [] {
      BackwardDfa u;
      u.roots = {sabpi::detail::dd_leaf(0)};
      u.out = {1};
      return u;
    }();
    return m;
  }

  BackwardDfa make(const Formula& f, const std::vector<std::uint32_t>& kids) {
    enum Kind : std::uint8_t { k_and, k_or, k_iff };
    auto no_context = [](std::uint8_t, std::uint32_t) { return std::uint8_t{0}; };
    auto combine = [&](Kind kind, const BackwardDfa& a, const BackwardDfa& b) {
      return minimise(product(
          a, b, 0, no_context,
          [](std::uint8_t, std::uint32_t, std::uint32_t) { return std::uint8_t{0}; },
          [kind, &a, &b](std::uint32_t x, std::uint32_t y, std::uint8_t) {
            const bool u = a.out[x] != 0;
            const bool v = b.out[y] != 0;
            return kind == k_and ? (u && v) : kind == k_or ? (u || v) : (u == v);
          }));
    };
    auto negate = [](BackwardDfa m) {
      for (std::size_t s = 1; s < m.out.size(); ++s) m.out[s] ^= 1;
      return m;
    };
    auto next = [&](const BackwardDfa& a, bool strong) {
      // The tag is phi's value one letter earlier: 0, 1, or 2 while that was the start.
      return minimise(product(
          a, unit(), 0,
          [&a](std::uint8_t, std::uint32_t x) {
            return static_cast<std::uint8_t>(x == 0 ? 2 : a.out[x]);
          },
          [](std::uint8_t ctx, std::uint32_t, std::uint32_t) { return ctx; },
          [strong](std::uint32_t, std::uint32_t, std::uint8_t e) {
            return strong ? e == 1 : e != 0;
          }));
    };
    auto until = [&](const BackwardDfa& a, const BackwardDfa& b, bool release) {
      // The tag is the value at the position just read; one letter earlier it was ctx (at the
      // start: false for U, true for R).
      return minimise(product(
          a, b, release ? 1 : 0, [](std::uint8_t e, std::uint32_t) { return e; },
          [&a, &b, release](std::uint8_t ctx, std::uint32_t x, std::uint32_t y) {
            const bool u = a.out[x] != 0;
            const bool v = b.out[y] != 0;
            return static_cast<std::uint8_t>(release ? (v && (u || ctx != 0))
                                                     : (v || (u && ctx != 0)));
          },
          [](std::uint32_t, std::uint32_t, std::uint8_t e) { return e != 0; }));
    };
    const BackwardDfa tt = constant(true);
    const BackwardDfa ff = constant(false);
    auto kid = [&](std::size_t i) -> const BackwardDfa& { return machines_[kids[i]]; };
    switch (f.op()) {
      case Op::constant_true:
        return tt;
      case Op::constant_false:
        return ff;
      case Op::atom: {
        BackwardDfa m;
        const DdRef r = m.table.make(atom_index_.at(f.name()), sabpi::detail::dd_leaf(1),
                                     sabpi::detail::dd_leaf(2));
        m.roots = {r, r, r};
        m.out = {0, 0, 1};
        return m;
      }
      case Op::negation:
        return negate(kid(0));
      case Op::conjunction:
      case Op::disjunction: {
        // Smallest first keeps the intermediate products small.
        std::vector<std::uint32_t> order(kids);
        std::sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) {
          return machines_[x].size() < machines_[y].size();
        });
        const Kind kind = f.op() == Op::conjunction ? k_and : k_or;
        BackwardDfa acc = machines_[order[0]];
        for (std::size_t i = 1; i < order.size(); ++i) {
          acc = combine(kind, acc, machines_[order[i]]);
        }
        return acc;
      }
      case Op::implication:
        return combine(k_or, negate(kid(0)), kid(1));
      case Op::equivalence:
        return combine(k_iff, kid(0), kid(1));
      case Op::strong_next:
        return next(kid(0), true);
      case Op::weak_next:
        return next(kid(0), false);
      case Op::eventually:
        return until(tt, kid(0), false);
      case Op::always:
        return until(ff, kid(0), true);
      case Op::until:
        return until(kid(0), kid(1), false);
      case Op::release:
        return until(kid(0), kid(1), true);
      case Op::weak_until: {
        // a W b == b R (b | a).
        const BackwardDfa b_or_a = combine(k_or, kid(1), kid(0));
        return until(kid(1), b_or_a, true);
      }
    }
    return ff;
  }

  // ---- the product --------------------------------------------------------------------------
  // States (x, y, e): x of `a`, y of `b`, e a small tag. From (x, y, e) on a letter to
  // (x', y', e') with x', y' the operands' successors and e' = next_tag(ctx, x', y'), where
  // ctx = context(e, x) is fixed per source state (so the leaf function, and the apply memo,
  // depend on ctx only); the output of (x, y, e) is output(x, y, e).
  template <class Context, class NextTag, class Output>
  BackwardDfa product(const BackwardDfa& a, const BackwardDfa& b, std::uint8_t start_tag,
                      Context context, NextTag next_tag, Output output) {
    BackwardDfa m;
    struct Key {
      std::uint32_t x, y;
      std::uint8_t e;
    };
    std::vector<Key> keys;
    std::unordered_map<std::uint64_t, std::uint32_t> ids;
    auto id_of = [&](std::uint32_t x, std::uint32_t y, std::uint8_t e) {
      const std::uint64_t k = (std::uint64_t{x} << 34) | (std::uint64_t{y} << 2) | e;
      auto [it, inserted] = ids.try_emplace(k, static_cast<std::uint32_t>(keys.size()));
      if (inserted) {
        if (keys.size() >= max_states_) {
          throw std::length_error("sabpi::ltlf::to_dfa: a subformula's automaton has more than " +
                                  std::to_string(max_states_) +
                                  " states (TranslationParams::max_states)");
        }
        keys.push_back(Key{x, y, e});
      }
      return it->second;
    };
    id_of(0, 0, start_tag);
    std::unordered_map<std::uint64_t, DdRef> memo[3];
    for (std::size_t s = 0; s < keys.size(); ++s) {
      const Key k = keys[s];
      const std::uint8_t ctx = context(k.e, k.x);
      auto leaf = [&](std::uint32_t x, std::uint32_t y) {
        return id_of(x, y, next_tag(ctx, x, y));
      };
      m.roots.push_back(apply(a, b, m, a.roots[k.x], b.roots[k.y], memo[ctx], leaf));
    }
    m.out.assign(keys.size(), 0);
    for (std::size_t s = 1; s < keys.size(); ++s) {
      m.out[s] = output(keys[s].x, keys[s].y, keys[s].e) ? 1 : 0;
    }
    return m;
  }

  template <class Leaf>
  DdRef apply(const BackwardDfa& a, const BackwardDfa& b, BackwardDfa& m, DdRef u, DdRef v,
              std::unordered_map<std::uint64_t, DdRef>& memo, Leaf& leaf) {
    using sabpi::detail::dd_is_leaf;
    using sabpi::detail::dd_value;
    const std::uint64_t key = (std::uint64_t{u} << 32) | v;
    if (auto it = memo.find(key); it != memo.end()) return it->second;
    spend(1);
    DdRef out;
    if (dd_is_leaf(u) && dd_is_leaf(v)) {
      out = sabpi::detail::dd_leaf(leaf(dd_value(u), dd_value(v)));
    } else {
      constexpr std::uint32_t big = std::numeric_limits<std::uint32_t>::max();
      const std::uint32_t vu = dd_is_leaf(u) ? big : a.table.node(u).var;
      const std::uint32_t vv = dd_is_leaf(v) ? big : b.table.node(v).var;
      const std::uint32_t var = std::min(vu, vv);
      const DdRef ulo = vu == var ? a.table.node(u).lo : u;
      const DdRef uhi = vu == var ? a.table.node(u).hi : u;
      const DdRef vlo = vv == var ? b.table.node(v).lo : v;
      const DdRef vhi = vv == var ? b.table.node(v).hi : v;
      const DdRef lo = apply(a, b, m, ulo, vlo, memo, leaf);
      const DdRef hi = apply(a, b, m, uhi, vhi, memo, leaf);
      out = m.table.make(var, lo, hi);
    }
    memo.emplace(key, out);
    return out;
  }

  // ---- minimisation -------------------------------------------------------------------------
  static DdRef relabel(DdRef r, const std::vector<std::uint32_t>& map, const BackwardDfa& m,
                       sabpi::detail::DdTable& out, std::vector<DdRef>& memo) {
    return sabpi::detail::dd_relabel(m.table, r, map, out, memo);
  }

  // Moore's refinement; the start is a class of its own (it has no incoming transition, and
  // its output is never read). Class ids are given in order of the first state, so the start
  // stays 0.
  BackwardDfa minimise(const BackwardDfa& m) {
    const std::size_t n = m.size();
    std::vector<std::uint32_t> cls(n);
    for (std::size_t s = 1; s < n; ++s) cls[s] = 1 + m.out[s];
    cls[0] = 0;
    std::size_t count = 0;
    std::vector<DdRef> memo;
    while (true) {
      sabpi::detail::DdTable sig;
      spend(n + m.table.size());
      memo.assign(m.table.size(), none);
      std::unordered_map<std::uint64_t, std::uint32_t> ids;
      std::vector<std::uint32_t> next(n);
      std::vector<DdRef> sigs(n);
      for (std::size_t s = 0; s < n; ++s) {
        sigs[s] = relabel(m.roots[s], cls, m, sig, memo);
        const std::uint64_t key = (std::uint64_t{cls[s]} << 32) | sigs[s];
        next[s] = ids.try_emplace(key, static_cast<std::uint32_t>(ids.size())).first->second;
      }
      cls = std::move(next);
      if (ids.size() == count) break;
      count = ids.size();
    }
    if (count == n) return m;
    BackwardDfa q;
    q.roots.assign(count, none);
    q.out.assign(count, 0);
    memo.assign(m.table.size(), none);
    for (std::size_t s = 0; s < n; ++s) {
      if (q.roots[cls[s]] != none) continue;
      q.roots[cls[s]] = relabel(m.roots[s], cls, m, q.table, memo);
      q.out[cls[s]] = m.out[s];
    }
    return q;
  }

  // ---- the forward DFA: subset construction of the reverse ---------------------------------
  sabpi::detail::DfaData forward(const BackwardDfa& m) {
    const std::size_t n = m.size();
    // preds[t]: the states with a transition to t.
    const std::vector<std::vector<std::uint32_t>> preds =
        sabpi::detail::dd_predecessors(m.table, m.roots);
    // Forward states: sets of backward states (sorted), identified by their fingerprint.
    std::unordered_map<Fingerprint, std::uint32_t, FingerprintHash> state_ids;
    std::vector<std::vector<std::uint32_t>> sets;
    auto state_of = [&](const Fingerprint& key, auto&& materialise) {
      auto [it, inserted] = state_ids.try_emplace(key, static_cast<std::uint32_t>(sets.size()));
      if (inserted) {
        if (sets.size() >= max_states_) {
          throw std::length_error("sabpi::ltlf::to_dfa: more than " + std::to_string(max_states_) +
                                  " states (TranslationParams::max_states)");
        }
        sets.push_back(materialise());
      }
      return it->second;
    };
    auto fingerprint_of = [](const std::vector<std::uint32_t>& set) {
      Fingerprint f;
      for (std::uint32_t q : set) f.add(q);
      return f;
    };
    std::vector<std::uint32_t> accepting;
    for (std::uint32_t q = 1; q < n; ++q) {
      if (m.out[q] != 0) accepting.push_back(q);
    }
    std::vector<std::uint32_t> with_start = accepting;
    with_start.insert(with_start.begin(), 0);
    const std::uint32_t init_false = state_of(fingerprint_of(accepting), [&] { return accepting; });
    const std::uint32_t init_true =
        state_of(fingerprint_of(with_start), [&] { return with_start; });

    sabpi::detail::DfaData data;
    data.atoms = atoms_;
    sabpi::detail::DdTable work;  // membership diagrams, leaves 0 / 1
    std::vector<std::uint8_t> member(n, 0);
    std::vector<std::uint32_t> cand;
    std::vector<std::uint8_t> is_cand(n, 0);
    for (std::size_t s = 0; s < sets.size(); ++s) {
      const std::vector<std::uint32_t> target = sets[s];
      for (std::uint32_t t : target) member[t] = 1;
      cand.clear();
      for (std::uint32_t t : target) {
        for (std::uint32_t q : preds[t]) {
          if (is_cand[q] == 0) {
            is_cand[q] = 1;
            cand.push_back(q);
          }
        }
      }
      for (std::uint32_t q : cand) is_cand[q] = 0;
      std::sort(cand.begin(), cand.end());
      // Candidates grouped by their diagram [delta(q, letter) in target]: the successor on a
      // letter is the union of the groups whose diagram is 1 there.
      std::unordered_map<DdRef, DdRef> bool_memo;
      std::unordered_map<DdRef, std::uint32_t> group_of;
      Descent d;
      for (std::uint32_t q : cand) {
        const DdRef b = membership(m, m.roots[q], member, work, bool_memo);
        if (b == sabpi::detail::dd_leaf(0)) continue;
        auto [it, inserted] = group_of.try_emplace(b, static_cast<std::uint32_t>(d.groups.size()));
        if (inserted) {
          d.groups.emplace_back();
          d.prints.emplace_back();
          d.start.push_back(b);
        }
        d.groups[it->second].push_back(q);
        d.prints[it->second].add(q);
      }
      for (std::uint32_t t : target) member[t] = 0;
      data.roots.push_back(descend(d, d.start, work, data.table, state_of));
    }
    for (const auto& set : sets) data.accepting.push_back(!set.empty() && set.front() == 0 ? 1 : 0);
    data.initial = init_false;
    // The empty trace: whichever initial acceptance gives the smaller DFA, rejecting on a tie.
    sabpi::detail::DfaData a = canonical_numbering(data, init_false);
    sabpi::detail::DfaData b = canonical_numbering(data, init_true);
    return b.roots.size() < a.roots.size() ? std::move(b) : std::move(a);
  }

  struct SetHash {
    std::size_t operator()(const std::vector<std::uint32_t>& v) const noexcept {
      std::uint64_t h = v.size();
      for (std::uint32_t x : v) h = (h ^ x) * 0x9E3779B97F4A7C15ull + (h >> 29);
      return static_cast<std::size_t>(h ^ (h >> 32));
    }
  };

  // A set's fingerprint: its size and two sums of 64-bit mixes of its members (sums, so that a
  // union of disjoint groups is the sum of theirs). Two different sets of the same size collide
  // only if both sums agree, with probability about 2^-128 per pair.
  struct Fingerprint {
    std::uint64_t size = 0;
    std::uint64_t h1 = 0;
    std::uint64_t h2 = 0;
    static std::uint64_t mix(std::uint64_t x) {
      x += 0x9E3779B97F4A7C15ull;
      x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
      x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
      return x ^ (x >> 31);
    }
    void add(std::uint32_t q) {
      ++size;
      h1 += mix(q);
      h2 += mix(std::uint64_t{q} | (std::uint64_t{1} << 40));
    }
    void add(const Fingerprint& f) {
      size += f.size;
      h1 += f.h1;
      h2 += f.h2;
    }
    bool operator==(const Fingerprint&) const = default;
  };
  struct FingerprintHash {
    std::size_t operator()(const Fingerprint& f) const noexcept {
      return static_cast<std::size_t>(f.h1 ^ (f.h2 * 0x9E3779B97F4A7C15ull) ^ f.size);
    }
  };

  struct Descent {
    std::vector<std::vector<std::uint32_t>> groups;  // backward states, increasing
    std::vector<Fingerprint> prints;                 // each group's fingerprint
    std::vector<DdRef> start;                        // each group's membership diagram
    std::unordered_map<std::vector<DdRef>, DdRef, SetHash> memo;
  };

  // The successor diagram, by a simultaneous descent of the groups' membership diagrams
  // (memoised on the vector of cofactors); a leaf is the union of the groups at 1.
  template <class StateOf>
  DdRef descend(Descent& d, const std::vector<DdRef>& bs, const sabpi::detail::DdTable& work,
                sabpi::detail::DdTable& out, StateOf& state_of) {
    if (auto it = d.memo.find(bs); it != d.memo.end()) return it->second;
    spend(bs.size());
    std::uint32_t var = std::numeric_limits<std::uint32_t>::max();
    for (DdRef r : bs) {
      if (!sabpi::detail::dd_is_leaf(r)) var = std::min(var, work.node(r).var);
    }
    DdRef result;
    if (var == std::numeric_limits<std::uint32_t>::max()) {
      Fingerprint key;
      for (std::size_t g = 0; g < bs.size(); ++g) {
        if (bs[g] == sabpi::detail::dd_leaf(1)) key.add(d.prints[g]);
      }
      result = sabpi::detail::dd_leaf(state_of(key, [&] {
        std::vector<std::uint32_t> set;
        for (std::size_t g = 0; g < bs.size(); ++g) {
          if (bs[g] == sabpi::detail::dd_leaf(1)) {
            set.insert(set.end(), d.groups[g].begin(), d.groups[g].end());
          }
        }
        std::sort(set.begin(), set.end());
        return set;
      }));
    } else {
      std::vector<DdRef> lo(bs);
      std::vector<DdRef> hi(bs);
      for (std::size_t g = 0; g < bs.size(); ++g) {
        if (sabpi::detail::dd_is_leaf(bs[g]) || work.node(bs[g]).var != var) continue;
        lo[g] = work.node(bs[g]).lo;
        hi[g] = work.node(bs[g]).hi;
      }
      const DdRef l = descend(d, lo, work, out, state_of);
      const DdRef h = descend(d, hi, work, out, state_of);
      result = out.make(var, l, h);
    }
    d.memo.emplace(bs, result);
    return result;
  }

  // [delta(q, letter) in target] as a diagram with leaves 0 / 1, in `work` (vars shared).
  static DdRef membership(const BackwardDfa& m, DdRef r, const std::vector<std::uint8_t>& member,
                          sabpi::detail::DdTable& work, std::unordered_map<DdRef, DdRef>& memo) {
    if (sabpi::detail::dd_is_leaf(r)) {
      return sabpi::detail::dd_leaf(member[sabpi::detail::dd_value(r)]);
    }
    if (auto it = memo.find(r); it != memo.end()) return it->second;
    const sabpi::detail::DdNode node = m.table.node(r);
    const DdRef lo = membership(m, node.lo, member, work, memo);
    const DdRef hi = membership(m, node.hi, member, work, memo);
    const DdRef out = work.make(node.var, lo, hi);
    memo.emplace(r, out);
    return out;
  }

  Formula formula_;
  std::vector<std::string> atoms_;
  std::size_t max_states_;
  std::size_t max_work_;
  std::size_t work_ = 0;

  void spend(std::size_t steps) {
    work_ += steps;
    if (work_ > max_work_) throw WorkBudgetExceeded();
  }
  std::unordered_map<std::string, std::uint32_t> atom_index_;
  std::vector<BackwardDfa> machines_;
  std::unordered_map<const void*, std::uint32_t> by_identity_;
  std::unordered_map<std::string, std::uint32_t> by_structure_;
};

}  // namespace sabpi::ltlf::detail
