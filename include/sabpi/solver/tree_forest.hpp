// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// `TreeForest`: planners of one problem, each with a seed of its own, grown side by side on
/// threads; the solve's answer is the best one's policy (`SolverParams::trees`,
/// docs/parallel.md). Standard library only.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <thread>
#include <vector>

#include "sabpi/random/rng.hpp"
#include "sabpi/solver/belief_tree.hpp"
#include "sabpi/solver/limits.hpp"

namespace sabpi {

/// The seed of tree `i` of a forest: tree 0 has the solve's own seed, so that its tree is the
/// one a one-tree solve grows; the others draw theirs in order from a generator of the seed.
inline std::uint64_t forest_tree_seed(std::uint64_t seed, unsigned i) {
  if (i == 0) return seed;
  Rng draws(seed ^ 0x666f72657374ULL);  // "forest": not the trees' own streams
  std::uint64_t s = 0;
  for (unsigned j = 0; j < i; ++j) s = draws();
  return s;
}

/// Where a forest's thread time went: in its trees' iterations and grafts, or not (waiting for
/// slower trees at a sharing round or at the end of a solve, the caller's bookkeeping).
struct ForestProfile {
  double wall_seconds = 0;  ///< of the forest's solves
  double busy_seconds = 0;  ///< thread-seconds in the trees' iterations and grafts
  unsigned threads = 0;
  /// Thread-seconds in the sharing rounds' critical section, which one thread at a time runs:
  /// the forest's only serial part.
  double serial_seconds = 0;
  /// Of the last solve, when the trees share: rounds[i][k] is the thread-seconds tree i spent
  /// growing (and grafting) from its k-th sharing round of the solve to the next (the solve's
  /// start counts as round 0, the last entry runs to its end). With the rule that a tree at
  /// round m waits for the others' round m - 1, this is what the schedule on more threads than
  /// this machine has can be modelled from (bench_parallel --model).
  std::vector<std::vector<double>> rounds;

  /// The share of the threads' time not spent growing a tree: 0 when every thread grew a tree
  /// for the whole solve.
  [[nodiscard]] double idle_share() const {
    const double total = wall_seconds * threads;
    return total > 0 ? std::max(0.0, 1.0 - busy_seconds / total) : 0;
  }
};

/// \brief Planners of one problem solved together: `solve` grows every tree, one iteration at
/// a time, on up to `threads` threads, and `chosen()` is the tree whose policy is the answer.
///
/// Reproducible whatever the threads: each tree grows as it would alone but for what it grafts
/// at the sharing rounds, which depends on iteration counts only; the limits that depend on the
/// work done are split between the trees (`iterations` applies to each; `max_nodes` and `max_bytes`
/// are divided evenly), and the chosen tree does not depend on which tree finished first. When
/// trees reach the target value (or the optimum), the chosen tree is the one that reached it after
/// the fewest iterations, the first on a tie; the others stop once they have done that many (a
/// later one can still win only by reaching it as soon). Otherwise the chosen tree is the one of
/// the highest value, the first on a tie.
///
/// Sharing (`share_every` R > 0): a tree, at every multiple m R of its iterations (counted over
/// all solves; `iterate()` does not share), publishes its value and policy and grafts the best
/// of the other trees' round m - 1 if it beats its own; see `share`.
///
/// `Planner` needs `solve(Limits)`, `iterate()`, `reset()`, `value()`, `statistics()`,
/// `memory_bytes()`, `policy()` and `graft(policy)`, and must be safe to use from another
/// thread than the one that made it.
template <class Planner>
class TreeForest {
 public:
  using ProgressCallback = std::function<void(const Progress&)>;
  using PolicyType = typename Planner::PolicyType;

