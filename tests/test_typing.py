"""The public API is typed: few public parameters are typed ``Any`` or ``object`` (or not at all).

Every public function of ``motioncurves.__all__`` and of every public module (``docs/publicapi.py``),
and every public method (and ``__init__``/``__call__``) of their public classes, has its hints
resolved with :func:`typing.get_type_hints` (names a module imports only under
``typing.TYPE_CHECKING`` are imported for it, as a type checker sees them). A parameter is *loose*
when it has no annotation, or its annotation is ``Any`` or ``object`` or a union with one of them.
``ALLOWED`` names the loose parameters that are loose on purpose, each with its reason; any other
fails the test, and so does an allowed one that is no longer loose (the list may only shrink).
"""

from __future__ import annotations

import ast
import importlib
import inspect
import sys
import types
import typing
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "docs"))
import publicapi  # noqa: E402

#: loose on purpose: ``**kw`` passed through unchanged to another typed function, or an object of
#: a library that is not installed with the core and has no stubs (bpy, matplotlib figures)
ALLOWED: dict[str, str] = {
    # keyword arguments passed on as they are (each documented where they land)
    "motioncurves.widget(**kw)": "passed to editor.notebook.widget",
    "motioncurves.editor.notebook.widget(**kw)": "the widget's traits (anywidget)",
    "motioncurves.editor.notebook.CurveEditorWidget.__init__(**kw)": "anywidget.AnyWidget's traits",
    "motioncurves.editor.create_app(**kw)": "the editor server's options, passed on",
    "motioncurves.editor.serve(**kw)": "uvicorn's and the server's options, passed on",
    "motioncurves.clip.ScalarChannel.__init__(*args)": "a Protocol's constructor (refuses every call)",
    "motioncurves.clip.ScalarChannel.__init__(**kwargs)": "a Protocol's constructor (refuses every call)",
    "motioncurves.clip.Clip.replace(**changes)": "dataclasses.replace's fields, of several types",
    "motioncurves.clip.Clip.edit(**kw)": "the keywords of the edit function named, passed on",
    "motioncurves.curve.Curve.replace(**changes)": "dataclasses.replace's fields, of several types",
    "motioncurves.curve.Curve.of_checked_keys(**fields)": "the Curve's fields, of several types",
    "motioncurves.keys.Key.replace(**changes)": "dataclasses.replace's fields, of several types",
    "motioncurves.bspline.BSplineCurve.replace(**changes)": "dataclasses.replace's fields, of several types",
    "motioncurves.io.write_any(**options)": "the chosen writer's options, passed on",
    "motioncurves.io.rotations.write_as_euler(**options)": "the writer's options, passed on to write",
    "motioncurves.io.readback.report_entry(**extra)": "extra JSON fields of a report entry",
    "motioncurves.fit.smooth_clip(**options)": "fit.smooth_values' keywords, passed on",
    "motioncurves.fit.fit_samples(**kw)": "fit.fit_arrays' keywords, passed on",
    "motioncurves.io.csv.keyed_curve(**kw)": "the Curve's channel settings, passed on",
    "motioncurves.plot.plot_curve(**kw)": "matplotlib's Line2D properties",
    "motioncurves.plot.curve_png(**kw)": "plot_curve's keywords, passed on",
    "motioncurves.plot.clip_png(**kw)": "plot_clip's keywords, passed on",
    # any value at all, on purpose
    "motioncurves.errors.shown(x)": "any value, shown as an error message shows it",
    "motioncurves.format.clip_from_dict(data)": "any decoded JSON value: validated, a non-dict is a FormatError",
    "motioncurves.piecewise.Piecewise.from_poly(**kw)": "Piecewise's own fields, passed on",
    # objects of libraries without stubs that the core does not install
    "motioncurves.blender.action_to_clip(action)": "a bpy.types.Action (bpy has no stubs, not installed)",
    "motioncurves.blender.action_to_clip(slot)": "a bpy.types.ActionSlot (bpy has no stubs, not installed)",
    "motioncurves.blender.clip_to_action(action)": "a bpy.types.Action (bpy has no stubs, not installed)",
    "motioncurves.plot.save_plot(fig)": "a matplotlib Figure ([plot] extra, not installed with the core)",
    "motioncurves.blender_addon.mapping.target_of(channel)": "a bpy F-curve or a channel name (bpy has no stubs)",
}


