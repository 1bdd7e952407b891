"""Every public function and class has a numpydoc docstring with the sections the project requires.

The public API is ``motioncurves.__all__`` and the ``__all__`` of every public module
(``docs/publicapi.py`` states which modules are public). Each function and class there is checked
with numpydoc's own validator (:func:`numpydoc.validate.validate`), which parses the docstring
and compares its Parameters with the signature (a class's with its constructor's), plus the
sections numpydoc does not insist on and this project does:

* a summary, every parameter documented with a description and none that does not exist
  (GL08, SS01, PR01, PR02, PR07), Returns/Yields with a description where the function returns
  something (RT01, RT03), and Examples (EX01);
* Notes (the maths and the rule followed) and References;
* Raises, where the function's own body raises (for a class: its ``__init__``/``__post_init__``).

``PENDING`` names the objects still to be documented; the list may only shrink: a pending name
that passes fails the test until it is taken off the list.
"""

from __future__ import annotations

import ast
import inspect
import sys
import textwrap
from pathlib import Path
from typing import Any

import pytest

numpydoc_validate = pytest.importorskip("numpydoc.validate", reason="numpydoc is in the [docs] extra")

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "docs"))
import publicapi  # noqa: E402

#: numpydoc's error codes that make a docstring incomplete here
REQUIRED_CODES = {
    "GL08": "no docstring",
    "SS01": "no summary",
    "PR01": "parameters not documented",
    "PR02": "unknown parameters documented",
    "PR07": "a parameter has no description",
    "RT01": "no Returns section",
    "RT03": "a return value has no description",
    "EX01": "no Examples section",
}

#: objects still to be documented (their import paths); the list may only shrink. (The Blender
#: bridge's two bpy functions have their Examples: tests/test_doctests.py skips them without bpy.)
PENDING: frozenset[str] = frozenset()


def _own_raises(func: Any) -> bool:
    """Whether ``func``'s own body (not a nested function) has a ``raise`` with an exception."""
    try:
        source = textwrap.dedent(inspect.getsource(func))
    except (OSError, TypeError):
        return False
    tree = ast.parse(source)
    body = tree.body[0] if tree.body else None
    if not isinstance(body, ast.FunctionDef | ast.AsyncFunctionDef):
        return False
    stack: list[ast.AST] = list(body.body)
    while stack:
        node = stack.pop()
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.Lambda | ast.ClassDef):
            continue
        if isinstance(node, ast.Raise) and node.exc is not None:
            return True
        stack.extend(ast.iter_child_nodes(node))
    return False


def _raises(obj: Any) -> bool:
    if inspect.isclass(obj):
        return any(_own_raises(vars(obj)[m]) for m in ("__init__", "__post_init__") if m in vars(obj))
    return _own_raises(obj)


def missing_sections(path: str, obj: Any) -> list[str]:
    """What the docstring of the object at ``path`` lacks (empty: complete)."""
    result = numpydoc_validate.validate(path)
    missing = sorted({f"{code} {REQUIRED_CODES[code]}" for code, _ in result["errors"] if code in REQUIRED_CODES})
    if any(code == "GL08" for code, _ in result["errors"]):
        return missing
    doc = numpydoc_validate.Validator(numpydoc_validate.get_doc_object(obj)).doc
    for section in ("Notes", "References"):
        if not "".join(doc[section]).strip():
            missing.append(f"no {section} section")
    if _raises(obj) and not doc["Raises"]:
        missing.append("no Raises section (the body raises)")
    return missing


def _public_objects() -> list[tuple[str, Any]]:
    return [(f"{module}.{name}", obj) for module, name, obj in publicapi.documented_objects()]


def test_every_public_module_states_its_names() -> None:
    import importlib

    modules = publicapi.public_modules()
    assert "motioncurves" in modules and "motioncurves.basis" in modules
    for name in modules:
        module = importlib.import_module(name)
        names = publicapi.public_names(module)
        assert names, name
        absent = [n for n in names if not hasattr(module, n)]
        assert not absent, f"{name}.__all__ names what the module lacks: {absent}"


def test_public_names_have_complete_numpydoc_docstrings() -> None:
    objects = _public_objects()
    assert len(objects) > 150  # the measurement covers the whole API, not a sample
    report = {path: missing_sections(path, obj) for path, obj in objects}
    incomplete = {path: m for path, m in report.items() if m and path not in PENDING}
    done = sorted(path for path in PENDING if path in report and not report[path])
    gone = sorted(path for path in PENDING if path not in report)
    complete = sum(not m for m in report.values())
    print(f"\n{complete} of {len(report)} public functions and classes have complete numpydoc docstrings")
    lines = [f"{path}: {'; '.join(m)}" for path, m in sorted(incomplete.items())]
    assert not incomplete, "incomplete numpydoc docstrings:\n" + "\n".join(lines)
    assert not done, f"now complete, take them off PENDING: {done}"
    assert not gone, f"no longer public, take them off PENDING: {gone}"


def test_the_validation_catches_an_incomplete_docstring() -> None:
    """The checker itself: a docstring without Notes, References, Raises or Examples fails."""

    def half_documented(x: float) -> float:
        """Return twice x.

        Parameters
        ----------
        x : float
            A number.

        Returns
        -------
        float
            ``2 x``.
        """
        if x != x:
            raise ValueError("x is NaN")
        return 2 * x

    module = sys.modules[__name__]
    module.half_documented = half_documented  # type: ignore[attr-defined]
    try:
        missing = missing_sections(f"{__name__}.half_documented", half_documented)
    finally:
        del module.half_documented  # type: ignore[attr-defined]
    assert any(m.startswith("EX01") for m in missing)
    assert "no Notes section" in missing and "no References section" in missing
    assert "no Raises section (the body raises)" in missing
    assert not any(m.startswith("PR01") or m.startswith("RT01") for m in missing)
