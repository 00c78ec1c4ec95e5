"""The objects platebif's commands return, and read(): the same objects from the files the CLI writes.

Names follow docs/outputs.md; the few that change are in _names.py.
"""

import csv
import json
import math
import os
import re

import numpy as np

from ._names import COLUMN_RENAMES, attribute_name, field_name


class Record(dict):
    """A JSON object of a result: its fields as keys and as attributes (``lambda`` as ``lambda_``)."""

    def __getattr__(self, attribute):
        try:
            return self[field_name(attribute)]
        except KeyError:
            raise AttributeError(f"no field '{field_name(attribute)}' (fields: {', '.join(self)})") from None

    def __dir__(self):
        return [attribute_name(name) for name in self] + list(super().__dir__())


def _records(value):
    """JSON objects as Records, in lists and objects alike."""
    if isinstance(value, dict):
        return Record((name, _records(item)) for name, item in value.items())
    if isinstance(value, list):
        return [_records(item) for item in value]
    return value


def _number(value):
    """A JSON number or null as a float (null: NaN)."""
    return math.nan if value is None else float(value)


def _significant(value, estimate, cap=15):
    """`value` with the digits its relative error estimate supports (6 when it has none)."""
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "-"
    digits = 6 if estimate is None or estimate <= 0 else max(3, min(cap, math.ceil(-math.log10(estimate)) + 1))
    return f"{value:.{digits}g}"


def _certified(row, value, estimate):
    """A modes row's value with its supported digits, or "not certified" in its place."""
    return _significant(value, estimate) if row.get("certified") else "not certified"


def _estimate_text(estimate):
    return "uncertified" if estimate is None else f"est {estimate:.1e}"


# ---------------------------------------------------------------- tables

def _pandas():
    try:
        import pandas
    except ImportError:
        return None
    return pandas


def _table_kind(table):
    if table not in ("auto", "numpy", "pandas"):
        raise ValueError(f"table = {table!r}: must be 'auto' (pandas when importable), 'numpy' or 'pandas'")
    if table == "auto":
        return "pandas" if _pandas() is not None else "numpy"
    if table == "pandas" and _pandas() is None:
        raise ImportError("table = 'pandas' needs pandas (Debian: apt-get install python3-pandas)")
    return table


def _column_type(cells):
    """int64 when every cell is an integer, float64 when every cell is a number, else text."""
    try:
        if all(cell.lstrip("-").isdigit() for cell in cells):
            return np.int64
        [float(cell) for cell in cells]
        return np.float64
    except ValueError:
        return None


def read_csv(path, table="auto"):
    """A CSV that platebif wrote: a NumPy structured array (columns as fields), or a pandas DataFrame."""
    with open(path, newline="", encoding="utf-8") as stream:
        rows = list(csv.reader(stream))
    header = [COLUMN_RENAMES.get(name, name) for name in rows[0]]
    body = rows[1:]
    columns = []
    for index, name in enumerate(header):
        cells = [row[index] for row in body]
        kind = _column_type(cells)
        if kind is None:
            width = max([len(cell) for cell in cells] + [1])
            columns.append((name, np.array(cells, dtype=f"U{width}")))
        else:
            columns.append((name, np.array(cells, dtype=kind) if cells else np.zeros(0, dtype=kind)))
    array = np.zeros(len(body), dtype=[(name, column.dtype) for name, column in columns])
    for name, column in columns:
        array[name] = column
    if _table_kind(table) == "pandas":
        return _pandas().DataFrame({name: array[name] for name in array.dtype.names})
    return array


def _structured(rows, fields):
    """Rows (dicts) as a structured array with the given (name, dtype, getter) fields."""
    array = np.zeros(len(rows), dtype=[(name, dtype) for name, dtype, _ in fields])
    for position, row in enumerate(rows):
        for name, _, getter in fields:
            array[position][name] = getter(row)
    return array


# ---------------------------------------------------------------- modes

def _character(row, key):
    character = row.get("character") or {}
    return character.get(key, "" if key == "name" else -1)


