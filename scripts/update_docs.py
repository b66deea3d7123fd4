#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Keeps the command outputs quoted in README.md and docs/*.md true (scripts/update_docs.sh).

A quoted output sits between two marker comments, around one fenced block:

    <!-- output: build/bin/sabpi plan --env door-key --seed 1 --iterations 300 -q -->
    ```
    ...what the command prints...
    ```
    <!-- /output -->

`output` blocks are deterministic (fixed seeds and iteration budgets): --check reruns them and
fails, naming the document, its line and the command, if the output differs. Only the figures
that measure time are masked in the comparison (the `seconds` line of a report, `"seconds":`
in JSON, `elapsed`). `measured` blocks (`<!-- measured: COMMAND -->` ... `<!-- /measured -->`)
depend on the machine (a time limit): --update rewrites them and the line after their fence,
which says when and at which commit they were measured; --check leaves them alone.

Commands run with bash from the repository root; `build/bin/` at the start of a command (or
after `&&`, `|`, `;`) is the --bin directory. Usage:
    update_docs.py --update [--bin DIR] [--only measured|output] [FILE...]
    update_docs.py --check  [--bin DIR] [FILE...]
"""
import argparse
import datetime
import difflib
import os
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
OPEN = re.compile(r"^<!-- (output|measured): (.*) -->$")
MASKS = [
    (re.compile(r'("seconds":)[-+0-9.eE]+'), r"\1<time>"),
    (re.compile(r"^(seconds +)[0-9.eE+-]+", re.M), r"\1<time>"),
    (re.compile(r"(elapsed )[0-9.]+s"), r"\1<time>s"),
]


def docs(files):
    if files:
        return [pathlib.Path(f).resolve() for f in files]
    return [ROOT / "README.md"] + sorted((ROOT / "docs").glob("*.md"))


def run(command, bindir):
    cmd = re.sub(r"(^|&&\s*|\|\s*|;\s*)build/bin/", lambda m: m.group(1) + str(bindir) + "/",
                 command)
    p = subprocess.run(["bash", "-o", "pipefail", "-c", cmd], cwd=ROOT, capture_output=True,
                       text=True, timeout=600)
    if p.returncode != 0:
        raise RuntimeError(f"`{command}` exited with {p.returncode}:\n{p.stderr}")
    return p.stdout


def mask(text):
    for pattern, repl in MASKS:
        text = pattern.sub(repl, text)
    return text


def blocks(lines):
    """(kind, command, open index, fence-open index, fence-close index, close index)."""
    i = 0
    while i < len(lines):
        m = OPEN.match(lines[i])
        if not m:
            i += 1
            continue
        kind, command = m.group(1), m.group(2)
        j = i + 1
        if j >= len(lines) or not lines[j].startswith("```"):
            raise RuntimeError(f"line {i + 1}: <!-- {kind}: --> must be followed by a ``` fence")
        k = j + 1
        while k < len(lines) and lines[k] != "```":
            k += 1
        end = k + 1
        while end < len(lines) and lines[end] != f"<!-- /{kind} -->":
            if OPEN.match(lines[end]):
                raise RuntimeError(f"line {i + 1}: no <!-- /{kind} --> before the next block")
            end += 1
        if k >= len(lines) or end >= len(lines):
            raise RuntimeError(f"line {i + 1}: unclosed <!-- {kind}: --> block")
        yield kind, command, i, j, k, end
        i = end + 1


def commit():
    p = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                       capture_output=True, text=True)
    return p.stdout.strip() or "unknown"


def main():
    ap = argparse.ArgumentParser()
    mode = ap.add_mutually_exclusive_group(required=True)
    mode.add_argument("--update", action="store_true")
    mode.add_argument("--check", action="store_true")
    ap.add_argument("--bin", default=str(ROOT / "build" / "bin"))
    ap.add_argument("--only", choices=["output", "measured"])
    ap.add_argument("files", nargs="*")
    a = ap.parse_args()
    bindir = pathlib.Path(a.bin).resolve()
    if not (bindir / "sabpi").exists():
        print(f"no sabpi binary in {bindir}: build the `sabpi` target (or pass --bin)",
              file=sys.stderr)
        return 1
    failures, checked, skipped, updated = [], 0, 0, 0
    stamp = (f"(measured {datetime.date.today().isoformat()} at commit {commit()}, load average "
             f"{os.getloadavg()[0]:.1f} on {os.cpu_count()} cores)")
    for path in docs(a.files):
        text = path.read_text()
        lines = text.split("\n")
        rel = path.relative_to(ROOT)
        edits = []
        for kind, command, i, j, k, end in blocks(lines):
            if a.check and kind == "measured":
                skipped += 1
                continue
            if a.only and kind != a.only:
                continue
            try:
                out = run(command, bindir)
            except RuntimeError as e:
                failures.append(f"{rel}:{i + 1}: {e}")
                continue
            new = out.rstrip("\n").split("\n")
            if a.check:
                checked += 1
                old = "\n".join(lines[j + 1:k])
                if mask(old) != mask("\n".join(new)):
                    diff = "\n".join(difflib.unified_diff(
                        old.split("\n"), new, f"{rel} (quoted)", f"`{command}` (now)",
                        lineterm=""))
                    failures.append(f"{rel}:{i + 1}: the output of `{command}` differs:\n{diff}")
            else:
                tail = [stamp] if kind == "measured" else []
                edits.append((j + 1, end, new, tail))
        for start, end, new, tail in reversed(edits):
            # Keep the closing fence; the measured stamp is the line after it.
            lines[start:end] = new + ["```"] + tail
            updated += 1
        if edits:
            path.write_text("\n".join(lines))
    for f in failures:
        print(f, file=sys.stderr)
    if a.check:
        print(f"{checked} quoted outputs rerun, {len(failures)} differ; {skipped} measured "
              "blocks (time-based) not compared")
        if failures:
            print("to refresh the docs: bash scripts/update_docs.sh", file=sys.stderr)
    else:
        print(f"{updated} quoted outputs rewritten")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
