# SPDX-License-Identifier: MIT
"""examples/python/rock_sample.py runs, reports the value beside its Monte-Carlo check and
writes a PNG that decodes."""
import os
import pathlib
import subprocess
import sys

import matplotlib.image

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_the_rock_sample_example(tmp_path):
    png = tmp_path / "rock.png"
    out = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "python" / "rock_sample.py"),
         "--iterations", "40", "--runs", "2000", "--png", str(png)],
        check=True, capture_output=True, text=True, env=os.environ).stdout
    lines = dict(line.split(None, 1) for line in out.splitlines())
    value = float(lines["value"].split()[0])
    mc, _, stderr = lines["monte"].split()[1:4]
    assert 0 < value <= 1
    assert abs(float(mc) - value) < 4 * float(stderr) + 1e-9
    assert "0 mismatches" in lines["monte"]
    image = matplotlib.image.imread(png)
    assert image.shape[0] > 100 and image.shape[1] > 100