# A branch label's punctuation and length, as continuation/branch_file_name.h defines them for the writer
# (kBranchLabelPunctuation, kMaxBranchLabelLength; tests/python/test_trace.py holds the two equal).
BRANCH_LABEL_PUNCTUATION = "_.+-"
MAX_BRANCH_LABEL_LENGTH = 64
_LABEL_CHARACTERS = "A-Za-z0-9" + re.escape(BRANCH_LABEL_PUNCTUATION)
# A label does not start with . + - (the header's IsBranchFileName).
_LABEL_FIRST_CHARACTERS = "A-Za-z0-9" + re.escape("".join(c for c in BRANCH_LABEL_PUNCTUATION if c not in ".+-"))


_MODE_FIELDS = [
    ("index", np.int64, lambda row: row["index"]),
    ("error_estimate", np.float64, lambda row: _number(row.get("error_estimate"))),
    ("certified", np.bool_, lambda row: bool(row.get("certified"))),
    ("uncertified_value", np.float64, lambda row: _number(row.get("uncertified_value"))),
    ("symmetry", "U13", lambda row: row.get("symmetry", "")),
    ("character", "U40", lambda row: _character(row, "name")),
    ("nodal_across", np.int64, lambda row: _character(row, "nodal_across")),
    ("nodal_along", np.int64, lambda row: _character(row, "nodal_along")),
]
_FREQUENCY_FIELDS = _MODE_FIELDS[:1] + [
    ("varpi2", np.float64, lambda row: _number(row.get("varpi2"))),
    ("varpi", np.float64, lambda row: _number(row.get("varpi"))),
    ("hz", np.float64, lambda row: _number(row.get("hz"))),
    ("unstable", np.bool_, lambda row: bool(row.get("unstable"))),
] + _MODE_FIELDS[1:]
_CRITICAL_FIELDS = _MODE_FIELDS[:1] + [
    ("lambda", np.float64, lambda row: _number(row.get("lambda"))),
    ("physical", np.float64, lambda row: _number(row.get("physical"))),
] + _MODE_FIELDS[1:]