  /// `trees` >= 1 planners, tree i made by `make(i)`, grown on min(threads, trees) threads.
  /// `share_every` > 0: every tree, at each multiple m R of its iterations, grafts the best
  /// policy the other trees had at (m - 1) R, if it is better than its own was then (0: the
  /// trees share nothing).
  template <class Make>
  TreeForest(unsigned trees, unsigned threads, std::uint64_t share_every, Make&& make)
      : threads_(std::max(1U, std::min(threads, trees))), share_every_(share_every) {
    trees_.reserve(trees);
    for (unsigned i = 0; i < trees; ++i) trees_.push_back(make(i));
    grown_.assign(trees, 0);
    rounds_.resize(trees);
    profile_.threads = threads_;
  }

  /// Grows every tree until the limits (above); `progress` is called on this thread after
  /// each of its trees' iterations and whenever another thread's tree reports one, with the
  /// iterations and nodes of all trees and the best value so far. Rethrows the exception of
  /// the first tree (by index) whose solve threw, after the others stopped.
  SolveResult solve(const Limits& limits, const ProgressCallback& progress = {}) {
    limits.validate();
    const auto start = std::chrono::steady_clock::now();
    const auto elapsed = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    const std::size_t n = trees_.size();
    Run run(n);
    run.limits = limits;
    run.deadline = deadline_of(limits, start);
    // Each call grows a tree by one iteration; the limits that depend on the work are split.
    run.one = limits;
    run.one.iterations = 1;
    run.one.stop = run.halt.get_token();
    if (limits.max_nodes != std::numeric_limits<std::size_t>::max())
      run.one.max_nodes = std::max<std::size_t>(1, limits.max_nodes / n);
    if (limits.max_bytes != std::numeric_limits<std::size_t>::max())
      run.one.max_bytes = std::max<std::size_t>(1, limits.max_bytes / n);
    for (std::size_t i = 0; i < n; ++i) publish(run, i);
    for (Rounds& r : rounds_) r.last.reset();  // every tree grows again in this solve
    const std::stop_callback forward(limits.stop, [&run] { run.halt.request_stop(); });

    const std::function<void()> report = [&] {
      if (!progress) return;
      Progress p{0, 0, 0, elapsed()};
      for (const Lane& l : run.lanes) {
        p.iteration += l.iterations.load(std::memory_order_relaxed);
        p.nodes += l.nodes.load(std::memory_order_relaxed);
        p.value = std::max(p.value, l.value.load(std::memory_order_relaxed));
      }
      progress(p);
    };
    run.running.store(threads_ - 1);
    on_threads(
        [&](unsigned t) {
          if (t != 0) {
            grow_lanes(run, t, {});
            run.running.fetch_sub(1);
            run.version.fetch_add(1);
            run.version.notify_all();
            return;
          }
          grow_lanes(run, 0, report);
          // This thread's trees are done: report the others' iterations until they are too.
          for (std::uint64_t seen = run.version.load(); run.running.load() > 0;) {
            run.version.wait(seen);
            seen = run.version.load();
            report();
          }
        },
        // a thread could not start, or the progress callback threw: the started threads
        // stop within an iteration
        [&] { run.halt.request_stop(); });
    profile_.wall_seconds += elapsed();
    profile_.rounds.clear();
    for (Lane& l : run.lanes) {
      profile_.busy_seconds += l.busy_seconds;
      profile_.serial_seconds += l.serial_seconds;
      if (share_every_ > 0) profile_.rounds.push_back(std::move(l.rounds));
    }
    for (const Lane& l : run.lanes)
      if (l.error) std::rethrow_exception(l.error);
    const StopReason reason = choose(run);
    return {value(), reason, elapsed(), statistics()};
  }

  /// One iteration of every tree, on the threads; false when no tree can grow any more.
  bool iterate() {
    std::vector<char> more(trees_.size(), 0);
    std::vector<std::exception_ptr> errors(trees_.size());
    const auto grow = [&](unsigned t) {
      for (std::size_t i = t; i < trees_.size(); i += threads_) try {
          more[i] = trees_[i]->iterate() ? 1 : 0;
        } catch (...) {
          errors[i] = std::current_exception();
        }
    };
    on_threads(grow, [] {});
    for (const auto& e : errors)
      if (e) std::rethrow_exception(e);
    choose_best();
    return std::find(more.begin(), more.end(), 1) != more.end();
  }

