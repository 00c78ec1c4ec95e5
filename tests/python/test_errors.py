"""Bad input, numerical failure: the CLI's own messages as Python exceptions."""

import pytest

import platebif
from conftest import run_cli, shipped_scene


@pytest.mark.parametrize("options", [
    {"plate.nu": 0.7},                       # out of range
    {"plate.nu": "abc"},                     # not a number
    {"plate.nuu": 0.3},                      # unknown option, with its suggestion
    {"plate.a": 1.0, "plate.b": 0.5},        # a partial physical plate
    {"scene.kind": "rest", "motion.p": 2},   # a motion option at rest
])
def test_a_bad_option_raises_the_clis_message(options):
    arguments = []
    for name, value in options.items():
        arguments += [f"--{name}", str(value)]
    code, _, cli_message = run_cli("modes", *arguments)
    assert code == 2
    # the command on a mapping: exactly the CLI's stderr
    with pytest.raises(platebif.UsageError) as raised:
        platebif.modes(options)
    assert str(raised.value) == cli_message.strip()
    assert raised.value.exit_code == 2
    # the Scene: the same message, after the CLI's "platebif modes: "
    with pytest.raises(platebif.UsageError) as raised:
        platebif.Scene(options)
    assert "platebif modes: " + str(raised.value) == cli_message.strip()
    assert isinstance(raised.value, ValueError)


def test_a_bad_value_in_a_scene_file_names_the_file_and_line(tmp_path):
    scene = tmp_path / "bad.ini"
    scene.write_text("[scene]\nkind = translation\n[plate]\nnu = 0.9\n")
    code, _, cli_message = run_cli("modes", "--scene", str(scene))
    assert code == 2 and f"scene file {scene}, line 4" in cli_message
    with pytest.raises(platebif.UsageError) as raised:
        platebif.Scene.from_file(scene)
    assert "platebif modes: " + str(raised.value) == cli_message.strip()


def test_the_command_line_wins_over_the_file_as_in_the_cli(tmp_path):
    scene = tmp_path / "nu.ini"
    scene.write_text("[scene]\nkind = translation\n[plate]\nmodel = strip\nnu = 0.9\n")
    # the mapping's nu replaces the file's bad one, as --plate.nu does on the command line
    result = platebif.modes(platebif.Scene.from_file(scene, {"plate.nu": 0.3}))
    assert abs(result.critical_load - 7.837347438943) <= 1e-8 * 7.84


def test_a_failure_without_a_result_raises_numerical_error():
    # An external hub (r > 0) stiffens every mode (docs/model.md 6): no critical load to follow.
    code, _, cli_message = run_cli("locus", "--scene", shipped_scene("external_rotation.ini"), "--vary", "r",
                                   "--from", "0.2", "--to", "1", "--out", "/nonexistent-never-written")
    assert code == 3
    with pytest.raises(platebif.NumericalError) as raised:
        platebif.locus(shipped_scene("external_rotation.ini"), vary="r", from_=0.2, to=1)
    assert str(raised.value) == cli_message.strip()
    assert raised.value.exit_code == 3 and isinstance(raised.value, RuntimeError)


def test_trace_into_a_directory_it_did_not_write_is_refused_with_the_clis_message(tmp_path):
    (tmp_path / "thesis").mkdir()
    (tmp_path / "thesis" / "notes.txt").write_text("mine")
    scene = {"scene.kind": "translation", "plate.model": "strip"}
    with pytest.raises(platebif.UsageError) as raised:
        platebif.trace(scene, out=tmp_path / "thesis", force=True)
    code, _, cli_message = run_cli("trace", "--scene.kind", "translation", "--plate.model", "strip", "--quiet",
                                   "--out", str(tmp_path / "thesis"), "--force")
    assert code == 2
    assert str(raised.value) == cli_message.strip()
    assert (tmp_path / "thesis" / "notes.txt").read_text() == "mine"


def test_an_output_that_cannot_be_written_raises_command_error():
    # exit code 1, the environment (docs/exit_codes.md): /proc takes no new directories
    with pytest.raises(platebif.CommandError) as raised:
        platebif.trace({"scene.kind": "translation", "plate.model": "strip"}, out="/proc/platebif-never-written")
    assert raised.value.exit_code == 1 and isinstance(raised.value, RuntimeError)
    assert str(raised.value).startswith("platebif trace: cannot create /proc/.platebif-never-written.partial-")