class ModesResult:
    """`platebif modes`: the natural frequencies of the straight plate at the scene's load and its
    critical loads, each with its estimated relative error (docs/outputs.md, modes --json).

    ``frequencies`` and ``critical_loads`` are NumPy structured arrays, one row per mode, with the
    JSON's fields (``varpi2``, ``varpi``, ``hz``; ``lambda``, ``physical``; ``error_estimate``,
    ``certified``, ``uncertified_value``, ``symmetry``, ``character``, ``nodal_across``,
    ``nodal_along``); absent values are NaN. A value that is not certified is NaN in its own fields
    (``varpi2``, ``varpi``, ``hz``; ``lambda``, ``physical``) and ``error_estimate``; the
    discretization's number is only in ``uncertified_value`` (varpi^2 or lambda; NaN when certified).
    ``json`` is the whole parsed JSON.
    """

    def __init__(self, document, messages=""):
        self.json = _records(document)
        self.scene = self.json["scene"]
        self.discretization = self.json["discretization"]
        self.accuracy = self.json["accuracy"]
        self.frequencies = _structured(document["frequencies"], _FREQUENCY_FIELDS)
        self.critical_loads = _structured(document["critical_loads"], _CRITICAL_FIELDS)
        self.critical_loads_note = document.get("critical_loads_note")
        self.one_mode_critical_load = document.get("one_mode_critical_load")
        self.messages = messages

    # Columns, for plotting and arithmetic.
    @property
    def varpi2(self):
        return self.frequencies["varpi2"]

    @property
    def varpi(self):
        return self.frequencies["varpi"]

    @property
    def hz(self):
        return self.frequencies["hz"]

    @property
    def lambda_(self):
        """The critical loads p or gamma^2 (lambda)."""
        return self.critical_loads["lambda"]

    @property
    def physical(self):
        """The critical loads in A [m/s^2] or Omega [rad/s] (NaN without a physical plate)."""
        return self.critical_loads["physical"]

    @property
    def critical_load(self):
        """The first critical load lambda, or None when there is none or it is not certified."""
        if not len(self.critical_loads) or not self.critical_loads["certified"][0]:
            return None
        return float(self.critical_loads["lambda"][0])

    @property
    def status(self):
        """The accuracy status: reached, not_reached or explicit."""
        return self.accuracy["status"]

    def __repr__(self):
        scene, disc, accuracy = self.scene, self.discretization, self.accuracy
        load_name = scene.get("load_name") or "load"
        lines = [f"ModesResult: {scene['kind']}, c = {scene['c']:g}, nu = {scene['nu']:g}"
                 + ("" if scene.get("load_name") is None else f", {load_name} = {scene['load']:g}")
                 + f"; {disc['basis']} {disc['nx']}x{disc['ny']} {disc['symmetry']} (n = {disc['size']})",
                 f"accuracy: {accuracy['status']}" + ("" if accuracy.get("tolerance") is None
                                                      else f" (tolerance {accuracy['tolerance']:g})")]
        if len(self.critical_loads):
            unit = scene.get("physical_load_unit")
            lines.append(f"critical loads ({load_name}" + (f"; {scene['physical_load_name']} [{unit}]"
                                                             if scene.get("physical") else "") + "):")
            for row in self.json["critical_loads"]:
                estimate = row.get("error_estimate")
                physical = "" if row.get("physical") is None else f"  {_significant(row['physical'], estimate)}"
                lines.append(f"  {row['index']:3d}  {_certified(row, row.get('lambda'), estimate):>16}{physical}"
                             f"  {_estimate_text(estimate)}  {row['symmetry']}  {_character(row, 'name')}")
        elif self.critical_loads_note:
            lines.append(f"critical loads: {self.critical_loads_note}")
        lines.append("frequencies (varpi^2, varpi" + (", Hz" if scene.get("physical") else "") + "):")
        for row in self.json["frequencies"]:
            estimate = row.get("error_estimate")
            half = None if estimate is None else estimate / 2  # varpi and Hz carry half of varpi^2's error
            hz = "" if row.get("hz") is None else f"  {_significant(row['hz'], half)}"
            lines.append(f"  {row['index']:3d}  {_certified(row, row.get('varpi2'), estimate):>16}"
                         f"  {_certified(row, row.get('varpi'), half):>16}{hz}  {_estimate_text(estimate)}"
                         f"  {row['symmetry']}  {_character(row, 'name')}")
        return "\n".join(lines)


# ---------------------------------------------------------------- trace

class SpecialPoint(Record):
    """A located special point of a trace (summary.json's special_points[]) with its branch label.

    ``type`` (pitchfork, transcritical, fold, multiple), ``branch`` (the label), ``lambda_`` and
    ``physical`` (its load; both None when the discretization's estimate of that critical load is not
    certified, the located number then only in ``uncertified_value``), ``precision`` (the located
    bracket's relative width), ``error_estimate`` (the discretization's estimated relative error of this
    critical load, or None when it is not certified or the point is not one of the estimated critical
    loads; ``error_reason`` says which), ``criticality``, ``kappa`` and every other field of summary.json.
    """

    def __repr__(self):
        estimate = self.get("error_estimate")
        physical = "" if self.get("physical") is None else f", physical = {self['physical']:.10g}"
        load = (f"lambda = {self['lambda']:.15g}" if self.get("lambda") is not None
                else f"lambda not certified (located at {self['uncertified_value']:.15g})")
        return (f"SpecialPoint({self['type']} on {self['branch']}: {load}{physical}, "
                f"precision {self['precision']:.1e}, " + _estimate_text(estimate)
                + (f", {self['criticality']}" if self.get("criticality") else "") + ")")


def _point_estimate(point, accuracy):
    """The point's own estimate (summary.json's ``error_estimate``); in a file written before the
    points carried it, the accuracy block's estimate of the critical load this point is: the same
    direct solve gives both, so a match agrees to the location precision (1e-6 relative is far above
    it, far below the gap between two critical loads)."""
    if "error_estimate" in point:
        return point["error_estimate"]
    if point.get("branch") != 0 or point.get("type") == "fold":
        return None
    for load in accuracy.get("critical_loads", []):
        # an uncertified load has its number only under uncertified_value (and no estimate)
        value = load["value"] if load.get("value") is not None else load.get("uncertified_value")
        if value is not None and abs(value - point["lambda"]) <= 1e-6 * abs(value):
            return load.get("error_estimate")
    return None


