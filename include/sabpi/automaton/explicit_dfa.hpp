// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// `ExplicitDfa`: a complete deterministic finite automaton over letters that are bitmasks of
/// atoms, with symbolic transitions (one decision diagram per state over the atoms it reads)
/// and an O(1) `next` for the planner's hot path. Built from LTLf by `ltlf::to_dfa`.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <sabpi/automaton/detail/decision_diagram.hpp>
#include <sabpi/automaton/detail/dfa_data.hpp>
#include <sabpi/concepts/concepts.hpp>
#include <sabpi/ltlf/formula.hpp>

namespace sabpi {

/// A set of letters given by the bits it fixes: `letter` is in it iff
/// `(letter & care) == value`.
struct LetterCube {
  Letter care = 0;
  Letter value = 0;
};

/// All letters that lead from one state to `target`, as disjoint cubes.
struct Guard {
  AutomatonState target = 0;
  std::vector<LetterCube> cubes;
};

/// \brief A complete DFA over `Letter`s, minimal when built by `ltlf::to_dfa`; models
/// `sabpi::Automaton`.
///
/// States are dense in [0, num_states()); bit k of a letter is atom `atoms()[k]`, bits beyond
/// the atoms are ignored. Transitions are decision diagrams over the atoms a state reads, so
/// nothing enumerates the 2^|atoms| letters. `next` reads a dense table when
/// num_states() * 2^|atoms| <= 2^20 (then every member is safe to call concurrently); above
/// that it evaluates the diagram once per (state, relevant bits) and caches the answer in
/// `mutable` storage: `next` is then O(1) amortised but NOT safe to call concurrently on one
/// object (copy the automaton per thread).
class ExplicitDfa {
 public:
  /// Entries (states x letters) up to which `next` uses a dense table.
  static constexpr std::size_t dense_table_limit = std::size_t{1} << 20;

  /// The automaton of `data` (checked: consistent sizes, at most 32 atoms).
  explicit ExplicitDfa(detail::DfaData data) : data_(std::move(data)) { finish(); }

  /// The minimal DFA of an LTLf formula (parse + `ltlf::to_dfa`); throws `ltlf::ParseError`
  /// on malformed input. Defined in <sabpi/ltlf/to_dfa.hpp>, which this header includes.
  static ExplicitDfa from_ltlf(std::string_view formula,
                               ltlf::Syntax syntax = ltlf::Syntax::standard);

  AutomatonState initial() const noexcept { return data_.initial; }
  std::size_t num_states() const noexcept { return data_.roots.size(); }
  bool is_accepting(AutomatonState q) const noexcept { return data_.accepting[q] != 0; }
  /// True iff no accepting state is reachable from `q` (q itself included).
  bool is_trap(AutomatonState q) const noexcept { return trap_[q] != 0; }
  /// The atoms; bit k of a letter is `atoms()[k]` (order of first appearance in the formula).
  const std::vector<std::string>& atoms() const noexcept { return data_.atoms; }

  /// The successor of `q` on `letter`. O(1) amortised; see the class comment on threads.
  AutomatonState next(AutomatonState q, Letter letter) const {
    if (!table_.empty()) return table_[(std::size_t{q} << data_.atoms.size()) | (letter & mask_)];
    return cached_next(q, letter);
  }

  /// The successor of `q` on `letter`, walking the decision diagram (at most |atoms| steps),
  /// without touching any cache: safe to call concurrently.
  AutomatonState next_uncached(AutomatonState q, Letter letter) const noexcept {
    return data_.table.eval(data_.roots[q], letter);
  }

  /// The atoms (as a mask of letter bits) that `q`'s transitions read.
  Letter relevant_atoms(AutomatonState q) const noexcept { return relevant_[q]; }

  /// `q`'s outgoing transitions, grouped by target: one cube per path of its decision diagram
  /// (few for typical tasks; exponential in the atoms for parity-like transitions).
  std::vector<Guard> guards(AutomatonState q) const {
    std::vector<Guard> out;
    collect(data_.roots[q], LetterCube{}, out);
    return out;
  }

  /// Whether `next` uses the dense table (and is then safe to call concurrently).
  bool has_dense_table() const noexcept { return !table_.empty(); }

  /// The number of decision-diagram nodes shared by all states.
  std::size_t num_diagram_nodes() const noexcept { return data_.table.size(); }

