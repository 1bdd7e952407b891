"""Interchange with other tools' files.

Every reader returns :class:`~motioncurves.clip.Clip` objects, every writer takes them; errors
are :class:`~motioncurves.errors.FormatError` naming the file and the place. :func:`read_any`
and :func:`write_any` pick the format from the file extension (or an explicit ``fmt``); a source
holding several clips (a glTF file with several animations) gives the one named by ``clip``, by
default the first; :func:`read_clips` gives every clip of a file, and in ``notes`` what the
reader noticed and did not keep (``strict``: the first is the error). A ``.json`` file is a
motioncurves document unless its content is a Lottie one.

Formats are registered in ``READERS`` / ``WRITERS`` as ``"module:function"`` so that importing
``motioncurves.io`` stays cheap; each format lives in its own module of this package.
"""

from __future__ import annotations

import contextvars
import importlib
import os
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..errors import FormatError
from ._notes import Note, note_lines

if TYPE_CHECKING:
    from collections.abc import Mapping

    from ..clip import Clip

__all__ = ["format_of", "extensions", "read_any", "read_clips", "Clips", "Note", "note_lines", "write_any"]

#: Told, in this context, of every file :func:`read_clips` reads, ``f("read", path, clips, format)``
#: (the clips by name), and every file :func:`write_any` writes, ``f("written", path, clip, format)``
#: (the clip or clips by name); None: nobody is. ``motioncurves.batch`` counts a job's keys this way
#: instead of reading its input and output again.
_observer: contextvars.ContextVar[Callable[[str, str, Any, str], None] | None] = \
    contextvars.ContextVar("motioncurves_io_observer", default=None)

#: format name -> file extensions
FORMATS: dict[str, tuple[str, ...]] = {
    "motioncurves": (".json", ".mc"),
    "gltf": (".gltf", ".glb"),
    "bvh": (".bvh",),
    "csv": (".csv",),
    "usd": (".usda", ".usdc", ".usd"),
    "maya": (".ma", ".anim"),
    "fbx": (".fbx",),
    "lottie": (),  # .json files, told from motioncurves documents by their content
}
#: format name -> "module:function" returning a Clip or a dict of clips
READERS: dict[str, str] = {
    "motioncurves": "motioncurves.format:load",
    "gltf": "motioncurves.io.gltf:read_gltf",
    "bvh": "motioncurves.io.bvh:read_bvh",
    "csv": "motioncurves.io.csv:read_csv",
    "usd": "motioncurves.io.usd:read_usd",
    "maya": "motioncurves.io.maya:read_maya",
    "fbx": "motioncurves.io.fbx:read_fbx",
    "lottie": "motioncurves.io.lottie:read_lottie",
}
#: format name -> "module:function" taking (clip, path)
WRITERS: dict[str, str] = {
    "motioncurves": "motioncurves.format:save",
    "gltf": "motioncurves.io.gltf:write_gltf",
    "bvh": "motioncurves.io.bvh:write_bvh",
    "csv": "motioncurves.io.csv:write_csv",
    "usd": "motioncurves.io.usd:write_usd",
    "maya": "motioncurves.io.maya:write_maya",
    "lottie": "motioncurves.io.lottie:write_lottie",
}


def extensions(*, writable: bool = False) -> tuple[str, ...]:
    """Every file extension :func:`format_of` knows, from :data:`FORMATS` (the one registry).

    Parameters
    ----------
    writable : bool, default False
        Only the extensions of formats with a writer in :data:`WRITERS`.

    Returns
    -------
    tuple of str
        The extensions, lower case with their dot, in the registry's order (a Lottie document is
        a ``.json`` file, told from a motioncurves document by its content when read).

    Notes
    -----
    ``convert --help`` and the usage error for an output extension nothing writes list these,
    so that the lists cannot drift from what :func:`format_of` accepts. ``.fbx`` is read only.

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): what each format
       keeps, converts and refuses.

    Examples
    --------
    >>> from motioncurves.io import extensions
    >>> ".anim" in extensions(writable=True), ".fbx" in extensions(writable=True)
    (True, False)
    """
    return tuple(e for name, exts in FORMATS.items() if not writable or name in WRITERS for e in exts)


