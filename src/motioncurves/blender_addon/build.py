"""Build the Blender extension (``motioncurves blender-addon -o motioncurves_blender.zip``).

The extension is a zip that Blender 4.2+ installs (Preferences > Get Extensions > Install from
Disk, or ``blender --command extension install-file``)::

    blender_manifest.toml       id "motioncurves", type "add-on", blender_version_min "4.2.0"
    __init__.py                 the add-on module: register()/unregister() of
                                motioncurves.blender_addon.operators
    wheels/motioncurves-V-py3-none-any.whl
    wheels/pygltflib-...whl ... the glTF reader's pure-Python dependencies, where installed
    wheels/starlette-...whl ... the editor's pure-Python dependencies, where installed

Everything is taken from the installed packages, without network: the ``motioncurves`` wheel is
the package directory as it is installed (sources and package data, no byte code), and each
dependency's wheel is repacked from its installed files (``importlib.metadata``: the files its
RECORD lists, less compiled extension modules, which the pure-Python packages we take only have
as optional speed-ups). Blender installs the manifest's ``wheels`` into the extension's own
site-packages; it resolves no dependency, so every wheel the add-on needs is listed.

Inside Blender motioncurves runs on numpy alone (Blender's Python has numpy; neither scipy nor
numba): the load, sample and convert paths the add-on uses take numpy paths, and a feature that
needs scipy says so in one line (:class:`motioncurves.errors.MissingExtra`).
"""

from __future__ import annotations

import base64
import hashlib
import importlib.metadata as md
import io
import os
import re
import zipfile
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from ..errors import FormatError

__all__ = ["EDITOR_DEPENDENCIES", "GLTF_DEPENDENCIES", "Built", "build_extension"]

#: The editor's dependencies and theirs (pure Python, or with optional compiled speed-ups only).
EDITOR_DEPENDENCIES = ("starlette", "anyio", "sniffio", "idna", "typing_extensions", "uvicorn", "h11", "click",
                       "websockets")
#: The glTF reader's dependencies and theirs (pure Python; wrapt's compiled speed-up is left out and
#: it runs on its pure-Python fallback).
GLTF_DEPENDENCIES = ("pygltflib", "dataclasses_json", "marshmallow", "packaging", "typing_inspect", "mypy_extensions",
                     "typing_extensions", "deprecated", "wrapt")
#: The extension's id (the add-on's module name inside Blender: ``bl_ext.REPO.motioncurves``).
EXTENSION_ID = "motioncurves"
#: The oldest Blender whose extension platform the add-on uses.
BLENDER_MIN = "4.2.0"
#: A fixed time stamp for every zip entry (the build is reproducible).
_DATE = (2024, 1, 1, 0, 0, 0)
_SHIM = '''"""motioncurves for Blender: the add-on module of the motioncurves extension (built by
``motioncurves blender-addon``). The code lives in the motioncurves package (a wheel of this
extension): motioncurves.blender_addon.operators."""


def register():
    from motioncurves.blender_addon import operators

    operators.register()


def unregister():
    from motioncurves.blender_addon import operators

    operators.unregister()
'''


@dataclass(frozen=True)
class Built:
    """What :func:`build_extension` wrote.

    Parameters
    ----------
    path : pathlib.Path
        The extension zip.
    wheels : tuple of str
        The file names of the wheels it holds (the manifest's ``wheels``), motioncurves first.
    notes : tuple of str
        What was left out and why (an editor dependency that is not installed).

    Notes
    -----
    The zip is what Blender's extension platform installs: ``blender_manifest.toml`` at the top,
    the add-on module ``__init__.py`` and the wheels under ``wheels/``.

    References
    ----------
    .. [1] Blender Manual, "Extensions: Getting started" and "Python Wheels",
       https://docs.blender.org/manual/en/latest/advanced/extensions/

    Examples
    --------
    >>> from motioncurves.blender_addon.build import build_extension
    >>> built = build_extension("motioncurves_blender.zip", editor=False)
    >>> built.wheels[0].startswith("motioncurves-")
    True
    """

    path: Path
    wheels: tuple[str, ...]
    notes: tuple[str, ...]


