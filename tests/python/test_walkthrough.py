"""docs/examples/walkthrough.py draws the README walkthrough's picture."""

import os
import subprocess
import sys

import platebif
from conftest import REPOSITORY, relative_error


def test_the_walkthrough_example_writes_its_png(tmp_path):
    out = tmp_path / "bifurcation.png"
    environment = dict(os.environ, MPLBACKEND="Agg")
    completed = subprocess.run([sys.executable, str(REPOSITORY / "docs" / "examples" / "walkthrough.py"), str(out)],
                               capture_output=True, text=True, env=environment, check=False, timeout=300)
    assert completed.returncode == 0, completed.stderr
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10000
    # 1000 x 700 pixels (figsize 10 x 7 at 100 dpi): the PNG header's width and height
    assert int.from_bytes(data[16:20], "big") == 1000 and int.from_bytes(data[20:24], "big") == 700


def test_the_walkthrough_scene_buckles_where_the_readme_says():
    # README: the pitchfork at p = 7.47449283606 (error estimate 1.3e-11); its independent check is
    # the direct route's critical load of the same scene at the same tolerance.
    diagram = platebif.trace(REPOSITORY / "scenes" / "paper_translation.ini", table="numpy")
    point = diagram.special_points[0]
    direct = platebif.modes(REPOSITORY / "scenes" / "paper_translation.ini")
    assert point.type == "pitchfork"
    assert relative_error(point.lambda_, direct.critical_load) <= 2 * 1e-8
