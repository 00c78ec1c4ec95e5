"""platebif from Python: the commands of the platebif engine run in this process (docs/python.md).

    import platebif
    result = platebif.modes({'scene.kind': 'translation', 'plate.c': 1})
    diagram = platebif.trace('scenes/paper_translation.ini')
    diagram = platebif.read('runs/walkthrough')          # a directory the CLI wrote

Every function takes a scene as a Scene, a mapping of section.key options (the names of scene
files), or the path of a scene file. Errors: UsageError (bad input, the CLI's message),
NumericalError, CommandError; Ctrl-C stops a run at its next safe point and raises
KeyboardInterrupt. The GIL is released while a command runs.
"""

import json
import os
import shutil
import tempfile
import warnings

try:
    import numpy  # noqa: F401  (the results' arrays)
except ImportError as error:
    raise ImportError("platebif needs NumPy: run Debian's /usr/bin/python3 with python3-numpy installed "
                      "(scripts/install_deps.sh), or, for another Python 3.11, put /usr/lib/python3/dist-packages "
                      "on PYTHONPATH after build/python (docs/python.md, Set-up)") from error

from . import _platebif
from ._errors import CommandError, Error, NumericalError, PlatebifWarning, UsageError
from ._results import Convergence, Diagram, Locus, ModesResult, Record, SpecialPoint, read, read_csv
from ._scene import Scene, as_scene

__all__ = ["Scene", "modes", "trace", "locus", "converge", "read", "run", "ModesResult", "Diagram", "Locus",
           "Convergence", "SpecialPoint", "Record", "Error", "UsageError", "NumericalError", "CommandError",
           "PlatebifWarning", "read_csv"]

# docs/exit_codes.md
_EXIT_SUCCESS, _EXIT_FAILURE, _EXIT_BAD_INPUT, _EXIT_NUMERICAL, _EXIT_INTERRUPTED = 0, 1, 2, 3, 130


def run(arguments):
    """Runs one platebif command in this process, as `platebif ARGUMENTS...` would, and returns
    (exit_code, report, messages): its stdout and stderr as text. Raises KeyboardInterrupt when
    SIGINT stopped it (exit code 130), and nothing else: the exit code is the caller's to read."""
    code, report, messages = _platebif.run([os.fspath(argument) for argument in arguments])
    if code == _EXIT_INTERRUPTED:
        raise KeyboardInterrupt(messages.strip())
    return code, report, messages


def _checked(arguments, partial_ok=False):
    """run(), with a failing exit code raised as the matching exception and warning lines warned."""
    code, report, messages = run(arguments)
    text = messages.strip()
    if code == _EXIT_BAD_INPUT:
        raise UsageError(text, code, messages)
    if code == _EXIT_NUMERICAL and not (partial_ok and report.strip()):
        raise NumericalError(text, code, messages)
    if code not in (_EXIT_SUCCESS, _EXIT_NUMERICAL):
        raise CommandError(text, code, messages)
    for line in messages.splitlines():
        if "warning:" in line or (code == _EXIT_NUMERICAL and line.strip()):
            warnings.warn(line.strip(), PlatebifWarning, stacklevel=3)
    return report, messages


def _scene_arguments(command, scene, options):
    scene = as_scene(scene)
    if options:
        scene = scene.replace(options, check=False)
    return [command] + scene.arguments(command)


def _tolerance(tol):
    return [] if tol is None else ["--tol", repr(float(tol))]


def modes(scene=None, tol=None, count=None):
    """`platebif modes --json`: the frequencies of the straight plate at the scene's load and its critical
    loads, with their error estimates, as a ModesResult. `tol` is `--tol` (default: the scene's ritz sizes,
    else 1e-8), `count` is `modes.count`."""
    arguments = _scene_arguments("modes", scene, None if count is None else {"modes.count": int(count)})
    report, messages = _checked(arguments + _tolerance(tol) + ["--json"])
    return ModesResult(json.loads(report), messages)


def _into_directory(command, arguments, out, force, table):
    """Runs a command that writes an output directory, into `out` or a temporary one, and reads it back."""
    temporary = None
    if out is None:
        temporary = tempfile.mkdtemp(prefix=f"platebif-{command}-")
        directory, force = temporary, True  # an empty directory: --force may use it
    else:
        directory = os.fspath(out)
    try:
        _checked(arguments + ["--out", directory] + (["--force"] if force else []))
        return read(directory, table)
    finally:
        if temporary is not None:
            shutil.rmtree(temporary, ignore_errors=True)


def trace(scene=None, out=None, *, tol=None, force=False, options=None, table="auto"):
    """`platebif trace`: continuation of the equilibria, read back as a Diagram. Writes into `out` (a new
    directory, or with `force` one platebif wrote) or, without `out`, a temporary directory that is removed
    after reading. `options` are further section.key options over the scene (e.g.
    {'continuation.to': 20}); `tol` is `--tol`; `table`: 'auto', 'numpy' or 'pandas' (read())."""
    arguments = _scene_arguments("trace", scene, options) + _tolerance(tol) + ["--quiet"]
    return _into_directory("trace", arguments, out, force, table)


def locus(scene=None, vary="r", from_=None, to=None, out=None, *, mode=None, tol=None, ds_max=None, force=False,
          table="auto"):
    """`platebif locus --vary VARY --from FROM --to TO`: the k-th critical load (`mode`, locus.mode) against r,
    c or nu, read back as a Locus; `tol` and `ds_max` are locus.tol and locus.ds_max. `out` as for trace()."""
    if from_ is None or to is None:
        raise UsageError("locus() needs from_ and to: the range of the varied parameter")
    arguments = _scene_arguments("locus", scene, None) + ["--vary", str(vary), "--from", repr(float(from_)), "--to",
                                                          repr(float(to))]
    for name, value in (("locus.mode", mode), ("locus.tol", tol), ("locus.ds_max", ds_max)):
        if value is not None:
            arguments += [f"--{name}", repr(value)]
    return _into_directory("locus", arguments, out, force, table)


def converge(scene=None, tol=None, load_factor=None):
    """`platebif converge --json`: the refinement study behind the error estimates, as a Convergence.
    Some runs failing (exit code 3) still gives the result, with a PlatebifWarning and its status."""
    arguments = _scene_arguments("converge", scene, None) + _tolerance(tol) + ["--json"]
    if load_factor is not None:
        arguments += ["--load-factor", repr(float(load_factor))]
    report, messages = _checked(arguments, partial_ok=True)
    return Convergence(json.loads(report), messages)
