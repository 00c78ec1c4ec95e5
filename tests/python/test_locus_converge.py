"""platebif.locus and platebif.converge, and read() of their outputs."""

import json

import numpy as np

import platebif
from conftest import assert_tables_equal, relative_error, run_cli, shipped_scene

GREENHILL = 7.837347438943  # Timoshenko and Gere, Theory of Elastic Stability, sec. 2.10


def test_the_one_function_locus_is_the_closed_form():
    # docs/model.md 4: one function gives gamma_c^2 = -72 / (1 + 9 r) for r < -1/9.
    scene = {"scene.kind": "rotation", "motion.r": -2, "ritz.basis": "paper"}
    locus = platebif.locus(scene, vary="r", from_=-3, to=-0.5, table="numpy")
    table = locus.table
    assert len(table) >= 10 and locus.vary == "r"
    closed_form = -72.0 / (1.0 + 9.0 * table["r"])
    np.testing.assert_allclose(table["lambda"], closed_form, rtol=1e-10)
    assert locus.status["status"] == "completed"


def test_read_of_a_cli_locus_directory_equals_locus(tmp_path):
    scene = shipped_scene("internal_rotation.ini")
    code, _, messages = run_cli("locus", "--scene", scene, "--plate.model", "strip", "--vary", "r", "--from", "-3",
                                "--to", "-0.5", "--out", str(tmp_path / "cli"))
    assert code == 0, messages
    from_cli = platebif.read(tmp_path / "cli", table="numpy")
    in_process = platebif.locus(platebif.Scene.from_file(scene, {"plate.model": "strip"}), vary="r", from_=-3,
                                to=-0.5, table="numpy")
    assert isinstance(from_cli, platebif.Locus)
    assert_tables_equal(from_cli.table, in_process.table)


def test_converge_on_the_strip_reaches_greenhills_load(tmp_path):
    scene = {"scene.kind": "translation", "plate.model": "strip"}
    result = platebif.converge(scene)
    runs = result.runs
    assert list(runs["nx"]) == list(range(4, 25, 2))  # docs/commands/converge.md: nx = 4, 6, ..., 24
    reference = runs[runs["reference"]]
    assert len(reference) == 1
    assert relative_error(reference["critical_load"][0], GREENHILL) <= 1e-12
    # each other run's difference is its distance to the reference, relative (the reference's own is absent)
    others = runs[~runs["reference"]]
    np.testing.assert_allclose(others["critical_load_difference"],
                               np.abs(others["critical_load"] - reference["critical_load"][0])
                               / reference["critical_load"][0], rtol=1e-12, atol=1e-16)
    assert np.isnan(reference["critical_load_difference"][0])
    # the Legendre series is nested: the Ritz critical loads never increase (min-max principle)
    assert np.all(np.diff(runs["critical_load"]) <= 1e-14 * GREENHILL)
    code, report, _ = run_cli("converge", "--scene.kind", "translation", "--plate.model", "strip", "--json")
    assert code == 0
    (tmp_path / "converge.json").write_text(report)
    from_file = platebif.read(tmp_path / "converge.json")
    np.testing.assert_array_equal(from_file.runs["critical_load"], runs["critical_load"])
    assert json.loads(report)["status"] == result.status
