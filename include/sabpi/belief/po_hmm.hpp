// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The persistent-observation HMM of the paper (Def. 1) joined with the task automaton: the
/// PO-SHS's discrete part. Beliefs over the joint (q, e) are interned: each distinct belief
/// is stored once and nodes refer to it by id.

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "sabpi/belief/environment.hpp"
#include "sabpi/belief/propositions.hpp"
#include "sabpi/concepts/concepts.hpp"
#include "sabpi/core/validation.hpp"
#include "sabpi/geometry/region.hpp"
#include "sabpi/random/rng.hpp"

namespace sabpi {

/// A named region with its label per environment state.
template <class R>
struct LabeledRegion {
  std::string name;
  R region;
};

/// A named observation region with its model Z(o | e).
template <class R>
struct ObservationRegion {
  std::string name;
  R region;
  ObservationModel model;
};

/// \brief How a run's success is read from its automaton states (docs/semantics.md).
///
/// `absorbing` (the default, the paper's reading): accepting automaton states absorb, so once
/// the trace satisfies the task for some environment state, that mass is success for good,
/// even if the trace later leaves acceptance. `trace` (the plain LTLf reading): the automaton
/// keeps stepping, and a run succeeds iff its whole finite trace, up to where the policy stops,
/// is accepted. Under `trace` the value of a stop is still its accepted mass, and an action can
/// lose accepted mass; values stay exact because a node's value is the maximum of stopping
/// and its best action.
enum class Acceptance { absorbing, trace };

/// \brief PO-HMM x DFA: labels L(r, e), observation regions with Z_k(o | e), memory bits,
/// the DFA jump and the Bayes update on the joint (q, e) belief (docs/semantics.md). Models
/// `BeliefModel`.
///
/// By default accepting automaton states absorb (`Acceptance`): once the trace satisfies the
/// task for some e, that mass is success for good (as in the paper); `set_acceptance` chooses
/// the plain trace reading. Not thread-safe: planning interns beliefs.
template <class StateT, Automaton A, class R = Region>
class PoHmm {
 public:
  using State = StateT;
  using Automaton = A;
  using RegionType = R;

  /// The model of `automaton` over `environment`; `propositions` are the problem's
  /// proposition names, bound to the automaton's atoms by name (`Propositions`). A formula
  /// atom that is not declared throws `UnknownAtomError`.
  PoHmm(A automaton, Environment environment, std::vector<std::string> propositions)
      : automaton_(std::move(automaton)),
        environment_(std::move(environment)),
        propositions_(automaton_, std::move(propositions)) {}

  /// As above, with propositions bound beforehand. They must come from an automaton with the
  /// same atoms: a `Propositions` built from a moved-from automaton throws ValidationError
  /// here instead of silently binding every proposition to no letter bit.
  PoHmm(A automaton, Environment environment, Propositions propositions)
      : automaton_(std::move(automaton)),
        environment_(std::move(environment)),
        propositions_(std::move(propositions)) {
    if constexpr (requires { automaton_.atoms(); }) {
      const auto& atoms = automaton_.atoms();
      const auto& bound = propositions_.atoms();
      detail::require(std::equal(atoms.begin(), atoms.end(), bound.begin(), bound.end()),
                      "propositions.atoms", list_text(bound),
                      "differ from the automaton's atoms " + list_text(atoms) +
                          " (built from a moved-from automaton?): pass the proposition names "
                          "to PoHmm instead");
    }
  }

  /// A region whose label is the same in every environment state.
  std::size_t add_labeled_region(std::string name, R region,
                                 const std::vector<std::string>& label) {
    const Letter letter = propositions_.letter(label);
    return add_labeled_region(std::move(name), std::move(region),
                              [letter](std::size_t) { return letter; });
  }

  /// A region whose label depends on the hidden state: `label_of(e)` is its letter bits.
  std::size_t add_labeled_region(std::string name, R region,
                                 const std::function<Letter(std::size_t)>& label_of) {
    check_region(region, "labeled region '" + name + "'");
    detail::require(labeled_.size() < 64, "labeled regions", labeled_.size() + 1, "at most 64");
    for (std::size_t e = 0; e < environment_.size(); ++e) labels_.push_back(label_of(e));
    labeled_.push_back({std::move(name), std::move(region)});
    return labeled_.size() - 1;
  }

