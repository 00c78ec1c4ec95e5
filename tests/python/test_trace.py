"""platebif.trace and platebif.read of trace directories."""

import numpy as np
import pytest

import platebif
from conftest import assert_tables_equal, relative_error, run_cli, shipped_scene

GREENHILL = 7.837347438943  # Timoshenko and Gere, Theory of Elastic Stability, sec. 2.10
STRIP = {"scene.kind": "translation", "plate.model": "strip"}


def test_the_located_pitchfork_is_the_direct_critical_load():
    diagram = platebif.trace(STRIP, table="numpy")
    assert list(diagram.branches) == ["primary", "bif1+", "bif1-"]
    pitchforks = [point for point in diagram.special_points if point["type"] == "pitchfork"]
    assert len(pitchforks) == 1
    point = pitchforks[0]
    assert point.branch == "primary" and point.criticality == "supercritical"
    direct = platebif.modes(STRIP)
    # The locator's bracket holds the direct solve's critical load of the same discretization
    # to its precision; both are Greenhill's load within the discretization's estimate.
    assert relative_error(point.lambda_, direct.critical_load) <= point.precision + 1e-14
    assert point.error_estimate is not None and point.error_estimate <= 1e-8
    assert relative_error(point.lambda_, GREENHILL) <= 2 * point.error_estimate + point.precision


def test_an_uncertified_critical_load_carries_its_digits_only_under_uncertified_value():
    # ritz.nx = 6 has no three smaller strip runs to estimate from: the pitchfork's load is located
    # (its precision) but carries no discretization error bar, so, as in modes --json, lambda and
    # physical are None and the located number is under uncertified_value, still near Greenhill's
    # load (a 6-function Legendre strip: within 1e-3).
    diagram = platebif.trace({**STRIP, "ritz.nx": 6}, table="numpy")
    point = diagram.special_points[0]
    assert point.type == "pitchfork"
    assert point.lambda_ is None and point.physical is None and point.error_estimate is None
    assert "too small" in point.error_reason
    assert relative_error(point.uncertified_value, GREENHILL) <= 1e-3
    assert "not certified" in repr(point)


def test_branches_are_tables_with_the_documented_columns():
    diagram = platebif.trace(STRIP, table="numpy")
    primary = diagram.branches["primary"]
    assert isinstance(primary, np.ndarray)
    for column in ("point", "lambda", "physical", "tip", "stable", "varpi_1", "type"):
        assert column in primary.dtype.names
    # The straight plate: W = 0 on the primary branch, stable below the pitchfork and unstable above.
    assert np.all(primary["tip"] == 0)
    critical = diagram.special_points[0].lambda_
    regular = primary[primary["type"] == 0]
    assert np.all(regular["stable"][regular["lambda"] < critical] == 1)
    assert np.all(regular["stable"][regular["lambda"] > critical] == 0)
    # The buckled halves are mirror images: W and -W at the same loads.
    np.testing.assert_array_equal(diagram.branches["bif1+"]["tip"], -diagram.branches["bif1-"]["tip"])


def test_read_of_a_cli_trace_directory_equals_trace(tmp_path):
    code, _, messages = run_cli("trace", "--scene.kind", "translation", "--plate.model", "strip", "--quiet",
                                "--out", str(tmp_path / "cli"))
    assert code == 0, messages
    from_cli = platebif.read(tmp_path / "cli", table="numpy")
    in_process = platebif.trace(STRIP, out=tmp_path / "module", table="numpy")
    assert list(from_cli.branches) == list(in_process.branches)
    for label, table in from_cli.branches.items():
        # the same arithmetic in the same build: the same numbers to the last bit
        assert_tables_equal(table, in_process.branches[label])
    for from_file, direct in zip(from_cli.special_points, in_process.special_points):
        assert from_file.lambda_ == direct.lambda_ and from_file.type == direct.type
    assert from_cli.accuracy["critical_loads"] == in_process.accuracy["critical_loads"]


def test_pandas_frames_hold_the_same_columns_as_arrays():
    pandas = pytest.importorskip("pandas")
    diagram = platebif.trace(STRIP, table="pandas")
    arrays = platebif.trace(STRIP, table="numpy")
    for label, frame in diagram.branches.items():
        assert isinstance(frame, pandas.DataFrame)
        assert list(frame.columns) == list(arrays.branches[label].dtype.names)
        np.testing.assert_array_equal(frame["lambda"].to_numpy(), arrays.branches[label]["lambda"])


def test_a_physical_scene_gives_the_critical_acceleration(tmp_path):
    scene = platebif.Scene.from_file(shipped_scene("paper_translation.ini"), {"plate.model": "strip"})
    diagram = platebif.trace(scene, table="numpy")
    point = diagram.special_points[0]
    rigidity = 7e10 * 0.005**3 / (12 * (1 - 0.3**2))
    # A = p D / (rho h a^3), docs/model.md 3
    assert relative_error(point.physical, point.lambda_ * rigidity / (2700 * 0.005)) <= 1e-14
    assert relative_error(point.physical, GREENHILL * rigidity / (2700 * 0.005)) <= 1e-8
    assert diagram.physical_parameter == "A" and diagram.physical_parameter_unit == "m/s^2"


def test_trace_and_locus_report_on_their_own_streams_not_the_processs(capfd):
    # The commands' reports go to the module (CommandIo::out), never to Python's stdout.
    platebif.trace(STRIP, table="numpy")
    platebif.locus({"scene.kind": "rotation", "motion.r": -2, "ritz.basis": "paper"}, vary="r", from_=-3, to=-0.5,
                   table="numpy")
    captured = capfd.readouterr()
    assert captured.out == "" and captured.err == ""


def test_read_refuses_a_branch_file_outside_the_grammar(tmp_path):
    import json
    import shutil
    diagram_dir = tmp_path / "diagram"
    platebif.trace(STRIP, out=diagram_dir, table="numpy")
    hostile = tmp_path / "hostile"
    shutil.copytree(diagram_dir, hostile)
    summary = json.loads((hostile / "summary.json").read_text())
    summary["branches"][0]["file"] = "../diagram/summary.json"
    (hostile / "summary.json").write_text(json.dumps(summary))
    with pytest.raises(ValueError, match="is not branch_<id>_<name>.csv"):
        platebif.read(hostile)


def test_the_reader_takes_the_branch_label_set_of_the_writer():
    """python/platebif/_results.py restates continuation/branch_file_name.h's two constants: they must agree."""
    import re
    from conftest import REPOSITORY
    from platebif import _results
    header = (REPOSITORY / "continuation" / "branch_file_name.h").read_text()
    punctuation = re.search(r'kBranchLabelPunctuation\[\] = "([^"]*)";', header).group(1)
    length = int(re.search(r"kMaxBranchLabelLength = (\d+);", header).group(1))
    assert _results.BRANCH_LABEL_PUNCTUATION == punctuation
    assert _results.MAX_BRANCH_LABEL_LENGTH == length
