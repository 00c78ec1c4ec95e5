"""platebif.modes against closed forms of docs/model.md 4 and published values."""

import os
import subprocess
import sys

import numpy as np

import platebif
from conftest import REPOSITORY, assert_tables_equal, relative_error, run_cli

# The clamped-free beam's first root of cos b cosh b = -1 (Blevins, Formulas for Natural
# Frequency and Mode Shape, table 8-1): the strip at rest has varpi_1^2 = b^4.
BEAM_ROOT = 1.875104068711961
# Greenhill's heavy column buckling under its own weight, (q l^3 / EI)_cr = 7.837 (Timoshenko and
# Gere, Theory of Elastic Stability, sec. 2.10), to 13 digits from the Bessel-function root.
GREENHILL = 7.837347438943
# The five-corner-graded-bases reference of the cantilever square plate's first critical load
# in translation (docs/graded_basis.md).
SQUARE_PLATE_PC = 7.62158561908


def test_strip_at_rest_has_the_clamped_free_beam_frequency():
    result = platebif.modes({"scene.kind": "rest", "plate.model": "strip"})
    assert isinstance(result.varpi2, np.ndarray)
    # The default tolerance 1e-8 bounds the estimated error; the estimate holds within a factor 2.
    assert result.frequencies["certified"][0]
    assert result.frequencies["error_estimate"][0] <= 1e-8
    assert relative_error(result.varpi2[0], BEAM_ROOT**4) <= 2e-8
    assert relative_error(result.varpi[0], BEAM_ROOT**2) <= 1e-8
    assert len(result.critical_loads) == 0 and result.critical_load is None
    assert result.critical_loads_note


def test_strip_in_translation_buckles_at_greenhills_load():
    result = platebif.modes({"scene.kind": "translation", "plate.model": "strip"}, tol=1e-12)
    # 1e-12 asked for; the estimate (about 3e-13) holds within a factor 2.
    assert relative_error(result.critical_load, GREENHILL) <= 2e-12
    assert result.critical_loads["symmetry"][0] == "symmetric"
    assert result.one_mode_critical_load == 8


def test_the_one_function_paper_basis_gives_the_closed_form_eight():
    # docs/model.md 4: one function gives p_c = 8 exactly in translation.
    result = platebif.modes({"scene.kind": "translation", "ritz.basis": "paper"}, count=1)
    assert len(result.critical_loads) == 1
    # One assumed function has nothing to refine: not certified, so the number is only under
    # uncertified_value, never in lambda (the text prints "not certified" in its place).
    assert not result.critical_loads["certified"][0] and result.critical_load is None
    assert np.isnan(result.lambda_[0]) and np.isnan(result.critical_loads["error_estimate"][0])
    assert relative_error(result.critical_loads["uncertified_value"][0], 8.0) <= 1e-13
    assert "not certified" in repr(result)
    assert result.accuracy["status"] == "explicit"


def test_physical_plate_gives_the_critical_acceleration():
    # A_c = p_c D / (rho h a^3) (docs/model.md 3) of the paper's panel as a strip.
    scene = platebif.Scene.from_file(os.path.join(REPOSITORY, "scenes", "paper_translation.ini"),
                                     {"plate.model": "strip"})
    result = platebif.modes(scene)
    rigidity = 7e10 * 0.005**3 / (12 * (1 - 0.3**2))
    expected = GREENHILL * rigidity / (2700 * 0.005 * 1.0**3)
    assert relative_error(result.physical[0], expected) <= 1e-8
    # the scene's load A = 200 m/s^2 is p = 200 rho h a^3 / D
    assert relative_error(result.scene["load"], 200 * 2700 * 0.005 / rigidity) <= 1e-14


def test_repr_shows_the_digits_the_estimate_supports():
    result = platebif.modes({"scene.kind": "translation", "plate.model": "strip"}, tol=1e-12)
    text = repr(result)
    estimate = result.critical_loads["error_estimate"][0]
    digits = max(3, min(15, int(np.ceil(-np.log10(estimate))) + 1))
    assert f"{result.critical_load:.{digits}g}" in text
    assert f"{GREENHILL:.10g}" == f"{result.critical_load:.10g}"
    assert "critical loads (p)" in text and "frequencies" in text


def test_scene_keywords_and_mapping_are_the_same_scene():
    by_keyword = platebif.Scene(scene_kind="translation", plate_model="strip")
    by_mapping = platebif.Scene({"scene.kind": "translation", "plate.model": "strip"})
    assert by_keyword == by_mapping
    assert platebif.modes(by_keyword).critical_load == platebif.modes(by_mapping).critical_load


def test_the_acceptance_line_prints_the_square_plates_critical_load():
    environment = dict(os.environ)
    command = "import platebif; print(platebif.modes({'scene.kind': 'translation', 'plate.c': 1}))"
    completed = subprocess.run([sys.executable, "-c", command], capture_output=True, text=True, env=environment,
                               check=False, timeout=300)
    assert completed.returncode == 0, completed.stderr
    lines = [line for line in completed.stdout.splitlines() if line.strip().startswith("1 ")]
    critical = float(lines[0].split()[1])
    # printed with the digits of its estimate (about 1e-11): within 2e-11 of the reference
    assert relative_error(critical, SQUARE_PLATE_PC) <= 2e-11
    assert "ModesResult: translation, c = 1" in completed.stdout


def test_modes_json_file_reads_into_the_same_result(tmp_path):
    code, report, _ = run_cli("modes", "--scene.kind", "translation", "--plate.model", "strip", "--json")
    assert code == 0
    path = tmp_path / "modes.json"
    path.write_text(report)
    from_file = platebif.read(path)
    direct = platebif.modes({"scene.kind": "translation", "plate.model": "strip"})
    assert isinstance(from_file, platebif.ModesResult)
    assert_tables_equal(from_file.critical_loads, direct.critical_loads)
    assert_tables_equal(from_file.frequencies, direct.frequencies)
