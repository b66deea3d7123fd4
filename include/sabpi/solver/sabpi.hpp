// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// SaBPI: Sampling-based Bandit-guided Policy Iteration (Ho, Sunberg and Lahijanian,
/// "Sampling-based Task and Kinodynamic Motion Planning under Semantic Uncertainty"),
/// Algorithms 1-3, on the semantics of docs/semantics.md.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <stop_token>
#include <string>
#include <thread>
#include <unordered_map>
#include <utility>
#include <vector>

#include "sabpi/bandit/ucb_st.hpp"
#include "sabpi/concepts/concepts.hpp"
#include "sabpi/core/validation.hpp"
#include "sabpi/expander/rrt_expander.hpp"
#include "sabpi/parallel/worker_pool.hpp"
#include "sabpi/policy/policy.hpp"
#include "sabpi/problem/problem.hpp"
#include "sabpi/random/rng.hpp"
#include "sabpi/sampler/uniform_sampler.hpp"
#include "sabpi/solver/belief_tree.hpp"
#include "sabpi/solver/limits.hpp"
#include "sabpi/solver/tree_forest.hpp"
#include "sabpi/spatial/spatial_index.hpp"
#include "sabpi/tree/and_or_tree.hpp"

namespace sabpi {

/// The solver's knobs (the paper's defaults: k = 1000, exploration constant e = 0.05).
struct SolverParams {
  std::size_t k = 1000;    ///< Explore steps per selected subtree
  double c = 0.05;         ///< UCB-ST exploration constant (the paper's e)
  double t_prop = 1.0;     ///< longest duration of one control, seconds
  double dt = 0.05;        ///< integration step, seconds
  std::uint64_t seed = 1;  ///< the only source of randomness
  /// ε >= 0: the Explore step's "nearest" node may be up to (1 + ε) times farther from the
  /// sample than the nearest one (0: exact). The approximate search is 1.5 to 2.5 times faster
  /// and measured no worse per second (docs/performance.md); values stay exact either way.
  double nn_approximation = 1.0;
  /// In [0, 1]: the share of Explore steps that, when the picked node's discrete mode holds a
  /// node with a better continuation (a witness), replay that witness's controls from the
  /// picked node instead of a random control (docs/semantics.md, "Replaying witnesses").
  double replay = 0.25;
  /// Threads for the solve (0: one per core, `std::thread::hardware_concurrency`).
  unsigned threads = 1;
  /// Independent trees (0: one per thread). From 2 on, the solve grows that many trees of the
  /// problem side by side, each with a seed of its own, on up to `threads` threads, and
  /// returns the best one's policy (`TreeForest`), the trees sharing their best policies
  /// (`share_every`); tree 0 has `seed` (without sharing it grows the one-tree solve's tree);
  /// the result depends on the seed and the number of trees, not on the threads. Each tree holds
  /// its own memory (`Limits::max_nodes` and `max_bytes` are split between them). 1 with threads >=
  /// 2 grows one shared tree instead: each iteration's Explore steps run in batches of
  /// `parallel_batch`, every step of a batch picking its node and propagating on the tree as the
  /// batch found it, in parallel, then joining the tree in a fixed order (the same tree for any
  /// thread count from 2 on, another than one thread's). docs/parallel.md.
  unsigned trees = 0;
  /// With several trees: every tree, at each multiple of this many of its iterations, grafts
  /// the best policy the other trees had at the multiple before, if it is better than its own
  /// was then (`BeliefTreePlanner::graft`), and goes on from there. 0: the trees share
  /// nothing (tree 0 is then the one-tree solve, above). docs/parallel.md.
  std::uint64_t share_every = 20;

  /// The threads `threads` asks for (0 resolved to the number of cores, at least 1).
  [[nodiscard]] unsigned resolved_threads() const {
    return threads != 0 ? threads : std::max(1U, std::thread::hardware_concurrency());
  }
  /// The trees `trees` asks for (0 resolved to one per thread).
  [[nodiscard]] unsigned resolved_trees() const { return trees != 0 ? trees : resolved_threads(); }

  /// Throws ValidationError naming the field.
  void validate() const {
    detail::require(k > 0, "params.k", k, "must be at least 1");
    detail::require(std::isfinite(c) && c >= 0, "params.c", c, "must be finite and >= 0");
    detail::require(std::isfinite(dt) && dt > 0, "params.dt", dt, "must be > 0");
    detail::require(std::isfinite(t_prop) && t_prop >= dt, "params.t_prop", t_prop,
                    "must be >= dt = " + detail::to_text(dt));
    detail::require(std::isfinite(nn_approximation) && nn_approximation >= 0,
                    "params.nn_approximation", nn_approximation, "must be finite and >= 0");
    detail::require(replay >= 0 && replay <= 1, "params.replay", replay, "must lie in [0, 1]");
    detail::require(threads <= max_threads, "params.threads", threads,
                    "must be at most " + detail::to_text(max_threads) + " (0: one per core)");
    detail::require(trees <= max_threads, "params.trees", trees,
                    "must be at most " + detail::to_text(max_threads) + " (0: one per thread)");
  }

  static constexpr unsigned max_threads = 1024;
  /// Explore steps per parallel batch (threads >= 2): a step's node is picked among the nodes
  /// that existed when its batch began, so a batch must be short against the k steps of an
  /// iteration; long enough that handing it to the threads costs little (docs/parallel.md).
  static constexpr std::size_t parallel_batch = 64;
};

/// An expander whose indices can defer their merges (`RrtExpander::defer_merges`,
/// `prepare_merges`, `merge_jobs`, `commit_merges`): optional, the index rebuilds then run
/// beside the next batch's steps on all threads instead of in the serial join.
template <class X>
concept MergingExpander = requires(X& e, std::vector<PreparedMerge>& v) {
  e.defer_merges(true);
  e.prepare_merges();
  e.merge_jobs(v);
  e.commit_merges();
};

/// Time of the parallel Explore steps (`SolverParams::threads` >= 2), split into the part run
/// on all threads (picking and propagating) and the part run on one (joining the tree): the
/// second bounds the speed-up more threads can give (docs/parallel.md).
struct ParallelProfile {
  /// Picking and propagating, and the last batch's index merges beside them: on all threads.
  double parallel_seconds = 0;
  /// Putting those merges in place and joining the tree (the new nodes appended to the
  /// indices): on one.
  double serial_seconds = 0;
  /// Preparing the batch's index merges (on one thread) and running an iteration's last ones.
  double merge_seconds = 0;
  std::uint64_t batches = 0;

