# SPDX-License-Identifier: BSD-3-Clause
"""Shared fixtures: the bundled data and the C++ reference program.

ctest sets TRAVKIT_DATA_DIR and TRAVKIT_PY_REFERENCE (python/CMakeLists.txt);
run by hand, the data defaults to the repository's tests/data and the
reference to build/release/python/travkit_py_reference."""
import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def data_dir():
    return pathlib.Path(os.environ.get("TRAVKIT_DATA_DIR", REPO / "tests" / "data"))


@pytest.fixture(scope="session")
def reference():
    """Runs the C++ reference: returns its stdout lines, split into words."""
    program = pathlib.Path(os.environ.get("TRAVKIT_PY_REFERENCE",
                                          REPO / "build" / "release" / "python" / "travkit_py_reference"))
    if not program.exists():
        pytest.fail(f"the C++ reference {program} is not built (set TRAVKIT_PY_REFERENCE)")

    def run(*args):
        done = subprocess.run([str(program), *map(str, args)], check=True, capture_output=True, text=True)
        return [line.split() for line in done.stdout.splitlines()]

    return run


def hex_floats(words):
    """C's %a output back into Python floats, exactly."""
    return [float.fromhex(w) if w not in ("inf", "-inf", "nan", "-nan") else float(w.lstrip("-") if "nan" in w
                                                                                     else w) for w in words]
