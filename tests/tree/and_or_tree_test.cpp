// SPDX-License-Identifier: MIT
// The AND/OR tree on a hand-built example: exact expectation and worst-case backups, deeper
// backups, the lexicographic tie-breaker, the user-tree recompute path, and a deep chain.
#include <sabpi/tree/and_or_tree.hpp>

#include <doctest/doctest.h>

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>

namespace {

using doctest::Approx;
using sabpi::ActionId;
using sabpi::no_id;
using sabpi::NodeId;
using sabpi::Score;

/// root (terminal 0): a1 -> n1 (w 1, terminal 0.5); a2 -> n2 (w 0.3, terminal 1.0) and
/// n3 (w 0.7, terminal 0.2). Node ids 0..3, action ids a1 = 0, a2 = 1.
template <class Backup>
struct HandTree {
  sabpi::AndOrTree<int, int, Backup> tree;
  NodeId root, n1, n2, n3;
  ActionId a1, a2;

  explicit HandTree(double root_terminal = 0.0) {
    root = tree.add_root(0, {root_terminal, 0});
    a1 = tree.add_action(root, 1);
    n1 = tree.add_outcome(a1, 1, 1.0, {0.5, 0});
    tree.backup(a1);
    a2 = tree.add_action(root, 2);
    n2 = tree.add_outcome(a2, 2, 0.3, {1.0, 0});
    n3 = tree.add_outcome(a2, 3, 0.7, {0.2, 0});
    tree.backup(a2);
  }
};

}  // namespace

