"""The Examples in the docstrings run: doctest over every public module (``docs/publicapi.py``).

This is ``pytest --doctest-modules`` restricted to the public modules, inside the README's test
command. Each module's examples run in a fresh temporary working directory (examples that write
files write there), with ``np`` and ``mc`` already imported as the docs assume.
"""

from __future__ import annotations

import doctest
import importlib
import sys
from pathlib import Path

import numpy as np
import pytest

import motioncurves as mc

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "docs"))
import publicapi  # noqa: E402

FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE


@pytest.mark.parametrize("name", publicapi.public_modules())
def test_docstring_examples_run(name: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    module = importlib.import_module(name)
    monkeypatch.chdir(tmp_path)
    finder = doctest.DocTestFinder(exclude_empty=True)
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    tests = [t for t in finder.find(module, name, extraglobs={"np": np, "mc": mc}) if t.examples]
    out: list[str] = []
    for test in tests:
        runner.run(test, out=out.append)
    result = runner.summarize(verbose=False)
    assert result.failed == 0, "".join(out)
