# SPDX-License-Identifier: MIT
"""scripts/summarize_bench.py: the paired statistics of results.md, checked against their
definitions (brute force over every sign assignment) and against published values."""
import importlib.util
import itertools
import subprocess
import sys

import pytest

from conftest import ROOT

SCRIPT = ROOT / "scripts" / "summarize_bench.py"
spec = importlib.util.spec_from_file_location("summarize_bench", SCRIPT)
summarize = importlib.util.module_from_spec(spec)
spec.loader.exec_module(summarize)


def brute_force_wilcoxon(d):
    """The two-sided p-value by definition: rank |d| (mean ranks for ties), then count the
    sign flips whose positive rank sum is at least as extreme as the observed one."""
    d = [x for x in d if x != 0]
    mags = sorted(abs(x) for x in d)
    rank = {m: (mags.index(m) + 1 + len(mags) - mags[::-1].index(m)) / 2 for m in mags}
    ranks = [rank[abs(x)] for x in d]
    observed = sum(r for r, x in zip(ranks, d) if x > 0)
    sums = [sum(r for r, s in zip(ranks, signs) if s) for signs in
            itertools.product([False, True], repeat=len(d))]
    below = sum(1 for w in sums if w <= observed + 1e-12) / len(sums)
    above = sum(1 for w in sums if w >= observed - 1e-12) / len(sums)
    return min(1.0, 2 * min(below, above))


def test_sign_test_published_values():
    assert summarize.sign_test(10, 0) == pytest.approx(2 / 1024)
    assert summarize.sign_test(0, 0) == 1.0
    assert summarize.sign_test(3, 3) == 1.0
    # 8 of 10: P(X <= 2) = 56 / 1024, doubled
    assert summarize.sign_test(8, 2) == pytest.approx(112 / 1024)


def test_wilcoxon_published_values():
    # All ten positive: only one of 1024 sign assignments is as extreme on each side.
    assert summarize.wilcoxon(list(range(1, 11))) == pytest.approx(2 / 1024)
    # W+ = 11 of 15 for n = 5: 7 of 32 assignments have W+ >= 11 (scipy gives 0.4375).
    assert summarize.wilcoxon([1, 2, 3, -4, 5]) == pytest.approx(0.4375)
    assert summarize.wilcoxon([0.0, 1e-12, -1e-12]) == 1.0  # all ties


@pytest.mark.parametrize("d", [
    [0.5, 0.5, 0.2, -0.2, 0.1, 0.3],          # tied magnitudes
    [0.3, -0.1, 0.0, 0.7, 0.7, -0.7, 0.2],    # a zero and a three-way tie
    [1.0, 2.0, 2.0, 2.0, -3.0, 4.0, 5.0, -5.0, 6.0, 7.0, 8.0],
])
def test_wilcoxon_equals_its_definition_with_ties(d):
    assert summarize.wilcoxon(d) == pytest.approx(brute_force_wilcoxon(d))


def test_tables_from_a_grid(tmp_path):
    runs = tmp_path / "runs.csv"
    lines = ["env,algorithm,trial,seed,prior_seed,time_limit,value,upper_bound,iterations,"
             "nodes,seconds"]
    for t in range(6):
        lines.append(f"fork,sabpi,{t},1,1,10,{0.6 + 0.01 * t},0.8,100,10,10")
        lines.append(f"fork,rrt,{t},1,1,10,{0.5 if t else 0.6},0.8,200,10,10")
    runs.write_text("\n".join(lines) + "\n")
    trace = tmp_path / "trace.csv"
    trace.write_text("env,algorithm,trial,seconds,value\n"
                     "fork,sabpi,0,0,0\nfork,sabpi,0,2.5,0.4\nfork,sabpi,0,7,0.6\n"
                     "fork,rrt,0,0,0\nfork,rrt,0,1,0.6\n")
    out = subprocess.run([sys.executable, str(SCRIPT), str(runs), "--trace", str(trace),
                          "--times", "1,5,10"], check=True, capture_output=True,
                         text=True).stdout
    assert "| fork | sabpi | 6 | 0.625 [0.613, 0.637] | 6 | 0.781 [0.766, 0.797] | 100 |" in out
    # trial 0 ties (0.6 = 0.6), the other five are wins of 0.11 to 0.15
    assert "| fork | sabpi - rrt | 6 | +0.125 [+0.112, +0.138] | 5 / 1 / 0 | 0.062 | 0.062 |" \
        in out
    assert "| fork | sabpi | 1 | 0.000 | 0.400 | 0.600 |" in out
    assert "| fork | rrt | 1 | 0.600 | 0.600 | 0.600 |" in out
