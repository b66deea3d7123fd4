#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The Python binding's overhead: the same solves (problem, seed, iteration budget) through
`sabpi plan` and through `sabpi.Solver`, alternated, compared by expansions per second of
solve time (the solver's own clock in both: process start and Python import excluded).

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py [--rounds 5] [--tool build/bin/sabpi]

Both grow exactly the same tree (the test python.solver checks it), so the ratio is the
binding's cost: the progress callback it passes and the thread the solve runs on.
"""
import argparse
import json
import statistics
import subprocess

import sabpi

CASES = [  # (benchmark, prior seed, planner seed, iterations): seconds each, no optimum known
    ("fire-detection", None, 1, 150),
    ("rock-sample", 3, 1, 150),
]


def tool_solve(tool, env, prior_seed, seed, iterations):
    prior = [] if prior_seed is None else ["--prior-seed", str(prior_seed)]
    out = subprocess.run([tool, "plan", "--env", env, *prior, "--seed", str(seed),
                          "--iterations", str(iterations), "--report", "json", "-q"],
                         check=True, capture_output=True, text=True).stdout
    j = json.loads(out)
    return j["expansions"] / j["seconds"], j["nodes"]


def python_solve(env, prior_seed, seed, iterations):
    problem = sabpi.benchmark(env, prior_seed=prior_seed)
    result = sabpi.Solver(problem, seed=seed).solve(iterations=iterations)
    return result.statistics["expansions"] / result.seconds, result.statistics["nodes"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--tool", default="build/bin/sabpi")
    args = parser.parse_args()
    print("benchmark       tool exp/s (min..max)       python exp/s (min..max)     python/tool")
    for env, prior_seed, seed, iterations in CASES:
        tool_rates, python_rates = [], []
        for _ in range(args.rounds):
            rate, tool_nodes = tool_solve(args.tool, env, prior_seed, seed, iterations)
            tool_rates.append(rate)
            rate, python_nodes = python_solve(env, prior_seed, seed, iterations)
            python_rates.append(rate)
            assert tool_nodes == python_nodes, "the two solves grew different trees"
        t, p = statistics.median(tool_rates), statistics.median(python_rates)
        print(f"{env:15} {t:9.0f} ({min(tool_rates):.0f}..{max(tool_rates):.0f})"
              f"   {p:9.0f} ({min(python_rates):.0f}..{max(python_rates):.0f})"
              f"   {p / t:.3f}")


if __name__ == "__main__":
    main()
