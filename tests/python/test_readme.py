"""The README's Python recipe runs as written (its ```python blocks, from the repository root)."""

import contextlib
import io
import os

from conftest import REPOSITORY, relative_error


def python_blocks(markdown):
    blocks, block = [], None
    for line in markdown.splitlines():
        if line.startswith("```"):
            if block is None and line.strip() == "```python":
                block = []
            elif block is not None:
                blocks.append("\n".join(block))
                block = None
            continue
        if block is not None:
            block.append(line)
    return blocks


def test_every_python_block_of_the_readme_runs_and_prints_the_panels_critical_load():
    blocks = python_blocks((REPOSITORY / "README.md").read_text())
    assert blocks, "the README has no ```python block"
    printed = io.StringIO()
    cwd = os.getcwd()
    try:
        os.chdir(REPOSITORY)
        with contextlib.redirect_stdout(printed):
            for block in blocks:
                exec(compile(block, "README.md", "exec"), {})
    finally:
        os.chdir(cwd)
    first = printed.getvalue().split()
    # The panel's first critical load: the enriched-basis plate value 7.4744928361 of docs/accuracy.md,
    # which the README quotes; the default tolerance is 1e-8.
    assert relative_error(float(first[0]), 7.4744928361) <= 1e-8
