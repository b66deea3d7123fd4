#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Prints an excerpt of a policy file (docs/policy-json.md), re-indented for reading: the header
and five nodes: the root, the first node whose action branches, its first two outcomes, and
the first stop below the last of them whose mass is all accepted. Numbers keep the file's own
text (17 significant digits). Usage: policy_excerpt.py POLICY.json"""
import json
import sys


class Raw(str):
    """A number as the file wrote it."""


def text(v):
    if isinstance(v, Raw):
        return str(v)
    if isinstance(v, bool):
        return "true" if v else "false"
    if v is None:
        return "null"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, list):
        return "[" + ", ".join(text(x) for x in v) + "]"
    return "{" + ", ".join(f"{json.dumps(k)}: {text(x)}" for k, x in v.items()) + "}"


def node_lines(n):
    groups = [["id", "value", "probability", "accepted", "trapped"],
              ["memory", "observed", "outcome", "observations"], ["belief"], ["x"], ["action"],
              ["children"]]
    return ["      " + ", ".join(f'"{k}": {text(n[k])}' for k in g) for g in groups]


def main():
    with open(sys.argv[1]) as f:
        p = json.load(f, parse_float=Raw, parse_int=int)
    nodes = p["nodes"]
    branch = next((n for n in nodes if len(n["children"]) > 1), None)
    chosen = [nodes[0]]
    if branch is not None:
        kids = [nodes[c] for c in branch["children"][:2]]
        chosen += [branch] + kids
        # The first stop with all its mass accepted below the last outcome shown.
        frontier = [kids[-1]["id"]]
        while frontier:
            n = nodes[frontier.pop(0)]
            if n["action"] is None and float(n["accepted"]) == 1:
                chosen.append(n)
                break
            frontier += n["children"]
    print("{")
    for k in ["format", "version", "value", "dt", "start"]:
        print(f'  "{k}": {text(p[k])},')
    env = p["environment"]
    print('  "environment": {')
    print(f'    "states": {text(env["states"])},')
    print(f'    "prior": {text(env["prior"])}')
    print("  },")
    print('  "observation_regions": [')
    regions = p["observation_regions"]
    for i, r in enumerate(regions):
        print("    " + text(r) + ("," if i + 1 < len(regions) else ""))
    print("  ],")
    print('  "nodes": [')
    for i, n in enumerate(chosen):
        print("    {")
        lines = node_lines(n)
        print(",\n".join(lines))
        print("    }" + ("," if i + 1 < len(chosen) else ""))
    print("  ]")
    print("}")


if __name__ == "__main__":
    main()