def _branch_file(directory, branch):
    """The branch's CSV, its name checked against the grammar platebif writes (docs/exit_codes.md), so that a
    directory from elsewhere cannot point the reader at another file."""
    name = str(branch.get("file", ""))
    label = rf"[{_LABEL_FIRST_CHARACTERS}][{_LABEL_CHARACTERS}]{{0,{MAX_BRANCH_LABEL_LENGTH - 1}}}"
    if not re.fullmatch(rf"branch_{int(branch['id'])}_{label}\.csv", name):
        raise ValueError(f"{directory}: branch {branch['id']}'s file {name[:40]!r} is not branch_<id>_<name>.csv")
    return os.path.join(directory, name)


class Diagram:
    """A trace's diagram: ``branches`` (label -> table: a pandas DataFrame when pandas is importable, else a
    NumPy structured array, the branch CSV's columns), ``branch_info`` (label -> summary.json's branch
    record), ``special_points`` (SpecialPoint records), ``accuracy``, ``status`` and the run's ``scene``,
    ``discretization``, ``continuation``; ``summary`` is the whole summary.json; ``directory`` where it was read.
    """

    def __init__(self, directory, table="auto"):
        with open(os.path.join(directory, "summary.json"), encoding="utf-8") as stream:
            summary = json.load(stream)
        self.directory = os.fspath(directory)
        self.summary = _records(summary)
        for name in ("scene", "discretization", "continuation", "accuracy", "status", "timings"):
            setattr(self, name, self.summary.get(name))
        self.parameter = summary.get("parameter")
        self.physical_parameter = summary.get("physical_parameter")
        self.physical_parameter_unit = summary.get("physical_parameter_unit")
        labels = {branch["id"]: branch["label"] for branch in summary["branches"]}
        self.branch_info = {branch["label"]: Record(branch) for branch in self.summary["branches"]}
        self.branches = {branch["label"]: read_csv(_branch_file(directory, branch), table)
                         for branch in summary["branches"]}
        self.special_points = []
        for point in summary["special_points"]:
            record = SpecialPoint(_records(point))
            record["error_estimate"] = _point_estimate(point, summary.get("accuracy") or {})
            record["branch_id"] = point["branch"]
            record["branch"] = labels.get(point["branch"], str(point["branch"]))
            self.special_points.append(record)

    def __repr__(self):
        lines = [f"Diagram ({self.directory}): {self.scene['kind']}, {self.parameter} from "
                 f"{self.continuation['lambda_from']:g} to {self.continuation['lambda_to']:g}; "
                 f"{self.discretization['basis']} {self.discretization['nx']}x{self.discretization['ny']} "
                 f"(n = {self.discretization['size']}); {self.status['status']}"]
        lines += [f"  {point!r}" for point in self.special_points]
        lines += [f"  branch {info['id']} {label}: {info['points']} points" for label, info in self.branch_info.items()]
        return "\n".join(lines)


# ---------------------------------------------------------------- locus

class Locus:
    """A locus: ``table`` (locus.csv: the varied parameter, ``lambda``, ``physical``, ``kappa``, ...),
    ``events`` (Records), ``threshold`` (rotation in r: the softening threshold's study, or None),
    ``status``, ``vary``, ``scene``, ``discretization``; ``summary`` is the whole summary.json."""

    def __init__(self, directory, table="auto"):
        with open(os.path.join(directory, "summary.json"), encoding="utf-8") as stream:
            self.summary = _records(json.load(stream))
        self.directory = os.fspath(directory)
        self.vary = self.summary["vary"]
        self.scene = self.summary.get("scene")
        self.discretization = self.summary.get("discretization")
        self.events = self.summary.get("events", [])
        self.threshold = self.summary.get("threshold")
        self.status = self.summary.get("summary")
        self.table = read_csv(os.path.join(directory, self.summary.get("file", "locus.csv")), table)

    def __repr__(self):
        return (f"Locus ({self.directory}): {self.summary.get('load_name', self.summary.get('load'))} against {self.vary} from {self.summary['from']:g} "
                f"to {self.summary['to']:g}, {len(self.table)} points, {len(self.events)} events; "
                f"{self.status['status']}")


