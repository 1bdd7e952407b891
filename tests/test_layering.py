"""The package's layering is one way (docs/architecture.md), checked on the source's imports.

* The engine (segments and their evaluation) knows no keys, curves or clips.
* The model (keys, tangents, curves, clips, rotations) knows no file format, figure or screen,
  except through the few convenience methods listed in ``FACADES`` (``Clip.save`` and the like),
  each a lazy import that hands the whole object to the layer above and is never used by the
  model's own logic.
* No library module imports the command line: only the CLI modules (``cli``, ``edit_cli``,
  ``__main__`` and each package's ``cli.py``) do. The user errors the verbs raise live in
  :mod:`motioncurves.errors` for that reason.

Every import counts: at module level, inside functions (lazy) and under ``TYPE_CHECKING``.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "motioncurves"

ENGINE = {"basis", "piecewise", "easing", "extrapolation", "_kernels", "_kernel_cache", "tridiagonal"}
MODEL = {"keys", "curve", "clip", "columns", "tangents", "quaternion", "bspline", "loops"}
ABOVE_MODEL = {"io", "format", "plot", "editor", "report", "batch", "cli", "edit_cli", "blender", "blender_addon",
               "museum", "fit", "edit", "analysis", "measure", "scene"}
#: (module, function's qualified name) -> the layer it may reach: the model's convenience methods
FACADES = {
    ("clip", "Clip.to_dict"): "format",
    ("clip", "Clip.from_dict"): "format",
    ("clip", "Clip.save"): "format",
    ("clip", "Clip.edit"): "editor",
    ("clip", "Clip._repr_png_"): "plot",
    ("curve", "Curve._repr_png_"): "plot",
}


def _module(path: Path) -> str:
    parts = list(path.relative_to(SRC).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def _is_cli(mod: str) -> bool:
    return mod in ("cli", "edit_cli", "__main__") or mod.split(".")[-1] == "cli"


class _Imports(ast.NodeVisitor):
    """Every import of a motioncurves module in one file: (imported module, enclosing qualname, line)."""

    def __init__(self, mod: str, is_pkg: bool) -> None:
        self.pkg = mod.split(".") if is_pkg else mod.split(".")[:-1]
        self.scope: list[str] = []
        self.found: list[tuple[str, str, int]] = []

    def _scoped(self, node: ast.AST, name: str) -> None:
        self.scope.append(name)
        self.generic_visit(node)
        self.scope.pop()

    def visit_ClassDef(self, node: ast.ClassDef) -> None:
        self._scoped(node, node.name)

    def visit_FunctionDef(self, node: ast.FunctionDef) -> None:
        self._scoped(node, node.name)

    def visit_AsyncFunctionDef(self, node: ast.AsyncFunctionDef) -> None:
        self._scoped(node, node.name)

    def visit_ImportFrom(self, node: ast.ImportFrom) -> None:
        if node.level:
            base = self.pkg[:len(self.pkg) - (node.level - 1)] if node.level > 1 else self.pkg
            target = ".".join(base + ([node.module] if node.module else []))
            names = [target + "." + a.name if target else a.name for a in node.names]
            if node.module:
                names.append(target)
        elif (node.module or "").startswith("motioncurves"):
            target = node.module[len("motioncurves"):].lstrip(".") if node.module else ""
            names = [target] + [(target + "." if target else "") + a.name for a in node.names]
        else:
            return
        for n in names:
            if n:
                self.found.append((n, ".".join(self.scope), node.lineno))

    def visit_Import(self, node: ast.Import) -> None:
        for a in node.names:
            if a.name.startswith("motioncurves."):
                self.found.append((a.name[len("motioncurves."):], ".".join(self.scope), node.lineno))


def _all_imports() -> list[tuple[str, str, str, int]]:
    rows = []
    for path in sorted(SRC.rglob("*.py")):
        mod = _module(path)
        v = _Imports(mod, path.name == "__init__.py")
        v.visit(ast.parse(path.read_text(encoding="utf-8")))
        rows += [(mod, imported, scope, line) for imported, scope, line in v.found]
    return rows


def _top(mod: str) -> str:
    return mod.split(".")[0]


def _real_modules() -> set[str]:
    return {_module(p) for p in SRC.rglob("*.py")}


def _imported_modules(imported: str, real: set[str]) -> set[str]:
    """The modules an import reaches (``from .io import gltf`` reaches ``io`` and ``io.gltf``)."""
    parts = imported.split(".")
    return {".".join(parts[:k]) for k in range(1, len(parts) + 1) if ".".join(parts[:k]) in real}


IMPORTS = _all_imports()
REAL = _real_modules()


def test_the_scan_sees_the_imports_it_checks() -> None:
    """The scanner itself: it finds imports known to exist, lazy and at module level."""
    seen = {(m, i) for m, i, _s, _l in IMPORTS}
    assert ("cli", "batch") in seen or ("cli", "batch.BatchError") in seen  # module level, relative
    assert ("clip", "format") in seen  # lazy, inside Clip.to_dict
    assert ("io.gltf", "clip") in seen or ("io.gltf", "clip.Clip") in seen  # two dots up
    assert len({m for m, *_ in IMPORTS}) > 40


@pytest.mark.parametrize("kind", ["engine", "model", "cli"])
def test_layering_is_one_way(kind: str) -> None:
    bad = []
    for mod, imported, scope, line in IMPORTS:
        reached = _imported_modules(imported, REAL)
        if kind == "engine" and _top(mod) in ENGINE:
            wrong = {r for r in reached if _top(r) in MODEL | ABOVE_MODEL}
        elif kind == "model" and _top(mod) in MODEL:
            allowed = FACADES.get((mod, scope))
            wrong = {r for r in reached if _top(r) in ABOVE_MODEL and _top(r) != allowed}
        elif kind == "cli" and not _is_cli(mod):
            wrong = {r for r in reached if _is_cli(r)}
        else:
            continue
        bad += [f"src/motioncurves/{mod.replace('.', '/')}: line {line} ({scope or 'module level'}) imports {w}"
                for w in sorted(wrong)]
    assert not bad, "\n".join(bad)


def test_every_facade_is_still_a_lazy_import_of_its_layer() -> None:
    """The exceptions are exact: each listed method exists and still makes that one import."""
    for (mod, scope), layer in FACADES.items():
        assert any(m == mod and s == scope and _top(i) == layer for m, i, s, _l in IMPORTS), (mod, scope, layer)
