# SPDX-License-Identifier: MIT
"""Problems: the built-in benchmarks, their priors, problem files, and the errors."""
import math

import pytest

import sabpi


def test_every_benchmark_builds_with_its_dimensions():
    names = [name for name, _ in sabpi.benchmarks()]
    assert names == ["door-key", "fork", "rock-sample", "fire-detection"]
    dims = {}
    for name in names:
        p = sabpi.benchmark(name)
        assert p.name == name
        assert p.start.shape == (p.state_dim,)
        assert len(p.workspace_axes) in (2, 3)
        assert math.isclose(sum(prior for _, prior in p.environments), 1.0)
        dims[name] = (p.state_dim, p.control_dim)
    assert dims["door-key"] == (2, 2)
    assert dims["fire-detection"][0] == 12


def test_the_paper_priors_and_random_priors():
    assert sabpi.benchmark("fork").optimum == pytest.approx(0.65)
    assert sabpi.benchmark("rock-sample").optimum == pytest.approx(0.84008)
    assert sabpi.benchmark("fire-detection").optimum is None
    b = sabpi.benchmark("rock-sample", prior="paper-b")
    assert b.optimum is None
    assert b.environments != sabpi.benchmark("rock-sample").environments
    r1 = sabpi.benchmark("fork", prior_seed=3)
    r2 = sabpi.benchmark("fork", prior_seed=3)
    assert r1.environments == r2.environments
    assert r1.environments != sabpi.benchmark("fork", prior_seed=4).environments
    assert r1.optimum is None  # a random prior's bound is not known to be reached


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"name": "maze"}, "unknown name 'maze'; the benchmarks are door-key, fork"),
        ({"name": "fork", "prior": "paper-b"}, "rock-sample's second prior"),
        ({"name": "fork", "prior": "uniform"}, "'uniform' is not a prior"),
        ({"name": "rock-sample", "prior": "paper-b", "prior_seed": 2}, "not both"),
    ],
)
def test_bad_benchmark_arguments_are_value_errors(kwargs, message):
    with pytest.raises(ValueError, match=message):
        sabpi.benchmark(**kwargs)


def test_a_prior_of_another_type_is_a_type_error():
    with pytest.raises(TypeError, match="prior must be a string or None"):
        sabpi.benchmark("fork", prior=0.5)
    with pytest.raises(TypeError):
        sabpi.benchmark("fork", prior_seed=-1)


def test_a_problem_file_gives_the_benchmark_it_describes(problems_dir):
    p = sabpi.load_problem(problems_dir / "fork.yaml")
    assert p.name == "fork"
    builtin = sabpi.benchmark("fork")
    assert p.state_dim == builtin.state_dim
    assert sabpi.oracle_upper_bound(p) == pytest.approx(sabpi.oracle_upper_bound(builtin))
    assert p.optimum is None  # a file's optimum is not known
    assert str(p.start.tolist()) == str(builtin.start.tolist())


def test_problem_file_errors_name_the_line_and_key(tmp_path, problems_dir):
    with pytest.raises(FileNotFoundError):
        sabpi.load_problem(tmp_path / "missing.yaml")
    bad = tmp_path / "bad.yaml"
    text = (problems_dir / "fork.yaml").read_text()
    bad.write_text(text.replace("model: second_order_car", "model: boat"))
    line = text[:text.index("model: second_order_car")].count("\n") + 1
    with pytest.raises(ValueError, match=rf"bad.yaml:{line}:\d+: robot.model"):
        sabpi.load_problem(str(bad))
    with pytest.raises(ValueError, match="not valid YAML"):
        sabpi.parse_problem("name: [", "inline")
    with pytest.raises(ValueError, match="the file is empty"):
        sabpi.parse_problem("")