# ---------------------------------------------------------------- converge

_QUANTITIES = ("critical_load", "second_critical_load", "varpi2", "tip")


def _run_field(quantity, part):
    def getter(run):
        entry = run.get(quantity) or {}
        return _number(entry.get(part))
    return getter


_RUN_FIELDS = [
    ("series", "U40", lambda run: run["series"]),
    ("basis", "U16", lambda run: run["discretization"]["basis"]),
    ("nx", np.int64, lambda run: run["discretization"]["nx"]),
    ("ny", np.int64, lambda run: run["discretization"]["ny"]),
    ("n", np.int64, lambda run: run["discretization"]["size"]),
    ("success", np.bool_, lambda run: bool(run["success"])),
    ("reference", np.bool_, lambda run: bool(run.get("reference"))),
] + [(f"{quantity}{suffix}", np.float64, _run_field(quantity, part))
     for quantity in _QUANTITIES
     for suffix, part in (("", "value"), ("_difference", "difference"), ("_estimate", "estimate"))] + [
    ("seconds_direct", np.float64, lambda run: _number(run.get("seconds_direct"))),
    ("seconds_post", np.float64, lambda run: _number(run.get("seconds_post"))),
]


class Convergence:
    """`platebif converge --json`: ``runs`` (one row per run: series, basis, nx, ny, n, success,
    reference, and per quantity (critical_load, second_critical_load, varpi2, tip) its value,
    ``_difference`` to the reference and ``_estimate``; NaN where absent), ``series``, ``reference``,
    ``warnings``, ``status``; ``json`` is the whole document."""

    def __init__(self, document, messages=""):
        self.json = _records(document)
        self.scene = self.json.get("scene")
        self.runs = _structured(document["runs"], _RUN_FIELDS)
        self.series = self.json.get("series", [])
        self.reference = self.json.get("reference")
        self.warnings = self.json.get("warnings", [])
        self.status = self.json.get("status")
        self.messages = messages

    def __repr__(self):
        reference = self.reference or {}
        load = reference.get("critical_load")
        return (f"Convergence: {len(self.runs)} runs in {len(self.series)} series; reference "
                + (f"nx = {reference['discretization']['nx']}" if "discretization" in reference else "none")
                + ("" if not isinstance(load, dict) else
                   f", critical load {_significant(load.get('value'), load.get('estimate'))} "
                   f"({_estimate_text(load.get('estimate'))})")
                + f"; {self.status['status']}")


# ---------------------------------------------------------------- read

def read(path, table="auto"):
    """The result a platebif command wrote at `path`: a trace directory (Diagram), a locus directory
    (Locus), or a JSON file of `modes --json` (ModesResult) or `converge --json` (Convergence).
    `table`: 'auto' (pandas DataFrames when pandas is importable), 'numpy' or 'pandas'."""
    path = os.fspath(path)
    if os.path.isdir(path):
        summary_path = os.path.join(path, "summary.json")
        if not os.path.isfile(summary_path):
            raise ValueError(f"{path}: a directory without summary.json is no trace or locus output")
        with open(summary_path, encoding="utf-8") as stream:
            command = json.load(stream).get("command")
        return Locus(path, table) if command == "locus" else Diagram(path, table)
    with open(path, encoding="utf-8") as stream:
        document = json.load(stream)
    command = document.get("command") if isinstance(document, dict) else None
    if command == "modes":
        return ModesResult(document)
    if command == "converge":
        return Convergence(document)
    raise ValueError(f"{path}: command = {command!r}: read() takes a trace or locus directory, or the JSON of "
                     "modes --json or converge --json")