 private:
  void finish() {
    const std::size_t n = data_.roots.size();
    if (data_.atoms.size() > max_atoms) {
      throw std::invalid_argument("sabpi::ExplicitDfa: " + std::to_string(data_.atoms.size()) +
                                  " atoms, but a letter holds at most 32");
    }
    if (n == 0 || data_.accepting.size() != n || data_.initial >= n) {
      throw std::invalid_argument("sabpi::ExplicitDfa: inconsistent automaton data");
    }
    mask_ = data_.atoms.size() >= 32 ? ~Letter{0}
                                     : static_cast<Letter>((Letter{1} << data_.atoms.size()) - 1);
    // Successors and relevant bits of every state, by a walk of its diagram.
    std::vector<std::vector<AutomatonState>> preds(n);
    relevant_.assign(n, 0);
    std::vector<std::uint32_t> seen(data_.table.size(), 0);
    std::uint32_t stamp = 0;
    std::vector<detail::DdRef> stack;
    for (AutomatonState q = 0; q < n; ++q) {
      ++stamp;
      stack.assign(1, data_.roots[q]);
      while (!stack.empty()) {
        const detail::DdRef r = stack.back();
        stack.pop_back();
        if (detail::dd_is_leaf(r)) {
          const std::uint32_t t = detail::dd_value(r);
          if (t >= n) throw std::invalid_argument("sabpi::ExplicitDfa: transition out of range");
          preds[t].push_back(q);
          continue;
        }
        if (seen[r] == stamp) continue;
        seen[r] = stamp;
        const detail::DdNode& node = data_.table.node(r);
        if (node.var >= data_.atoms.size()) {
          throw std::invalid_argument("sabpi::ExplicitDfa: transition reads an unknown atom");
        }
        relevant_[q] |= Letter{1} << node.var;
        stack.push_back(node.hi);
        stack.push_back(node.lo);
      }
    }
    // Traps: states that cannot reach an accepting state (backward search from acceptance).
    trap_.assign(n, 1);
    std::vector<AutomatonState> work;
    for (AutomatonState q = 0; q < n; ++q) {
      if (data_.accepting[q] != 0) {
        trap_[q] = 0;
        work.push_back(q);
      }
    }
    while (!work.empty()) {
      const AutomatonState q = work.back();
      work.pop_back();
      for (AutomatonState p : preds[q]) {
        if (trap_[p] != 0) {
          trap_[p] = 0;
          work.push_back(p);
        }
      }
    }
    const std::size_t k = data_.atoms.size();
    if (k < 21 && (n << k) <= dense_table_limit) {
      table_.resize(n << k);
      for (AutomatonState q = 0; q < n; ++q) {
        for (Letter a = 0; a < (Letter{1} << k); ++a) {
          table_[(std::size_t{q} << k) | a] = data_.table.eval(data_.roots[q], a);
        }
      }
    }
  }

  void collect(detail::DdRef r, LetterCube cube, std::vector<Guard>& out) const {
    if (detail::dd_is_leaf(r)) {
      const AutomatonState t = detail::dd_value(r);
      auto it = std::find_if(out.begin(), out.end(), [&](const Guard& g) { return g.target == t; });
      if (it == out.end()) {
        out.push_back(Guard{t, {}});
        it = std::prev(out.end());
      }
      it->cubes.push_back(cube);
      return;
    }
    const detail::DdNode& node = data_.table.node(r);
    const Letter bit = Letter{1} << node.var;
    collect(node.lo, LetterCube{cube.care | bit, cube.value}, out);
    collect(node.hi, LetterCube{cube.care | bit, cube.value | bit}, out);
  }

  // Open addressing, keyed by (state, letter restricted to the state's relevant bits); at most
  // cache_limit entries, beyond which answers are computed and not stored.
  static constexpr std::size_t cache_limit = std::size_t{1} << 22;
  struct CacheEntry {
    std::uint64_t key = 0;  // 0 = empty; else ((q << 32) | letter) + 1
    AutomatonState value = 0;
  };

  AutomatonState cached_next(AutomatonState q, Letter letter) const {
    const Letter bits = letter & relevant_[q];
    const std::uint64_t key = ((std::uint64_t{q} << 32) | bits) + 1;
    if (!cache_.empty()) {
      const std::size_t mask = cache_.size() - 1;
      for (std::size_t i = hash(key) & mask;; i = (i + 1) & mask) {
        const CacheEntry& e = cache_[i];
        if (e.key == key) return e.value;
        if (e.key == 0) break;
      }
    }
    const AutomatonState value = data_.table.eval(data_.roots[q], bits);
    if (cache_used_ < cache_limit) {
      if (2 * (cache_used_ + 1) > cache_.size()) grow();
      insert(key, value);
      ++cache_used_;
    }
    return value;
  }

  static std::size_t hash(std::uint64_t key) noexcept {
    key ^= key >> 31;
    key *= 0x7FB5D329728EA185ull;
    key ^= key >> 27;
    key *= 0x81DADEF4BC2DD44Dull;
    return static_cast<std::size_t>(key ^ (key >> 33));
  }

  void insert(std::uint64_t key, AutomatonState value) const {
    const std::size_t mask = cache_.size() - 1;
    std::size_t i = hash(key) & mask;
    while (cache_[i].key != 0) i = (i + 1) & mask;
    cache_[i] = CacheEntry{key, value};
  }

  void grow() const {
    std::vector<CacheEntry> old = std::move(cache_);
    cache_.assign(std::max<std::size_t>(64, 2 * old.size()), CacheEntry{});
    for (const CacheEntry& e : old) {
      if (e.key != 0) insert(e.key, e.value);
    }
  }

  detail::DfaData data_;
  Letter mask_ = 0;
  std::vector<std::uint8_t> trap_;
  std::vector<Letter> relevant_;
  std::vector<AutomatonState> table_;
  mutable std::vector<CacheEntry> cache_;
  mutable std::size_t cache_used_ = 0;
};

static_assert(Automaton<ExplicitDfa>);

}  // namespace sabpi

#include <sabpi/ltlf/to_dfa.hpp>