  /// The letter bits of the named propositions (for label functions).
  Letter letter_of(const std::vector<std::string>& propositions) const {
    return propositions_.letter(propositions);
  }

  std::size_t add_observation_region(std::string name, R region, ObservationModel model) {
    check_region(region, "observation region '" + name + "'");
    model.validate(environment_.size(), "observation region '" + name + "'");
    detail::require(observation_.size() < 64, "observation regions", observation_.size() + 1,
                    "at most 64");
    // Any set of regions may be entered on one step: the joint outcomes of all of them must
    // have distinct codes (e.g. at most 31 regions of two outcomes each).
    const std::uint64_t n = std::max<std::size_t>(model.num_outcomes(), 1);
    detail::require(outcome_codes_ <= max_outcome_codes / n, "observation regions",
                    observation_.size() + 1,
                    "too many observation outcomes: the product of the regions' outcome counts "
                    "must be at most 2^31 (outcome codes are 31 bits), region '" +
                        name + "' makes it " + detail::to_text(outcome_codes_ * n));
    outcome_codes_ *= n;
    observation_.push_back({std::move(name), std::move(region), std::move(model)});
    return observation_.size() - 1;
  }

  // ---- BeliefModel ------------------------------------------------------------------------

  RegionMask occupancy(const State& x) const {
    RegionMask m = 0;
    for (std::size_t r = 0; r < labeled_.size(); ++r)
      if (labeled_[r].region.contains(x)) m |= RegionMask{1} << r;
    return m;
  }

  RegionMask pending_observations(const State& x, BeliefId b) const {
    return unvisited_observations(x, records_[b].memory);
  }

  /// Observation regions containing x whose bit in `visited` is 0.
  RegionMask unvisited_observations(const State& x, std::uint64_t visited) const {
    RegionMask m = 0;
    for (std::size_t k = 0; k < observation_.size(); ++k)
      if (!((visited >> k) & 1U) && observation_[k].region.contains(x)) m |= RegionMask{1} << k;
    return m;
  }

  /// The start belief: prior over e, memory 0, q = delta(q0, letter(x0, e)).
  BeliefId initial_belief(const State& x0) {
    scratch_.clear();
    for (std::size_t e = 0; e < environment_.size(); ++e)
      if (environment_.prior(e) > 0)
        scratch_.push_back(
            {static_cast<std::uint32_t>(e), initial_automaton_state(x0, e), environment_.prior(e)});
    return intern(0);
  }

  /// The DFA jump at a letter guard: every q(e) steps on the letter of `occupancy` under e.
  BeliefId after_letter(BeliefId b, RegionMask occupancy) {
    return letter_jump(b, occupancy, scratch_,
                       [this](std::uint64_t memory) { return intern(memory); });
  }

  /// The observations of every region in `regions` (lowest index first): one outcome per
  /// joint result with P > 0, with the Bayes-updated belief and the memory bits set.
  void after_observations(BeliefId b, RegionMask regions, std::vector<ObservationOutcome>& out) {
    bayes_update(b, regions, out, staged_, scratch_,
                 [this](std::uint64_t memory) { return intern(memory); });
  }

  /// `after_letter` if the belief it leads to is stored already, else nothing; stores nothing
  /// (safe on several threads while nothing is stored). `scratch` is working room.
  std::optional<BeliefId> find_after_letter(BeliefId b, RegionMask occupancy,
                                            std::vector<BeliefEntry>& scratch) const {
    const BeliefId id = letter_jump(b, occupancy, scratch,
                                    [&](std::uint64_t memory) { return find(memory, scratch); });
    return id == none_ ? std::nullopt : std::optional<BeliefId>(id);
  }

  /// `after_observations` if every belief it leads to is stored already (then true), else
  /// false; stores nothing (safe on several threads while nothing is stored). `staged` and
  /// `scratch` are working room.
  bool find_after_observations(BeliefId b, RegionMask regions, std::vector<ObservationOutcome>& out,
                               std::vector<ObservationOutcome>& staged,
                               std::vector<BeliefEntry>& scratch) const {
    return bayes_update(b, regions, out, staged, scratch,
                        [&](std::uint64_t memory) { return find(memory, scratch); });
  }

