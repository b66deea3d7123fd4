# SPDX-License-Identifier: MIT
"""Solver: exact agreement with `sabpi plan`, reproducibility, every algorithm, limits,
progress, errors, and Ctrl-C."""
import _thread
import json
import subprocess
import threading

import pytest

import sabpi


def plan(tool, *args):
    out = subprocess.run([tool, "plan", "--report", "json", "-q", *args], check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out)


@pytest.mark.parametrize("env, algorithm, seed, iterations", [
    ("fire-detection", "sabpi", 3, 30),
    ("fork", "sabpi", 2, 40),
    ("rock-sample", "rrt", 1, 20),
    ("door-key", "mcts", 5, 3),  # an MCTS iteration is 1000 simulations
])
def test_a_solve_is_the_tools_with_the_same_seed(tool, env, algorithm, seed, iterations):
    expected = plan(tool, "--env", env, "--algorithm", algorithm, "--seed", str(seed),
                    "--iterations", str(iterations))
    solver = sabpi.Solver(sabpi.benchmark(env), algorithm=algorithm, seed=seed)
    result = solver.solve(iterations=iterations)
    assert result.value == expected["value"]  # exactly: the same tree
    assert result.statistics["iterations"] == expected["iterations"]
    assert result.statistics["nodes"] == expected["nodes"]
    assert result.reason == expected["stop_reason"]
    assert len(solver.policy()) == expected["policy_nodes"]


def test_a_problem_file_solve_is_the_tools(tool, problems_dir):
    path = problems_dir / "fork.yaml"
    expected = plan(tool, "--problem", str(path), "--seed", "4", "--iterations", "25")
    result = sabpi.Solver(sabpi.load_problem(path), seed=4).solve(iterations=25)
    assert (result.value, result.statistics["nodes"]) == (expected["value"], expected["nodes"])


def test_the_same_seed_gives_the_same_solve_and_solve_continues():
    def run():
        s = sabpi.Solver(sabpi.benchmark("rock-sample"), seed=7)
        first = s.solve(iterations=10)
        second = s.solve(iterations=10)
        return first, second, s
    a1, a2, sa = run()
    b1, b2, _ = run()
    assert (a1.value, a1.statistics, a2.value, a2.statistics) == \
        (b1.value, b1.statistics, b2.value, b2.statistics)
    assert a2.statistics["iterations"] == 20  # the second call grows the same tree
    assert a2.statistics["nodes"] > a1.statistics["nodes"]
    assert sa.value == a2.value == sa.policy().value
    assert sa.statistics == a2.statistics


@pytest.mark.parametrize("algorithm", ["sabpi", "rrt", "sabrs", "mcts"])
def test_every_algorithm_returns_a_sound_policy(algorithm):
    problem = sabpi.benchmark("fork")
    solver = sabpi.Solver(problem, algorithm=algorithm, seed=1)
    result = solver.solve(iterations=30 if algorithm != "mcts" else 3)
    assert 0 <= result.value <= sabpi.oracle_upper_bound(problem) + 1e-12
    assert solver.algorithm == algorithm


def test_a_known_optimum_stops_the_solve_unless_told_otherwise():
    result = sabpi.Solver(sabpi.benchmark("fork"), seed=1).solve(seconds=30)
    assert result.reason == "optimal" and result.value == pytest.approx(0.65)
    result = sabpi.Solver(sabpi.benchmark("fork"), seed=1).solve(
        iterations=200, stop_at_optimum=False)
    assert result.reason == "iterations"


def test_limits():
    s = sabpi.Solver(sabpi.benchmark("fire-detection"), seed=1)
    assert s.solve(max_nodes=3000, seconds=30).reason == "nodes"
    assert s.solve(seconds=0.2).reason == "time"
    assert s.solve(target=0.0).reason == "target"


def test_progress_is_reported_once_per_iteration_and_its_exception_stops_the_solve():
    seen = []
    s = sabpi.Solver(sabpi.benchmark("fire-detection"), seed=1)
    s.solve(iterations=5, progress=seen.append)
    assert [p.iteration for p in seen] == [1, 2, 3, 4, 5]
    assert seen[-1].nodes == s.statistics["nodes"]

    def stop_at_three(p):
        if p.iteration == 3:
            raise RuntimeError("enough")
    s = sabpi.Solver(sabpi.benchmark("fire-detection"), seed=1)
    with pytest.raises(RuntimeError, match="enough"):
        s.solve(iterations=50, progress=stop_at_three)
    assert s.statistics["iterations"] == 3