def _normal(name: str) -> str:
    return re.sub(r"[-_.]+", "_", name).lower()


def _semver(version: str) -> str:
    """A version Blender's manifest accepts (semantic versioning: MAJOR.MINOR.PATCH)."""
    m = re.match(r"^(\d+)(?:\.(\d+))?(?:\.(\d+))?", version)
    if not m:
        raise FormatError(f"the package version {version!r} is not MAJOR.MINOR.PATCH", field="version")
    return ".".join(g or "0" for g in m.groups())


def _record_hash(data: bytes) -> str:
    return "sha256=" + base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()


def _write_wheel(out: Path, name: str, version: str, files: Iterable[tuple[str, bytes]], metadata: str) -> Path:
    """A py3-none-any wheel of ``files`` (archive name, bytes) with its dist-info and RECORD."""
    dist = f"{_normal(name)}-{version}"
    path = out / f"{dist}-py3-none-any.whl"
    info = f"{dist}.dist-info"
    entries = sorted(files)
    entries.append((f"{info}/METADATA", metadata.encode()))
    entries.append((f"{info}/WHEEL", b"Wheel-Version: 1.0\nGenerator: motioncurves blender-addon\n"
                                     b"Root-Is-Purelib: true\nTag: py3-none-any\n"))
    record = "".join(f"{n},{_record_hash(d)},{len(d)}\n" for n, d in entries) + f"{info}/RECORD,,\n"
    entries.append((f"{info}/RECORD", record.encode()))
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
        for n, d in entries:
            zi = zipfile.ZipInfo(n, _DATE)
            zi.compress_type = zipfile.ZIP_DEFLATED
            zi.external_attr = 0o644 << 16
            z.writestr(zi, d)
    path.write_bytes(buf.getvalue())
    return path


def _package_wheel(out: Path) -> Path:
    """The motioncurves package as installed (the directory this module is in), as a wheel."""
    import motioncurves

    root = Path(motioncurves.__file__).resolve().parent
    version = md.version("motioncurves")
    files = []
    for p in sorted(root.rglob("*")):
        rel = p.relative_to(root.parent).as_posix()
        if p.is_dir() or "__pycache__" in p.parts or p.suffix in (".pyc", ".pyo") or p.name.startswith("."):
            continue
        files.append((rel, p.read_bytes()))
    meta = (f"Metadata-Version: 2.1\nName: motioncurves\nVersion: {version}\n"
            "Summary: Animation motion curves: evaluation, conversion, fitting and editing\nRequires-Dist: numpy\n")
    return _write_wheel(out, "motioncurves", version, files, meta)


def _repack_wheel(dist_name: str, out: Path) -> Path:
    """An installed distribution's files (its RECORD, less byte code and compiled extension
    modules) repacked as a pure-Python wheel. ``PackageNotFoundError`` when not installed."""
    dist = md.distribution(dist_name)
    files = []
    for f in dist.files or []:
        rel = str(f).replace(os.sep, "/")
        if rel.startswith("..") or "__pycache__" in rel or rel.endswith((".pyc", ".so", ".pyd", ".dylib")):
            continue
        if ".dist-info/" in rel:
            continue  # written anew (RECORD and WHEEL must describe this wheel)
        src = Path(str(f.locate()))
        if src.is_file():
            files.append((rel, src.read_bytes()))
    meta_text = dist.read_text("METADATA") or f"Metadata-Version: 2.1\nName: {dist.metadata['Name']}\n"
    return _write_wheel(out, dist.metadata["Name"], dist.version, files, meta_text)