  double accepted_mass(BeliefId b) const { return records_[b].accepted; }
  /// Task progress, -E[letters still needed to accept]: a search tie-breaker, not a value.
  double progress(BeliefId b) const { return records_[b].progress; }
  /// Prepares `progress`: breadth-first distances to acceptance over the letters that the
  /// given occupancies (e.g. of sampled states) produce in any environment state. Only a
  /// search heuristic: it never changes a value. Skipped (all 0) when too large.
  void prepare_progress(const std::vector<RegionMask>& occupancies) {
    const std::size_t nq = automaton_.num_states();
    distance_.assign(nq, 0.0);
    std::vector<Letter> letters;
    for (RegionMask occ : occupancies)
      for (std::size_t e = 0; e < environment_.size(); ++e) letters.push_back(letter(occ, e));
    std::sort(letters.begin(), letters.end());
    letters.erase(std::unique(letters.begin(), letters.end()), letters.end());
    if (nq * letters.size() > 4'000'000) return;
    std::vector<std::vector<AutomatonState>> incoming(nq);
    for (AutomatonState q = 0; q < nq; ++q)
      for (Letter l : letters) incoming[automaton_.next(q, l)].push_back(q);
    const double unreachable = static_cast<double>(nq) + 1.0;
    distance_.assign(nq, unreachable);
    std::vector<AutomatonState> frontier;
    for (AutomatonState q = 0; q < nq; ++q)
      if (automaton_.is_accepting(q)) {
        distance_[q] = 0;
        frontier.push_back(q);
      }
    for (std::size_t i = 0; i < frontier.size(); ++i)
      for (AutomatonState p : incoming[frontier[i]])
        if (distance_[p] == unreachable) {
          distance_[p] = distance_[frontier[i]] + 1;
          frontier.push_back(p);
        }
  }

  /// The largest distance to acceptance over the support of b.
  double worst_distance(BeliefId b) const { return records_[b].worst_distance; }
  /// The largest distance to acceptance over the support's states that can still reach it
  /// (trapped states left out; the unreachable distance when all are trapped): SaBRS's
  /// heuristic cost, which keeps ranking the progress of the mass that can still win.
  double worst_live_distance(BeliefId b) const { return records_[b].worst_live_distance; }

  /// Fewest letters (of those the regions can produce) from q to acceptance.
  double distance_to_acceptance(AutomatonState q) const {
    return q < distance_.size() ? distance_[q] : 0.0;
  }
  double trapped_mass(BeliefId b) const { return records_[b].trapped; }

  // ---- execution in a true environment ----------------------------------------------------

  std::size_t num_environments() const { return environment_.size(); }

  std::size_t sample_environment(Rng& rng) const {
    double u = rng.uniform01(), acc = 0;
    for (std::size_t e = 0; e < environment_.size(); ++e) {
      acc += environment_.prior(e);
      if (u < acc) return e;
    }
    for (std::size_t e = environment_.size(); e-- > 0;)
      if (environment_.prior(e) > 0) return e;
    return 0;
  }

  AutomatonState initial_automaton_state(const State& x0, std::size_t e) const {
    return automaton_.next(automaton_.initial(), letter(occupancy(x0), e));
  }

  AutomatonState automaton_step(AutomatonState q, RegionMask occupancy, std::size_t e) const {
    if (acceptance_ == Acceptance::absorbing && automaton_.is_accepting(q)) return q;
    return automaton_.next(q, letter(occupancy, e));
  }

  /// Chooses how accepting states are read; set it before planning (beliefs already interned
  /// were stepped under the previous reading).
  void set_acceptance(Acceptance a) { acceptance_ = a; }
  Acceptance acceptance() const { return acceptance_; }

  std::uint32_t sample_observations(RegionMask regions, std::size_t e, Rng& rng) const {
    std::uint32_t code = 0, radix = 1;
    for (RegionMask rest = regions; rest; rest &= rest - 1) {
      const auto k = static_cast<std::size_t>(std::countr_zero(rest));
      const ObservationModel& z = observation_[k].model;
      double u = rng.uniform01(), acc = 0;
      std::size_t o = 0, last_possible = 0;
      for (; o < z.num_outcomes(); ++o) {
        const double p = z(o, e, environment_.size());
        if (p > 0) last_possible = o;
        acc += p;
        if (u < acc && p > 0) break;
      }
      if (o == z.num_outcomes()) o = last_possible;  // u landed in the rounding gap
      code += static_cast<std::uint32_t>(o) * radix;
      radix *= static_cast<std::uint32_t>(z.num_outcomes());
    }
    return code;
  }