  /// serial / (serial + parallel), or 0 before any batch.
  [[nodiscard]] double serial_fraction() const {
    const double total = serial_seconds + parallel_seconds;
    return total > 0 ? serial_seconds / total : 0;
  }
};

/// Success probability, backed up as an exact expectation (SaBPI and the RRT baseline).
/// Ties between equal values go to more expected task progress.
struct ExpectedSuccess {
  using Backup = ExpectationBackup;
  /// The tree's value is the policy's exact success probability.
  static constexpr bool tree_value_is_exact = true;

  template <class M>
  static Score leaf(const M& model, BeliefId b) {
    if constexpr (requires { model.progress(b); })
      return {model.accepted_mass(b), model.progress(b)};
    else
      return {model.accepted_mass(b), 0.0};
  }
  /// Worth growing: some mass is still undecided and the value is below 1.
  template <class M>
  static bool improvable(const M& model, BeliefId b, double value) {
    return value < 1.0 - 1e-12 && model.accepted_mass(b) + model.trapped_mass(b) < 1.0 - 1e-12;
  }
};

/// Worst-case semantics of SaBRS (Ho, Sunberg and Lahijanian, "Sampling-based reactive
/// synthesis for nondeterministic hybrid systems", RA-L 2024), ignoring probabilities: a
/// node wins (1) when every environment state of its support is accepted; an action's value
/// is the minimum over its outcomes. Ties (and all losing policies) are ordered by the
/// heuristic cost of docs/baselines.md: the worst case, over the support's states that are not
/// trapped, of the automaton distance to acceptance. The policy it returns is scored by exact
/// evaluation, like every other.
struct WorstCase {
  using Backup = WorstCaseBackup;
  static constexpr bool tree_value_is_exact = false;

  template <class M>
  static Score leaf(const M& model, BeliefId b) {
    const double win = model.accepted_mass(b) >= 1.0 - 1e-12 ? 1.0 : 0.0;
    if constexpr (requires { model.worst_live_distance(b); })
      return {win, -model.worst_live_distance(b)};
    else if constexpr (requires { model.worst_distance(b); })
      return {win, -model.worst_distance(b)};
    else
      return {win, 0.0};
  }
  /// Worth growing: not won yet, and some mass neither accepted nor trapped. A node with
  /// trapped mass can never win, but its live mass can still progress, which the heuristic
  /// ranks: its best trajectory is the policy SaBRS returns when nothing wins.
  template <class M>
  static bool improvable(const M& model, BeliefId b, double value) {
    return value < 1.0 - 1e-12 && model.accepted_mass(b) + model.trapped_mass(b) < 1.0 - 1e-12;
  }
};

/// Which nodes an iteration grows: the subtree UCB-ST selects (SaBPI, SaBRS), with one RRT
/// per discrete mode.
struct BanditSubtree {
  static constexpr bool bandit = true;
};

/// The whole tree, no bandit selection: every node that can still improve, one RRT per
/// discrete mode, each pick's mode uniform over them (the kinodynamic RRT baseline,
/// docs/baselines.md).
struct WholeTree {
  static constexpr bool bandit = false;
};

/// \brief The belief-tree planner that SaBPI and its tree-growing baselines share: an
/// iteration selects what to grow (`Selection`), k Explore steps grow it by kinodynamic
/// propagation with guards, and backups under `Semantics` keep every value exact.
///
/// Anytime: after every iteration `value()` and `policy()` give the best policy so far.
/// The same problem, params and seed give the same tree, policy and value.
template <Dynamics D, BeliefModel M, class S, class E, class Semantics, class Selection>
requires Sampler<S, D> && Expander<E, D, S>
class BeliefTreePlanner {
 public:
  using State = typename D::State;
  using Control = typename D::Control;
  /// Values only rise here (nodes gain actions, backups are monotone): no terminal values kept.
  using Tree = AndOrTree<BeliefNode<State>, ControlAction<Control>, typename Semantics::Backup,
                         TerminalStorage::drop>;
  using PolicyType = Policy<State, Control>;
  using ProgressCallback = std::function<void(const Progress&)>;

  /// Throws ValidationError for invalid params or problem.
  BeliefTreePlanner(Problem<D, M> problem, SolverParams params = {})
      : problem_(std::move(problem)),
        params_((params.validate(), params)),
        sampler_(problem_.dynamics, problem_.sample_lower, problem_.sample_upper),
        expander_(make_expander(problem_.dynamics, params_)),
        rng_(params.seed) {
    problem_.validate();
    if (const unsigned trees = params_.resolved_trees(); trees >= 2) {
      if constexpr (std::copy_constructible<Problem<D, M>>) {
        forest_ = std::make_unique<Forest>(
            trees, params_.resolved_threads(), params_.share_every, [&](unsigned i) {
              SolverParams own = params_;
              own.threads = 1;
              own.trees = 1;
              own.seed = forest_tree_seed(params_.seed, i);
              return std::make_unique<BeliefTreePlanner>(problem_, own);
            });
      } else {
        throw ValidationError("params.trees", detail::to_text(params_.trees),
                              "several trees need a problem that can be copied (each tree "
                              "holds its own); use 1");
      }
    } else if (const unsigned threads = params_.resolved_threads(); threads >= 2) {
      if constexpr (parallel_capable) {
        pool_ = std::make_unique<WorkerPool>(threads);
        if constexpr (MergingExpander<E>) expander_.defer_merges(true);
      } else {
        throw ValidationError("params.threads", detail::to_text(params_.threads),
                              "this planner's expander or sampler cannot run on several threads "
                              "(needs ParallelExpander and ParallelSampler); use 1");
      }
    }
    if (!forest_) reset();  // each tree of a forest reset itself when it was made
  }

  /// Whether this planner's components allow `SolverParams::threads` >= 2.
  static constexpr bool parallel_capable = ParallelExpander<E, S> && ParallelSampler<S, D>;