def _manifest_text(version: str, wheels: Iterable[str]) -> str:
    """The extension's ``blender_manifest.toml``."""
    listed = ",\n".join(f'  "./wheels/{w}"' for w in wheels)
    return f'''schema_version = "1.0.0"

id = "{EXTENSION_ID}"
version = "{_semver(version)}"
name = "motioncurves"
tagline = "Import, export and edit animation curves with motioncurves"
maintainer = "motioncurves developers"
type = "add-on"
tags = ["Animation", "Import-Export"]
blender_version_min = "{BLENDER_MIN}"
license = ["SPDX:MIT"]

wheels = [
{listed}
]

[permissions]
files = "Import and export motion curve files; the editor saves the clip it edits"
network = "The motioncurves editor: a local server on 127.0.0.1 only"
'''


def build_extension(path: str | os.PathLike[str], *, editor: bool = True) -> Built:
    """Write the Blender extension zip to ``path`` (atomically) and say what it holds.

    Parameters
    ----------
    path : str or os.PathLike
        The zip to write (replaced only once it is complete).
    editor : bool, default True
        Also bundle the editor's dependencies (:data:`EDITOR_DEPENDENCIES`) where they are
        installed; a missing one is left out with a note (the "Open in motioncurves editor"
        operator then says which is missing).

    Returns
    -------
    Built
        The zip's path, its wheels and the notes.

    Notes
    -----
    Nothing is downloaded: the motioncurves wheel is the installed package directory (sources
    and package data, no byte code), each dependency's wheel is repacked from the files its
    installed RECORD lists (``importlib.metadata``), less compiled modules. Every entry has a
    fixed time stamp, so the same installation gives the same bytes. The manifest's
    ``version`` is the package's as MAJOR.MINOR.PATCH.

    References
    ----------
    .. [1] Blender Manual, "Extensions", blender_manifest.toml reference,
       https://docs.blender.org/manual/en/latest/advanced/extensions/getting_started.html
    .. [2] PEP 427, "The Wheel Binary Package Format 1.0", https://peps.python.org/pep-0427/

    Examples
    --------
    >>> import zipfile
    >>> from motioncurves.blender_addon.build import build_extension
    >>> built = build_extension("motioncurves_blender.zip", editor=False)
    >>> sorted(zipfile.ZipFile(built.path).namelist())[:2]
    ['__init__.py', 'blender_manifest.toml']
    """
    import tempfile

    from ..format import temporary_for

    target = Path(path)
    notes: list[str] = []
    with tempfile.TemporaryDirectory(prefix="motioncurves-addon-") as tmp:
        out = Path(tmp)
        wheels = [_package_wheel(out)]
        for dep in GLTF_DEPENDENCIES:
            try:
                wheels.append(_repack_wheel(dep, out))
            except md.PackageNotFoundError:
                notes.append(f"{dep} is not installed: glTF files will not import inside Blender "
                             "(pip install 'motioncurves[gltf]' before building)")
        if editor:
            for dep in EDITOR_DEPENDENCIES:
                if any(_normal(w.name.split("-")[0]) == _normal(dep) for w in wheels):
                    continue
                try:
                    wheels.append(_repack_wheel(dep, out))
                except md.PackageNotFoundError:
                    notes.append(f"{dep} is not installed: the editor will not run inside Blender "
                                 "(pip install 'motioncurves[editor]' before building)")
        version = md.version("motioncurves")
        names = [w.name for w in wheels]
        buf = io.BytesIO()
        with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
            for arc, data in [("blender_manifest.toml", _manifest_text(version, names).encode()),
                              ("__init__.py", _SHIM.encode())] + [(f"wheels/{w.name}", w.read_bytes()) for w in wheels]:
                zi = zipfile.ZipInfo(arc, _DATE)
                zi.compress_type = zipfile.ZIP_STORED if arc.endswith(".whl") else zipfile.ZIP_DEFLATED
                zi.external_attr = 0o644 << 16
                z.writestr(zi, data)
        fd, tmpname = temporary_for(target)
        try:
            with os.fdopen(fd, "wb") as f:
                f.write(buf.getvalue())
            os.replace(tmpname, target)
        except BaseException:
            if os.path.exists(tmpname):
                os.unlink(tmpname)
            raise
    return Built(target, tuple(names), tuple(notes))
