// SPDX-License-Identifier: MIT
// Parallel Explore steps (SolverParams::threads): the worker pool itself, and that a solve on
// several threads is reproducible (the same seed and any thread count from 2 on give the same
// tree, policy and value, run after run), sound, and convergent. Built and run under
// ThreadSanitizer too (quality.tsan).

#include <doctest/doctest.h>

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "../sanitized.hpp"
#include "sabpi/baselines/tree_baselines.hpp"
#include "sabpi/benchmarks/door_key.hpp"
#include "sabpi/benchmarks/fire_detection.hpp"
#include "sabpi/benchmarks/fork.hpp"
#include "sabpi/benchmarks/rock_sample.hpp"
#include "sabpi/dynamics/integrated.hpp"
#include "sabpi/dynamics/single_integrator.hpp"
#include "sabpi/evaluation/monte_carlo.hpp"
#include "sabpi/expander/est_expander.hpp"
#include "sabpi/expander/rrt_expander.hpp"
#include "sabpi/parallel/worker_pool.hpp"
#include "sabpi/sampler/uniform_sampler.hpp"
#include "sabpi/solver/sabpi.hpp"

namespace {

#if defined(__SANITIZE_THREAD__)
constexpr bool thread_sanitized = true;
#else
constexpr bool thread_sanitized = false;
#endif
/// Solves are 5 to 15 times slower under either sanitizer.
constexpr bool slow_build = sabpi::test::sanitized || thread_sanitized;

/// Everything a solve produced that must not depend on the thread count.
struct Outcome {
  double value;
  std::size_t nodes;
  std::size_t actions;
  std::size_t beliefs;
  std::uint64_t expansions;
  std::uint64_t replays;
  std::uint64_t integration_steps;
  std::vector<double> states;  ///< every tree node's state, in node order
  std::vector<double> policy;  ///< the policy's controls and states, in its order
  bool operator==(const Outcome&) const = default;
};

template <class Planner>
Outcome outcome_of(const Planner& planner) {
  Outcome o{planner.value(), 0, 0, 0, 0, 0, 0, {}, {}};
  const auto s = planner.statistics();
  o.nodes = s.nodes;
  o.actions = s.actions;
  o.beliefs = s.beliefs;
  o.expansions = s.expansions;
  o.replays = s.replays;
  o.integration_steps = s.integration_steps;
  const auto& tree = planner.tree();
  for (sabpi::NodeId n = 0; n < tree.num_nodes(); ++n) {
    const auto& x = tree.node(n).data.x;
    o.states.insert(o.states.end(), x.data(), x.data() + x.size());
    o.states.push_back(tree.node(n).data.belief);
  }
  const auto policy = planner.policy();
  for (const auto& node : policy.nodes()) {
    o.policy.insert(o.policy.end(), node.x.data(), node.x.data() + node.x.size());
    o.policy.insert(o.policy.end(), node.u.data(), node.u.data() + node.u.size());
    o.policy.push_back(node.steps);
  }
  return o;
}

template <template <class...> class Planner, class P>
Outcome solve(P problem, unsigned threads, std::uint64_t seed, std::uint64_t iterations,
              unsigned trees = 1, std::uint64_t share_every = 0) {
  sabpi::SolverParams params;
  params.threads = threads;
  params.trees = trees;
  params.share_every = share_every;
  params.seed = seed;
  Planner<typename P::DynamicsType, typename P::ModelType> planner(std::move(problem), params);
  sabpi::Limits limits;
  limits.iterations = iterations;
  planner.solve(limits);
  return outcome_of(planner);
}

template <class D, class M>
using SaBPI = sabpi::SaBPI<D, M>;
template <class D, class M>
using Rrt = sabpi::KinodynamicRrt<D, M>;
template <class D, class M>
using SaBRS = sabpi::SaBRS<D, M>;

/// One shared tree on threads 2 and 4, each twice: four equal outcomes (and a tree that grew).
template <template <class...> class Planner, class Make>
void check_reproducible(const Make& make, std::uint64_t iterations) {
  const Outcome first = solve<Planner>(make(), 2, 7, iterations);
  CHECK(first.nodes > 1);
  CHECK(solve<Planner>(make(), 2, 7, iterations) == first);
  CHECK(solve<Planner>(make(), 4, 7, iterations) == first);
  CHECK(solve<Planner>(make(), 4, 7, iterations) == first);
}

/// The policy's exact value, and a Monte-Carlo estimate of its success within 4 standard errors.
template <class Planner>
void check_sound(const Planner& planner, std::uint64_t seed) {
  const auto policy = planner.policy();
  CHECK(policy.value() == doctest::Approx(planner.value()).epsilon(1e-12));
  const auto mc = sabpi::evaluate_policy(planner.problem().dynamics, planner.problem().model,
                                         policy, sabpi::test::monte_carlo_runs, sabpi::Rng(seed));
  CHECK(mc.mismatches == 0);
  CHECK(std::abs(mc.success_rate - planner.value()) <= 4 * mc.standard_error + 1e-9);
}

}  // namespace

