"""The Examples in the docstrings run: doctest over every public module (``docs/publicapi.py``).

This is ``pytest --doctest-modules`` restricted to the public modules, inside the README's test
command. Each module's examples run in a fresh temporary working directory (examples that write
files write there), with empty globals: each docstring imports what it uses (``import numpy as
np``, ``import motioncurves as mc``, ``from motioncurves import Curve``), so that an example runs as
a user copies it into a fresh interpreter.
"""

from __future__ import annotations

import doctest
import importlib
import importlib.util
import os
import subprocess
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "docs"))
import publicapi  # noqa: E402

FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE


def _has_bpy() -> bool:
    return importlib.util.find_spec("bpy") is not None


def test_bpy_examples_are_found_and_skipped_without_bpy() -> None:
    """The Blender bridge's two bpy functions have examples, skipped (not failed) without bpy."""
    import motioncurves.blender as bridge

    finder = doctest.DocTestFinder(exclude_empty=True)
    found = {t.name.rsplit(".", 1)[-1]: t for t in finder.find(bridge, "motioncurves.blender")}
    for fn in ("action_to_clip", "clip_to_action"):
        assert found[fn].examples[0].source.startswith("import bpy")


def test_bpy_examples_run_in_blender() -> None:
    """Where a Python with bpy is given (``MOTIONCURVES_BPY_PYTHON``, as ``.ci/run`` sets up), the
    bridge's bpy examples run there and pass."""
    py = os.environ.get("MOTIONCURVES_BPY_PYTHON")
    if not py:
        pytest.skip("no Python with bpy (set MOTIONCURVES_BPY_PYTHON; .ci/run does)")
    code = (
        "import doctest, motioncurves.blender as b\n"
        "runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)\n"
        "for f in (b.action_to_clip, b.clip_to_action):\n"
        "    for t in doctest.DocTestFinder().find(f, f.__name__, globs={}):\n"
        "        runner.run(t)\n"
        "s = runner.summarize(verbose=False)\n"
        "raise SystemExit(1 if s.failed or s.attempted < 10 else 0)\n"
    )
    src = str(Path(__file__).resolve().parents[1] / "src")
    run = subprocess.run([py, "-c", code], env={**os.environ, "PYTHONPATH": src}, capture_output=True, text=True,
                         timeout=600)
    assert run.returncode == 0, run.stdout + run.stderr


@pytest.mark.parametrize("name", publicapi.public_modules())
def test_docstring_examples_run(name: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    module = importlib.import_module(name)
    monkeypatch.chdir(tmp_path)
    finder = doctest.DocTestFinder(exclude_empty=True)
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    tests = [t for t in finder.find(module, name, globs={}) if t.examples]
    for test in tests:  # Blender's bpy is not installed here: its examples are skipped, not failed
        if any(e.source.startswith("import bpy") for e in test.examples) and not _has_bpy():
            for e in test.examples:
                e.options[doctest.SKIP] = True
    out: list[str] = []
    for test in tests:
        runner.run(test, out=out.append)
    result = runner.summarize(verbose=False)
    assert result.failed == 0, "".join(out)