def _resolve(spec: str) -> Any:
    mod, _, func = spec.partition(":")
    return getattr(importlib.import_module(mod), func)


def format_of(path: str | os.PathLike[str], fmt: str | None = None, *, reading: bool = True) -> str:
    """The format name of a file, from an explicit name or its extension.

    Parameters
    ----------
    path : str or os.PathLike
        The file.
    fmt : str, optional
        An explicit format name (``motioncurves``, ``gltf``, ``bvh``, ``csv``, ``usd``, ``maya``,
        ``fbx``, ``lottie``).
    reading : bool, default True
        Whether the file is to be read (a ``.json`` file's content then decides between
        motioncurves and Lottie).

    Returns
    -------
    str
        The format name.

    Raises
    ------
    FormatError
        For an unknown ``fmt`` or extension (the message lists the known ones).

    Notes
    -----
    Extensions: ``.json``/``.mc`` motioncurves, ``.gltf``/``.glb``, ``.bvh``, ``.csv``,
    ``.usda``/``.usdc``/``.usd``, ``.ma``/``.anim``, ``.fbx``; a ``.json`` file to be read is a
    Lottie document when its first 64 KiB look like one.

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): what each format
       keeps, converts and refuses.

    Examples
    --------
    >>> from motioncurves.io import format_of
    >>> format_of("walk.glb"), format_of("take.bvh"), format_of("shot.usda")
    ('gltf', 'bvh', 'usd')
    """
    if fmt is not None:
        if fmt not in FORMATS:
            raise FormatError(f"unknown format {fmt!r}; known: {', '.join(FORMATS)}", file=str(path))
        return fmt
    suffix = Path(path).suffix.lower()
    if suffix == ".json" and reading and _is_lottie(path):
        return "lottie"
    for name, exts in FORMATS.items():
        if suffix in exts:
            return name
    known = ", ".join(extensions())
    raise FormatError(f"cannot tell the format from the extension {suffix!r} (known: {known}); "
                      "name it with --from/--to", file=str(path))


def _is_lottie(path: str | os.PathLike[str]) -> bool:
    """Whether an existing .json file is a Lottie document (by its first 64 KiB)."""
    try:
        with open(path, "rb") as f:
            head = f.read(65536)
    except OSError:
        return False
    from .lottie import looks_like_lottie

    return looks_like_lottie(head)


#: formats whose files hold several clips (a glTF file's animations, an FBX file's stacks)
MULTI_CLIP = frozenset({"gltf", "fbx"})


#: a reader's keyword value: ``interp``, ``time_unit``, ``length_unit`` (str), ``fps`` (float),
#: ``layer`` (int or str), ``prims`` (str or a sequence of them)
ReaderOption = str | float | Sequence[str] | None


class Clips(dict):  # type: ignore[type-arg]
    """Every clip of a file, by name (a ``dict``), and the reader's ``notes``.

    Parameters
    ----------
    clips : mapping of str to Clip
        The clips, in the file's order.
    notes : list of Note, optional
        What the reader noticed and did not keep.

    Attributes
    ----------
    notes : list of Note
        One per thing the file holds that the clips do not keep (an attribute not read, a channel
        of a kind motioncurves does not read, a layer not read ...) or that the reader had to
        assume (FBX's frame rate), each naming the file and, where there is one, the channel, key
        and field, its ``kind`` and ``figure``: ``str(note)`` is its one line, :func:`note_lines`
        the lines the command line prints. Not raised (``read_clips(..., strict=True)`` raises
        the first instead).

    Notes
    -----
    A ``dict`` of clips as :func:`read_clips` always returned, with ``notes`` beside them: the
    notes of this read, not stored in the clips' ``meta`` (a document saved from them and read
    again has no notes of its own).

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): what each reader
       notes.

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io import Clips
    >>> clips = Clips({"": mc.Clip({"a": mc.Curve([mc.Key(0, 1.0)])})})
    >>> list(clips), clips.notes
    ([''], [])
    """

    def __init__(self, clips: Mapping[str, Clip] | None = None, notes: list[Note] | None = None) -> None:
        super().__init__(clips or {})
        self.notes: list[Note] = list(notes or [])