TEST_SUITE("tree") {
  TEST_CASE("Score: lexicographic with value first and tie second") {
    CHECK(Score{0.6, -10}.beats(Score{0.5, 10}));
    CHECK(Score{0.5, 1}.beats(Score{0.5, 0}));
    CHECK_FALSE(Score{0.5, 0}.beats(Score{0.5, 0}));  // strict
    CHECK_FALSE(Score{0.5, 0}.beats(Score{0.5, 1}));
    CHECK_FALSE(Score{0.4, 100}.beats(Score{0.5, 0}));
    CHECK(Score{0.5, 1} == Score{0.5, 1});
    CHECK_FALSE(Score{0.5, 1} == Score{0.5, 2});
  }

  TEST_CASE("hand-built tree with the expectation backup") {
    HandTree<sabpi::ExpectationBackup> h;
    auto& t = h.tree;
    // Q(a1) = 1 * 0.5; Q(a2) = 0.3 * 1.0 + 0.7 * 0.2 = 0.44; V(root) = max(0, 0.5, 0.44).
    CHECK(t.q(h.a1).value == Approx(0.5));
    CHECK(t.q(h.a2).value == Approx(0.44));
    CHECK(t.value(h.root) == Approx(0.5));
    CHECK(t.node(h.root).best == h.a1);

    SUBCASE("structure: ids, parents, weights, children ranges, newest action first") {
      CHECK(t.num_nodes() == 4);
      CHECK(t.num_actions() == 2);
      CHECK(h.root == 0);
      CHECK(h.n3 == 3);
      CHECK(t.node(h.root).parent == no_id);
      CHECK(t.node(h.n2).parent == h.a2);
      CHECK(t.weight(h.n2) == 0.3);
      CHECK(t.weight(h.root) == 1.0);
      CHECK(t.action(h.a2).parent == h.root);
      CHECK(t.children(h.a2) == std::pair<NodeId, NodeId>{2, 4});
      CHECK(t.children(h.a1) == std::pair<NodeId, NodeId>{1, 2});
      CHECK(t.node(h.root).first_action == h.a2);
      CHECK(t.action(h.a2).next_sibling == h.a1);
      CHECK(t.action(h.a1).next_sibling == no_id);
      CHECK(t.node(h.n1).best == no_id);  // a leaf stops
      CHECK(t.node(h.n2).data == 2);
      CHECK(t.action(h.a2).data == 2);
      CHECK(t.node(h.root).visits == 0);
    }

    SUBCASE("deeper backups") {
      // n3 gets a3 -> n4 (terminal 0.9): V(n3) = 0.9, Q(a2) = 0.3 * 1 + 0.7 * 0.9 = 0.93.
      const ActionId a3 = t.add_action(h.n3, 3);
      const NodeId n4 = t.add_outcome(a3, 4, 1.0, {0.9, 0});
      t.backup(a3);
      CHECK(t.value(h.n3) == Approx(0.9));
      CHECK(t.node(h.n3).best == a3);
      CHECK(t.q(h.a2).value == Approx(0.93));
      CHECK(t.value(h.root) == Approx(0.93));
      CHECK(t.node(h.root).best == h.a2);
      // n2 (terminal 1.0) gets a worse action: Q = 0.4, n2 still stops, nothing above moves.
      const ActionId a4 = t.add_action(h.n2, 4);
      t.add_outcome(a4, 5, 1.0, {0.4, 0});
      t.backup(a4);
      CHECK(t.q(a4).value == Approx(0.4));
      CHECK(t.node(h.n2).best == no_id);
      CHECK(t.value(h.n2) == 1.0);
      CHECK(t.q(h.a2).value == Approx(0.93));
      // Two levels at once: n4 gets an action reaching 1.0, so V(n3) = 1 and Q(a2) = 1.
      const ActionId a5 = t.add_action(n4, 5);
      t.add_outcome(a5, 6, 0.25, {1.0, 0});
      t.add_outcome(a5, 7, 0.75, {1.0, 0});
      t.backup(a5);
      CHECK(t.value(n4) == Approx(1.0));
      CHECK(t.value(h.n3) == Approx(1.0));
      CHECK(t.value(h.root) == Approx(1.0));
      CHECK(t.node(h.root).best == h.a2);
    }

    SUBCASE("a terminal value above every action: the root stops") {
      HandTree<sabpi::ExpectationBackup> s(0.6);
      CHECK(s.tree.value(s.root) == Approx(0.6));
      CHECK(s.tree.node(s.root).best == no_id);
      CHECK(s.tree.q(s.a1).value == Approx(0.5));  // Q kept even when not chosen
    }

    SUBCASE("a user tree whose best action gets worse: recomputed from all actions") {
      t.node(h.n1).value = {0.1, 0};
      t.backup(h.a1);
      CHECK(t.q(h.a1).value == Approx(0.1));
      CHECK(t.value(h.root) == Approx(0.44));  // max(0, 0.1, 0.44)
      CHECK(t.node(h.root).best == h.a2);
      t.node(h.n1).value = {0.0, 0};
      t.node(h.root).terminal = {0.05, 0};
      t.node(h.n2).value = {0.0, 0};
      t.node(h.n3).value = {0.0, 0};
      t.backup(h.a2);
      t.backup(h.a1);
      CHECK(t.value(h.root) == Approx(0.05));  // the terminal wins once every Q is 0
      CHECK(t.node(h.root).best == no_id);
    }

    SUBCASE("outcomes must follow their action") {
      const ActionId a3 = t.add_action(h.n1, 3);
      t.add_outcome(a3, 4, 1.0, {0.3, 0});  // node 4
      const ActionId a4 = t.add_action(h.n2, 4);
      t.add_outcome(a4, 5, 1.0, {0.3, 0});  // node 5: a3's range [4, 5) is closed now
      CHECK_THROWS_AS(t.add_outcome(a3, 6, 1.0, {0.3, 0}), std::logic_error);
      CHECK(t.children(a3) == std::pair<NodeId, NodeId>{4, 5});
      CHECK(t.num_nodes() == 6);
    }

    SUBCASE("clear empties the tree") {
      t.clear();
      CHECK(t.num_nodes() == 0);
      CHECK(t.num_actions() == 0);
      CHECK(t.add_root(9, {0.25, 0}) == 0);
      CHECK(t.value(0) == 0.25);
    }
  }

  TEST_CASE("hand-built tree with the worst-case backup") {
    HandTree<sabpi::WorstCaseBackup> h;
    auto& t = h.tree;
    // Q(a2) = min(1.0, 0.2) = 0.2, weights ignored; V(root) = max(0, 0.5, 0.2) = 0.5.
    CHECK(t.q(h.a2).value == Approx(0.2));
    CHECK(t.q(h.a1).value == Approx(0.5));
    CHECK(t.value(h.root) == Approx(0.5));
    CHECK(t.node(h.root).best == h.a1);
    SUBCASE("deeper: n3 reaches 0.9, so Q(a2) = min(1.0, 0.9)") {
      const ActionId a3 = t.add_action(h.n3, 3);
      t.add_outcome(a3, 4, 1.0, {0.9, 0});
      t.backup(a3);
      CHECK(t.q(h.a2).value == Approx(0.9));
      CHECK(t.value(h.root) == Approx(0.9));
      CHECK(t.node(h.root).best == h.a2);
    }
    SUBCASE("the minimum is lexicographic") {
      sabpi::AndOrTree<int, int, sabpi::WorstCaseBackup> w;
      const NodeId r = w.add_root(0, {0, 0});
      const ActionId a = w.add_action(r, 0);
      w.add_outcome(a, 1, 0.5, {0.5, -2});
      w.add_outcome(a, 2, 0.5, {0.5, -4});
      w.add_outcome(a, 3, 0.5, {0.7, -9});
      w.backup(a);
      CHECK(w.q(a) == Score{0.5, -4});
      const ActionId b = w.add_action(r, 1);
      w.add_outcome(b, 4, 1.0, {0.3, 10});
      w.add_outcome(b, 5, 1.0, {0.5, -10});
      w.backup(b);
      CHECK(w.q(b) == Score{0.3, 10});
      CHECK(w.node(r).best == a);
    }
  }

  TEST_CASE("the tie-breaker picks among equal values and never changes the value") {
    // a_near: one child {0.5, -1}; a_far: children 0.5 / 0.5 of {0.5, -2} and {0.5, -4}, so
    // Q(a_far) = {0.5, -3}. Both are worth 0.5; a_near makes more progress.
    sabpi::AndOrTree<int, int> t;
    const NodeId r = t.add_root(0, {0, -100});
    ActionId near = no_id, far = no_id;
    const auto add_near = [&] {
      near = t.add_action(r, 1);
      t.add_outcome(near, 1, 1.0, {0.5, -1});
      t.backup(near);
    };
    const auto add_far = [&] {
      far = t.add_action(r, 2);
      t.add_outcome(far, 2, 0.5, {0.5, -2});
      t.add_outcome(far, 3, 0.5, {0.5, -4});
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
    CHECK(t.q(far).value == Approx(0.5));
    CHECK(t.q(far).tie == Approx(-3.0));
    CHECK(t.node(r).best == near);
    CHECK(t.value(r) == Approx(0.5));
    CHECK(t.node(r).value.tie == Approx(-1.0));
  }

  TEST_CASE("add_outcome rejects an older action once a newer action exists") {
    // add_outcome's contract: outcomes belong to the newest action. Here a3 is older than
    // a4, which has no outcome yet. The guard only checks that the new node extends a3's
    // range, so the call is accepted, node 2 becomes a3's child while a4's range starts at
    // node 2 too, and a4's own first outcome then throws, reporting the wrong call.
    sabpi::AndOrTree<int, int> t;
    const NodeId r = t.add_root(0, {0, 0});
    const ActionId a3 = t.add_action(r, 3);
    t.add_outcome(a3, 1, 1.0, {0.5, 0});  // node 1
    const ActionId a4 = t.add_action(r, 4);
    CHECK(t.action(a4).first_child == 2);
    CHECK_THROWS_AS(t.add_outcome(a3, 2, 1.0, {0.5, 0}), std::logic_error);
    CHECK_NOTHROW(t.add_outcome(a4, 3, 1.0, {0.5, 0}));
  }

  TEST_CASE("equal scores: the first action to reach the value keeps it") {
    sabpi::AndOrTree<int, int> t;
    const NodeId r = t.add_root(0, {0, 0});
    const ActionId a = t.add_action(r, 0);
    t.add_outcome(a, 1, 1.0, {0.5, 0});
    t.backup(a);
    const ActionId b = t.add_action(r, 1);
    t.add_outcome(b, 2, 1.0, {0.5, 0});
    t.backup(b);
    CHECK(t.node(r).best == a);  // b is not strictly better
  }

  TEST_CASE("a chain of 100000 nodes backs up to the root without recursion") {
    // Every node i < N has one action with one child i + 1 (weight 1); only the leaf's
    // terminal is non-zero, 0.7, so every value on the chain becomes 0.7.
    constexpr std::uint32_t n = 100000;
    sabpi::AndOrTree<std::uint32_t, int> t;
    t.reserve(n + 1, n);
    NodeId node = t.add_root(0, {0, 0});
    ActionId last = no_id;
    for (std::uint32_t i = 1; i <= n; ++i) {
      last = t.add_action(node, 0);
      node = t.add_outcome(last, i, 1.0, {i == n ? 0.7 : 0.0, 0});
      t.backup(last);
    }
    CHECK(t.num_nodes() == n + 1);
    CHECK(t.value(0) == Approx(0.7));
    CHECK(t.value(n / 2) == Approx(0.7));
    CHECK(t.node(0).best == 0);
    CHECK(t.node(n).data == n);
    CHECK(t.node(n).parent == last);
  }
}

TEST_SUITE("tree") {
  TEST_CASE("TerminalStorage::drop: the same values and choices while values only rise") {
    using Keep = sabpi::AndOrTree<int, int, sabpi::ExpectationBackup>;
    using Drop = sabpi::AndOrTree<int, int, sabpi::ExpectationBackup, sabpi::TerminalStorage::drop>;
    static_assert(Keep::keeps_terminals && !Drop::keeps_terminals);
    static_assert(sizeof(Drop::Node) + sizeof(Score) <= sizeof(Keep::Node));
    Keep keep;
    Drop drop;
    const auto both = [&](auto&& f) {
      f(keep);
      f(drop);
    };
    // A root that stops (terminal 0.6 beats Q = 0.5), then gains a better action two levels
    // deep; the children of every action are the range up to the next action's first child.
    both([](auto& t) {
      const NodeId root = t.add_root(0, {0.6, 0});
      const ActionId a = t.add_action(root, 1);
      const NodeId n1 = t.add_outcome(a, 1, 0.5, {1.0, 0});
      const NodeId n2 = t.add_outcome(a, 2, 0.5, {0.0, 0});
      t.backup(a);
      CHECK(t.value(root) == Approx(0.6));
      CHECK(t.node(root).best == no_id);
      CHECK(t.children(a) == std::pair<NodeId, NodeId>{n1, n2 + 1});
      const ActionId b = t.add_action(n2, 2);
      const NodeId n3 = t.add_outcome(b, 3, 1.0, {0.9, 0});
      CHECK(t.children(a) == std::pair<NodeId, NodeId>{n1, n2 + 1});  // closed by b
      CHECK(t.children(b) == std::pair<NodeId, NodeId>{n3, n3 + 1});
      t.backup(b);
      CHECK(t.value(n2) == Approx(0.9));
      CHECK(t.value(root) == Approx(0.95));  // 0.5 * 1 + 0.5 * 0.9
      CHECK(t.node(root).best == a);
    });
  }
}