  BeliefTreePlanner(const BeliefTreePlanner&) = delete;  // the expander refers to our dynamics
  BeliefTreePlanner& operator=(const BeliefTreePlanner&) = delete;
  /// Forgets the tree and restarts from the root with the same seed.
  void reset() {
    if (forest_) {
      forest_->reset();
      return;
    }
    tree_.clear();
    ucb_.clear();
    problem_.model.clear_beliefs();
    rng_.reseed(params_.seed);
    stats_ = {};
    profile_ = {};
    witness_filled_.clear();
    merges_.clear();
    witness_merging_.clear();
    if constexpr (requires(std::vector<RegionMask> v) { problem_.model.prepare_progress(v); }) {
      // The letters the workspace can produce, from states sampled with a generator of
      // their own (the planner's stream stays as the seed made it).
      Rng probe(params_.seed ^ 0x5eed5eed5eedULL);
      std::vector<RegionMask> seen{problem_.model.occupancy(problem_.start)};
      for (int i = 0; i < 4096; ++i)
        seen.push_back(problem_.model.occupancy(sampler_.sample_state(probe)));
      std::sort(seen.begin(), seen.end());
      seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
      problem_.model.prepare_progress(seen);
    }
    const State& x0 = problem_.start;
    const BeliefId b0 = problem_.model.initial_belief(x0);
    mode_of_.clear();
    const RegionMask occ0 = problem_.model.occupancy(x0);
    tree_.add_root({x0, b0}, Semantics::leaf(problem_.model, b0));
    expander_.reset();
    branch_of_.assign(1, 0);  // the root is the first branch
    witnesses_.clear();
    witness_.assign(1, false);
    if (expandable(0)) {
      if constexpr (BranchAwareExpander<E, D> && Selection::bandit)
        expander_.add(0, x0, mode(b0, occ0), 0);
      else
        expander_.add(0, x0, mode(b0, occ0));
    }
    refresh_value();
  }

  /// One iteration of Algorithm 1: select a subtree, explore it k times. Returns false when
  /// no node anywhere can grow: none can improve, or those that could are stuck (exhausted).
  /// With several trees, one iteration of each.
  bool iterate() {
    if (forest_) return forest_->iterate();
    return iterate_until(std::chrono::steady_clock::time_point::max());
  }

  /// Runs iterations until a limit is reached.
  /// With several trees, the limits and the progress reports are those of `TreeForest::solve`.
  SolveResult solve(const Limits& limits = {}, const ProgressCallback& progress = {}) {
    if (forest_) return forest_->solve(limits, progress);
    limits.validate();
    const auto start = std::chrono::steady_clock::now();
    const auto elapsed = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    node_cap_ = limits.max_nodes;
    deadline_ = deadline_of(limits, start);
    StopReason reason = StopReason::iterations;
    std::uint64_t done = 0;       // iterations that count against limits.iterations
    std::uint64_t empty_run = 0;  // empty iterations in a row
    for (;;) {
      if (const auto r =
              limit_reached(limits, done, value(), tree_.num_nodes(), memory_bytes(), deadline_)) {
        reason = *r;
        break;
      }
      last_was_empty_ = false;
      const bool more = iterate_until(deadline_);
      // An empty iteration (no node of the selected subtree could grow) costs a selection
      // only; counting it would let a policy whose own nodes are all done use up the limit.
      // A long run of them counts, so that a selection that never finds a node still ends.
      empty_run = last_was_empty_ ? empty_run + 1 : 0;
      if (!last_was_empty_ || empty_run > max_uncounted_empty) ++done;
      if (progress) progress({stats_.iterations, tree_.num_nodes(), value(), elapsed()});
      if (!more) {
        reason = StopReason::exhausted;
        break;
      }
    }
    node_cap_ = std::numeric_limits<std::size_t>::max();
    deadline_ = std::chrono::steady_clock::time_point::max();
    return {value(), reason, elapsed(), statistics()};
  }

  /// Replays `policy` into the tree from the root: each of its actions is applied (held for
  /// its steps) from the node its parent action reached, the outcomes matched by their
  /// observation codes, the values backed up exactly as for any action. A policy of this
  /// problem (from another tree of it, or a file) is reproduced exactly, so the value becomes
  /// at least the policy's; of another problem, whatever its controls reach here is added,
  /// with its own exact value. An action the tree holds already (the same control for the
  /// same steps from the same node) is not added again: the graft goes on below it, so what
  /// another tree improved below a policy both hold joins what this one grew there. Returns
  /// the actions added. With several trees, each grafts it.
  std::size_t graft(const PolicyType& policy) {
    if (forest_) return forest_->graft(policy);
    std::size_t added = 0;
    std::vector<std::pair<NodeId, std::uint32_t>> stack;  // (tree node, policy node)
    if (policy.size() > 0) stack.emplace_back(0, 0);
    while (!stack.empty() && tree_.num_nodes() < node_cap_) {
      const auto [n, i] = stack.back();
      stack.pop_back();
      const auto& step = policy.node(i);
      if (!step.acts || step.steps == 0 || !expandable(n)) continue;
      ActionId a = held(n, step.u, step.steps);
      if (a == no_id) {
        a = extend(n, step.u, step.steps, false);
        if (a == no_id) continue;
        ++added;
      }
      const auto [c0, c1] = tree_.children(a);
      for (std::uint32_t q = step.first_child; q < step.first_child + step.num_children; ++q) {
        const auto& child = policy.node(q);
        const std::uint32_t label = child.observed ? (child.outcome | observed_bit) : 0;
        for (NodeId c = c0; c < c1; ++c)
          if (tree_.label(c) == label) {
            stack.emplace_back(c, q);
            break;
          }
      }
    }
    refresh_value();
    return added;
  }

  /// The exact success probability of the best policy found so far (`policy().value()`).
  double value() const { return forest_ ? forest_->value() : value_; }

  /// The best policy so far (greedy in the tree: argmax Q, or stop where stopping is best).
  PolicyType policy() const {
    if (forest_) return forest_->chosen().policy();
    return extract_policy(tree_, problem_.model, problem_.start, params_.dt,
                          [this](NodeId n) { return tree_.node(n).best; });
  }

