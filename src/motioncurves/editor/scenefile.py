"""The glTF scene file an editing session shows in its 3-D preview, and the only files served for it.

The file is the one given with ``motioncurves edit clip.json --scene model.glb``, else the one the
clip was read from when it says so (``meta["source"]`` of a clip read by
:func:`~motioncurves.io.gltf.read_gltf`: format ``gltf`` and the file's name, looked up beside the
clip). The server serves, under ``/scene/``, exactly that file and the external resources its JSON
names (``buffers[].uri`` and ``images[].uri`` that are relative paths inside the file's folder),
read from a table made once when the session opens; anything else is 404 (the token is required as
for every route). :func:`description` is what the page fetches (``/scene.json``): the
:func:`motioncurves.scene.describe` of the current clip with this file's node tree.
"""

from __future__ import annotations

import json
import os
import struct
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path, PurePosixPath
from typing import Any
from urllib.parse import quote, unquote, urlsplit

from ..clip import Clip
from ..errors import FormatError

SCENE_SUFFIXES = (".gltf", ".glb")
#: The URL prefix of the served scene files.
PREFIX = "/scene/"


@dataclass(frozen=True)
class SceneFile:
    """A glTF scene file and the resources it names: URL path -> file on disk."""

    path: Path
    nodes: Mapping[str, Any]
    files: Mapping[str, Path] = field(default_factory=dict)

    @property
    def url(self) -> str:
        return PREFIX + quote(self.path.name)

    def file_for(self, url_path: str) -> Path | None:
        """The file served at ``url_path``, or None (not the scene's)."""
        return self.files.get(url_path)


def _json_of(path: Path) -> Any:
    raw = path.read_bytes()
    if raw[:4] == b"glTF":
        if len(raw) < 20:
            raise FormatError("truncated GLB header", file=str(path))
        n, kind = struct.unpack_from("<II", raw, 12)
        if kind != 0x4E4F534A:
            raise FormatError("the first GLB chunk is not JSON", file=str(path))
        raw = raw[20:20 + n]
    try:
        return json.loads(raw)
    except (ValueError, RecursionError) as e:
        raise FormatError(f"not glTF JSON: {e}", file=str(path)) from None


def _resources(path: Path, doc: Any) -> dict[str, Path]:
    """The relative URIs of buffers and images, resolved inside the file's folder."""
    out: dict[str, Path] = {}
    if not isinstance(doc, Mapping):
        return out
    root = path.parent.resolve()
    for key in ("buffers", "images"):
        for item in doc.get(key) or []:
            uri = item.get("uri") if isinstance(item, Mapping) else None
            if not isinstance(uri, str) or not uri or uri.startswith("data:"):
                continue
            parts = urlsplit(uri)
            if parts.scheme or parts.netloc or parts.query or parts.fragment:
                continue
            rel = PurePosixPath(unquote(parts.path))
            if rel.is_absolute() or ".." in rel.parts:
                continue
            target = (root / rel).resolve()
            if not target.is_relative_to(root) or not target.is_file():
                continue
            out[PREFIX + quote(str(rel))] = target
    return out


def load(path: str | os.PathLike[str]) -> SceneFile:
    """Open a scene file: its node tree and its served resources (raises :class:`FormatError`)."""
    from ..scene import gltf_nodes

    p = Path(path).absolute()
    if p.suffix.lower() not in SCENE_SUFFIXES:
        raise FormatError("a 3-D scene must be a glTF file (.gltf or .glb)", file=str(p))
    if not p.is_file():
        raise FormatError("no such scene file", file=str(p))
    nodes = gltf_nodes(p)
    files = _resources(p, _json_of(p))
    files[PREFIX + quote(p.name)] = p
    return SceneFile(p, nodes, files)


def find(clip: Clip, clip_path: Path,
         explicit: str | os.PathLike[str] | None = None) -> tuple[SceneFile | None, str | None]:
    """The session's scene file: ``explicit``, else the glTF file the clip was read from when it
    lies beside the clip. Returns (scene file or None, a note when the clip names a file that
    cannot be shown)."""
    if explicit is not None:
        return load(explicit), None
    meta = clip.meta if isinstance(clip.meta, Mapping) else {}
    src = meta.get("source")
    if not isinstance(meta.get("gltf"), Mapping) or not isinstance(src, Mapping) or src.get("format") != "gltf":
        return None, None
    name = src.get("file")
    if not isinstance(name, str) or not name or Path(name).name != name:
        return None, None
    candidate = clip_path.parent / name
    if not candidate.is_file():
        return None, (f"the clip was read from {name}, which is not beside it: its nodes are drawn as joints "
                      f"(motioncurves edit {clip_path.name} --scene PATH shows the model)")
    try:
        return load(candidate), None
    except FormatError as e:
        return None, f"{name}: {e}; its nodes are drawn as joints"


def description(clip: Clip, scene: SceneFile | None, note: str | None = None) -> dict[str, Any]:
    """What the page's 3-D view draws (``/scene.json``): :func:`motioncurves.scene.describe`."""
    from ..scene import describe

    d = describe(clip, nodes=scene.nodes if scene is not None else None,
                 file=scene.url if scene is not None else None).to_dict()
    if note:
        d["notes"] = [note, *d["notes"]]
    return d