@pytest.mark.parametrize("kwargs, message", [
    ({"k": 0}, r"params.k = 0: must be at least 1"),
    ({"dt": -1.0}, r"params.dt = -1: must be > 0"),
    ({"t_prop": 0.01}, r"params.t_prop = 0.01: must be >= dt"),
    ({"algorithm": "prm"}, r"unknown algorithm 'prm'"),
    ({"algorithm": "mcts", "k": 10}, r"k does not apply: algorithm 'mcts'"),
    ({"algorithm": "rrt", "c": 1.0}, r"c does not apply: algorithm 'rrt'"),
    ({"algorithm": "mcts", "threads": 2}, r"threads does not apply: algorithm 'mcts'"),
    ({"threads": 5000}, r"params.threads = 5000: must be at most 1024"),
    ({"algorithm": "mcts", "trees": 2}, r"trees does not apply: algorithm 'mcts'"),
    ({"trees": 5000}, r"params.trees = 5000: must be at most 1024"),
    ({"algorithm": "mcts", "share_every": 5}, r"share_every does not apply: algorithm 'mcts'"),
])
def test_bad_parameters_are_value_errors_naming_the_field(kwargs, message):
    with pytest.raises(ValueError, match=message):
        sabpi.Solver(sabpi.benchmark("fork"), **kwargs)


def test_bad_limits_are_value_errors():
    s = sabpi.Solver(sabpi.benchmark("fork"))
    with pytest.raises(sabpi.ValidationError, match="limits.seconds"):
        s.solve(seconds=float("nan"))
    with pytest.raises(ValueError, match="limits.seconds"):
        s.solve(seconds=-1.0)
    with pytest.raises(ValueError, match="limits.target_value"):
        s.solve(target=1.5)
    with pytest.raises(TypeError):
        s.solve(iterations=-1)
    assert issubclass(sabpi.ValidationError, ValueError)


def interrupt_after(seconds):
    timer = threading.Timer(seconds, _thread.interrupt_main)
    timer.start()
    return timer


def test_ctrl_c_stops_the_solve_and_keeps_the_best_policy():
    s = sabpi.Solver(sabpi.benchmark("fire-detection"), seed=2)
    timer = interrupt_after(0.5)
    with pytest.raises(KeyboardInterrupt):
        s.solve(seconds=60)
    timer.join()
    stats = s.statistics
    assert stats["iterations"] > 0
    assert s.policy().value == s.value
    # the solver is still usable
    before = stats["iterations"]
    assert s.solve(iterations=2).statistics["iterations"] == before + 2


def test_ctrl_c_stops_an_evaluation():
    problem = sabpi.benchmark("fork")
    s = sabpi.Solver(problem, seed=1)
    s.solve(iterations=20)
    timer = interrupt_after(0.3)
    with pytest.raises(KeyboardInterrupt):
        sabpi.evaluate(problem, s.policy(), runs=10**9)
    timer.join()


def test_a_solve_in_another_thread_runs_and_the_solver_refuses_to_race():
    s = sabpi.Solver(sabpi.benchmark("fire-detection"), seed=1)
    started, checked, results, inside = threading.Event(), threading.Event(), [], []

    def progress(p):
        inside.append(s.value == p.value)  # reading from the callback is allowed
        started.set()
        checked.wait(10)  # the solve waits here while the main thread checks

    t = threading.Thread(target=lambda: results.append(s.solve(iterations=3, progress=progress)))
    t.start()
    assert started.wait(30)
    with pytest.raises(RuntimeError, match="already solving"):
        s.solve(iterations=1)
    checked.set()
    t.join()
    assert results[0].reason == "iterations" and all(inside)
    assert s.statistics["iterations"] == 3


def test_threads_give_the_tools_solve_and_the_same_for_any_count_from_two(tool):
    # One shared tree (trees=1): the same solve for any thread count from 2 on.
    expected = plan(tool, "--env", "fork", "--seed", "3", "--iterations", "8", "--threads", "2",
                    "--trees", "1")
    results = []
    for threads in (2, 3):
        solver = sabpi.Solver(sabpi.benchmark("fork"), seed=3, threads=threads, trees=1)
        assert solver.params["threads"] == threads
        assert solver.params["trees"] == 1
        results.append(solver.solve(iterations=8))
        assert solver.value == solver.policy().value
    assert results[0].value == results[1].value == expected["value"]
    assert results[0].statistics == results[1].statistics
    assert results[0].statistics["nodes"] == expected["nodes"]


def test_several_trees_give_the_tools_solve_whatever_the_threads(tool):
    expected = plan(tool, "--env", "fork", "--seed", "3", "--iterations", "8", "--trees", "3")
    one = sabpi.Solver(sabpi.benchmark("fork"), seed=3).solve(iterations=8)
    results = []
    for threads in (1, 3):
        solver = sabpi.Solver(sabpi.benchmark("fork"), seed=3, threads=threads, trees=3)
        results.append(solver.solve(iterations=8))
        assert solver.value == solver.policy().value
    assert results[0].value == results[1].value == expected["value"]
    assert results[0].statistics == results[1].statistics
    assert results[0].statistics["nodes"] == expected["nodes"]
    assert results[0].value >= one.value  # tree 0 is the one-tree solve