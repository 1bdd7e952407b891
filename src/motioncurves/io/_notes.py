"""What each reader noticed and did not keep, as :class:`Note` values: the readers record them
while they read (:func:`record`), :func:`motioncurves.io.read_clips` gathers the notes of its read
(:func:`collecting`) into :attr:`motioncurves.io.Clips.notes`, and the text a user reads is built
here, from the notes' fields, in one place: :meth:`Note.message` and ``str(note)`` for one note,
:func:`note_lines` for a read's notes (a note more than :data:`SHARED_OVER` channels share said once,
with the count and the worst figure).

By format (``kind``): Maya (``.ma``) the attributes not read (``maya.unknown-attribute``,
``maya.attribute-not-read``, ``maya.form-not-read``) and a Maya file cut short (``maya.no-end-line``);
glTF the animation channels not read (``gltf.channel-not-read``: ``KHR_animation_pointer`` targets,
channels with no node); FBX the layers of a stack holding curves that were not read
(``fbx.layers-not-read``), the channels whose counted repetitions read differently past the last one
(``fbx.hold-differs``, the figure: by how much), no frame rate in the file (``fbx.no-frame-rate``,
the figure: the 24 fps assumed) and a ``UnitScaleFactor`` that is no known length unit
(``fbx.unknown-unit``, the figure: the factor); USD the time-sampled attributes not read
(``usd.samples-not-read``: of a type other than ``double``, ``float``, ``half``); Lottie what its
reader baked or did not read (``lottie.baked``, ``lottie.not-read``). BVH, CSV and motioncurves
documents refuse what they cannot read (an error), so they have no notes.
"""

from __future__ import annotations

import contextlib
import contextvars
import math
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import asdict, dataclass
from typing import Any

from ..errors import FormatError

__all__ = ["Note", "record", "collecting", "note_lines", "channels_text", "SHARED_OVER", "FIGURE"]

#: where a note's ``text`` shows its ``figure``
FIGURE = "{figure}"
#: a note shared by more than this many channels is said once, with the count and the first names
SHARED_OVER = 3


@dataclass(frozen=True)
class Note:
    """One thing a reader noticed and did not keep (or had to assume), with its place.

    Parameters
    ----------
    kind : str
        What sort of note, ``FORMAT.WHAT`` (``"usd.samples-not-read"``, ``"fbx.hold-differs"``):
        notes of one kind and text are said together.
    text : str
        What was found and what was kept instead, without the place; :data:`FIGURE` marks where
        ``figure`` is shown.
    file : str, optional
        The file read.
    channel : str, optional
        The channel (or the node, an attribute) it concerns.
    key : int, optional
        The key's index in its channel.
    field : str, optional
        The field as the file format spells it.
    figure : float, optional
        The measured or assumed number the note is about (a difference, a frame rate, a factor).
    line : int, optional
        The file's line it was found on.

    Notes
    -----
    ``str(note)`` reads as a :class:`~motioncurves.errors.FormatError` does, ``FILE: channel NAME,
    key I, field F: message``; :meth:`error` is that error (``read_clips(..., strict=True)``
    raises it), :meth:`as_dict` the fields as JSON (``motioncurves info --format json``).

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): what each reader
       notes.

    Examples
    --------
    >>> from motioncurves.io import Note
    >>> n = Note("fbx.no-frame-rate", "the file records no frame rate: {figure} fps assumed",
    ...          file="take.fbx", figure=24.0)
    >>> str(n)
    'take.fbx: the file records no frame rate: 24 fps assumed'
    """

    kind: str
    text: str
    file: str | None = None
    channel: str | None = None
    key: int | None = None
    field: str | None = None
    figure: float | None = None
    line: int | None = None

    @property
    def message(self) -> str:
        """The note's text with its figure (and the line it was found on), without the place."""
        return self.said(self.figure)

    def said(self, figure: float | None) -> str:
        """The text with ``figure`` in place of the note's own (the worst of a group's)."""
        body = self.text.replace(FIGURE, figure_text(figure)) if FIGURE in self.text else self.text
        return f"line {self.line}: {body}" if self.line is not None else body

    def error(self) -> FormatError:
        """The note as the error ``strict`` raises."""
        return FormatError(self.message, file=self.file, channel=self.channel, key=self.key, field=self.field)

    def as_dict(self) -> dict[str, Any]:
        """The note's fields and its ``message``, as JSON values (a non-finite figure as None)."""
        d = asdict(self)
        d["message"] = self.message
        if d["figure"] is not None and not math.isfinite(d["figure"]):
            d["figure"] = None
        return d

    def __str__(self) -> str:
        return str(self.error())


