"""Shared set-up of the platebif module's tests: the repository, the executable, a CLI runner.

CTest runs them with PYTHONPATH=build/python and PLATEBIF_EXECUTABLE=build/platebif
(python/CMakeLists.txt); by hand: PYTHONPATH=build/python python3 -m pytest tests/python.
"""

import os
import pathlib
import subprocess

import pytest

REPOSITORY = pathlib.Path(__file__).resolve().parents[2]
EXECUTABLE = os.environ.get("PLATEBIF_EXECUTABLE", str(REPOSITORY / "build" / "platebif"))


def shipped_scene(name):
    return str(REPOSITORY / "scenes" / name)


def run_cli(*arguments):
    """build/platebif ARGUMENTS: (exit code, stdout, stderr)."""
    completed = subprocess.run([EXECUTABLE, *arguments], capture_output=True, text=True, check=False)
    return completed.returncode, completed.stdout, completed.stderr


def relative_error(value, reference):
    return abs(value - reference) / abs(reference)


@pytest.fixture
def strip_translation():
    """Greenhill's heavy column: the paper's panel as a strip in translation (docs/model.md 4)."""
    return {"scene.kind": "translation", "plate.model": "strip"}


def assert_tables_equal(left, right):
    """Two structured arrays with the same fields and the same values to the last bit (NaN equal to NaN)."""
    import numpy as np
    assert left.dtype == right.dtype
    for field in left.dtype.names:
        if left.dtype[field].kind == "f":
            np.testing.assert_array_equal(left[field], right[field], err_msg=field)  # NaNs compare equal here
        else:
            assert list(left[field]) == list(right[field]), field
