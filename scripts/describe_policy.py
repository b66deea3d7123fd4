#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Prints a policy file (docs/policy-json.md) as an outline: each branch as the waypoints it
drives through (one per control, position coordinates only), and at each observation the
outcome, its probability and the branch's value. Standard library only.

Usage: python3 scripts/describe_policy.py policy.json [--every N]
"""
import json
import sys


def fmt(x, dims):
    return "(" + ", ".join(f"{v:.1f}" for v in x[:dims]) + ")"


def main(path, every):
    policy = json.load(open(path))
    nodes = policy["nodes"]
    dims = 3 if len(policy["start"]) == 12 else 2
    print(f"value {policy['value']:.6f}, {len(nodes)} nodes, start {fmt(policy['start'], dims)}")

    def walk(i, depth):
        pad = "  " * depth
        seconds, waypoints, k = 0.0, [], 0
        while True:
            n = nodes[i]
            if n["action"] is None:
                end = "task done" if n["accepted"] >= 1 - 1e-12 else (
                    f"stop: task done with probability {n['accepted']:.3f} here")
                print(f"{pad}drive {seconds:.1f} s via {' '.join(waypoints) or '-'}; {end}")
                return
            seconds += n["action"]["duration"]
            kids = n["children"]
            if len(kids) == 1 and not nodes[kids[0]]["observed"]:
                k += 1
                if k % every == 0:
                    waypoints.append(fmt(nodes[kids[0]]["x"], dims))
                i = kids[0]
                continue
            waypoints.append(fmt(nodes[kids[0]]["x"], dims))
            print(f"{pad}drive {seconds:.1f} s via {' '.join(waypoints)}")
            for c in kids:
                child = nodes[c]
                seen = ", ".join(f"{o['region']}: {o['outcome']}" for o in child["observations"])
                print(f"{pad}- observe {seen} (p = {child['probability']:.3f}, "
                      f"branch value {child['value']:.3f})")
                walk(c, depth + 1)
            return

    walk(0, 0)


if __name__ == "__main__":
    every = int(sys.argv[sys.argv.index("--every") + 1]) if "--every" in sys.argv else 4
    main(sys.argv[1], every)
