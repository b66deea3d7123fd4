# SPDX-License-Identifier: MIT
"""Shared fixtures of the Python tests: run by CTest (python/CMakeLists.txt) with PYTHONPATH
set to the built module and SABPI_TOOL to the built `sabpi` tool."""
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def tool():
    path = os.environ.get("SABPI_TOOL")
    if not path:
        pytest.fail("SABPI_TOOL is not set: run the tests through ctest (python.pytest)")
    return path


@pytest.fixture(scope="session")
def problems_dir():
    return ROOT / "examples" / "problems"
