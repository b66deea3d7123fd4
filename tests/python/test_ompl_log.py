# SPDX-License-Identifier: MIT
"""`sabpi bench --ompl-log PREFIX` against a parser written from the grammar of OMPL's benchmark
log format ("How to Benchmark Planners", "The benchmark logfile format"), strictly: every line
where the grammar puts it, every count honoured, the runs equal to the grid's CSV."""
import csv
import math
import re
import subprocess

import pytest

NUM = r"[-+]?(\d+(\.\d*)?|\.\d+)([eE][-+]?\d+)?|inf|nan"


class Log:
    def __init__(self, text):
        assert text.endswith("\n")
        self.lines = text.split("\n")[:-1]
        self.i = 0

    def line(self, pattern=None):
        line = self.lines[self.i]
        self.i += 1
        if pattern is not None:
            m = re.fullmatch(pattern, line)
            assert m, f"line {self.i}: {line!r} does not match {pattern!r}"
            return m
        return line

    def multi_line_string(self):
        self.line(r"<<<\|")
        out = []
        while self.lines[self.i] != "|>>>":
            out.append(self.line())
        self.line(r"\|>>>")
        return out


def data(field):
    assert re.fullmatch(NUM, field) or field == "", field
    return None if field == "" else float(field)


def parse(text):
    log = Log(text)
    exp = {"version": log.line(r"(\S+) version (\S+)").groups()}
    exp["name"] = log.line(r"Experiment (\S+)").group(1)
    if re.fullmatch(r"\d+ experiment properties", log.lines[log.i]):
        for _ in range(int(log.line().split()[0])):
            log.line(r".+ (INTEGER|REAL|BOOLEAN)=.+")
    exp["host"] = log.line(r"Running on (\S+)").group(1)
    exp["date"] = log.line(r"Starting at (.+)").group(1)
    exp["setup"] = log.multi_line_string()
    if log.lines[log.i] == "<<<|":
        log.multi_line_string()  # cpuinfo
    exp["seed"] = int(log.line(r"(\d+) is the random seed").group(1))
    exp["time_limit"] = float(log.line(rf"({NUM}) seconds per run").group(1))
    exp["memory_limit"] = float(log.line(rf"({NUM}) MB per run").group(1))
    m = re.fullmatch(r"(\d+) runs per planner", log.lines[log.i])
    if m:
        exp["runs"] = int(m.group(1))
        log.i += 1
    exp["total_time"] = float(log.line(rf"({NUM}) seconds spent to collect the data").group(1))
    if re.fullmatch(r"\d+ enum types?", log.lines[log.i]):
        for _ in range(int(log.line().split()[0])):
            log.line(r"[^|]+(\|[^|]+)+")
    planners = {}
    for _ in range(int(log.line(r"(\d+) planners").group(1))):
        name = log.line(r"\S+")
        name = name.group(0)
        for _ in range(int(log.line(r"(\d+) common properties").group(1))):
            log.line(r".+ = .*")
        props = [log.line(r"(.+) (BOOLEAN|INTEGER|REAL)").group(1)
                 for _ in range(int(log.line(r"(\d+) properties for each run").group(1)))]
        runs = []
        for _ in range(int(log.line(r"(\d+) runs").group(1))):
            line = log.line()
            assert line.endswith("; ")
            fields = line.split("; ")[:-1]
            assert len(fields) == len(props)
            runs.append(dict(zip(props, map(data, fields))))
        progress = []
        if log.lines[log.i] != ".":
            names = [log.line(r"(.+) (BOOLEAN|INTEGER|REAL)").group(1) for _ in
                     range(int(log.line(r"(\d+) progress properties for each run").group(1)))]
            for _ in range(int(log.line(r"(\d+) runs").group(1))):
                series = []
                for sample in log.line().split(";")[:-1]:
                    assert sample.endswith(",")
                    values = [data(x) for x in sample.split(",")[:-1]]
                    assert len(values) == len(names)
                    series.append(dict(zip(names, values)))
                progress.append(series)
        log.line(r"\.")
        planners[name] = (runs, progress)
    assert log.i == len(log.lines), "text after the last planner"
    return exp, planners


def test_the_ompl_log_follows_the_grammar_and_holds_the_grids_runs(tool, tmp_path):
    prefix, table = tmp_path / "grid", tmp_path / "grid.csv"
    subprocess.run([tool, "bench", "--envs", "fork,door-key", "--algorithms", "sabpi,rrt",
                    "--trials", "2", "--iterations", "3", "--csv", str(table), "--ompl-log",
                    str(prefix), "-q"], check=True, capture_output=True)
    rows = list(csv.DictReader(table.open()))
    for env in ("fork", "door-key"):
        exp, planners = parse((tmp_path / f"grid.{env}.log").read_text())
        assert exp["name"] == env and exp["version"][0] == "sabpi"
        assert exp["seed"] == 1 and math.isinf(exp["time_limit"]) and exp["runs"] == 2
        assert list(planners) == ["sabpi", "rrt"]
        for algorithm, (runs, progress) in planners.items():
            expected = [r for r in rows if r["env"] == env and r["algorithm"] == algorithm]
            assert [run["value"] for run in runs] == [float(r["value"]) for r in expected]
            assert [run["upper bound"] for run in runs] == [float(r["upper_bound"])
                                                            for r in expected]
            assert [int(run["graph states"]) for run in runs] == [int(r["nodes"])
                                                                 for r in expected]
            assert all(run["solved"] == (run["value"] > 0) for run in runs)
            for run, series in zip(runs, progress):
                times = [s["time"] for s in series]
                assert times == sorted(times) and len(set(times)) == len(times)
                assert series[-1]["value"] == run["value"]
                values = [s["value"] for s in series]
                assert values == sorted(values)  # anytime: never worse


def test_a_bad_ompl_log_path_fails_before_any_solve(tool, tmp_path):
    r = subprocess.run([tool, "bench", "--envs", "fork", "--trials", "1", "--iterations", "1",
                        "--csv", str(tmp_path / "g.csv"), "--ompl-log",
                        str(tmp_path / "missing" / "g"), "-q"], capture_output=True, text=True)
    assert r.returncode != 0 and "OMPL log" in r.stderr
    assert not (tmp_path / "g.csv").exists()


@pytest.mark.parametrize("text", [
    "sabpi version 1\nExperiment x\nRunning on h\n",  # cut short
])
def test_the_parser_refuses_what_the_grammar_does_not_allow(text):
    with pytest.raises((AssertionError, IndexError)):
        parse(text)
