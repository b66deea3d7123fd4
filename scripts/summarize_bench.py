#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Median and quartiles of a `sabpi bench` CSV, per environment and algorithm, as a Markdown
table (value, value / upper_bound, iterations). Standard library only.

Usage: python3 scripts/summarize_bench.py runs.csv
"""
import csv
import statistics
import sys


def quartiles(xs):
    xs = sorted(xs)
    if len(xs) == 1:
        return xs[0], xs[0], xs[0]
    q = statistics.quantiles(xs, n=4, method="inclusive")
    return q[0], statistics.median(xs), q[2]


def main(path):
    rows = list(csv.DictReader(open(path, newline="")))
    envs, algorithms = [], []
    for r in rows:
        if r["env"] not in envs:
            envs.append(r["env"])
        if r["algorithm"] not in algorithms:
            algorithms.append(r["algorithm"])
    print("| env | algorithm | runs | value median [q1, q3] | value / bound median [q1, q3] "
          "| iterations median |")
    print("|---|---|---|---|---|---|")
    for env in envs:
        for alg in algorithms:
            sel = [r for r in rows if r["env"] == env and r["algorithm"] == alg]
            if not sel:
                continue
            values = [float(r["value"]) for r in sel]
            q1, med, q3 = quartiles(values)
            ratios = [float(r["value"]) / float(r["upper_bound"]) for r in sel
                      if r["upper_bound"] not in ("", "0", "0.0")]
            ratio = ""
            if ratios:
                r1, rm, r3 = quartiles(ratios)
                ratio = f"{rm:.3f} [{r1:.3f}, {r3:.3f}]"
            its = statistics.median(int(r["iterations"]) for r in sel)
            print(f"| {env} | {alg} | {len(sel)} | {med:.3f} [{q1:.3f}, {q3:.3f}] | {ratio} "
                  f"| {its:g} |")


if __name__ == "__main__":
    main(sys.argv[1])
