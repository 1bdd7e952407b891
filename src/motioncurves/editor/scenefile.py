"""The glTF scene file an editing session shows in its 3-D preview, and the only files served for it.

The file is the one given with ``motioncurves edit clip.json --scene model.glb``, else the one the
clip was read from when it says so (``meta["source"]`` of a clip read by
:func:`~motioncurves.io.gltf.read_gltf`: format ``gltf`` and the file's name, looked up beside the
clip). The server serves, under ``/scene/``, exactly that file and the external resources its JSON
names (``buffers[].uri`` and ``images[].uri`` that are relative paths inside the file's folder),
read from a table made once when the session opens; anything else is 404 (the token is required as
for every route). Each request opens the file again, and serves it only if it is still a regular
file inside the scene's folder (:meth:`SceneFile.read`): a name replaced meanwhile by a symbolic
link leading out of the folder, a FIFO, a device or a directory is refused without reading a byte
(opened with ``O_NONBLOCK``, every folder on the way with ``O_NOFOLLOW``), and no file larger
than :data:`MAX_FILE` is read. :func:`description` is what the page fetches (``/scene.json``): the
:func:`motioncurves.scene.describe` of the current clip with this file's node tree.
"""

from __future__ import annotations

import json
import os
import stat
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
#: The largest scene file or resource served (bytes).
MAX_FILE = 512 * 1024 * 1024


class Refused(OSError):
    """A scene file that is no longer what it was when the session opened (why in the message)."""


@dataclass(frozen=True)
class SceneFile:
    """A glTF scene file and the resources it names: URL path -> file on disk."""

    path: Path
    nodes: Mapping[str, Any]
    #: URL path -> the file as found when the session opened (symbolic links resolved)
    files: Mapping[str, Path] = field(default_factory=dict)
    #: the folder the served files must stay inside (resolved): the scene file's
    root: Path | None = None

    @property
    def url(self) -> str:
        return PREFIX + quote(self.path.name)

    def file_for(self, url_path: str) -> Path | None:
        """The file served at ``url_path``, or None (not the scene's)."""
        return self.files.get(url_path)

    def read(self, url_path: str, limit: int = MAX_FILE) -> bytes | None:
        """The bytes served at ``url_path`` (None: not the scene's).

        Raises :class:`Refused` when the file, as it is now, resolves outside the scene's folder,
        is not a regular file or holds more than ``limit`` bytes; ``OSError`` when it cannot be
        read. Never blocks (FIFOs and devices are refused before a byte is read)."""
        hit = self.files.get(url_path)
        if hit is None:
            return None
        root = self.root if self.root is not None else hit.parent
        return read_inside(root, hit, limit)


_DIR_FLAGS = os.O_RDONLY | getattr(os, "O_DIRECTORY", 0) | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_CLOEXEC", 0)
_FILE_FLAGS = (os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOFOLLOW", 0)
               | getattr(os, "O_NOCTTY", 0) | getattr(os, "O_CLOEXEC", 0))


def read_inside(root: Path, path: Path, limit: int = MAX_FILE) -> bytes:
    """The bytes of the regular file ``path`` if it resolves inside the folder ``root``.

    ``path`` is resolved (symbolic links followed) and must lie inside ``root``; the resolved path
    is then opened from ``root`` one name at a time with ``O_NOFOLLOW`` (a link swapped in after
    the check is refused, not followed) and the file with ``O_NONBLOCK``; its ``fstat`` must say a
    regular file of at most ``limit`` bytes, and no more than ``limit + 1`` bytes are read.

    Raises
    ------
    Refused
        Outside ``root``, not a regular file, or too large.
    OSError
        The file cannot be opened or read (missing, permissions).
    """
    real = Path(os.path.realpath(path))
    if not real.is_relative_to(root):
        raise Refused(f"{path.name} leads outside the scene's folder")
    parts = real.relative_to(root).parts
    if not parts:
        raise Refused(f"{path.name} is a folder")
    fds = [os.open(root, _DIR_FLAGS)]
    try:
        for name in parts[:-1]:
            fds.append(os.open(name, _DIR_FLAGS, dir_fd=fds[-1]))
        try:
            fd = os.open(parts[-1], _FILE_FLAGS, dir_fd=fds[-1])
        except OSError as e:
            if e.errno in (getattr(os, "ELOOP", -1), getattr(os, "EMLINK", -1)):
                raise Refused(f"{path.name} changed into a symbolic link") from None
            raise
        fds.append(fd)
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise Refused(f"{path.name} is not a regular file")
        if st.st_size > limit:
            raise Refused(f"{path.name} holds more than {limit} bytes")
        chunks: list[bytes] = []
        got = 0
        while got <= limit:
            b = os.read(fd, min(1 << 20, limit + 1 - got))
            if not b:
                break
            chunks.append(b)
            got += len(b)
        if got > limit:
            raise Refused(f"{path.name} holds more than {limit} bytes")
        return b"".join(chunks)
    except NotADirectoryError:
        raise Refused(f"{path.name}: a folder on its way is not a folder") from None
    finally:
        for fd in reversed(fds):
            os.close(fd)


def _json_of(path: Path) -> Any:
    raw = read_inside(path.parent, path)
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
    real = Path(os.path.realpath(p))
    try:
        doc = _json_of(real)
    except OSError as e:
        raise FormatError(f"cannot read the scene file: {e.strerror or e}", file=str(p)) from None
    nodes = gltf_nodes(real)
    root = p.parent.resolve()
    files = _resources(p, doc)
    if real.is_relative_to(root):
        files[PREFIX + quote(p.name)] = real
        return SceneFile(p, nodes, files, root)
    # a scene file named on the command line that links elsewhere: it is served from its own
    # folder, and so are its resources
    files = _resources(real, doc)
    files[PREFIX + quote(p.name)] = real
    return SceneFile(p, nodes, files, real.parent)


def find(clip: Clip, clip_path: Path | None,
         explicit: str | os.PathLike[str] | None = None) -> tuple[SceneFile | None, str | None]:
    """The session's scene file: ``explicit``, else the glTF file the clip was read from when it
    lies beside the clip. Returns (scene file or None, a note when the clip names a file that
    cannot be shown). Without ``clip_path`` (a clip that has no file) only ``explicit`` is shown."""
    if explicit is not None:
        return load(explicit), None
    if clip_path is None:
        return None, None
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