def read_clips(path: str | os.PathLike[str], *, fmt: str | None = None, strict: bool = False,
               **options: ReaderOption) -> Clips:
    """Every clip of a file, by name, in the file's order, with what the reader did not keep.

    Parameters
    ----------
    path : str or os.PathLike
        The file.
    fmt : str, optional
        The format (default from the extension, :func:`format_of`).
    strict : bool, default False
        A note is an error: raise the first (:class:`~motioncurves.errors.FormatError`, saying how
        many more there are) instead of returning it in ``notes``.
    **options
        The reader's keywords: ``interp``, ``time_unit``, ``fps`` (CSV, :func:`~motioncurves.io.csv.read_csv`),
        ``length_unit`` (BVH), ``prims`` (USD), ``layer`` (FBX).

    Returns
    -------
    Clips
        A ``dict`` of the clips by name (``{"": clip}`` for a one-clip format; a format holding
        several, ``MULTI_CLIP``, gives them all, and is refused when it holds none), and ``notes``,
        the reader's notes (:class:`Clips`).

    Raises
    ------
    FormatError
        For a file the reader refuses, naming the file and the place; with ``strict`` for the
        first note.

    Notes
    -----
    The notes by format: Maya the attributes not read and a file cut short; glTF the channels not
    read (``KHR_animation_pointer`` targets); FBX the layers not read, counted repetitions that
    read differently (by how much), the 24 fps assumed where the file records no frame rate and an
    unknown ``UnitScaleFactor``; USD the time-sampled attributes of a type not read
    (``xformOp:translate`` ...); Lottie what was baked or not read. BVH, CSV and motioncurves
    documents refuse what they cannot read, so they have none. Readers record the notes while they
    read (:class:`Note`: kind, place, figure); the command line prints them, one line each
    (:func:`note_lines`: a note of one kind many channels share once, with the count and the worst
    figure), and ``--strict`` makes them errors.

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): what each format
       keeps, converts and refuses.

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io import read_clips, write_any
    >>> _ = write_any(mc.Clip({"ball.tz": mc.Curve([mc.Key(0, 0.0), mc.Key(12, 1.0)])}), "ball.csv")
    >>> clips = read_clips("ball.csv", fps=30)
    >>> clips[""].fps, clips.notes
    (30.0, [])
    """
    from ._notes import collecting

    name = format_of(path, fmt)
    reader = _resolve(READERS[name])
    with collecting() as notes:  # what the reader records while it reads (motioncurves.io._notes)
        result = reader(path, strict=strict, **options) if name == "maya" else reader(path, **options)
    if isinstance(result, dict):
        if not result:
            raise FormatError("the file holds no animation", file=str(path))
        clips = Clips(result)
    else:
        clips = Clips({"": result})
    clips.notes = notes
    if strict and clips.notes:
        first, more = clips.notes[0], len(clips.notes) - 1
        raise FormatError(first.message + (f" (and {more} more note{'s' if more > 1 else ''})" if more else ""),
                          file=first.file or str(path), channel=first.channel, key=first.key, field=first.field)
    observer = _observer.get()
    if observer is not None:
        observer("read", os.fspath(path), clips, name)
    return clips


def pick_clip(clips: dict[str, Any], clip: str | None, file: str | os.PathLike[str]) -> tuple[str, Any]:
    """``(name, clip)``: the clip named ``clip`` of :func:`read_clips`'s result, by default the first."""
    if clip is None:
        name = next(iter(clips))
        return name, clips[name]
    if list(clips) == [""]:
        raise FormatError("this file holds a single clip: --clip does not apply", file=str(file))
    if clip not in clips:
        raise FormatError(f"no clip named {clip!r}; clips: {', '.join(clips)}", file=str(file))
    return clip, clips[clip]


