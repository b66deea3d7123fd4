# SPDX-License-Identifier: MIT
"""sabpi.ltlf_to_dfa against the tool's `sabpi ltlf` table, and its errors."""
import subprocess

import numpy as np
import pytest

import sabpi


def tool_table(tool, formula, syntax="standard"):
    out = subprocess.run([tool, "ltlf", "--syntax", syntax, formula], check=True,
                         capture_output=True, text=True).stdout.splitlines()
    head = dict(line.split(":", 1) for line in out[:5])
    rows = [tuple(map(int, line.split())) for line in out[5:]]
    return head, rows


@pytest.mark.parametrize("formula, syntax", [
    ("F a", "standard"),
    ("(!door U key) & F door", "standard"),
    ("G (a -> X b) & F c", "standard"),
    ("a U X[!] b", "spot"),
])
def test_the_dfa_is_the_tools(tool, formula, syntax):
    dfa = sabpi.ltlf_to_dfa(formula, syntax=syntax)
    head, rows = tool_table(tool, formula, syntax)
    assert dfa["atoms"] == head["aps"].split()
    assert dfa["states"] == int(head["states"])
    assert dfa["initial"] == int(head["initial"])
    assert dfa["accepting"] == [int(q) for q in head["accepting"].split()]
    assert dfa["trap"] == [int(q) for q in head["trap"].split()]
    t = dfa["transitions"]
    assert t.shape == (dfa["states"], 2 ** len(dfa["atoms"]))
    assert t.dtype == np.uint32
    assert sorted(rows) == sorted((q, l, int(t[q, l])) for q in range(t.shape[0])
                                  for l in range(t.shape[1]))


def test_f_a_is_two_states():
    dfa = sabpi.ltlf_to_dfa("F a")
    assert dfa["states"] == 2 and dfa["trap"] == []
    q0 = dfa["initial"]
    assert dfa["transitions"][q0, 1] in dfa["accepting"]  # letter 1: a holds


def test_errors_are_value_errors():
    with pytest.raises(ValueError, match="column"):
        sabpi.ltlf_to_dfa("F (a &")
    with pytest.raises(ValueError, match="not a syntax"):
        sabpi.ltlf_to_dfa("F a", syntax="mona")
    many = " & ".join(f"F p{i}" for i in range(25))
    with pytest.raises(ValueError, match="at most 24 atoms"):
        sabpi.ltlf_to_dfa(many)