  /// Every tree grafts `policy` (`Planner::graft`); returns the actions added in all.
  std::size_t graft(const PolicyType& policy) {
    std::size_t added = 0;
    for (auto& t : trees_) added += t->graft(policy);
    choose_best();
    return added;
  }

  /// Every tree restarted from its root with its seed.
  void reset() {
    for (auto& t : trees_) t->reset();
    grown_.assign(trees_.size(), 0);
    for (auto& r : rounds_) r = {};
    chosen_ = 0;
    profile_ = ForestProfile{};
    profile_.threads = threads_;
  }

  /// The tree whose policy is the answer (rules above).
  const Planner& chosen() const { return *trees_[chosen_]; }
  std::size_t chosen_index() const { return chosen_; }
  double value() const { return chosen().value(); }
  std::size_t size() const { return trees_.size(); }
  const Planner& tree(std::size_t i) const { return *trees_.at(i); }
  unsigned threads() const { return threads_; }

  /// The trees' counts added up (nodes, bytes, iterations, ...).
  Statistics statistics() const {
    Statistics s;
    for (const auto& t : trees_) s += t->statistics();
    return s;
  }
  std::size_t memory_bytes() const {
    std::size_t bytes = 0;
    for (const auto& t : trees_) bytes += t->memory_bytes();
    return bytes;
  }
  const ForestProfile& profile() const { return profile_; }

 private:
  static constexpr std::uint64_t never = std::numeric_limits<std::uint64_t>::max();

  /// One tree's part of a solve: written by the thread that grows it; the atomics are read by
  /// the progress reports.
  struct Lane {
    std::uint64_t done = 0;         ///< iterations done in this solve
    std::uint64_t reached = never;  ///< `done` when its value reached the target or optimum
    bool finished = false;
    StopReason reason = StopReason::iterations;
    std::exception_ptr error;
    double busy_seconds = 0;
    double serial_seconds = 0;        ///< in the sharing lock, not waiting
    std::vector<double> rounds{0.0};  ///< busy seconds per sharing round (ForestProfile::rounds)
    std::atomic<double> value{0};
    std::atomic<std::size_t> nodes{0};
    std::atomic<std::uint64_t> iterations{0};
  };
  struct Run {
    explicit Run(std::size_t n) : lanes(n), running(0) {}
    std::vector<Lane> lanes;
    Limits limits;
    Limits one;  ///< one tree's limits for one call
    std::chrono::steady_clock::time_point deadline;
    std::stop_source halt;  ///< a stop request, or a tree's error: every tree stops
    /// Trees that reached the target stop the others once those have done this many
    /// iterations: a tree still short of it may yet reach it as soon.
    std::atomic<std::uint64_t> stop_at{never};
    std::atomic<unsigned> running;
    std::atomic<std::uint64_t> version{0};  ///< bumped for every report from another thread
    std::mutex share;                       ///< guards the forest's rounds_
    std::condition_variable shared;         ///< a tree published a round or finished
  };

  void publish(Run& run, std::size_t i) {
    Lane& l = run.lanes[i];
    const Statistics s = trees_[i]->statistics();
    l.value.store(trees_[i]->value(), std::memory_order_relaxed);
    l.nodes.store(s.nodes, std::memory_order_relaxed);
    l.iterations.store(s.iterations, std::memory_order_relaxed);
  }