  bool is_accepting(AutomatonState q) const { return automaton_.is_accepting(q); }

  // ---- inspection -------------------------------------------------------------------------

  /// The letter of a set of occupied labeled regions under environment state e.
  Letter letter(RegionMask occupancy, std::size_t e) const {
    Letter l = 0;
    const std::size_t n = environment_.size();
    for (RegionMask rest = occupancy; rest; rest &= rest - 1)
      l |= labels_[static_cast<std::size_t>(std::countr_zero(rest)) * n + e];
    return l;
  }

  BeliefView belief(BeliefId b) const {
    const Record& rec = records_[b];
    return {rec.memory, {arena_.data() + rec.offset, rec.count}, rec.accepted, rec.trapped};
  }

  /// P(e) under belief b (0 outside its support).
  double probability(BeliefId b, std::size_t e) const {
    for (const auto& entry : belief(b).entries)
      if (entry.env == e) return entry.p;
    return 0;
  }

  std::size_t num_beliefs() const { return records_.size(); }
  std::size_t memory_bytes() const {
    return records_.capacity() * sizeof(Record) + arena_.capacity() * sizeof(BeliefEntry) +
           index_.size() * (sizeof(std::uint64_t) + sizeof(BeliefId) + 2 * sizeof(void*));
  }

  /// Forgets every interned belief (ids become invalid): a new solve starts from here.
  void clear_beliefs() {
    records_.clear();
    arena_.clear();
    index_.clear();
    next_same_hash_.clear();
  }

  const A& automaton() const { return automaton_; }
  const Environment& environment() const { return environment_; }
  const Propositions& propositions() const { return propositions_; }
  const std::vector<LabeledRegion<R>>& labeled_regions() const { return labeled_; }
  const std::vector<ObservationRegion<R>>& observation_regions() const { return observation_; }
  Letter label(std::size_t region, std::size_t e) const {
    return labels_[region * environment_.size() + e];
  }

 private:
  struct Record {
    std::uint64_t memory;
    std::size_t offset;
    std::uint32_t count;
    double accepted;
    double trapped;
    double progress;
    double worst_distance;
    double worst_live_distance;
  };

  static std::string list_text(const std::vector<std::string>& names) {
    std::string out = "{";
    for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
    return out + "}";
  }

  void check_region(const R& region, const std::string& what) const {
    if constexpr (requires { region.max_axis(); } && State::RowsAtCompileTime > 0) {
      detail::require(region.max_axis() < State::RowsAtCompileTime, what + ".axes",
                      region.max_axis(),
                      "exceeds the state dimension " + std::to_string(State::RowsAtCompileTime));
    }
  }

  static std::uint64_t hash_of(std::uint64_t memory, std::span<const BeliefEntry> entries) {
    std::uint64_t h = 0x9e3779b97f4a7c15ULL ^ memory;
    for (const auto& entry : entries) {
      std::uint64_t bits;
      std::memcpy(&bits, &entry.p, sizeof bits);
      for (std::uint64_t v : {std::uint64_t{entry.env} << 32 | entry.q, bits}) {
        h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
        h *= 0xff51afd7ed558ccdULL;
      }
    }
    return h;
  }

  /// The DFA jump of belief b at a letter guard, into `scratch`, then `store(memory)`'s id for
  /// it (`intern`, or `find`: none_ when absent).
  template <class Store>
  BeliefId letter_jump(BeliefId b, RegionMask occupancy, std::vector<BeliefEntry>& scratch,
                       Store&& store) const {
    const Record rec = records_[b];
    scratch.clear();
    for (std::size_t i = 0; i < rec.count; ++i) {
      BeliefEntry entry = arena_[rec.offset + i];
      entry.q = automaton_step(entry.q, occupancy, entry.env);
      scratch.push_back(entry);
    }
    return store(rec.memory);
  }

