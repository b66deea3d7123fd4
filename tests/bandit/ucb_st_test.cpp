// SPDX-License-Identifier: MIT
// UCB-ST on a hand-built AND/OR tree: the UCB1 scores worked by hand for several exploration
// constants, untried arms, the tie-breaker, selection order and counts, and a deep chain.
#include <sabpi/bandit/ucb_st.hpp>
#include <sabpi/tree/and_or_tree.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace {

using doctest::Approx;
using sabpi::ActionId;
using sabpi::no_id;
using sabpi::NodeId;
using sabpi::UcbSt;
using Tree = sabpi::AndOrTree<int, int>;

/// root: a1 -> n1 (terminal 0.5); a2 -> n2 (w 0.3, terminal 1.0), n3 (w 0.7, 0.2).
/// Q(a1) = 0.5, Q(a2) = 0.3 + 0.14 = 0.44.
struct HandTree {
  Tree tree;
  NodeId root = 0, n1 = 0, n2 = 0, n3 = 0;
  ActionId a1 = 0, a2 = 0;

  HandTree() {
    root = tree.add_root(0, {0, 0});
    a1 = tree.add_action(root, 1);
    n1 = tree.add_outcome(a1, 1, 1.0, {0.5, 0});
    tree.backup(a1);
    a2 = tree.add_action(root, 2);
    n2 = tree.add_outcome(a2, 2, 0.3, {1.0, 0});
    n3 = tree.add_outcome(a2, 3, 0.7, {0.2, 0});
    tree.backup(a2);
  }

  void set_visits(std::uint32_t root_visits, std::uint32_t v1, std::uint32_t v2) {
    tree.node(root).visits = root_visits;
    tree.action(a1).visits = v1;
    tree.action(a2).visits = v2;
  }
};

}  // namespace

