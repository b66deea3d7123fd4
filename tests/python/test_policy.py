# SPDX-License-Identifier: MIT
"""Policies: value, branches and trajectories, JSON both ways, evaluation."""
import json
import math

import numpy as np
import pytest

import sabpi


@pytest.fixture(scope="module")
def rock():
    problem = sabpi.benchmark("rock-sample")
    solver = sabpi.Solver(problem, seed=1)
    solver.solve(iterations=40)
    return problem, solver.policy()


def test_branches_add_up_to_the_value(rock):
    problem, policy = rock
    branches = policy.branches
    assert len(branches) >= 2 and policy.branch_points >= 1
    assert math.isclose(sum(b.probability for b in branches), 1.0, abs_tol=1e-9)
    assert math.isclose(sum(b.probability * b.success for b in branches), policy.value,
                        abs_tol=1e-12)
    probs = [b.probability for b in branches]
    assert probs == sorted(probs, reverse=True)
    assert any(b.observations for b in branches)


def test_trajectories_are_numpy_arrays_from_the_start(rock):
    problem, policy = rock
    for b in policy.branches:
        states, controls, times = b.states, b.controls, b.times
        assert states.dtype == np.float64 and states.shape[1] == problem.state_dim
        assert controls.shape == (states.shape[0] - 1, problem.control_dim)
        assert times.shape == (states.shape[0],)
        np.testing.assert_array_equal(states[0], problem.start)
        assert times[1] == pytest.approx(0.05)
        assert np.all(np.isfinite(states))


def test_json_round_trip(rock, tmp_path):
    problem, policy = rock
    text = policy.to_json()
    doc = json.loads(text)
    assert doc["format"] == "sabpi-policy" and doc["value"] == policy.value
    back = sabpi.Policy.from_json(text, problem)
    assert back.value == policy.value and len(back) == len(policy)
    assert back.to_json() == text
    assert back.problem.name == "rock-sample"


def test_a_policy_from_the_tool_reads(tool, tmp_path):
    import subprocess
    path = tmp_path / "fork.json"
    subprocess.run([tool, "plan", "--env", "fork", "--iterations", "20", "-q",
                    "--policy-json", str(path)], check=True, capture_output=True)
    problem = sabpi.benchmark("fork")
    policy = sabpi.Policy.from_json(path.read_text(), problem)
    assert policy.value == json.loads(path.read_text())["value"]


def test_bad_policy_documents_are_value_errors(rock):
    problem, policy = rock
    with pytest.raises(ValueError, match="not valid JSON"):
        sabpi.Policy.from_json("{", problem)
    with pytest.raises(ValueError, match="format"):
        sabpi.Policy.from_json("{}", problem)
    doc = json.loads(policy.to_json())
    doc["nodes"][1]["probability"] = 1.5
    with pytest.raises(ValueError, match=r"nodes\[1\].probability"):
        sabpi.Policy.from_json(json.dumps(doc), problem)
    with pytest.raises(ValueError, match="made for the problem 'rock-sample'"):
        sabpi.Policy.from_json(policy.to_json(), sabpi.benchmark("fork"))


def test_evaluation_agrees_with_the_value(rock):
    problem, policy = rock
    check = sabpi.evaluate(problem, policy, runs=20000, seed=3)
    assert check.runs == 20000 and check.mismatches == 0
    assert abs(check.success_rate - policy.value) < 4 * check.standard_error + 1e-9
    again = sabpi.evaluate(problem, policy, runs=20000, seed=3)
    assert again.successes == check.successes


def test_evaluation_refuses_another_problems_policy(rock):
    problem, policy = rock
    with pytest.raises(ValueError, match="made for the problem"):
        sabpi.evaluate(sabpi.benchmark("rock-sample"), policy, runs=10)
    with pytest.raises(ValueError, match="runs = 0"):
        sabpi.evaluate(problem, policy, runs=0)
