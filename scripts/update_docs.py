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

`usage-table` blocks (`<!-- usage-table -->` ... `<!-- /usage-table -->`) hold a Markdown table of
tool runs that fail, one per row: | `sabpi ARGS` | status | `first line of stderr` | ... The command
is the first cell's code span, or a `<!-- run: COMMAND -->` comment in that cell where the cell
describes the input in words; it runs in a scratch directory with `sabpi` the built tool and `$C`
the bench CSV corpus (tests/fuzz/corpus/bench_csv). --check compares the status and the third
cell's first code span, where `...` stands for any text (a path left out); the rest of a cell is
commentary. --update rewrites the rows that differ.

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
import tempfile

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


TABLE_OPEN, TABLE_CLOSE = "<!-- usage-table -->", "<!-- /usage-table -->"
RUN = re.compile(r"<!-- run: (.*?) -->")
CODE = re.compile(r"`([^`]*)`")
CELL = re.compile(r"(?<!\\)\|")


def cells(row):
    """The cells of a Markdown table row (`\\|` inside a cell is not a separator)."""
    parts = CELL.split(row.strip())
    return [p.strip() for p in parts[1:-1]]


def usage_run(command, bindir):
    """(status, first stderr line) of a usage-table command, run in a scratch directory."""
    corpus = ROOT / "tests" / "fuzz" / "corpus" / "bench_csv"
    prelude = f'sabpi() {{ "{bindir}/sabpi" "$@"; }}; C="{corpus}"; '
    with tempfile.TemporaryDirectory() as scratch:
        p = subprocess.run(["bash", "-c", prelude + command], cwd=scratch, capture_output=True,
                           text=True, timeout=600)
    first = next((line for line in p.stderr.split("\n") if line.strip()), "")
    return p.returncode, first


def usage_matches(expected, actual):
    """Whether `actual` is `expected`, where `...` in expected stands for any text."""
    pattern = ".*".join(re.escape(part) for part in expected.split("..."))
    return re.fullmatch(pattern, actual) is not None


def usage_rows(lines, rel, bindir, update, failures):
    """Checks (or rewrites) every usage-table row; returns the rows checked and rewritten."""
    checked, rewritten, i = 0, 0, 0
    while i < len(lines):
        if lines[i] != TABLE_OPEN:
            i += 1
            continue
        j = i + 3  # after the header and its separator
        while j < len(lines) and lines[j] != TABLE_CLOSE:
            row = lines[j]
            where = f"{rel}:{j + 1}"
            c = cells(row)
            run_comment = RUN.search(c[0]) if c else None
            spans = CODE.findall(c[0]) if c else []
            command = run_comment.group(1) if run_comment else (spans[0] if spans else "")
            expected = CODE.findall(c[2]) if len(c) >= 3 else []
            if not (run_comment or command.startswith("sabpi ")) or not expected:
                failures.append(f"{where}: a usage-table row needs | `sabpi ...` (or <!-- run: -->) "
                                "| status | `stderr` |")
                j += 1
                continue
            status, first = usage_run(command, bindir)
            want = expected[0].replace("\\|", "|")
            ok = c[1] == str(status) and usage_matches(want, first)
            checked += 1
            if not ok and update:
                c[1] = str(status)
                c[2] = c[2].replace(f"`{expected[0]}`", "`" + first.replace("|", "\\|") + "`", 1)
                lines[j] = "| " + " | ".join(c) + " |"
                rewritten += 1
            elif not ok:
                failures.append(f"{where}: `{command}` now gives status {status} and "
                                f"`{first}`; the table says {c[1]} and `{want}`")
            j += 1
        if j >= len(lines):
            raise RuntimeError(f"{rel}:{i + 1}: unclosed {TABLE_OPEN}")
        i = j + 1
    return checked, rewritten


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
        rewritten = 0
        if not a.only or a.only == "output":
            rows, rewritten = usage_rows(lines, rel, bindir, a.update, failures)
            checked += rows
            updated += rewritten
        for start, end, new, tail in reversed(edits):
            # Keep the closing fence; the measured stamp is the line after it.
            lines[start:end] = new + ["```"] + tail
            updated += 1
        if edits or rewritten:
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
