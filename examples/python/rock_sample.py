#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Solve continuous Rock-Sample with SaBPI, check the policy's value by Monte-Carlo
execution, and draw its trajectories (one colour per observation branch) to a PNG.

    PYTHONPATH=build/python python3 examples/python/rock_sample.py --seconds 5 --png rock.png
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt  # noqa: E402

import sabpi  # noqa: E402


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=5.0, help="planning time (default 5)")
    parser.add_argument("--iterations", type=int, help="stop after this many iterations instead")
    parser.add_argument("--seed", type=int, default=1, help="the planner's seed (default 1)")
    parser.add_argument("--runs", type=int, default=10000, help="Monte-Carlo runs (default 10000)")
    parser.add_argument("--png", default="rock_sample_policy.png", help="the picture to write")
    args = parser.parse_args(argv)

    problem = sabpi.benchmark("rock-sample")
    solver = sabpi.Solver(problem, seed=args.seed)
    if args.iterations is not None:
        result = solver.solve(iterations=args.iterations)
    else:
        result = solver.solve(seconds=args.seconds)
    policy = solver.policy()
    check = sabpi.evaluate(problem, policy, runs=args.runs, seed=args.seed)
    print(f"value        {result.value:.5f} (exact success probability, {result.reason})")
    print(f"upper bound  {sabpi.oracle_upper_bound(problem):.5f}")
    print(f"monte carlo  {check.success_rate:.5f} +- {check.standard_error:.5f} "
          f"({check.runs} runs, {check.mismatches} mismatches)")

    ax_x, ax_y = problem.workspace_axes[:2]
    fig, ax = plt.subplots(figsize=(6, 6))
    for rank, branch in enumerate(policy.branches[:10]):
        states = branch.states
        label = f"P {branch.probability:.2f}, S {branch.success:.2f}"
        ax.plot(states[:, ax_x], states[:, ax_y], color=f"C{rank}", label=label)
        ax.plot(states[-1, ax_x], states[-1, ax_y], "o", color=f"C{rank}")
    ax.plot(problem.start[ax_x], problem.start[ax_y], "ks", label="start")
    ax.set_xlabel(problem.workspace_names[0])
    ax.set_ylabel(problem.workspace_names[1])
    ax.set_aspect("equal")
    ax.set_title(f"Rock-Sample: value {policy.value:.4f}, {len(policy.branches)} branches")
    ax.legend(fontsize=8, loc="best")
    fig.savefig(args.png, dpi=100)
    print(f"picture      {args.png}")
    return 0 if check.mismatches == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