  /// Runs body(t) for every t in [0, threads): t >= 1 each on a thread of its own, t = 0 on
  /// the caller, and returns when all have returned. If a thread cannot start or body(0)
  /// throws, `stop` runs (it must make the other bodies return soon) and the exception
  /// propagates once they have.
  template <class Body, class Stop>
  void on_threads(const Body& body, const Stop& stop) {
    std::vector<std::jthread> workers;
    workers.reserve(threads_ - 1);
    try {
      for (unsigned t = 1; t < threads_; ++t) workers.emplace_back(body, t);
      body(0U);
    } catch (...) {
      stop();
      throw;  // after `workers` has joined them
    }
  }

  /// Thread t's trees (t, t + threads, ...), one iteration each in turn, until all are done.
  /// The caller's thread (t = 0) reports progress itself; the others wake it.
  void grow_lanes(Run& run, unsigned t, const std::function<void()>& report) {
    for (bool any = true; any;) {
      any = false;
      for (std::size_t i = t; i < trees_.size(); i += threads_) {
        if (!grow_once(run, i)) continue;
        any = true;
        if (t == 0) {
          report();
        } else {
          run.version.fetch_add(1);
          run.version.notify_all();
        }
      }
    }
  }

  /// One iteration of tree i, unless its part of the solve is over; false when it is.
  bool grow_once(Run& run, std::size_t i) {
    Lane& l = run.lanes[i];
    if (l.finished) return false;
    const auto finish = [&](StopReason r) {
      l.finished = true;
      l.reason = r;
      if (share_every_ > 0) {   // its last state stands for the rounds it will not reach
        Snapshot last{-1, {}};  // a tree that threw offers nothing
        if (!l.error) last = {trees_[i]->value(), trees_[i]->policy()};
        const std::lock_guard lock(run.share);
        rounds_[i].last = std::move(last);
        run.shared.notify_all();
      }
      return false;
    };
    if (const auto r = value_reached(run.limits, trees_[i]->value())) {
      l.reached = l.done;
      for (std::uint64_t s = run.stop_at.load();
           l.done < s && !run.stop_at.compare_exchange_weak(s, l.done);) {
      }
      return finish(*r);
    }
    if (l.done >= run.limits.iterations || l.done >= run.stop_at.load())
      return finish(StopReason::iterations);
    Limits one = run.one;
    const auto now = std::chrono::steady_clock::now();
    if (run.deadline != std::chrono::steady_clock::time_point::max())
      one.seconds = std::max(0.0, std::chrono::duration<double>(run.deadline - now).count());
    SolveResult r{};
    try {
      r = trees_[i]->solve(one);
    } catch (...) {
      l.error = std::current_exception();
      run.halt.request_stop();
      return finish(StopReason::stop_request);
    }
    const double busy =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - now).count();
    l.busy_seconds += busy;
    l.rounds.back() += busy;
    if (r.reason == StopReason::iterations) {
      ++l.done;
      if (share_every_ > 0 && ++grown_[i] % share_every_ == 0) share(run, i);
    }
    publish(run, i);
    if (r.reason == StopReason::iterations) return true;
    if (r.reason == StopReason::target || r.reason == StopReason::optimal)
      return true;  // next call records it
    return finish(r.reason);
  }

