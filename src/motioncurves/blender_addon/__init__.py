"""motioncurves inside Blender: the extension (built by ``motioncurves blender-addon``).

* :mod:`.build` writes the extension zip (``blender_manifest.toml``, the add-on module and the
  wheels of motioncurves and of the editor's pure-Python dependencies) from the installed packages;
* :mod:`.mapping` (pure, no ``bpy``) says which Blender property each channel animates and back;
* :mod:`.rig` (pure) builds the armature a skeleton clip (BVH, a glTF skin) poses;
* :mod:`.operators` (inside Blender only) holds the Import/Export operators and the editor's.

See docs/blender.md.
"""

from __future__ import annotations

import importlib
from types import ModuleType

__all__ = ["build", "mapping", "rig"]


def __getattr__(name: str) -> ModuleType:
    # the submodules load when first used: ``motioncurves``'s command line registers the
    # ``blender-addon`` verb (its .cli) without paying for them (importlib.metadata, numpy code)
    if name in __all__:
        return importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