TEST_SUITE("bandit") {
  TEST_CASE("UCB1 at the root with N = 10 and N(a1) = 9 and N(a2) = 1") {
    HandTree h;
    h.set_visits(10, 9, 1);
    REQUIRE(h.tree.q(h.a1).value == Approx(0.5));
    REQUIRE(h.tree.q(h.a2).value == Approx(0.44));
    // 2 ln 10 = 4.605170; sqrt(4.605170 / 9) = 0.715322; sqrt(4.605170) = 2.145966.
    // UCB(a1) = 0.5 + c 0.715322, UCB(a2) = 0.44 + c 2.145966; equal at
    // c* = 0.06 / (2.145966 - 0.715322) = 0.041939.
    CHECK(std::sqrt(2 * std::log(10.0) / 9) == Approx(0.715322).epsilon(1e-6));
    CHECK(std::sqrt(2 * std::log(10.0)) == Approx(2.145966).epsilon(1e-6));
    SUBCASE("c = 0: greedy, a1") {
      CHECK(UcbSt::choose(h.tree, h.root, 0.0) == h.a1);
    }
    SUBCASE("c = 1: 1.2153 vs 2.586, a2") {
      CHECK(0.5 + 0.715322 == Approx(1.2153).epsilon(1e-4));
      CHECK(0.44 + 2.145966 == Approx(2.586).epsilon(1e-4));
      CHECK(UcbSt::choose(h.tree, h.root, 1.0) == h.a2);
    }
    SUBCASE("c = 0.05: 0.5358 vs 0.5473, a2") {
      CHECK(UcbSt::choose(h.tree, h.root, 0.05) == h.a2);
    }
    SUBCASE("c = 0.01: 0.5072 vs 0.4615, a1") {
      CHECK(UcbSt::choose(h.tree, h.root, 0.01) == h.a1);
    }
    SUBCASE("either side of c* = 0.041939") {
      CHECK(UcbSt::choose(h.tree, h.root, 0.0415) == h.a1);
      CHECK(UcbSt::choose(h.tree, h.root, 0.0424) == h.a2);
    }
    SUBCASE("choose does not change counts") {
      UcbSt::choose(h.tree, h.root, 1.0);
      CHECK(h.tree.node(h.root).visits == 10);
      CHECK(h.tree.action(h.a2).visits == 1);
    }
    SUBCASE("a leaf has no action") {
      CHECK(UcbSt::choose(h.tree, h.n1, 1.0) == no_id);
    }
  }

  TEST_CASE("untried actions go first when c > 0 and the newest first") {
    HandTree h;
    h.set_visits(10, 9, 1);
    const ActionId a3 = h.tree.add_action(h.root, 3);  // Q = 0 (no outcome, no backup)
    CHECK(UcbSt::choose(h.tree, h.root, 0.01) == a3);
    CHECK(UcbSt::choose(h.tree, h.root, 1e-9) == a3);
    CHECK(UcbSt::choose(h.tree, h.root, 0.0) == h.a1);  // c = 0 compares Q only
    const ActionId a4 = h.tree.add_action(h.root, 4);
    CHECK(UcbSt::choose(h.tree, h.root, 0.01) == a4);
    h.tree.action(a4).visits = 1;
    CHECK(UcbSt::choose(h.tree, h.root, 0.01) == a3);
  }

  TEST_CASE("equal UCB scores go to the better tie-breaker of Q") {
    // Q(near) = {0.5, -1}, Q(far) = {0.5, -3}, both visited 4 times of N = 8: equal bonuses.
    Tree t;
    const NodeId r = t.add_root(0, {0, 0});
    ActionId near = no_id, far = no_id;
    const auto add_near = [&] {
      near = t.add_action(r, 1);
      t.add_outcome(near, 1, 1.0, {0.5, -1});
      t.backup(near);
    };
    const auto add_far = [&] {
      far = t.add_action(r, 2);
      t.add_outcome(far, 2, 1.0, {0.5, -3});
      t.backup(far);
    };
    SUBCASE("near first") {
      add_near();
      add_far();
    }
    SUBCASE("far first") {
      add_far();
      add_near();
    }
    t.node(r).visits = 8;
    t.action(near).visits = 4;
    t.action(far).visits = 4;
    CHECK(UcbSt::choose(t, r, 0.0) == near);
    CHECK(UcbSt::choose(t, r, 0.05) == near);
  }

  TEST_CASE("select: depth-first order from the root and visit counts") {
    HandTree h;
    auto& t = h.tree;
    // Deepen: n3 -> a3 -> n4 (0.9), so Q(a2) = 0.3 + 0.63 = 0.93 > Q(a1) = 0.5.
    const ActionId a3 = t.add_action(h.n3, 3);
    const NodeId n4 = t.add_outcome(a3, 4, 1.0, {0.9, 0});
    t.backup(a3);
    REQUIRE(t.node(h.root).best == h.a2);
    UcbSt ucb;
    std::vector<NodeId> out;

    SUBCASE("greedy, then exploring") {
      // c = 0: a2's subtree: root, n2 (leaf), n3, then n3's chosen a3 -> n4.
      CHECK(ucb.select(t, h.root, 0.0, out) == 4);
      CHECK(out == std::vector<NodeId>{h.root, h.n2, h.n3, n4});
      CHECK(t.node(h.root).visits == 1);
      CHECK(t.action(h.a2).visits == 1);
      CHECK(t.action(h.a1).visits == 0);
      CHECK(t.node(h.n2).visits == 1);
      CHECK(t.node(h.n3).visits == 1);
      CHECK(t.action(a3).visits == 1);
      CHECK(t.node(n4).visits == 1);
      CHECK(t.node(h.n1).visits == 0);
      // c = 1: N(root) becomes 2; a1 was never selected, so it goes first. Appended.
      CHECK(ucb.select(t, h.root, 1.0, out) == 2);
      CHECK(out.size() == 6);
      CHECK(out[4] == h.root);
      CHECK(out[5] == h.n1);
      CHECK(t.node(h.root).visits == 2);
      CHECK(t.action(h.a1).visits == 1);
      // c = 1, N = 3: UCB(a1) = 0.5 + sqrt(2 ln 3) = 1.9823, UCB(a2) = 0.93 + 1.4823 = 2.4123.
      out.clear();
      CHECK(ucb.select(t, h.root, 1.0, out) == 4);
      CHECK(out[1] == h.n2);
      CHECK(t.action(h.a2).visits == 2);
      CHECK(t.node(n4).visits == 2);
    }
    SUBCASE("N(root) is incremented before choosing") {
      // Preset N = 9, N(a1) = 9, N(a2) = 1 and make Q(a2) = 0.44 again by a user edit; the
      // select sees N = 10 and picks a2 with c = 1 (as in the test above).
      t.node(h.n3).value = {0.2, 0};
      t.backup(h.a2);
      t.backup(h.a1);
      REQUIRE(t.q(h.a2).value == Approx(0.44));
      h.set_visits(9, 9, 1);
      CHECK(ucb.select(t, h.root, 1.0, out) == 4);
      CHECK(t.node(h.root).visits == 10);
      CHECK(t.action(h.a2).visits == 2);
      CHECK(t.action(h.a1).visits == 9);
    }
  }

  TEST_CASE("select on a chain of 100000 nodes uses no recursion") {
    constexpr std::uint32_t n = 100000;
    Tree t;
    t.reserve(n + 1, n);
    NodeId node = t.add_root(0, {0, 0});
    for (std::uint32_t i = 1; i <= n; ++i) {
      const ActionId a = t.add_action(node, 0);
      node = t.add_outcome(a, static_cast<int>(i), 1.0, {i == n ? 1.0 : 0.0, 0});
      t.backup(a);
    }
    REQUIRE(t.value(0) == Approx(1.0));
    UcbSt ucb;
    std::vector<NodeId> out;
    CHECK(ucb.select(t, 0, 0.05, out) == n + 1);
    bool in_order = true;
    for (std::uint32_t i = 0; i <= n; ++i) in_order = in_order && out[i] == i;
    CHECK(in_order);
    CHECK(t.node(n).visits == 1);
    CHECK(t.action(n - 1).visits == 1);
  }
}