  /// Tree i at round m (m R iterations, counted over all solves): publishes its value and
  /// policy for round m, waits until every other tree has published round m - 1 (or
  /// finished: then its last state stands for the rounds it did not reach) and grafts the
  /// best of those (the highest value, the first tree on a tie) if it beats its own round
  /// m - 1. What it grafts depends on iteration counts alone, never on timing.
  void share(Run& run, std::size_t i) {
    using clock = std::chrono::steady_clock;
    const auto seconds = [](clock::time_point from) {
      return std::chrono::duration<double>(clock::now() - from).count();
    };
    Lane& l = run.lanes[i];
    const std::uint64_t m = grown_[i] / share_every_;
    Snapshot own{trees_[i]->value(), trees_[i]->policy()};
    const Snapshot* take = nullptr;
    {
      std::unique_lock lock(run.share);
      auto held = clock::now();
      Rounds& mine = rounds_[i];
      mine.kept.push_back(std::move(own));
      ++mine.published;
      run.shared.notify_all();
      if (m >= 2) {
        const auto at = [&](std::size_t j) -> const Snapshot* {  // tree j's round m - 1
          const Rounds& r = rounds_[j];
          if (r.published >= m - 1) return &r.kept[m - 2 - r.first];
          return r.last ? &*r.last : nullptr;
        };
        const auto ready = [&] {
          for (std::size_t j = 0; j < trees_.size(); ++j)
            if (j != i && at(j) == nullptr) return false;
          return true;
        };
        if (!ready()) {
          l.serial_seconds += seconds(held);
          run.shared.wait(lock, ready);
          held = clock::now();
        }
        const Snapshot* best = nullptr;
        for (std::size_t j = 0; j < trees_.size(); ++j)
          if (j != i && (best == nullptr || at(j)->value > best->value)) best = at(j);
        if (best != nullptr && best->value > at(i)->value + 1e-12) take = best;
        // Rounds every tree has moved past are needed no more: a tree that has published round
        // p may still wait for the others' round p - 1 (in this solve or the next). So `take`,
        // a round m - 1 (or a finished tree's last state, replaced only between solves), stays
        // until this tree publishes round m + 1, and it is grafted outside the lock (a deque's
        // elements stay where they are when others are added or removed).
        std::uint64_t oldest = never;
        for (const Rounds& r : rounds_) oldest = std::min(oldest, r.published);
        for (Rounds& r : rounds_)
          while (!r.kept.empty() && r.first + 2 < oldest) {
            r.kept.pop_front();
            ++r.first;
          }
      }
      l.serial_seconds += seconds(held);
    }
    const auto grafting = clock::now();
    if (take != nullptr) trees_[i]->graft(take->policy);
    const double graft = seconds(grafting);
    l.busy_seconds += graft;
    l.rounds.back() += graft;
    l.rounds.push_back(0);
  }

  /// Picks the chosen tree and the solve's stop reason (rules in the class comment).
  StopReason choose(const Run& run) {
    std::uint64_t first = never;
    for (std::size_t i = 0; i < run.lanes.size(); ++i)
      if (run.lanes[i].reached < first) {
        first = run.lanes[i].reached;
        chosen_ = i;
      }
    if (first != never) return run.lanes[chosen_].reason;
    choose_best();
    bool all_exhausted = true;
    for (const Lane& l : run.lanes)
      all_exhausted = all_exhausted && l.reason == StopReason::exhausted;
    if (all_exhausted) return StopReason::exhausted;
    for (const StopReason r :
         {StopReason::stop_request, StopReason::time, StopReason::nodes, StopReason::memory})
      for (const Lane& l : run.lanes)
        if (l.reason == r) return r;
    return StopReason::iterations;
  }

  /// The tree of the highest value, the first on a tie.
  void choose_best() {
    chosen_ = 0;
    for (std::size_t i = 1; i < trees_.size(); ++i)
      if (trees_[i]->value() > trees_[chosen_]->value()) chosen_ = i;
  }

  /// A tree's value and policy at one round, for the others to graft.
  struct Snapshot {
    double value;
    PolicyType policy;
  };
  /// Tree i's published rounds: kept[k] is round first + k + 1; `last`, once it has finished.
  struct Rounds {
    std::deque<Snapshot> kept;
    std::uint64_t first = 0;
    std::uint64_t published = 0;
    std::optional<Snapshot> last;
  };

  std::vector<std::unique_ptr<Planner>> trees_;
  unsigned threads_;
  std::uint64_t share_every_;
  std::vector<std::uint64_t> grown_;  ///< tree i's iterations over all solves
  std::vector<Rounds> rounds_;
  std::size_t chosen_ = 0;
  ForestProfile profile_;
};

}  // namespace sabpi
