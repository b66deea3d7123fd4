// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Boolean connectives of minimal DFAs: the product of two forward DFAs, minimised.
///
/// For a formula whose top is a Boolean connective (a conjunction of task clauses, of random
/// LTLf patterns, `G p1 & F p2 & ... & F pn`), each operand is translated on its own and the
/// results are combined by the synchronous product of their minimal DFAs, with the acceptance
/// combined, and minimised after every step, the smallest operands first. This is how MONA
/// handles the Boolean part of a formula. It wins where the operands are small and their
/// product is large but simple: progression pays for every product state with a formula
/// (obligations of many conjuncts), the backward translation with a large subset construction.
///
/// The operands' DFAs may have any acceptance at their initial states (it only concerns the
/// empty trace); every state reached by a non-empty trace has the right one. So the product
/// accepts the right non-empty traces, and the minimisation (`minimal_nonempty`) chooses the
/// initial state's acceptance again by the rule of both translators: the smaller DFA, rejecting
/// on a tie.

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
#include <sabpi/ltlf/detail/compositional.hpp>
#include <sabpi/ltlf/detail/translator.hpp>

namespace sabpi::ltlf::detail {

enum class Connective : std::uint8_t { conjunction, disjunction, equivalence };

/// Counts elementary steps (diagram nodes built or relabelled, states); past `limit` it throws
/// `WorkBudgetExceeded`.
struct WorkCounter {
  std::size_t limit = std::numeric_limits<std::size_t>::max();
  std::size_t spent = 0;
  void spend(std::size_t steps) {
    spent += steps;
    if (spent > limit) throw WorkBudgetExceeded();
  }
};

/// The minimal DFA, canonically numbered, of the non-empty traces that `in` accepts from
/// `start`. The initial state is a state reached by some non-empty trace when one has the same
/// transitions (a rejecting one if both acceptances occur), else a state of its own, rejecting.
inline sabpi::detail::DfaData minimal_nonempty(const sabpi::detail::DfaData& in,
                                               std::uint32_t start, WorkCounter& work) {
  using sabpi::detail::dd_no_ref;
  using sabpi::detail::DdRef;
  const std::size_t n = in.roots.size();
  // Moore's refinement: a class is (previous class, successor classes as a diagram).
  std::vector<std::uint32_t> cls(n);
  for (std::size_t s = 0; s < n; ++s) cls[s] = in.accepting[s];
  std::size_t count = 0;
  std::vector<DdRef> memo;
  while (true) {
    work.spend(n + in.table.size());
    sabpi::detail::DdTable sig;
    memo.assign(in.table.size(), dd_no_ref);
    std::unordered_map<std::uint64_t, std::uint32_t> ids;
    std::vector<std::uint32_t> next(n);
    for (std::size_t s = 0; s < n; ++s) {
      const DdRef r = sabpi::detail::dd_relabel(in.table, in.roots[s], cls, sig, memo);
      const std::uint64_t key = (std::uint64_t{cls[s]} << 32) | r;
      next[s] = ids.try_emplace(key, static_cast<std::uint32_t>(ids.size())).first->second;
    }
    cls = std::move(next);
    if (ids.size() == count) break;
    count = ids.size();
  }
  // The quotient, one representative per class.
  sabpi::detail::DfaData q;
  q.atoms = in.atoms;
  q.roots.assign(count, dd_no_ref);
  q.accepting.assign(count, 0);
  memo.assign(in.table.size(), dd_no_ref);
  for (std::size_t s = 0; s < n; ++s) {
    if (q.roots[cls[s]] != dd_no_ref) continue;
    q.roots[cls[s]] = sabpi::detail::dd_relabel(in.table, in.roots[s], cls, q.table, memo);
    q.accepting[cls[s]] = in.accepting[s];
  }
  // The classes reached by a non-empty trace: everything reachable from the start's successors.
  std::vector<std::uint8_t> reached(count, 0);
  std::vector<std::uint32_t> queue;
  sabpi::detail::DdLeafWalk walk(q.table);  // one round: a node's leaves are pushed once
  auto push_successors = [&](std::uint32_t c) {
    walk.for_each_leaf(q.roots[c], [&](std::uint32_t t) {
      if (reached[t] != 0) return;
      reached[t] = 1;
      queue.push_back(t);
    });
  };
  const std::uint32_t start_class = cls[start];
  push_successors(start_class);
  for (std::size_t i = 0; i < queue.size(); ++i) push_successors(queue[i]);
  work.spend(count + q.table.size());
  // Equal diagrams in one table are equal functions: the candidates for the initial state.
  std::uint32_t initial = std::numeric_limits<std::uint32_t>::max();
  for (std::uint32_t c = 0; c < count; ++c) {
    if (reached[c] == 0 || q.roots[c] != q.roots[start_class]) continue;
    if (initial == std::numeric_limits<std::uint32_t>::max() || q.accepting[c] == 0) initial = c;
  }
  if (initial == std::numeric_limits<std::uint32_t>::max()) {
    // Not reached again and no twin: its own state, rejecting the empty trace.
    initial = start_class;
    q.accepting[start_class] = 0;
  }
  return canonical_numbering(q, initial);
}

/// The minimal DFA of the Boolean combination of `a` and `b` (same atoms, same letter bits).
inline sabpi::detail::DfaData combine(const sabpi::detail::DfaData& a,
                                      const sabpi::detail::DfaData& b, Connective connective,
                                      std::size_t max_states, WorkCounter& work) {
  using sabpi::detail::DdRef;
  sabpi::detail::DfaData p;
  p.atoms = a.atoms;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  std::unordered_map<std::uint64_t, std::uint32_t> ids;
  auto id_of = [&](std::uint32_t x, std::uint32_t y) {
    auto [it, inserted] =
        ids.try_emplace((std::uint64_t{x} << 32) | y, static_cast<std::uint32_t>(pairs.size()));
    if (inserted) {
      if (pairs.size() >= max_states) {
        throw std::length_error(
            "sabpi::ltlf::to_dfa: a product of subformula automata has more "
            "than " +
            std::to_string(max_states) + " states (TranslationParams::max_states)");
      }
      pairs.emplace_back(x, y);
    }
    return it->second;
  };
  // The successor diagram of (x, y) is apply(delta_a(x), delta_b(y)); the memo on node pairs
  // holds for every state, as the leaf function (a pair's id) does not depend on the source.
  std::unordered_map<std::uint64_t, DdRef> memo;
  auto apply = [&](auto& self, DdRef u, DdRef v) -> DdRef {
    const std::uint64_t key = (std::uint64_t{u} << 32) | v;
    if (auto it = memo.find(key); it != memo.end()) return it->second;
    work.spend(1);
    DdRef out;
    if (sabpi::detail::dd_is_leaf(u) && sabpi::detail::dd_is_leaf(v)) {
      out = sabpi::detail::dd_leaf(id_of(sabpi::detail::dd_value(u), sabpi::detail::dd_value(v)));
    } else {
      constexpr std::uint32_t big = std::numeric_limits<std::uint32_t>::max();
      const std::uint32_t vu = sabpi::detail::dd_is_leaf(u) ? big : a.table.node(u).var;
      const std::uint32_t vv = sabpi::detail::dd_is_leaf(v) ? big : b.table.node(v).var;
      const std::uint32_t var = std::min(vu, vv);
      const DdRef ulo = vu == var ? a.table.node(u).lo : u;
      const DdRef uhi = vu == var ? a.table.node(u).hi : u;
      const DdRef vlo = vv == var ? b.table.node(v).lo : v;
      const DdRef vhi = vv == var ? b.table.node(v).hi : v;
      const DdRef lo = self(self, ulo, vlo);
      const DdRef hi = self(self, uhi, vhi);
      out = p.table.make(var, lo, hi);
    }
    memo.emplace(key, out);
    return out;
  };
  id_of(a.initial, b.initial);
  for (std::size_t s = 0; s < pairs.size(); ++s) {
    const auto [x, y] = pairs[s];
    p.roots.push_back(apply(apply, a.roots[x], b.roots[y]));
    const bool u = a.accepting[x] != 0;
    const bool v = b.accepting[y] != 0;
    const bool acc = connective == Connective::conjunction   ? (u && v)
                     : connective == Connective::disjunction ? (u || v)
                                                             : (u == v);
    p.accepting.push_back(acc ? 1 : 0);
  }
  return minimal_nonempty(p, 0, work);
}

/// `d` with every acceptance flipped: the complement on non-empty traces, minimal again.
inline sabpi::detail::DfaData complement(sabpi::detail::DfaData d, WorkCounter& work) {
  for (auto& acc : d.accepting) acc ^= 1;
  return minimal_nonempty(d, d.initial, work);
}

}  // namespace sabpi::ltlf::detail