TEST_SUITE("bandit") {
  TEST_CASE("select's cached action arrays choose as the list walk does, while arms are added") {
    // A root with many arms (past the array threshold), arms added between selections, Q
    // values drawn from few levels so that scores tie and the tie-breaker and the newest-first
    // order decide; some arms untried. Every selection must pick what `choose` picks.
    for (const double c : {0.0, 0.05, 1.0}) {
      CAPTURE(c);
      Tree tree;
      const NodeId root = tree.add_root(0, {0, 0});
      std::uint64_t state = 12345;
      const auto next = [&state] {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<std::uint32_t>(state >> 33);
      };
      const auto add_arm = [&] {
        const ActionId a = tree.add_action(root, 0);
        tree.add_outcome(a, 0, 1.0, {0.1 * (next() % 4), 0.5 * (next() % 2)});
        tree.backup(a);
        tree.action(a).visits = next() % 8 == 0 ? 0 : 1 + next() % 3;
      };
      for (int i = 0; i < 40; ++i) add_arm();
      UcbSt ucb;
      std::vector<NodeId> out;
      int checked = 0;
      for (int round = 0; round < 400; ++round) {
        for (std::uint32_t k = next() % 4; k > 0; --k) add_arm();
        // select increments N(root) before choosing: compare against the same counts.
        ++tree.node(root).visits;
        const ActionId expect = UcbSt::choose(tree, root, c);
        --tree.node(root).visits;
        out.clear();
        ucb.select(tree, root, c, out);
        REQUIRE(out.size() == 2);
        CHECK(tree.node(out[1]).parent == expect);
        ++checked;
      }
      CHECK(checked == 400);
      // The root's array exists and is counted: at least one id per arm.
      CHECK(ucb.memory_bytes() >= tree.num_actions() * sizeof(ActionId));
      // A new, smaller tree: the arrays are dropped, and choices stay right.
      Tree small;
      const NodeId r = small.add_root(0, {0, 0});
      const ActionId a = small.add_action(r, 0);
      small.add_outcome(a, 0, 1.0, {0.5, 0});
      small.backup(a);
      small.action(a).visits = 1;
      out.clear();
      ucb.select(small, r, c, out);
      CHECK(out.size() == 2);
    }
  }
}
