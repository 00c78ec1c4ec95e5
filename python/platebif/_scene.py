"""platebif.Scene: the section.key options of a scene file, checked by the commands' parser."""

import os

from . import _platebif
from ._errors import UsageError

# Sections only `platebif trace` reads: the other commands skip them in a
# scene file (docs/scenes.md) and so does the module when it runs them.
TRACE_ONLY_SECTIONS = ("continuation", "output")


def _option_text(value):
    """A Python value as the command line spells it."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)  # the shortest text that reads back to the same double
    if isinstance(value, (list, tuple)):
        return ", ".join(_option_text(item) for item in value)
    return str(value)


def _keyword_name(keyword):
    """plate_c -> plate.c: the first underscore of a keyword is the section's dot."""
    section, _, key = keyword.partition("_")
    if not key:
        raise UsageError(f"Scene keyword '{keyword}' is not section_key (e.g. plate_c=1 for plate.c); "
                         "give dotted names in the mapping: Scene({'plate.c': 1})")
    return f"{section}.{key}"


class Scene:
    """A scene: a scene file's section.key options, and optionally the file itself.

    ``Scene({'scene.kind': 'translation', 'plate.c': 1})``, ``Scene(scene_kind='translation', plate_c=1)``
    (a keyword's first underscore is the dot) or ``Scene.from_file(path, {'plate.nu': 0.25})`` (the
    mapping wins over the file, as the command line does). The options are checked at once by the
    commands' own parser; a bad one raises UsageError with the message a command prints after
    "platebif <command>: " (``check=False`` leaves the check to the command that runs the scene).
    """

    def __init__(self, mapping=None, *, file=None, check=True, **keywords):
        values = {}
        if isinstance(mapping, Scene):
            file = file if file is not None else mapping.file
            values.update(mapping.values)
        elif mapping is not None:
            values.update({str(name): value for name, value in dict(mapping).items()})
        values.update({_keyword_name(name): value for name, value in keywords.items()})
        self._values = values
        self._file = os.fspath(file) if file is not None else None
        message = _platebif.check_scene(self.arguments("trace")) if check else ""
        if message:
            raise UsageError(message)

    @classmethod
    def from_file(cls, path, mapping=None, **keywords):
        """The scene file `path`, with the options of `mapping` and `keywords` over it."""
        return cls(mapping, file=path, **keywords)

    @property
    def values(self):
        """The options given here (not the file's), section.key -> value."""
        return dict(self._values)

    @property
    def file(self):
        """The scene file, or None."""
        return self._file

    def replace(self, mapping=None, *, check=True, **keywords):
        """A new Scene: these options over this one's."""
        values = dict(self._values)
        values.update(dict(mapping or {}))
        values.update({_keyword_name(name): value for name, value in keywords.items()})
        return Scene(values, file=self._file, check=check)

    def arguments(self, command):
        """The command-line arguments that give this scene to `command` (`--scene FILE`, then
        `--section.key value`; trace's own sections only for trace)."""
        arguments = ["--scene", self._file] if self._file is not None else []
        for name, value in self._values.items():
            if command != "trace" and name.split(".", 1)[0] in TRACE_ONLY_SECTIONS:
                continue
            arguments += [f"--{name}", _option_text(value)]
        return arguments

    def __eq__(self, other):
        return isinstance(other, Scene) and (self._file, self._values) == (other._file, other._values)

    def __repr__(self):
        parts = [repr(self._values)] if self._values else []
        if self._file is not None:
            parts.append(f"file={self._file!r}")
        return f"Scene({', '.join(parts)})"


def as_scene(scene):
    """A Scene from a Scene, a mapping, a path of a scene file, or None (every default). A mapping or a
    path is left to the command to check, so that its message is the command's, prefix and all."""
    if isinstance(scene, Scene):
        return scene
    if scene is None:
        return Scene(check=False)
    if isinstance(scene, (str, os.PathLike)):
        return Scene(file=scene, check=False)
    return Scene(scene, check=False)