TEST_SUITE("parallel") {
  TEST_CASE("the worker pool calls every index once, on any number of threads") {
    for (unsigned threads : {1U, 2U, 4U}) {
      sabpi::WorkerPool pool(threads);
      CHECK(pool.size() == threads);
      for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{3}, std::size_t{1000}}) {
        for (int round = 0; round < 50; ++round) {
          std::vector<std::atomic<int>> calls(n);
          pool.for_each(n, [&](std::size_t i) { calls[i].fetch_add(1); });
          for (std::size_t i = 0; i < n; ++i) REQUIRE(calls[i].load() == 1);
        }
      }
    }
  }

  TEST_CASE("the worker pool rethrows the exception of the smallest index, and goes on") {
    sabpi::WorkerPool pool(3);
    for (int round = 0; round < 20; ++round) {
      try {
        pool.for_each(200, [](std::size_t i) {
          if (i % 50 == 17) throw std::runtime_error("index " + std::to_string(i));
        });
        FAIL("no exception");
      } catch (const std::runtime_error& e) {
        CHECK(std::string(e.what()) == "index 17");
      }
      std::atomic<std::size_t> sum{0};
      pool.for_each(100, [&](std::size_t i) { sum.fetch_add(i); });
      CHECK(sum.load() == 4950);
    }
  }

  TEST_CASE(
      "an RrtExpander with deferred merges prepares each filled index once and answers "
      "exact queries as one that merges at once") {
    using Robot = sabpi::Integrated<sabpi::SingleIntegrator<2>>;
    sabpi::SingleIntegratorParams<2> p;
    p.position_lower = {0, 0};
    p.position_upper = {9, 9};
    const Robot robot{sabpi::SingleIntegrator<2>(p)};
    const sabpi::UniformSampler<Robot> sampler(robot, {0, 0}, {9, 9});
    const sabpi::SpatialIndexParams exact{.approximation = 0};
    sabpi::RrtExpander<Robot> at_once(robot, exact);
    sabpi::RrtExpander<Robot> deferred(robot, exact);
    deferred.defer_merges(true);
    // Two modes; branches 0 and 1 in mode 0, branch 2 in mode 1: five indices in all.
    std::vector<std::size_t> mode_waiting(2, 0);  // points appended since the index's last merge
    std::vector<std::size_t> tree_waiting(3, 0);  // the same for the (mode, branch) trees
    const std::size_t buffer = exact.buffer_size;
    sabpi::Rng rng(11);
    std::uint32_t id = 0;
    std::vector<sabpi::PreparedMerge> jobs;
    std::size_t merged = 0;
    for (int batch = 0; batch < 40; ++batch) {
      const int adds = 5 + batch % 7 * 9;  // 5 to 59: some batches fill a buffer twice over
      for (int j = 0; j < adds; ++j, ++id) {
        const std::uint32_t branch = id % 3;
        const std::uint32_t mode = branch == 2 ? 1 : 0;
        const Robot::State x = sampler.sample_state(rng);
        at_once.add(id, x, mode, branch);
        deferred.add(id, x, mode, branch);
        ++mode_waiting[mode];
        ++tree_waiting[branch];
      }
      deferred.prepare_merges();
      jobs.clear();
      deferred.merge_jobs(jobs);
      std::size_t expected = 0;  // one merge per full buffer, however full
      for (auto* waiting : {&mode_waiting, &tree_waiting}) {
        for (std::size_t& w : *waiting) {
          if (w >= buffer) {
            ++expected;
            w = 0;
          }
        }
      }
      REQUIRE(jobs.size() == expected);
      merged += jobs.size();
      for (const auto& job : jobs) job.run();
      deferred.commit_merges();
      at_once.clear();
      deferred.clear();
      at_once.activate(0);
      at_once.activate(1);
      deferred.activate(0);
      deferred.activate(1);
      sabpi::Rng a(batch);
      sabpi::Rng b(batch);
      for (int q = 0; q < 50; ++q)
        REQUIRE(at_once.pick(a, sampler).id == deferred.pick(b, sampler).id);
    }
    CHECK(merged > 40);
    CHECK(deferred.size() == at_once.size());
  }

  TEST_CASE("threads 2 and 4 grow the same SaBPI tree, policy and value, run after run") {
    const std::uint64_t iterations = slow_build ? 2 : 6;
    SUBCASE("rock-sample") {
      check_reproducible<SaBPI>([] { return sabpi::rock_sample(); }, iterations);
    }
    SUBCASE("fire-detection") {
      check_reproducible<SaBPI>([] { return sabpi::fire_detection(); }, iterations);
    }
    SUBCASE("door-key") {
      check_reproducible<SaBPI>([] { return sabpi::door_key(); }, iterations);
    }
    SUBCASE("fork") {
      check_reproducible<SaBPI>([] { return sabpi::fork(); }, iterations);
    }
  }

  TEST_CASE("the tree baselines are reproducible on several threads too") {
    const std::uint64_t iterations = slow_build ? 2 : 6;
    check_reproducible<Rrt>([] { return sabpi::door_key(); }, iterations);
    check_reproducible<SaBRS>([] { return sabpi::fork(); }, iterations);
  }

  TEST_CASE("one solve continued equals one solve of the sum of its budgets, on two threads") {
    sabpi::SolverParams params;
    params.threads = 2;
    params.trees = 1;
    sabpi::SaBPI<sabpi::RockSampleDynamics, sabpi::RockSampleModel<sabpi::ExplicitDfa>> a(
        sabpi::rock_sample(), params),
        b(sabpi::rock_sample(), params);
    sabpi::Limits five, ten;
    five.iterations = 5;
    ten.iterations = 10;
    a.solve(five);
    a.solve(five);
    b.solve(ten);
    CHECK(outcome_of(a) == outcome_of(b));
  }

  TEST_CASE("values on several threads are sound: exact, and Monte-Carlo agrees") {
    sabpi::SolverParams params;
    params.threads = 2;
    params.trees = 1;
    sabpi::Limits limits;
    limits.iterations = slow_build ? 4 : 20;
    sabpi::SaBPI<sabpi::RockSampleDynamics, sabpi::RockSampleModel<sabpi::ExplicitDfa>> rock(
        sabpi::rock_sample(), params);
    rock.solve(limits);
    CHECK(rock.value() > 0);
    check_sound(rock, 11);
    sabpi::SaBPI<sabpi::ForkDynamics, sabpi::ForkModel<sabpi::ExplicitDfa>> fork(sabpi::fork(),
                                                                                 params);
    fork.solve(limits);
    check_sound(fork, 12);
  }

  TEST_CASE("on two threads SaBPI still reaches Door-Key's and Fork's optima") {
    // Door-Key 1.0 and Fork 0.65 (docs/benchmarks.md), as on one thread. A claim about
    // convergence, checked in the Release build: under a sanitizer it takes minutes, and the
    // tests above run the same code on several threads.
    if (slow_build) return;
    sabpi::SolverParams params;
    params.threads = 2;
    params.trees = 1;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      params.seed = seed;
      sabpi::Limits limits;
      limits.iterations = 600;
      limits.optimum = 1.0;
      sabpi::SaBPI<sabpi::DoorKeyDynamics, sabpi::DoorKeyModel<sabpi::ExplicitDfa>> door(
          sabpi::door_key(), params);
      CHECK(door.solve(limits).reason == sabpi::StopReason::target);
      limits.optimum = 0.65;
      sabpi::SaBPI<sabpi::ForkDynamics, sabpi::ForkModel<sabpi::ExplicitDfa>> fork(sabpi::fork(),
                                                                                   params);
      CHECK(fork.solve(limits).reason == sabpi::StopReason::optimal);
    }
  }

  TEST_CASE("limits hold on several threads") {
    sabpi::SolverParams params;
    params.threads = 2;
    params.trees = 1;
    sabpi::SaBPI<sabpi::RockSampleDynamics, sabpi::RockSampleModel<sabpi::ExplicitDfa>> solver(
        sabpi::rock_sample(), params);
    sabpi::Limits limits;
    limits.max_nodes = 5000;
    const auto r = solver.solve(limits);
    CHECK(r.reason == sabpi::StopReason::nodes);
    // A batch stops joining the tree once the cap is reached: at most one action's outcomes over.
    CHECK(solver.statistics().nodes < 5000 + 64);
    sabpi::Limits time;
    time.seconds = 0.2;
    CHECK(solver.solve(time).reason == sabpi::StopReason::time);
    CHECK(solver.parallel_profile().batches > 0);
    CHECK(solver.parallel_profile().serial_fraction() > 0);
    CHECK(solver.parallel_profile().serial_fraction() < 1);
  }

  TEST_CASE("the EST expander runs on several threads, reproducibly") {
    using Est = sabpi::EstExpander<sabpi::DoorKeyDynamics>;
    const auto run = [](unsigned threads) {
      sabpi::SolverParams params;
      params.threads = threads;
      params.trees = 1;
      sabpi::SaBPI<sabpi::DoorKeyDynamics, sabpi::DoorKeyModel<sabpi::ExplicitDfa>,
                   sabpi::UniformSampler<sabpi::DoorKeyDynamics>, Est>
          solver(sabpi::door_key(), params);
      sabpi::Limits limits;
      limits.iterations = 5;
      solver.solve(limits);
      return outcome_of(solver);
    };
    CHECK(run(2) == run(3));
  }

  TEST_CASE("bad thread counts and components that cannot run on threads are refused") {
    sabpi::SolverParams params;
    params.threads = sabpi::SolverParams::max_threads + 1;
    CHECK_THROWS_WITH_AS(params.validate(), doctest::Contains("params.threads"),
                         sabpi::ValidationError);
    params.threads = 0;
    CHECK(params.resolved_threads() >= 1);

    // A sampler whose draws change it cannot be shared by threads.
    struct CountingSampler : sabpi::UniformSampler<sabpi::DoorKeyDynamics> {
      using UniformSampler::UniformSampler;
      std::size_t draws = 0;
      auto sample_state(sabpi::Rng& rng) {
        ++draws;
        return UniformSampler::sample_state(rng);
      }
    };
    using Planner = sabpi::SaBPI<sabpi::DoorKeyDynamics, sabpi::DoorKeyModel<sabpi::ExplicitDfa>,
                                 CountingSampler>;
    static_assert(!Planner::parallel_capable);
    params.threads = 2;
    params.trees = 1;
    CHECK_THROWS_WITH_AS(Planner(sabpi::door_key(), params), doctest::Contains("params.threads"),
                         sabpi::ValidationError);
    params.threads = 1;
    CHECK_NOTHROW(Planner(sabpi::door_key(), params));
    // Several trees need no shared components: each tree is grown by one thread.
    params.threads = 2;
    params.trees = 0;
    CHECK_NOTHROW(Planner(sabpi::door_key(), params));
    params.trees = sabpi::SolverParams::max_threads + 1;
    CHECK_THROWS_WITH_AS(params.validate(), doctest::Contains("params.trees"),
                         sabpi::ValidationError);
  }

  TEST_CASE(
      "several trees that share nothing: tree 0 is the one-tree solve; threads change nothing") {
    const std::uint64_t iterations = slow_build ? 2 : 5;
    const auto make = [] { return sabpi::rock_sample(); };
    // Four trees on 1, 2 and 4 threads, each twice.
    const Outcome forest = solve<SaBPI>(make(), 1, 7, iterations, 4);
    CHECK(forest.nodes > 1);
    for (const unsigned threads : {1U, 2U, 2U, 4U, 4U})
      CHECK(solve<SaBPI>(make(), threads, 7, iterations, 4) == forest);

    sabpi::SolverParams params;
    params.seed = 7;
    params.threads = 2;
    params.trees = 3;
    params.share_every = 0;  // sharing would graft into tree 0 too
    SaBPI<sabpi::RockSampleDynamics, sabpi::RockSampleModel<sabpi::ExplicitDfa>> three(make(),
                                                                                       params);
    params.threads = 1;
    params.trees = 1;
    SaBPI<sabpi::RockSampleDynamics, sabpi::RockSampleModel<sabpi::ExplicitDfa>> one(make(),
                                                                                     params);
    sabpi::Limits limits;
    limits.iterations = iterations;
    three.solve(limits);
    one.solve(limits);
    REQUIRE(three.num_trees() == 3);
    CHECK(outcome_of(three.forest_tree(0)) == outcome_of(one));
    CHECK(outcome_of(three.forest_tree(1)) != outcome_of(one));  // a seed of its own
    CHECK(three.value() >= one.value());
    CHECK(three.value() == three.forest_tree(three.chosen_tree()).value());
    std::size_t nodes = 0;
    for (std::size_t i = 0; i < 3; ++i) {
      CHECK(three.forest_tree(i).value() <= three.value());
      CHECK(three.forest_tree(i).statistics().iterations == iterations);
      nodes += three.forest_tree(i).statistics().nodes;
    }
    CHECK(three.statistics().nodes == nodes);
    CHECK_THROWS_AS((void)three.forest_tree(3), std::out_of_range);
    CHECK(&one.forest_tree(0) == &one);
    check_sound(three, 13);
  }

  TEST_CASE("several trees stop at the first to reach the optimum, whatever the threads") {
    if (slow_build) return;  // hundreds of iterations; the test above runs the same code
    const auto run = [](unsigned threads) {
      sabpi::SolverParams params;
      params.threads = threads;
      params.trees = 3;
      params.seed = 2;
      SaBPI<sabpi::DoorKeyDynamics, sabpi::DoorKeyModel<sabpi::ExplicitDfa>> door(sabpi::door_key(),
                                                                                  params);
      sabpi::Limits limits;
      limits.iterations = 600;
      const auto r = door.solve(limits);
      CHECK(r.reason == sabpi::StopReason::target);
      CHECK(r.value == 1.0);
      // Which tree reached 1 first in time depends on the threads; the chosen one (the one
      // that reached it after the fewest iterations) does not.
      const auto& chosen = door.forest_tree(door.chosen_tree());
      CHECK(chosen.value() == 1.0);
      return std::pair{door.chosen_tree(), outcome_of(chosen)};
    };
    const auto first = run(1);
    CHECK(run(3) == first);
    CHECK(run(2) == first);
  }

  TEST_CASE("a forest's profile holds each tree's work per sharing round") {
    sabpi::SolverParams params;
    params.threads = 2;
    params.trees = 2;
    params.share_every = 20;
    SaBPI<sabpi::RockSampleDynamics, sabpi::RockSampleModel<sabpi::ExplicitDfa>> solver(
        sabpi::rock_sample(), params);
    sabpi::Limits limits;
    limits.iterations = 45;  // rounds at 20 and 40, then 5 more iterations
    REQUIRE(solver.solve(limits).reason == sabpi::StopReason::iterations);
    const sabpi::ForestProfile& profile = solver.forest_profile();
    REQUIRE(profile.rounds.size() == 2);
    double work = 0;
    for (const auto& tree : profile.rounds) {
      CHECK(tree.size() == 3);
      for (double seconds : tree) {
        CHECK(seconds > 0);
        work += seconds;
      }
    }
    CHECK(work == doctest::Approx(profile.busy_seconds));
    CHECK(profile.serial_seconds >= 0);
    CHECK(profile.serial_seconds < profile.busy_seconds);
    params.share_every = 0;  // no rounds, no record of them
    SaBPI<sabpi::RockSampleDynamics, sabpi::RockSampleModel<sabpi::ExplicitDfa>> apart(
        sabpi::rock_sample(), params);
    apart.solve(limits);
    CHECK(apart.forest_profile().rounds.empty());
  }

  TEST_CASE("limits hold on several trees, and a progress callback that throws stops them") {
    sabpi::SolverParams params;
    params.threads = 2;
    params.trees = 2;
    SaBPI<sabpi::RockSampleDynamics, sabpi::RockSampleModel<sabpi::ExplicitDfa>> solver(
        sabpi::rock_sample(), params);
    sabpi::Limits limits;
    limits.max_nodes = 6000;  // 3000 per tree
    CHECK(solver.solve(limits).reason == sabpi::StopReason::nodes);
    for (std::size_t i = 0; i < 2; ++i) {
      CHECK(solver.forest_tree(i).statistics().nodes >= 3000);
      CHECK(solver.forest_tree(i).statistics().nodes < 3000 + 64);
    }
    sabpi::Limits time;
    time.seconds = 0.2;
    std::uint64_t reports = 0;
    const auto r = solver.solve(time, [&](const sabpi::Progress& p) {
      ++reports;
      CHECK(p.value <= 1.0);
    });
    CHECK(r.reason == sabpi::StopReason::time);
    CHECK(reports > 0);
    CHECK(solver.forest_profile().threads == 2);
    CHECK(solver.forest_profile().busy_seconds > 0);
    CHECK(solver.forest_profile().idle_share() < 1);

    struct Stop {};
    sabpi::Limits more;
    more.iterations = 1000;
    CHECK_THROWS_AS(solver.solve(more, [](const sabpi::Progress&) { throw Stop{}; }), Stop);
    // The trees stopped within an iteration, and the solver goes on from where they are.
    const auto before = solver.statistics().iterations;
    more.iterations = 1;
    CHECK(solver.solve(more).reason == sabpi::StopReason::iterations);
    CHECK(solver.statistics().iterations == before + 2);
  }

  TEST_CASE("a grafted policy is reproduced exactly: the value reaches at least the policy's") {
    using Rock = SaBPI<sabpi::RockSampleDynamics, sabpi::RockSampleModel<sabpi::ExplicitDfa>>;
    sabpi::Limits limits;
    limits.iterations = slow_build ? 3 : 12;
    sabpi::SolverParams params;
    params.seed = 3;
    Rock giver(sabpi::rock_sample(), params);
    giver.solve(limits);
    REQUIRE(giver.value() > 0);
    params.seed = 4;
    Rock taker(sabpi::rock_sample(), params);
    const double before = taker.value();
    const auto policy = giver.policy();
    std::size_t acting = 0;
    for (const auto& node : policy.nodes()) acting += node.acts ? 1 : 0;
    REQUIRE(acting > 0);
    CHECK(taker.graft(policy) == acting);  // every action reproduced, every outcome matched
    CHECK(taker.value() >= policy.value() - 1e-12);
    CHECK(taker.value() >= before);
    check_sound(taker, 14);
    // What a tree holds already is not added again: not the same policy a second time, nor a
    // tree's own policy.
    const auto nodes = taker.statistics().nodes;
    CHECK(taker.graft(policy) == 0);
    CHECK(taker.statistics().nodes == nodes);
    CHECK(giver.graft(policy) == 0);
    // It goes on growing from there; a policy of nothing adds nothing.
    taker.solve(limits);
    CHECK(taker.value() >= policy.value() - 1e-12);
    CHECK(taker.graft(Rock::PolicyType{}) == 0);
  }

  TEST_CASE("trees that share their best policies stay reproducible whatever the threads") {
    const std::uint64_t iterations = slow_build ? 4 : 8;
    const auto make = [] { return sabpi::rock_sample(); };
    const Outcome first = solve<SaBPI>(make(), 1, 5, iterations, 3, 2);
    for (const unsigned threads : {2U, 3U, 3U})
      CHECK(solve<SaBPI>(make(), threads, 5, iterations, 3, 2) == first);
    if (slow_build) return;
    const auto door = [](unsigned threads) {
      sabpi::SolverParams params;
      params.threads = threads;
      params.trees = 3;
      params.share_every = 5;
      params.seed = 2;
      SaBPI<sabpi::DoorKeyDynamics, sabpi::DoorKeyModel<sabpi::ExplicitDfa>> solver(
          sabpi::door_key(), params);
      sabpi::Limits limits;
      limits.iterations = 600;
      CHECK(solver.solve(limits).reason == sabpi::StopReason::target);
      return std::pair{solver.chosen_tree(), outcome_of(solver.forest_tree(solver.chosen_tree()))};
    };
    const auto one = door(1);
    CHECK(door(3) == one);
    CHECK(door(2) == one);
  }
}
