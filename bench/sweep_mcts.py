#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The sweep that chose MCTS-PW's defaults (docs/baselines.md): a coordinate search over its
knobs, one group at a time, each setting scored on the four benchmarks by `sabpi plan
--algorithm mcts`, one solve at a time.

The priors are randomised from prior seeds 11, 12 and 13, which `sabpi bench` never uses (its
prior seeds are 64-bit hashes of the base seed and the trial, docs/experiments.md), nor does
`sabpi plan` by default (the paper's fixed prior), so the constants are not tuned on the
instances they are reported on. A setting's score is the mean over all runs of value / oracle
bound; a stage keeps the incumbent unless another setting scores strictly higher.

    python3 bench/sweep_mcts.py [--sabpi build/bin/sabpi] [--time 3] > sweep.md

Prints a Markdown table, one row per setting tried, in the order tried; progress on stderr.
"""

import argparse
import json
import subprocess
import sys
import time

ENVS = ["fork", "rock-sample", "door-key", "fire-detection"]
RUNS = [(11, 1), (12, 2), (13, 3)]  # (prior seed, solver seed)

# The old defaults, where the search starts.
START = {"k_a": 10, "alpha_a": 0.5, "c": 1, "normalise_c": "false", "rollout_depth": 20,
         "rollout": "uniform", "final": "mean"}


def widening():
    return [{"k_a": k, "alpha_a": a}
            for k, a in [(10, 0.5), (1, 0.05), (1, 0.1), (2, 0.1), (1, 0.25), (2, 0.25)]]


STAGES = [
    ("widening", widening()),
    ("rollout", [{"rollout_depth": d, "rollout": r}
                 for d in (20, 50, 100) for r in ("uniform", "sticky")]),
    ("c", [{"c": c, "normalise_c": n}
           for c, n in [(1, "false"), (0.25, "true"), (0.5, "true"), (1, "true"), (2, "true")]]),
    ("final", [{"final": f} for f in ("mean", "visits")]),
    ("widening again", widening()),
]


def solve(sabpi, seconds, env, prior_seed, seed, knobs):
    cmd = [sabpi, "plan", "--env", env, "--algorithm", "mcts", "--time", str(seconds),
           "--prior-seed", str(prior_seed), "--seed", str(seed), "--report", "json", "-q"]
    for key, value in knobs.items():
        cmd += ["--mcts-" + key.replace("_", "-"), str(value)]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sabpi", default="build/bin/sabpi")
    ap.add_argument("--time", type=float, default=3.0, help="seconds per solve")
    args = ap.parse_args()

    scores = {}  # frozen knobs -> (score, per-env mean values, mean policy nodes)
    rows = []
    best = dict(START)
    started = time.monotonic()

    def evaluate(knobs):
        key = tuple(sorted(knobs.items()))
        if key in scores:
            return scores[key]
        ratios, values, nodes = [], {e: [] for e in ENVS}, []
        for env in ENVS:
            for prior_seed, seed in RUNS:
                r = solve(args.sabpi, args.time, env, prior_seed, seed, knobs)
                values[env].append(r["value"])
                ratios.append(r["value"] / r["upper_bound"] if r["upper_bound"] > 0 else 0.0)
                nodes.append(r["policy_nodes"])
        result = (sum(ratios) / len(ratios), {e: sum(v) / len(v) for e, v in values.items()},
                  sum(nodes) / len(nodes))
        scores[key] = result
        print(f"[{time.monotonic() - started:6.0f} s] {knobs}: {result[0]:.3f}", file=sys.stderr)
        return result

    for stage, settings in STAGES:
        incumbent = evaluate(best)[0]
        choice = dict(best)
        for setting in settings:
            knobs = {**best, **setting}
            score, per_env, nodes = evaluate(knobs)
            rows.append((stage, knobs, score, per_env, nodes))
            if score > incumbent:
                incumbent, choice = score, knobs
        best = choice

    print(f"{len(RUNS)} runs per benchmark (prior seed, seed) = {RUNS}, {args.time:g} s each; "
          f"value = mean exact success probability, score = mean value / oracle bound.\n")
    print("| stage | k_a | alpha_a | rollout | c | final | " + " | ".join(ENVS) +
          " | score | policy nodes |")
    print("|---" * (8 + len(ENVS)) + "|")
    for stage, k, score, per_env, nodes in rows:
        c = f"{k['c']:g}" + (" x range" if k["normalise_c"] == "true" else "")
        print(f"| {stage} | {k['k_a']:g} | {k['alpha_a']:g} | {k['rollout_depth']} {k['rollout']} "
              f"| {c} | {k['final']} | " + " | ".join(f"{per_env[e]:.3f}" for e in ENVS) +
              f" | {score:.3f} | {nodes:.1f} |")
    print("\nchosen: " + " ".join(f"--mcts-{k.replace('_', '-')} {v}" for k, v in best.items()))
    print(f"({len(scores)} settings, {len(scores) * len(ENVS) * len(RUNS)} solves, "
          f"{time.monotonic() - started:.0f} s)")


if __name__ == "__main__":
    main()