def _type_checking_names(module: types.ModuleType) -> dict[str, Any]:
    """The names ``module`` imports under ``if TYPE_CHECKING:``, imported (what a type checker sees)."""
    try:
        tree = ast.parse(inspect.getsource(module))
    except (OSError, TypeError):
        return {}
    names: dict[str, Any] = {}
    for node in ast.walk(tree):
        if not (isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test)):
            continue
        for stmt in node.body:
            if isinstance(stmt, ast.ImportFrom):
                base = importlib.import_module(
                    stmt.module or "", module.__package__) if stmt.level == 0 else importlib.import_module(
                    "." * stmt.level + (stmt.module or ""), module.__package__)
                for alias in stmt.names:
                    names[alias.asname or alias.name] = getattr(base, alias.name)
            elif isinstance(stmt, ast.Import):
                for alias in stmt.names:
                    names[alias.asname or alias.name.split(".")[0]] = importlib.import_module(alias.name)
    return names


def _loose(hint: Any) -> bool:
    if hint is Any or hint is object:
        return True
    if typing.get_origin(hint) in (typing.Union, types.UnionType):
        return any(_loose(a) for a in typing.get_args(hint))
    return False


def _public_callables() -> Iterator[tuple[str, Callable[..., Any]]]:
    seen: set[int] = set()
    for modname in publicapi.public_modules():
        module = importlib.import_module(modname)
        for name in publicapi.public_names(module):
            obj = getattr(module, name)
            home = getattr(obj, "__module__", "") or ""
            if not (inspect.isfunction(obj) or inspect.isclass(obj)) or not home.startswith("motioncurves"):
                continue
            if id(obj) in seen:
                continue
            seen.add(id(obj))
            if inspect.isfunction(obj):
                yield f"{home}.{name}", obj
                continue
            for attr, value in vars(obj).items():
                if attr.startswith("_") and attr not in ("__init__", "__call__"):
                    continue
                func = value.__func__ if isinstance(value, staticmethod | classmethod) else value
                if inspect.isfunction(func):
                    yield f"{home}.{name}.{attr}", func


def loose_parameters() -> list[str]:
    """``module.function(parameter)`` for every loose public parameter."""
    out = []
    for qual, func in _public_callables():
        module = sys.modules[func.__module__]
        ns = {**_type_checking_names(module), **vars(module)}
        hints = typing.get_type_hints(func, globalns=ns)
        for p in inspect.signature(func).parameters.values():
            if p.name in ("self", "cls"):
                continue
            if p.name not in hints or _loose(hints[p.name]):
                out.append(f"{qual}({'*' if p.kind is p.VAR_POSITIONAL else ''}"
                           f"{'**' if p.kind is p.VAR_KEYWORD else ''}{p.name})")
    return out


def test_public_parameters_are_typed() -> None:
    loose = loose_parameters()
    unexpected = sorted(set(loose) - set(ALLOWED))
    assert not unexpected, f"{len(unexpected)} public parameters typed Any/object or not at all:\n" + \
        "\n".join(unexpected)


def test_allowlist_only_shrinks() -> None:
    stale = sorted(set(ALLOWED) - set(loose_parameters()))
    assert not stale, "typed now, take them off ALLOWED:\n" + "\n".join(stale)


def test_the_checker_sees_a_loose_parameter() -> None:
    def f(a: Any, b: int, c: object | None = None, d=1) -> None:  # type: ignore[no-untyped-def]
        """A function with loose parameters."""

    hints = typing.get_type_hints(f)
    assert [p for p in ("a", "b", "c", "d") if p not in hints or _loose(hints[p])] == ["a", "c", "d"]