def figure_text(x: float | None) -> str:
    """A note's figure as its text shows it (6 significant digits, ``24`` for 24.0)."""
    return "?" if x is None else f"{x:.6g}"


#: the notes of the read under way in this context (None: nobody gathers them)
_gathered: contextvars.ContextVar[list[Note] | None] = contextvars.ContextVar("motioncurves_io_notes",
                                                                             default=None)


def record(notes: Iterable[Note]) -> None:
    """Add notes to those of the read under way (:func:`collecting`); nothing where none is.

    A reader records its notes once it has made the clips they belong to (not before a path that
    may give up and leave the file to another: that one records its own)."""
    into = _gathered.get()
    if into is not None:
        into.extend(notes)


@contextlib.contextmanager
def collecting() -> Iterator[list[Note]]:
    """Gather, in a list, every note the readers record inside the ``with`` block."""
    notes: list[Note] = []
    token = _gathered.set(notes)
    try:
        yield notes
    finally:
        _gathered.reset(token)


def _as_note(n: Any) -> Note:
    """A note, or a :class:`~motioncurves.errors.FormatError` (or text) said as one."""
    if isinstance(n, Note):
        return n
    return Note("", str(getattr(n, "message", n)), file=getattr(n, "file", None), channel=getattr(n, "channel", None),
                key=getattr(n, "key", None), field=getattr(n, "field", None))


def channels_text(names: Sequence[Any], shown: int = SHARED_OVER) -> str:
    """``60 channels (a, b, c, and 57 more)``: a group's count and its first names."""
    listed = ", ".join(str(n) for n in names[:shown])
    return f"{len(names)} channels ({listed}{f', and {len(names) - shown} more' if len(names) > shown else ''})"


def note_lines(notes: Sequence[Any], over: int = SHARED_OVER) -> list[str]:
    """The lines a read's notes are said in, in their order.

    Parameters
    ----------
    notes : sequence of Note
        :attr:`motioncurves.io.Clips.notes` (a ``FormatError`` is taken as a note of no kind).
    over : int, default SHARED_OVER
        A note of one kind and text that more than this many channels share is one line.

    Returns
    -------
    list of str
        ``str(note)`` for each note; for a shared one ``FILE: 60 channels (a, b, c, and 57 more):
        text``, with the worst figure of them (the largest in size, and whose it is) and the lines
        they were found on where the file has lines.

    Notes
    -----
    The command line prints each line as a warning (``convert``, ``check``, ``info``,
    ``to-euler``), the Blender add-on's import shows each in Blender's info area.

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): what each reader
       notes.

    Examples
    --------
    >>> from motioncurves.io import Note, note_lines
    >>> notes = [Note("fbx.hold-differs", "held values differ by {figure}", file="a.fbx", channel=f"n{i}.tx",
    ...               figure=float(i)) for i in range(5)]
    >>> note_lines(notes)
    ['a.fbx: 5 channels (n0.tx, n1.tx, n2.tx, and 2 more): held values differ by 4 (the largest, n4.tx)']
    """
    items = [_as_note(n) for n in notes]
    groups: dict[tuple[Any, ...], list[int]] = {}
    for i, n in enumerate(items):
        key = (n.file, n.kind, n.text, n.key, n.field) if n.channel is not None else (i,)
        groups.setdefault(key, []).append(i)
    lines: list[tuple[int, str]] = []
    for idx in groups.values():
        group = [items[i] for i in idx]
        if len(idx) <= over or len({n.channel for n in group}) != len(idx):
            lines.extend((i, str(items[i])) for i in idx)
            continue
        first = group[0]
        figures = [n for n in group if n.figure is not None]
        worst = max(figures, key=lambda n: abs(n.figure) if math.isfinite(n.figure) else math.inf,  # type: ignore[arg-type]
                    default=None)
        text = Note(first.kind, first.text, figure=None if worst is None else worst.figure).message
        tail = []
        at = [str(n.line) for n in group if n.line is not None]
        if at:
            tail.append(f"lines {', '.join(at[:3])}{', ...' if len(at) > 3 else ''}")
        if worst is not None and len({n.figure for n in figures}) > 1:
            tail.append(f"the largest, {worst.channel}")
        place = "".join(f", {k} {v}" for k, v in (("key", first.key), ("field", first.field)) if v is not None)
        lines.append((idx[0], f"{first.file + ': ' if first.file else ''}"
                              f"{channels_text([n.channel for n in group], over)}{place}: {text}"
                              + (f" ({'; '.join(tail)})" if tail else "")))
    return [text for _, text in sorted(lines, key=lambda x: x[0])]
