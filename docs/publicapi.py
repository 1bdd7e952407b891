"""The public API, stated once: the modules the API reference documents and their public names.

``docs/conf.py`` writes one API page per module from this list and ``tests/test_docstrings.py``
validates every name with numpydoc. A public module is every module of the package whose dotted
name has no part starting with ``_``, except the application modules below (the command line and
the editor's server internals: they serve the ``motioncurves`` command, not Python callers).
Every public module states its public names in ``__all__``.
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil
from types import ModuleType

PACKAGE = "motioncurves"

#: Modules that implement the command line or the editor's server; they are not a library API.
APPLICATION = (
    "motioncurves.batch",  # the CLI's many-inputs machinery (argparse, summaries)
    "motioncurves.blender_addon.cli",
    "motioncurves.blender_addon.operators",  # runs inside Blender only (imports bpy)
    "motioncurves.cli",
    "motioncurves.edit_cli",
    "motioncurves.editor.cli",
    "motioncurves.editor.connections",
    "motioncurves.editor.geometry",
    "motioncurves.editor.ops",
    "motioncurves.editor.scenefile",
    "motioncurves.editor.server",
    "motioncurves.editor.service",
    "motioncurves.editor.session",
    "motioncurves.editor.sessionlock",
    "motioncurves.io.cli",
)


def public_modules() -> list[str]:
    """Dotted names of the public modules, the package itself first."""
    package = importlib.import_module(PACKAGE)
    names = [PACKAGE]
    for info in pkgutil.walk_packages(package.__path__, PACKAGE + "."):
        if any(part.startswith("_") for part in info.name.split(".")) or info.name in APPLICATION:
            continue
        names.append(info.name)
    return sorted(names, key=lambda n: (n != PACKAGE, n))


def public_names(module: ModuleType) -> list[str]:
    """The module's ``__all__`` (every public module has one)."""
    names = getattr(module, "__all__", None)
    if names is None:
        raise AttributeError(f"public module {module.__name__} has no __all__")
    return list(names)


def documented_objects() -> list[tuple[str, str, object]]:
    """``(module, name, object)`` for every public function and class of every public module.

    Constants, type aliases and submodules listed in ``__all__`` are left out (they have no
    docstring of their own; their modules document them), and so are objects defined outside the
    package (an alias such as ``Selection = Any`` is ``typing.Any``, not ours to document). A name
    re-exported from another public module is listed once, under the module that defines it.
    """
    seen: set[int] = set()
    out = []
    modules = public_modules()
    for modname in modules:
        module = importlib.import_module(modname)
        for name in public_names(module):
            obj = getattr(module, name)
            if not (inspect.isfunction(obj) or inspect.isclass(obj)):
                continue
            home = getattr(obj, "__module__", modname)
            if home != modname and home in modules:
                continue
            if home != PACKAGE and not str(home).startswith(PACKAGE + "."):
                continue
            if id(obj) in seen:
                continue
            seen.add(id(obj))
            out.append((modname, name, obj))
    return out