  /// With several trees, their counts added up.
  Statistics statistics() const {
    if (forest_) return forest_->statistics();
    Statistics s = stats_;
    s.nodes = tree_.num_nodes();
    s.actions = tree_.num_actions();
    s.beliefs = problem_.model.num_beliefs();
    s.bytes = memory_bytes();
    return s;
  }

  /// Where the time of the parallel batches went (all zero with one thread).
  const ParallelProfile& parallel_profile() const { return profile_; }
  /// Where the time of several trees' solves went (all zero with one tree).
  ForestProfile forest_profile() const { return forest_ ? forest_->profile() : ForestProfile{}; }
  /// The trees this solver grows (`SolverParams::trees` resolved).
  std::size_t num_trees() const { return forest_ ? forest_->size() : 1; }
  /// Which of them holds the answer: `tree()`, `policy()` and `problem()` are that tree's.
  std::size_t chosen_tree() const { return forest_ ? forest_->chosen_index() : 0; }
  /// Tree i's planner (i < num_trees(); with one tree, this one). Throws std::out_of_range.
  const BeliefTreePlanner& forest_tree(std::size_t i) const {
    if (forest_) return forest_->tree(i);
    if (i != 0) throw std::out_of_range("forest_tree: this solver grows one tree");
    return *this;
  }

  /// Bytes held by the tree, the beliefs, UCB-ST's action arrays and the expander's indices
  /// (what `max_bytes` caps).
  std::size_t memory_bytes() const {
    if (forest_) return forest_->memory_bytes();
    std::size_t bytes = tree_.memory_bytes() + problem_.model.memory_bytes() + ucb_.memory_bytes();
    if constexpr (requires { expander_.memory_bytes(); }) bytes += expander_.memory_bytes();
    for (const auto& w : witnesses_) bytes += w.memory_bytes();
    return bytes + branch_of_.capacity() * sizeof(NodeId) + witness_.capacity() / 8 +
           witnesses_.capacity() * sizeof(WitnessIndex);
  }

  const Tree& tree() const { return forest_ ? forest_->chosen().tree() : tree_; }
  /// The search's own value of the root (for SaBRS: won or not, not a probability).
  Score tree_score() const { return tree().node(0).value; }
  /// The problem, its beliefs those of `tree()` (with several trees, each has its own).
  const Problem<D, M>& problem() const { return forest_ ? forest_->chosen().problem() : problem_; }
  const SolverParams& params() const { return params_; }

 private:
  /// An action of a replay planned ahead (`plan_replay`): `followed` applied from `from`, and
  /// where its propagation ended. The replay takes it for a node of that very state and
  /// belief, the propagation's only inputs besides the model's regions.
  struct PlannedAction {
    ActionId followed;
    BeliefNode<State> from;
    Propagated<State> end;
  };
  /// Working room of `plan_replay` and `planned_outcomes`.
  struct PlanScratch {
    std::vector<std::pair<ActionId, BeliefNode<State>>> stack;  ///< (action to apply, from)
    std::vector<BeliefId> beliefs;
    std::vector<ObservationOutcome> outcomes;
    std::vector<ObservationOutcome> staged;
    std::vector<BeliefEntry> entries;
  };

  /// One Explore step of a parallel batch (`explore_in_batches`): its pick, and the
  /// propagations it calls for.
  struct ProposedStep {
    enum Kind : std::uint8_t { skip, extend, replay };
    Kind kind = skip;
    bool local = false;
    NodeId node = 0;
    NodeId witness = no_id;  ///< a replay's: the witness it follows
    std::uint64_t seed = 0;  ///< its generator's seed
    Control u = Control::Zero();
    std::uint32_t max_steps = 0;
    Propagated<State> end{};
    std::vector<PlannedAction> plan;  ///< a replay's: its actions, propagated ahead
    Statistics counts;    ///< the propagations' counters, added to the solver's in order
    PlanScratch scratch;  ///< `plan_replay`'s working room, kept from batch to batch
  };

  /// An expander that takes index knobs gets the approximation; any other, the dynamics alone.
  static E make_expander(const D& dynamics, const SolverParams& params) {
    if constexpr (std::constructible_from<E, const D&, SpatialIndexParams>)
      return E(dynamics, SpatialIndexParams{.approximation = params.nn_approximation});
    else
      return E(dynamics);
  }

  bool iterate_until(std::chrono::steady_clock::time_point deadline) {
    expander_.clear();
    if constexpr (Selection::bandit) {
      subtree_.clear();
      ucb_.select(tree_, 0, params_.c, subtree_);
      for (NodeId n : subtree_)
        if (expandable(n)) {
          const auto& d = tree_.node(n).data;
          const std::uint32_t m = mode(d.belief, problem_.model.occupancy(d.x));
          expander_.activate(m);
          if constexpr (BranchAwareExpander<E, D>) {
            // The whole branch grows, not just the chain UCB-ST chose in it; a branch whose
            // root can no longer improve is done.
            const NodeId b = branch_of_[n];
            if (!expander_.branch_active(b) && improvable(b)) expander_.activate_branch(b);
          } else {
            expander_.add_local(n, d.x, m);
          }
        }
    } else {
      // Every discrete state: RRT on the hybrid space picks one uniformly, then its node
      // nearest to a sampled state (one RRT over all nodes would let the states with most
      // nodes take nearly every pick: a branch below an observation would never grow).
      for (std::uint32_t m = 0; m < mode_of_.size(); ++m) expander_.activate(m);
    }
    ++stats_.iterations;
    if (expander_.size() == 0) {
      last_was_empty_ = true;
      refresh_value();
      return any_expandable();
    }
    bool batched = false;
    if constexpr (parallel_capable) {
      if (pool_) {
        explore_in_batches(deadline);
        batched = true;
      }
    }
    for (std::size_t j = 0; !batched && j < params_.k && expander_.size() > 0; ++j) {
      explore_once();
      if (tree_.num_nodes() >= node_cap_) break;
      // the clock is read every 32 steps: a time limit holds to well under a millisecond
      if ((j & 31U) == 31U && std::chrono::steady_clock::now() >= deadline) break;
    }
    refresh_value();
    return true;
  }

