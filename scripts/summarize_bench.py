#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Markdown tables of a `sabpi bench` grid. Standard library only.

Usage: python3 scripts/summarize_bench.py runs.csv [--trace trace.csv] [--reference sabpi]
                                                   [--times 1,5,10,30,60]

Prints, per environment and algorithm:
  1. the median and quartiles of the value, the number of runs whose value is above 0, the
     median and quartiles of value / upper_bound and the median iterations;
  2. the paired comparison per trial of the reference algorithm (default sabpi) against each
     other one: every trial planned every algorithm on the same prior, so the difference
     reference - baseline is taken trial by trial; the table gives its median and quartiles,
     the wins, ties and losses, and two-sided exact p-values of the sign test and of the
     Wilcoxon signed-rank test (zero differences dropped, tied magnitudes given their mean
     rank). Two values closer than TIE (1e-9) are a tie: the values are exact probabilities
     summed in floating point, and two policies worth the same can differ in the last bits;
  3. with --trace, the anytime table: the median over trials of the value each run had
     reached by each of the given times (a run's value at t is that of its last trace row at
     or before t; 0 before its first).
"""
import argparse
import csv
import math
import statistics

TIE = 1e-9


def quartiles(xs):
    xs = sorted(xs)
    if len(xs) == 1:
        return xs[0], xs[0], xs[0]
    q = statistics.quantiles(xs, n=4, method="inclusive")
    return q[0], statistics.median(xs), q[2]


def sign_test(wins, losses):
    """Two-sided exact sign test: ties dropped, the smaller count against Binomial(n, 1/2)."""
    n = wins + losses
    if n == 0:
        return 1.0
    k = min(wins, losses)
    tail = sum(math.comb(n, i) for i in range(k + 1)) / 2**n
    return min(1.0, 2 * tail)


def wilcoxon(differences):
    """Two-sided exact Wilcoxon signed-rank p-value of the non-zero differences.

    The magnitudes are ranked with mean ranks for ties (doubled, so that they stay integers),
    and the null distribution of the positive rank sum is counted exactly over all 2^n sign
    assignments by dynamic programming, which is exact with ties too."""
    d = [x for x in differences if abs(x) > TIE]
    n = len(d)
    if n == 0:
        return 1.0
    order = sorted(range(n), key=lambda i: abs(d[i]))
    doubled = [0] * n  # twice the mean rank
    i = 0
    while i < n:
        j = i
        while j + 1 < n and abs(abs(d[order[j + 1]]) - abs(d[order[i]])) <= TIE:
            j += 1
        for k in range(i, j + 1):
            doubled[order[k]] = i + j + 2  # (i+1 + j+1) / 2 ranks, doubled
        i = j + 1
    observed = sum(r for r, x in zip(doubled, d) if x > 0)
    total = sum(doubled)
    counts = [0] * (total + 1)  # counts[w]: sign assignments whose positive doubled sum is w
    counts[0] = 1
    for r in doubled:
        for w in range(total, r - 1, -1):
            counts[w] += counts[w - r]
    below = sum(counts[: observed + 1]) / 2**n
    above = sum(counts[observed:]) / 2**n
    return min(1.0, 2 * min(below, above))


def fmt_p(p):
    return f"{p:.2g}" if p < 0.001 else f"{p:.3f}"


def ordered(rows, key):
    seen = []
    for r in rows:
        if r[key] not in seen:
            seen.append(r[key])
    return seen


def medians_table(rows, envs, algorithms):
    print("| env | algorithm | runs | value median [q1, q3] | runs above 0 "
          "| value / bound median [q1, q3] | iterations median |")
    print("|---|---|---|---|---|---|---|")
    for env in envs:
        for alg in algorithms:
            sel = [r for r in rows if r["env"] == env and r["algorithm"] == alg]
            if not sel:
                continue
            values = [float(r["value"]) for r in sel]
            q1, med, q3 = quartiles(values)
            above = sum(1 for v in values if v > TIE)
            ratios = [float(r["value"]) / float(r["upper_bound"]) for r in sel
                      if r["upper_bound"] not in ("", "0", "0.0")]
            ratio = ""
            if ratios:
                r1, rm, r3 = quartiles(ratios)
                ratio = f"{rm:.3f} [{r1:.3f}, {r3:.3f}]"
            its = statistics.median(int(r["iterations"]) for r in sel)
            print(f"| {env} | {alg} | {len(sel)} | {med:.3f} [{q1:.3f}, {q3:.3f}] | {above} "
                  f"| {ratio} | {its:g} |")


def paired_table(rows, envs, algorithms, reference):
    value = {(r["env"], r["algorithm"], r["trial"]): float(r["value"]) for r in rows}
    print(f"| env | {reference} - baseline | trials | difference median [q1, q3] "
          "| wins / ties / losses | sign test p | Wilcoxon p |")
    print("|---|---|---|---|---|---|---|")
    for env in envs:
        trials = [t for (e, a, t) in value if e == env and a == reference]
        for alg in algorithms:
            if alg == reference:
                continue
            diffs = [value[(env, reference, t)] - value[(env, alg, t)] for t in trials
                     if (env, alg, t) in value]
            if not diffs:
                continue
            wins = sum(1 for x in diffs if x > TIE)
            losses = sum(1 for x in diffs if x < -TIE)
            ties = len(diffs) - wins - losses
            q1, med, q3 = quartiles(diffs)
            print(f"| {env} | {reference} - {alg} | {len(diffs)} | {med:+.3f} [{q1:+.3f}, "
                  f"{q3:+.3f}] | {wins} / {ties} / {losses} | {fmt_p(sign_test(wins, losses))} "
                  f"| {fmt_p(wilcoxon(diffs))} |")


def anytime_table(trace_rows, envs, algorithms, times):
    runs = {}
    for r in trace_rows:
        runs.setdefault((r["env"], r["algorithm"], r["trial"]), []).append(
            (float(r["seconds"]), float(r["value"])))
    for points in runs.values():
        points.sort()

    def value_at(points, t):
        v = 0.0
        for s, x in points:
            if s > t:
                break
            v = x
        return v

    print("| env | algorithm | runs | " + " | ".join(f"median at {t:g} s" for t in times) + " |")
    print("|---|---|---|" + "---|" * len(times))
    for env in envs:
        for alg in algorithms:
            sel = [p for (e, a, _), p in runs.items() if e == env and a == alg]
            if not sel:
                continue
            cells = [f"{statistics.median(value_at(p, t) for p in sel):.3f}" for t in times]
            print(f"| {env} | {alg} | {len(sel)} | " + " | ".join(cells) + " |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("runs", help="the runs CSV of `sabpi bench` (or `bench merge`)")
    parser.add_argument("--trace", help="its trace CSV, for the anytime table")
    parser.add_argument("--reference", default="sabpi",
                        help="the algorithm compared with every other one (default: sabpi)")
    parser.add_argument("--times", default="1,5,10,30,60",
                        help="comma-separated times of the anytime table, seconds")
    args = parser.parse_args()
    with open(args.runs, newline="") as f:
        rows = list(csv.DictReader(f))
    envs, algorithms = ordered(rows, "env"), ordered(rows, "algorithm")
    medians_table(rows, envs, algorithms)
    if args.reference in algorithms and len(algorithms) > 1:
        print()
        paired_table(rows, envs, algorithms, args.reference)
    if args.trace:
        times = [float(t) for t in args.times.split(",")]
        with open(args.trace, newline="") as f:
            trace_rows = list(csv.DictReader(f))
        print()
        anytime_table(trace_rows, envs, algorithms, times)


if __name__ == "__main__":
    main()
