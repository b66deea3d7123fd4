// SPDX-License-Identifier: MIT
// AndOrTree and UcbSt on their own, on a decision problem built by hand: no robot, no task.
//
// At the root you may stop (worth 0.2), play `safe` (worth 0.6 for sure) or `gamble`: a coin
// flip that wins (1.0) or leaves you at `second chance` (worth 0 if you stop there). From there
// `retry` wins with probability 0.8. Nodes and actions carry just a name.
//
//   root (0.2) -+- safe   --1.0--> safe end (0.6)
//               +- gamble --0.5--> win (1.0)
//                         --0.5--> second chance (0) --- retry --0.8--> win again (1.0)
//                                                                --0.2--> lose (0.0)
//
// Expectation backup (SaBPI's): before `retry` exists, Q(gamble) = 0.5 * 1 + 0.5 * 0 = 0.5 <
// Q(safe) = 0.6, so V(root) = 0.6 with `safe`. Adding `retry` gives Q(retry) = 0.8, V(second
// chance) = 0.8, Q(gamble) = 0.5 + 0.5 * 0.8 = 0.9: V(root) = 0.9 with `gamble`.
// Worst-case backup (SaBRS's, weights ignored): Q(gamble) = min(1, V(second chance)) and
// Q(retry) = min(1, 0) = 0, so `gamble` stays at 0 and V(root) = 0.6 with `safe`.
//
// UCB-ST on the expectation tree. c = 0 follows the best policy: root, win, second chance,
// win again, lose (nodes 0, 2, 3, 4, 5). Then c = 1, three times; N(n) is counted before the
// choice, score = Q + c sqrt(2 ln N(n) / N(n, a)), an arm never pulled goes first:
//   N(root) = 2: `safe` was never pulled                                   -> safe
//   N(root) = 3: gamble 0.9 + sqrt(2 ln 3 / 1) = 2.382, safe 0.6 + 1.482 = 2.082 -> gamble
//   N(root) = 4: gamble 0.9 + sqrt(2 ln 4 / 2) = 2.077, safe 0.6 + sqrt(2 ln 4) = 2.265 -> safe
#include <sabpi/sabpi.hpp>

#include <cmath>
#include <cstdio>
#include <string_view>
#include <vector>

template <class Backup>
using Tree = sabpi::AndOrTree<const char*, const char*, Backup>;

// Builds the tree above; `with_retry` adds the action at `second chance`.
template <class Backup>
Tree<Backup> build(bool with_retry) {
  Tree<Backup> t;
  const sabpi::NodeId root = t.add_root("root", {0.2});
  const sabpi::ActionId safe = t.add_action(root, "safe");  // outcomes right after their action
  t.add_outcome(safe, "safe end", 1.0, {0.6});
  t.backup(safe);
  const sabpi::ActionId gamble = t.add_action(root, "gamble");
  t.add_outcome(gamble, "win", 0.5, {1.0});
  const sabpi::NodeId second = t.add_outcome(gamble, "second chance", 0.5, {0.0});
  t.backup(gamble);
  if (with_retry) {
    const sabpi::ActionId retry = t.add_action(second, "retry");
    t.add_outcome(retry, "win again", 0.8, {1.0});
    t.add_outcome(retry, "lose", 0.2, {0.0});
    t.backup(retry);  // the new value travels up to the root
  }
  return t;
}

bool ok = true;
void check(const char* what, double got, double want) {
  const bool good = std::abs(got - want) < 1e-9;
  ok = ok && good;
  std::printf("%-44s %.4f  (expected %.4f)%s\n", what, got, want, good ? "" : "  WRONG");
}
template <class T>
void check_action(const char* what, const T& tree, sabpi::ActionId got, const char* want) {
  const char* name = got == sabpi::no_id ? "stop" : tree.action(got).data;
  const bool good = std::string_view(name) == want;
  ok = ok && good;
  std::printf("%-44s %s  (expected %s)%s\n", what, name, want, good ? "" : "  WRONG");
}

int main() {
  const auto before = build<sabpi::ExpectationBackup>(false);
  check("expectation, no retry: V(root)", before.value(0), 0.6);
  check_action("expectation, no retry: best at root", before, before.node(0).best, "safe");

  auto tree = build<sabpi::ExpectationBackup>(true);
  check("expectation: V(second chance)", tree.value(3), 0.8);
  check("expectation: V(root)", tree.value(0), 0.9);
  check_action("expectation: best at root", tree, tree.node(0).best, "gamble");

  const auto worst = build<sabpi::WorstCaseBackup>(true);
  check("worst case: V(root)", worst.value(0), 0.6);
  check_action("worst case: best at root", worst, worst.node(0).best, "safe");

  sabpi::UcbSt ucb;
  std::vector<sabpi::NodeId> subtree;
  ucb.select(tree, 0, 0.0, subtree);
  std::printf("c = 0 selects nodes:");
  for (sabpi::NodeId n : subtree) std::printf(" %u (%s)", n, tree.node(n).data);
  std::printf("\n");
  ok = ok && subtree == std::vector<sabpi::NodeId>{0, 2, 3, 4, 5};
  for (const char* want : {"safe", "gamble", "safe"}) {
    subtree.clear();
    ucb.select(tree, 0, 1.0, subtree);  // the root's choice is the action of subtree[1]
    check_action("c = 1 selects at root", tree, tree.node(subtree[1]).parent, want);
  }
  return ok ? 0 : 1;
}