  /// The k Explore steps of an iteration on several threads, `parallel_batch` at a time.
  /// Each step of a batch gets a generator of its own, seeded in order from the planner's;
  /// all of a batch's steps pick their node and propagate their control on the tree as the
  /// batch found it, in parallel (nothing is written but the step's own record), then join
  /// the tree in order on this thread. Each step thus depends on the seed and its place
  /// alone, never on the thread that ran it. A step whose node reached value 1 earlier in its
  /// batch is skipped, as one that reached it since it was filed. A replay joins whole, as in
  /// `replay`: it was planned, with its propagations, in the parallel phase (`plan_replay`),
  /// and the join follows the plan where the replay's outcomes are those planned, choosing
  /// and propagating itself elsewhere.
  void explore_in_batches(std::chrono::steady_clock::time_point deadline) requires
      parallel_capable {
    for (std::size_t done = 0; done < params_.k && expander_.size() > 0;) {
      const std::size_t fresh = std::min(SolverParams::parallel_batch, params_.k - done);
      steps_.resize(fresh);  // kept, not cleared: the replays' lists keep their room
      for (ProposedStep& p : steps_) p.seed = rng_();
      const auto t0 = std::chrono::steady_clock::now();
      // The last batch's index merges run beside this one's steps, the largest first (the
      // steps query the indices as they were: the same points, so the same answers).
      const std::size_t merges = merges_.size();
      pool_->for_each(merges + steps_.size(), [this, merges](std::size_t j) {
        if (j < merges)
          merges_[j].run();
        else
          propose(steps_[j - merges]);
      });
      const auto t1 = std::chrono::steady_clock::now();
      commit_merges();
      bool full = false;
      for (const ProposedStep& p : steps_) {
        take(p);
        if ((full = tree_.num_nodes() >= node_cap_)) break;
      }
      const auto t2 = std::chrono::steady_clock::now();
      prepare_merges();
      const auto t3 = std::chrono::steady_clock::now();
      profile_.parallel_seconds += std::chrono::duration<double>(t1 - t0).count();
      profile_.serial_seconds += std::chrono::duration<double>(t2 - t1).count();
      profile_.merge_seconds += std::chrono::duration<double>(t3 - t2).count();
      ++profile_.batches;
      done += fresh;
      if (full || t3 >= deadline) break;
    }
    // The iteration's last merges, before anything but the steps touches the indices.
    const auto t0 = std::chrono::steady_clock::now();
    pool_->for_each(merges_.size(), [this](std::size_t j) { merges_[j].run(); });
    commit_merges();
    profile_.merge_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  /// Puts the merges that ran in place.
  void commit_merges() {
    if constexpr (MergingExpander<E>) expander_.commit_merges();
    for (std::uint32_t m : witness_merging_) witnesses_[m].commit_merge();
    witness_merging_.clear();
    merges_.clear();
  }

  /// The merges the batch's inserts call for (the expander's, then the witness indices'), to
  /// run beside the next batch's steps, the largest first (their order only balances the
  /// threads: each builds its own index).
  void prepare_merges() {
    if constexpr (MergingExpander<E>) {
      expander_.prepare_merges();
      expander_.merge_jobs(merges_);
    }
    for (const std::uint32_t m : witness_filled_) {
      if (auto job = witnesses_[m].prepare_merge()) {
        merges_.push_back(*job);
        witness_merging_.push_back(m);
      }
    }
    witness_filled_.clear();
    std::sort(merges_.begin(), merges_.end(),
              [](const PreparedMerge& a, const PreparedMerge& b) { return a.points > b.points; });
  }

  /// The parallel half of a batch's step: reads the tree, the beliefs and the indices, writes
  /// only `p`.
  void propose(ProposedStep& p) const requires parallel_capable {
    p.plan.clear();
    p.counts = {};
    Rng rng(p.seed);
    const ExpanderPick pick = expander_.pick(rng, sampler_);
    p.node = pick.id;
    p.local = pick.local;
    p.kind = ProposedStep::skip;
    if (!improvable(p.node)) return;
    if constexpr (Selection::bandit) {
      if (params_.replay > 0 && rng.uniform01() < params_.replay) {
        const NodeId z = better_witness(p.node);
        if (z != no_id) {
          p.witness = z;
          p.kind = ProposedStep::replay;
          return plan_replay(p);
        }
      }
    }
    p.u = sampler_.sample_control(rng);
    p.max_steps = steps_for(sampler_.sample_duration(rng, params_.t_prop), params_.dt);
    p.kind = ProposedStep::extend;
    p.end = propagate(problem_.dynamics, problem_.model, tree_.node(p.node).data, p.u, p.max_steps,
                      params_.dt, p.counts);
  }

  /// A replay of witness `p.witness` from `p.node`, planned and propagated ahead on the tree
  /// as the batch found it: the witness's best action from the node, then, depth first, for
  /// each outcome that action will have (`planned_outcomes`), the action `replay` would choose
  /// there, propagated from where the action before it ended. The join (`replay_from`)
  /// follows the plan where its outcomes are as planned (the same state and belief) and
  /// chooses and propagates itself elsewhere. At most `max_replay_steps` actions, as the
  /// replay itself.
  void plan_replay(ProposedStep& p) const requires parallel_capable {
    PlanScratch& work = p.scratch;
    auto& stack = work.stack;
    stack.clear();
    if (const ActionId best = tree_.node(p.witness).best; best != no_id)
      stack.push_back({best, tree_.node(p.node).data});
    while (!stack.empty() && p.plan.size() < max_replay_steps) {
      const auto [followed, from] = stack.back();
      stack.pop_back();
      const auto& act = tree_.action(followed).data;
      const Propagated<State> end = propagate(problem_.dynamics, problem_.model, from, act.u,
                                              act.steps, params_.dt, p.counts);
      p.plan.push_back({followed, from, end});
      if (end.steps == 0) continue;
      planned_outcomes(from.belief, end, followed, work);
      for (auto i = work.beliefs.size(); i-- > 0;) {  // the last first, as `replay_from`
        const BeliefId b = work.beliefs[i];
        const double value = Semantics::leaf(problem_.model, b).value;  // a new node's
        if (!expandable_at(end.x, b, value)) continue;
        const NodeId next = replay_witness_at(end.x, b, value, followed);
        if (next == no_id) continue;
        if (const ActionId a = tree_.node(next).best; a != no_id)
          stack.push_back({a, BeliefNode<State>{end.x, b}});
      }
    }
  }

  /// The beliefs of the outcomes a planned action will have, in `work.beliefs`, in the order
  /// `attach` adds them: with a `BeliefLookup` model the model's, if it has them all stored
  /// (else none: a new belief has no witness yet); with another, those of the witness's action
  /// `followed`.
  void planned_outcomes(BeliefId from, const Propagated<State>& end, ActionId followed,
                        PlanScratch& work) const {
    work.beliefs.clear();
    if constexpr (BeliefLookup<M>) {
      const auto& model = problem_.model;
      std::optional<BeliefId> b = from;
      if (end.occupancy != end.from_occupancy)
        b = model.find_after_letter(*b, end.occupancy, work.entries);
      if (b && end.observations == 0) {
        work.beliefs.push_back(*b);
        return;
      }
      if (b && model.find_after_observations(*b, end.observations, work.outcomes, work.staged,
                                             work.entries))
        for (const ObservationOutcome& o : work.outcomes) work.beliefs.push_back(o.belief);
      // else a belief no node has yet: no witness to follow there, nothing to plan
    } else {
      const auto [w0, w1] = tree_.children(followed);
      for (NodeId v = w0; v < w1; ++v) work.beliefs.push_back(tree_.node(v).data.belief);
    }
  }

  /// The serial half: the step joins the tree.
  void take(const ProposedStep& p) {
    stats_.integration_steps += p.counts.integration_steps;
    stats_.non_finite += p.counts.non_finite;
    stats_.truncated += p.counts.truncated;
    stats_.zero_length += p.counts.zero_length;
    switch (p.kind) {
      case ProposedStep::skip:
        ++stats_.skipped;
        return;
      case ProposedStep::extend:
        if (!improvable(p.node)) {
          ++stats_.skipped;
          return;
        }
        attach(p.node, p.u, p.end, p.local);
        return;
      case ProposedStep::replay:
        // The witness must still hold more than the node, whose value may have risen.
        if (!improvable(p.node) ||
            !(tree_.node(p.witness).value.value > tree_.node(p.node).value.value + 1e-12)) {
          ++stats_.skipped;
          return;
        }
        replay_from(p.node, p.witness, p.local, &p.plan);
        return;
    }
  }

  void refresh_value() {
    if constexpr (Semantics::tree_value_is_exact)
      value_ = tree_.value(0);
    else
      value_ = policy().value();
  }

  /// The unit of one RRT: a discrete state (belief, occupied regions). Its nodes may come
  /// from different paths; each is a valid start for the rest of the task from that state,
  /// and its value reaches the root through its own ancestors. (Keying modes also by the
  /// latest observation node, so that one tree serves one branch only, fragmented the trees
  /// and measured far worse on Door-Key: docs/semantics.md.)
  std::uint32_t mode(BeliefId b, RegionMask occupancy) {
    const auto [it, fresh] =
        mode_of_.try_emplace(ModeKey{b, occupancy}, static_cast<std::uint32_t>(mode_of_.size()));
    return it->second;
  }

  /// A node the Explore step may grow: its value is below 1 and some mass is undecided.
  bool improvable(NodeId n) const {
    const auto& node = tree_.node(n);
    return Semantics::improvable(problem_.model, node.data.belief, node.value.value);
  }

  /// A node the Explore step may pick: improvable, and not stuck (`StuckAwareDynamics`).
  bool expandable(NodeId n) const {
    const auto& node = tree_.node(n);
    return expandable_at(node.data.x, node.data.belief, node.value.value);
  }

  /// `expandable` for a node at x with belief b and value `value` (that may not exist yet).
  bool expandable_at(const State& x, BeliefId b, double value) const {
    if constexpr (StuckAwareDynamics<D>) {
      if (problem_.dynamics.stuck(x, params_.dt)) return false;
    }
    return Semantics::improvable(problem_.model, b, value);
  }

  bool any_expandable() const {
    for (NodeId n = 0; n < tree_.num_nodes(); ++n)
      if (expandable(n)) return true;
    return false;
  }

  /// Algorithm 3: pick a node, sample (u, t), propagate until the first guard, add the
  /// action with one child per outcome, back the values up. A share `params.replay` of the
  /// picks whose mode holds a better witness replays the witness's controls instead.
  void explore_once() {
    const NodeId n = expander_.select(rng_, sampler_);
    const bool local = expander_.last_was_local();
    if (!improvable(n)) {  // its value reached 1 since it joined its mode
      ++stats_.skipped;
      return;
    }
    if constexpr (Selection::bandit) {
      if (params_.replay > 0 && rng_.uniform01() < params_.replay && replay(n, local)) return;
    }
    const Control u = sampler_.sample_control(rng_);
    const double t = sampler_.sample_duration(rng_, params_.t_prop);
    extend(n, u, steps_for(t, params_.dt), local);
  }

  /// The action of node n that holds u for `steps` steps, if the tree has one: the same
  /// propagation, so a graft goes on below it instead of adding it again (and what the graft
  /// brings below it meets what this tree grew there). no_id when controls cannot be compared.
  ActionId held(NodeId n, const Control& u, std::uint32_t steps) const {
    if constexpr (std::equality_comparable<Control>) {
      for (ActionId a = tree_.node(n).first_action; a != no_id; a = tree_.action(a).next_sibling) {
        const auto& data = tree_.action(a).data;
        if (data.steps == steps && Control(data.u) == u) return a;
      }
    }
    return no_id;
  }

  /// Holds u from node n for up to max_steps, adds the action and its outcomes, backs up,
  /// and files the new nodes with the expander. Returns the action, or no_id when the
  /// propagation was discarded.
  ActionId extend(NodeId n, const Control& u, std::uint32_t max_steps, bool local) {
    return attach(n, u,
                  propagate(problem_.dynamics, problem_.model, tree_.node(n).data, u, max_steps,
                            params_.dt, stats_),
                  local);
  }

  /// The rest of `extend`, from the end of the propagation: the action, its outcomes, the
  /// backup and the new nodes' filing.
  ActionId attach(NodeId n, const Control& u, const Propagated<State>& end, bool local) {
    const BeliefNode<State> from = tree_.node(n).data;
    auto& model = problem_.model;
    const auto& [x, occupancy, observations, steps, from_occupancy] = end;
    if (steps == 0) return no_id;
    ++stats_.expansions;

    BeliefId b = from.belief;
    if (occupancy != from_occupancy) b = model.after_letter(b, occupancy);  // DFA, then Z
    const ActionId a = tree_.add_action(n, {u, steps});
    // Creating an arm is its first pull: its exact Q is known at once. Without this every
    // iteration's thousand new arms would each demand a selection first, and UCB-ST would
    // select new random subtrees forever instead of deepening good ones (docs/semantics.md).
    tree_.action(a).visits = 1;
    ++tree_.node(n).visits;
    const auto first = static_cast<NodeId>(tree_.num_nodes());
    if (observations != 0) {
      model.after_observations(b, observations, outcomes_);
      for (const auto& o : outcomes_)
        tree_.add_outcome(a, {x, o.belief}, o.probability, Semantics::leaf(model, o.belief),
                          o.code | observed_bit);
    } else {
      tree_.add_outcome(a, {x, b}, 1.0, Semantics::leaf(model, b));
    }
    tree_.backup(a);
    if constexpr (Selection::bandit) {
      // One flag per new outcome: `push_back` is inline, `resize` of a `vector<bool>` a
      // generic bit-range insert (3 % of a two-thread Rock-Sample solve); the same capacities.
      while (witness_.size() < tree_.num_nodes()) witness_.push_back(false);
      if (tree_.node(n).best == a) record_witnesses(n);
    }
    // New nodes join the subtree being grown; a guard starts a new mode, an observation with
    // several outcomes a new branch per outcome, active when its parent's branch is.
    const bool branches = tree_.num_nodes() - first > 1;
    for (auto c = first; c < tree_.num_nodes(); ++c) {
      if constexpr (BranchAwareExpander<E, D>) branch_of_.push_back(branches ? c : branch_of_[n]);
      if (!expandable(c)) continue;
      const std::uint32_t m = mode(tree_.node(c).data.belief, occupancy);
      expander_.activate(m);
      if constexpr (BranchAwareExpander<E, D>) {
        if constexpr (Selection::bandit) {
          expander_.add(c, x, m, branch_of_[c]);
          if (branches && expander_.branch_active(branch_of_[n])) expander_.activate_branch(c);
        } else {
          expander_.add(c, x, m);
        }
      } else {
        expander_.add(c, x, m);
        if (local) expander_.add_local(c, x, m);
      }
    }
    return a;
  }

  /// The mode of node n.
  std::uint32_t mode_of(NodeId n) {
    const auto& d = tree_.node(n).data;
    return mode(d.belief, problem_.model.occupancy(d.x));
  }

  /// A witness of mode m: a node of m whose best action leads to more success than it holds
  /// itself. Files n and its ancestors that have become witnesses, up to the first one filed
  /// before. A mode's witnesses are what other paths into the same discrete state replay.
  void record_witnesses(NodeId n) {
    const auto& model = problem_.model;
    for (;;) {
      if (witness_[n]) return;
      const auto& node = tree_.node(n);
      if (node.best != no_id &&
          node.value.value > Semantics::leaf(model, node.data.belief).value + 1e-12) {
        witness_[n] = true;
        ++stats_.witnesses;
        const std::uint32_t m = mode_of(n);
        while (witnesses_.size() <= m) {
          witnesses_.emplace_back(WitnessIndex(metric_));
          witnesses_.back().defer_merges(pool_ != nullptr);  // `prepare_merges` prepares them
        }
        if (witnesses_[m].insert(compact(node.data.x), n)) witness_filled_.push_back(m);
      }
      if (node.parent == no_id) return;
      n = tree_.action(node.parent).parent;
    }
  }

  /// The witness of n's mode nearest to n, if it holds more than n; else no_id (also when n
  /// has no mode yet). Creates nothing: safe on several threads.
  NodeId better_witness(NodeId n) const {
    const auto& node = tree_.node(n);
    return better_witness_at(node.data.x, node.data.belief, node.value.value);
  }

  /// `better_witness` for a node at x with belief b and value `value` (that may not exist yet).
  NodeId better_witness_at(const State& x, BeliefId b, double value) const {
    const auto it = mode_of_.find(ModeKey{b, problem_.model.occupancy(x)});
    return it == mode_of_.end() ? no_id : better_witness_in(it->second, x, value);
  }

  /// The witness of mode m nearest to x, if it holds more than `value`; else no_id.
  NodeId better_witness_in(std::uint32_t m, const State& x, double value) const {
    if (m >= witnesses_.size() || witnesses_[m].empty()) return no_id;
    const NodeId z = witnesses_[m].nearest(compact(x));
    return tree_.node(z).value.value > value + 1e-12 ? z : no_id;
  }

  /// Replays from n the policy of a better witness z of n's mode: z's best action is applied
  /// from n, and each outcome of the new action then follows the outcome of z's action that
  /// reached the same mode (if that one holds more; else the nearest better witness of the
  /// outcome's own mode takes over), depth first, for up to `max_replay_steps` actions in all.
  /// A whole sub-policy (its observations and every branch below them) is thus carried over
  /// to another path into the same discrete state in one Explore step, which is what a cheaper
  /// path needs before it can win: its branches must be solved too, not just its first leg.
  /// Sound as any Explore step: each replayed action is propagated and valued exactly.
  /// Returns false when n's mode has no better witness.
  bool replay(NodeId n, bool local) {
    const NodeId z = better_witness(n);
    if (z == no_id) return false;
    replay_from(n, z, local, nullptr);
    return true;
  }

  /// The replay of witness z from node n (`replay`). With `plan` (`plan_replay`), an
  /// outcome that has an action planned from its very state and belief applies it, with the
  /// propagation done there; the others choose and propagate here, as without a plan.
  void replay_from(NodeId n, NodeId z, bool local, const std::vector<PlannedAction>* plan) {
    ++stats_.replays;
    replay_stack_.clear();
    // A plan starts with z's best action from n itself (`plan_replay`).
    replay_stack_.push_back({n, z, plan && !plan->empty() ? &plan->front() : nullptr});
    std::size_t cursor = 0;
    std::uint32_t budget = max_replay_steps;
    while (!replay_stack_.empty() && budget > 0 && tree_.num_nodes() < node_cap_) {
      const ReplayItem item = replay_stack_.back();
      replay_stack_.pop_back();
      const ActionId best = item.planned ? item.planned->followed : tree_.node(item.witness).best;
      if (best == no_id) continue;
      --budget;
      const auto& act = tree_.action(best).data;
      const ActionId a = item.planned ? attach(item.node, act.u, item.planned->end, local)
                                      : extend(item.node, act.u, act.steps, local);
      if (a == no_id) continue;
      const auto [c0, c1] = tree_.children(a);
      for (NodeId c = c1; c-- > c0;) {  // the last first: the first is popped first
        if (!expandable(c)) continue;
        if (plan) {
          if (const PlannedAction* s = find_planned(*plan, tree_.node(c).data, cursor)) {
            replay_stack_.push_back({c, no_id, s});
            continue;
          }
        }
        if (const NodeId next = replay_witness(c, best); next != no_id)
          replay_stack_.push_back({c, next, nullptr});
      }
    }
  }

  /// The action `plan` holds for a node of this state and belief, or nullptr. The plan is in
  /// the replay's own order, so the search starts after the last one found.
  static const PlannedAction* find_planned(const std::vector<PlannedAction>& plan,
                                           const BeliefNode<State>& at, std::size_t& cursor) {
    for (std::size_t i = 0; i < plan.size(); ++i) {
      const std::size_t j = (cursor + i) % plan.size();
      if (plan[j].from.belief == at.belief && plan[j].from.x == at.x) {
        cursor = j + 1;
        return &plan[j];
      }
    }
    return nullptr;
  }

  /// What a replay's outcome c (of an action that replayed `followed`) follows next: the
  /// outcome of `followed` that reached c's mode, if it holds more than c, else the nearest
  /// better witness of c's mode; no_id if neither. Creates nothing: safe on several threads.
  NodeId replay_witness(NodeId c, ActionId followed) const {
    const auto& node = tree_.node(c);
    return replay_witness_at(node.data.x, node.data.belief, node.value.value, followed);
  }

  /// `replay_witness` for a node at x with belief b and value `value` (that may not exist
  /// yet). Two nodes share a mode when they share its key, so the outcomes of `followed` are
  /// compared by key, without a lookup each.
  NodeId replay_witness_at(const State& x, BeliefId b, double value, ActionId followed) const {
    const RegionMask occupancy = problem_.model.occupancy(x);
    const auto mode = mode_of_.find(ModeKey{b, occupancy});
    if (mode == mode_of_.end()) return no_id;  // no mode, so no witness
    const auto [w0, w1] = tree_.children(followed);
    for (NodeId v = w0; v < w1; ++v) {
      const auto& w = tree_.node(v);
      if (w.data.belief == b && w.value.value > value + 1e-12 &&
          problem_.model.occupancy(w.data.x) == occupancy)
        return v;
    }
    return better_witness_in(mode->second, x, value);
  }

  static CompactState<D> compact(const State& x) { return x.template cast<float>(); }

  /// The longest replay of one Explore step, in actions (over all its branches).
  static constexpr std::uint32_t max_replay_steps = 256;
  /// A replay's next node to grow, with the witness it follows or the action planned for it.
  struct ReplayItem {
    NodeId node;
    NodeId witness;
    const PlannedAction* planned;
  };
  std::vector<ReplayItem> replay_stack_;

  Problem<D, M> problem_;
  SolverParams params_;
  S sampler_;
  E expander_;
  Rng rng_;
  Tree tree_;
  UcbSt ucb_;
  Statistics stats_;
  std::vector<NodeId> subtree_;
  /// The branch of every node (branch-aware expanders): the node id of its nearest ancestor,
  /// itself included, that is one outcome of several, or the root.
  std::vector<NodeId> branch_of_;
  std::vector<ObservationOutcome> outcomes_;
  using WitnessIndex = CompactIndex<D>;
  CompactDynamicsMetric<D> metric_{&problem_.dynamics};
  std::vector<WitnessIndex> witnesses_;  ///< per mode: its witnesses (`record_witnesses`)
  std::vector<bool> witness_;            ///< per node: filed as a witness
  struct ModeKey {
    BeliefId belief;
    RegionMask occupancy;
    friend bool operator==(const ModeKey&, const ModeKey&) = default;
  };
  struct ModeKeyHash {
    std::size_t operator()(const ModeKey& k) const {
      const std::uint64_t h = std::uint64_t{k.belief} * 0x9e3779b97f4a7c15ULL;
      return std::hash<std::uint64_t>{}(h ^ (k.occupancy + 0x632be59bd9b4e019ULL + (h >> 7)));
    }
  };
  std::unordered_map<ModeKey, std::uint32_t, ModeKeyHash> mode_of_;
  double value_ = 0;
  bool last_was_empty_ = false;  ///< the last iteration had no node to grow
  static constexpr std::uint64_t max_uncounted_empty = 1000;
  std::size_t node_cap_ = std::numeric_limits<std::size_t>::max();
  std::chrono::steady_clock::time_point deadline_ = std::chrono::steady_clock::time_point::max();

  std::vector<ProposedStep> steps_;
  std::vector<std::uint32_t> witness_filled_;   ///< witness indices whose buffer filled
  std::vector<PreparedMerge> merges_;           ///< index merges to run with the next batch
  std::vector<std::uint32_t> witness_merging_;  ///< the witness indices among them
  std::unique_ptr<WorkerPool> pool_;            ///< one tree on threads >= 2 only
  using Forest = TreeForest<BeliefTreePlanner>;
  std::unique_ptr<Forest> forest_;  ///< trees >= 2 only: the trees that do the work
  ParallelProfile profile_;
};

/// \brief SaBPI: Sampling-based Bandit-guided Policy Iteration, Algorithms 1-3 of the paper:
/// UCB-ST selects a policy subtree, k RRT-style Explore steps grow it, exact expectation
/// backups keep the reported success probability a sound lower bound.
template <Dynamics D, BeliefModel M, class S = UniformSampler<D>, class E = RrtExpander<D>>
using SaBPI = BeliefTreePlanner<D, M, S, E, ExpectedSuccess, BanditSubtree>;

}  // namespace sabpi