def read_any(path: str | os.PathLike[str], *, clip: str | None = None, fmt: str | None = None,
             strict: bool = False, **options: ReaderOption) -> Any:
    """Read one clip from any supported file.

    Parameters
    ----------
    path : str or os.PathLike
        The file.
    clip : str, optional
        The clip to read from a file holding several (a glTF file's animations, an FBX file's
        stacks); default the first.
    fmt : str, optional
        The format (default from the extension, :func:`format_of`).
    strict : bool, default False
        What the reader notes (what it does not keep) is an error (:func:`read_clips`).
    **options
        The reader's keywords (:func:`read_clips`).

    Returns
    -------
    Clip
        The clip.

    Notes
    -----
    Errors are :class:`~motioncurves.errors.FormatError` naming the file and the place; a format
    whose extra is not installed raises an ``ImportError`` naming the ``pip install`` command.
    ``read_clips`` gives every clip of a file, and the reader's notes.

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): what each format
       keeps, converts and refuses.

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io import read_any, write_any
    >>> clip = mc.Clip({"ball.tz": mc.Curve([mc.Key(0, 0.0), mc.Key(12, 1.0)])})
    >>> _ = write_any(clip, "ball.csv")
    >>> read_any("ball.csv").names
    ('ball.tz',)
    """
    return pick_clip(read_clips(path, fmt=fmt, strict=strict, **options), clip, path)[1]


def write_any(clip: Clip | Mapping[str, Clip], path: str | os.PathLike[str], *, fmt: str | None = None,
              **options: Any) -> Any:
    """Write a clip to any supported file format, atomically.

    Parameters
    ----------
    clip : Clip or mapping of str to Clip
        The clip (or, for glTF, the one writable format of :data:`MULTI_CLIP`, clips by name).
    path : str or os.PathLike
        The file; ``.json`` is motioncurves unless ``fmt="lottie"``; the writable extensions are
        ``extensions(writable=True)`` (FBX is read only).
    fmt : str, optional
        The format (default from the extension).
    **options
        The writer's keywords (:func:`motioncurves.io.gltf.write_gltf` ...).

    Returns
    -------
    object
        What the writer returns: for interchange formats a dict per channel of what the file's
        reader sees (keys written, ``max_error`` measured on the file read back, where, and
        ``name_in_file`` with a note where the format renames the channel,
        :func:`motioncurves.io.readback.note_renames`); None for motioncurves files.

    Raises
    ------
    FormatError
        For a format motioncurves cannot write (FBX), a ``path`` that exists and is not a regular
        file (a device, a pipe, a folder: refused before any work), or what the writer refuses.

    Notes
    -----
    Writers refuse what their format cannot hold ("<format> cannot hold ...") rather than drop it
    silently, and report what a conversion changed; saves are atomic, so a failed save leaves
    the user's file as it was.

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): what each format
       keeps, converts and refuses.

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io import write_any
    >>> clip = mc.Clip({"ball.tz": mc.Curve([mc.Key(0, 0.0), mc.Key(12, 1.0)])})
    >>> write_any(clip, "ball.json") is None
    True
    """
    name = format_of(path, fmt, reading=False)
    if name not in WRITERS:
        raise FormatError(f"motioncurves cannot write {name} files (writable: {', '.join(extensions(writable=True))})",
                          file=str(path))
    from ..format import refuse_special_target
    from .readback import note_renames

    refuse_special_target(path)  # a device or pipe would become a plain file: refused before any work

    result = note_renames(_resolve(WRITERS[name])(clip, path, **options), name, path, clip)
    observer = _observer.get()
    if observer is not None:
        observer("written", os.fspath(path), clip, name)
    return result


#: public readers and writers, imported on first use: ``mc.io.read_gltf`` etc.
_PUBLIC = {"read_gltf": "gltf", "write_gltf": "gltf", "read_bvh": "bvh", "write_bvh": "bvh",
           "read_csv": "csv", "write_csv": "csv", "read_usd": "usd", "write_usd": "usd",
           "read_maya": "maya", "write_maya": "maya", "read_fbx": "fbx", "read_lottie": "lottie",
           "write_lottie": "lottie"}


def __getattr__(name: str) -> Any:
    if name in _PUBLIC:
        return getattr(importlib.import_module(f"{__name__}.{_PUBLIC[name]}"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
