# SPDX-License-Identifier: MIT
"""`cmake --install` puts the module where this interpreter finds it under the prefix."""
import os
import subprocess
import sys

import pytest


def test_the_installed_module_imports(tmp_path):
    build, rel = os.environ.get("SABPI_BUILD_DIR"), os.environ.get("SABPI_PYTHON_INSTALL_DIR")
    if not build or not rel:
        pytest.fail("SABPI_BUILD_DIR and SABPI_PYTHON_INSTALL_DIR are set by ctest (python.install)")
    prefix = tmp_path / "prefix"
    subprocess.run([os.environ.get("SABPI_CMAKE", "cmake"), "--install", build, "--prefix",
                    str(prefix)], check=True, capture_output=True)
    env = dict(os.environ, PYTHONPATH=str(prefix / rel))
    where = subprocess.run([sys.executable, "-c", "import sabpi; print(sabpi.__file__)"],
                           check=True, capture_output=True, text=True, env=env).stdout.strip()
    assert where.startswith(str(prefix / rel))
    if sys.executable == "/usr/bin/python3":  # Debian's: the default prefix is on its path
        assert os.path.join("/usr/local", rel) in sys.path