  /// The Bayes update of `after_observations`, each outcome's belief built in `scratch` and
  /// named by `store(memory)`; false (out incomplete) as soon as `store` answers none_.
  template <class Store>
  bool bayes_update(BeliefId b, RegionMask regions, std::vector<ObservationOutcome>& out,
                    std::vector<ObservationOutcome>& staged, std::vector<BeliefEntry>& scratch,
                    Store&& store) const {
    out.clear();
    out.push_back({0, 1.0, b});
    std::uint32_t radix = 1;
    for (RegionMask rest = regions; rest; rest &= rest - 1) {
      const auto k = static_cast<std::size_t>(std::countr_zero(rest));
      const ObservationModel& z = observation_[k].model;
      staged.clear();
      for (const ObservationOutcome& prev : out) {
        for (std::size_t o = 0; o < z.num_outcomes(); ++o) {
          const Record rec = records_[prev.belief];
          scratch.clear();
          double p_o = 0;
          for (std::size_t i = 0; i < rec.count; ++i) {
            BeliefEntry entry = arena_[rec.offset + i];
            entry.p *= z(o, entry.env, environment_.size());
            if (entry.p > 0) {
              p_o += entry.p;
              scratch.push_back(entry);
            }
          }
          if (p_o <= 0) continue;
          for (auto& entry : scratch) entry.p /= p_o;
          const BeliefId next = store(rec.memory | (std::uint64_t{1} << k));
          if (next == none_) return false;
          staged.push_back(
              {prev.code + static_cast<std::uint32_t>(o) * radix, prev.probability * p_o, next});
        }
      }
      radix *= static_cast<std::uint32_t>(z.num_outcomes());
      out.swap(staged);
    }
    return true;
  }

  /// The stored belief equal to `entries` with `memory`, or none_.
  BeliefId find(std::uint64_t memory, std::span<const BeliefEntry> entries) const {
    return find(memory, entries, index_.find(hash_of(memory, entries)));
  }

  template <class It>
  BeliefId find(std::uint64_t memory, std::span<const BeliefEntry> entries, It found) const {
    if (found == index_.end()) return none_;
    for (BeliefId id = found->second; id != none_; id = next_same_hash_[id]) {
      const Record& rec = records_[id];
      if (rec.memory != memory || rec.count != entries.size()) continue;
      bool same = true;
      for (std::size_t i = 0; i < rec.count && same; ++i) {
        const BeliefEntry& a = arena_[rec.offset + i];
        same = a.env == entries[i].env && a.q == entries[i].q && a.p == entries[i].p;
      }
      if (same) return id;
    }
    return none_;
  }

  /// Stores scratch_ with `memory` unless an identical belief exists; returns its id.
  BeliefId intern(std::uint64_t memory) {
    const std::uint64_t h = hash_of(memory, scratch_);
    const auto found = index_.find(h);
    if (const BeliefId id = find(memory, scratch_, found); id != none_) return id;
    Record rec{memory, arena_.size(), static_cast<std::uint32_t>(scratch_.size()), 0, 0, 0, 0, -1};
    for (const auto& entry : scratch_) {
      const double d = distance_to_acceptance(entry.q);
      rec.progress -= entry.p * d;
      rec.worst_distance = std::max(rec.worst_distance, d);
      if (automaton_.is_accepting(entry.q))
        rec.accepted += entry.p;
      else if (automaton_.is_trap(entry.q))
        rec.trapped += entry.p;
      if (!automaton_.is_trap(entry.q))
        rec.worst_live_distance = std::max(rec.worst_live_distance, d);
    }
    if (rec.worst_live_distance < 0)  // every state trapped
      rec.worst_live_distance = static_cast<double>(automaton_.num_states()) + 1.0;
    arena_.insert(arena_.end(), scratch_.begin(), scratch_.end());
    const auto id = static_cast<BeliefId>(records_.size());
    records_.push_back(rec);
    next_same_hash_.push_back(found != index_.end() ? found->second : none_);
    index_[h] = id;
    return id;
  }

  static constexpr BeliefId none_ = ~BeliefId{0};

  A automaton_;
  Acceptance acceptance_ = Acceptance::absorbing;
  Environment environment_;
  Propositions propositions_;
  std::vector<LabeledRegion<R>> labeled_;
  std::vector<Letter> labels_;  ///< labels_[r * |E| + e] = L(r, e)
  std::vector<ObservationRegion<R>> observation_;

  std::vector<Record> records_;
  std::vector<BeliefEntry> arena_;
  std::unordered_map<std::uint64_t, BeliefId> index_;
  std::vector<BeliefId> next_same_hash_;
  std::vector<BeliefEntry> scratch_;
  std::vector<ObservationOutcome> staged_;
  std::vector<double> distance_;     ///< per automaton state, see compute_distances
  std::uint64_t outcome_codes_ = 1;  ///< product of the observation regions' outcome counts
};

}  // namespace sabpi
