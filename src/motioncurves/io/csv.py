"""CSV: one column per channel, one row per time.

The file is ``time,NAME,NAME,...`` followed by one row of numbers per time::

    time,ball.tx,ball.ty
    0,0.0,1.0
    1,0.25,0.9375

:func:`read_csv` makes one key per row and column (``linear`` or ``constant``, chosen by
``interp``), in ``time_unit`` with ``fps``: those the header's first cell names when it is
``time (seconds @ 30 fps)`` or ``time (frames @ 25 fps)``, else frames at 24 fps. :func:`write_csv`
writes that cell (plain ``time`` for frames at 24 fps), so a clip's time unit and rate come back.
:func:`write_csv` samples every channel (rotations as
``NAME.x`` ... ``NAME.w``) at given times, given frames, every ``step`` frames of a frame range, or by
default at every whole frame of the keyed range (at most ``max_rows`` rows unless asked), and prints
each number with ``repr`` (the shortest text that reads back to the same float), so export ->
import is exact.

Refused, with the line number (and column): a missing or bad header, duplicate or empty names,
ragged rows, empty or non-numeric cells, NaN and infinities, and times that do not strictly
increase. The numbers are parsed with numpy in one pass (no Python loop per value or row);
:func:`numeric_table` is shared with the BVH reader.
"""

from __future__ import annotations

import math
import os
import re
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..clip import TIME_UNITS, Clip
from ..curve import Curve
from ..errors import FormatError
from ..format import read_file_bytes

__all__ = ["read_csv", "write_csv", "numeric_table", "read_bytes", "keyed_curve", "keyed_curves", "time_header"]

#: key interpolations a CSV import can make
CSV_INTERPS = ("linear", "constant")

_SPACE = np.array([ord(c) for c in " \t\r\n\v\f"], dtype=np.uint8)
_IS_SPACE = np.zeros(256, bool)  # a look-up table: faster than np.isin on a file's bytes
_IS_SPACE[_SPACE] = True


read_bytes = read_file_bytes  # the readers' shared way to read a file

def numeric_table(
    data: bytes,
    *,
    sep: str | None,
    first_line: int,
    file: str | None,
    columns: int | None = None,
    what: str = "row",
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    r"""Parse rows of numbers in one vectorised pass.

    Parameters
    ----------
    data : bytes
        The text of the rows (blank lines skipped).
    sep : str or None
        ``","``, or ``None`` for whitespace.
    first_line : int
        The file's line number of the first line of ``data`` (for messages).
    file : str or None
        The file name messages name.
    columns : int, optional
        The number of cells every row must have.
    what : str, default "row"
        What a row is called in messages.

    Returns
    -------
    values : numpy.ndarray
        (rows, columns) float64.
    lines : numpy.ndarray
        The file line number of every row.
    cells : numpy.ndarray
        The cells' text (bytes).

    Raises
    ------
    FormatError
        For rows of different lengths or a cell that is not a finite number (naming the file, line
        and column).

    Notes
    -----
    One ``numpy`` conversion of all cells, no Python loop per cell; the exact text of every cell
    is kept so that a writer can reproduce its digits.

    References
    ----------
    .. [1] Shafranovich, Y., "Common Format and MIME Type for Comma-Separated Values (CSV)
       Files", RFC 4180, 2005, https://www.rfc-editor.org/rfc/rfc4180

    Examples
    --------
    >>> from motioncurves.io.csv import numeric_table
    >>> values, lines, cells = numeric_table(b"0,1\n1,2\n", sep=",", first_line=2, file="t.csv")
    >>> values, lines
    (array([[0., 1.],
           [1., 2.]]), array([2, 3]))
    """
    buf = np.frombuffer(data, dtype=np.uint8)
    nl_pos = np.flatnonzero(buf == 10)
    n_lines = len(nl_pos) + 1
    is_space = _IS_SPACE[buf]
    starts = ~is_space
    starts[1:] &= is_space[:-1]
    start_line = np.searchsorted(nl_pos, np.flatnonzero(starts))  # newlines before each token start
    filled = np.bincount(start_line, minlength=n_lines) > 0  # non-blank lines
    if sep is None:
        cells = np.bincount(start_line, minlength=n_lines)
    else:
        sep_line = np.searchsorted(nl_pos, np.flatnonzero(buf == ord(sep)))
        cells = np.bincount(sep_line, minlength=n_lines) + 1
    rows = np.flatnonzero(filled)
    if len(rows) == 0:
        return np.zeros((0, columns or 0)), np.zeros(0, np.int64), np.zeros(0, "S1")
    width = int(cells[rows[0]]) if columns is None else columns
    bad = np.flatnonzero(cells[rows] != width)
    if len(bad):
        r = rows[bad[0]]
        raise FormatError(
            f"line {r + first_line}: {what} has {cells[r]} values, expected {width}",
            file=file,
        )
    if sep is None:
        tokens = np.array(data.split())
    else:
        all_cells = re.split(rb"[,\n]", data)
        cell_line = np.repeat(np.arange(n_lines), cells)
        keep = filled[cell_line]
        tokens = np.array(all_cells)[keep]
    try:
        if b"_" in data:  # Python's float() accepts 1_000; a table cell must not
            raise ValueError
        values = tokens.astype(np.float64)
    except ValueError:
        values = None
    if values is None:  # error path only: find the first bad cell
        for i, tok in enumerate(tokens.tolist()):
            try:
                if b"_" in tok:
                    raise ValueError
                float(tok)
            except ValueError:
                r, c = divmod(i, width)
                line = int(rows[r]) + first_line
                shown = tok.decode("utf-8", "replace").strip()
                text = f"{shown!r} is not a number" if shown else "an empty cell"
                raise FormatError(f"line {line}, column {c + 1}: {text}", file=file) from None
        raise FormatError("cannot parse the numbers", file=file)  # pragma: no cover
    table = values.reshape(len(rows), width)
    nonfinite = np.argwhere(~np.isfinite(table))
    if len(nonfinite):
        r, c = (int(x) for x in nonfinite[0])
        line = int(rows[r]) + first_line
        raise FormatError(
            f"line {line}, column {c + 1}: {float(table[r, c])!r} is not a finite number",
            file=file,
        )
    return table, rows + first_line, tokens


def keyed_curve(times: ArrayLike, values: ArrayLike, interp: str, **kw: Any) -> Curve:
    r"""A curve with one key per (time, value) pair, all of one interpolation.

    Parameters
    ----------
    times, values : array_like
        The keys, times strictly increasing.
    interp : str
        The keys' interpolation (``linear``, ``constant`` ...).
    **kw
        Other channel settings (``unit``, ``rotation_order``, ``meta``, ``pre``, ``post``,
        ``frames_per_unit``, ...: :func:`keyed_curves`).

    Returns
    -------
    Curve
        The curve; tangents ``vector`` (Maya's linear), so a ``bezier`` reading is the polyline.

    Notes
    -----
    What CSV and other sample tables are read as: the samples exact, straight (or held) between
    them. Built in bulk as :func:`keyed_curves` builds many (no Key objects).

    References
    ----------
    .. [1] Shafranovich, Y., "Common Format and MIME Type for Comma-Separated Values (CSV)
       Files", RFC 4180, 2005, https://www.rfc-editor.org/rfc/rfc4180

    Examples
    --------
    >>> from motioncurves.io.csv import keyed_curve
    >>> keyed_curve([0, 1, 2], [0, 1, 0], "linear")
    Curve(3 keys, t=[0, 2], pre=constant, post=constant)
    """
    return keyed_curves(times, np.asarray(values, dtype=float)[:, None], interp, [kw])[0]


def keyed_curves(times: ArrayLike, values: np.ndarray, interp: str, settings: list[dict[str, Any]],
                 names: list[str] | None = None, file: str | None = None) -> list[Curve]:
    """One curve per column of ``values`` (n keys x C), all keyed at ``times`` with ``interp`` keys
    and ``vector`` tangents, ``settings[c]`` the channel's (unit, rotation order, ...): built in
    bulk (:func:`motioncurves.columns.curves`), without a Key object.

    Parameters
    ----------
    times : (n,) array_like
        The key times, strictly increasing.
    values : (n, C) array
        One column of key values per channel.
    interp : str
        The interpolation of every key (``linear``, ``constant``, ...).
    settings : list of dict
        Per channel, :meth:`motioncurves.columns.KeyTable.of_arrays` settings and ``unit``,
        ``rotation_order``, ``meta``.
    names : list of str, optional
        The channels' names, for error messages.
    file : str, optional
        The file read, for error messages.

    Returns
    -------
    list of Curve
        One curve per column, all backed by one key table.

    Raises
    ------
    FormatError
        A non-finite value or times not strictly increasing, naming the channel and key.

    Notes
    -----
    Every key of every column is checked with array operations at once; the clip the curves
    go into resolves and compiles them together on first use.

    References
    ----------
    .. [1] The motioncurves file format, ``docs/format.md``.

    Examples
    --------
    >>> from motioncurves.io.csv import keyed_curves
    >>> import numpy as np
    >>> a, b = keyed_curves([0.0, 1.0], np.array([[0.0, 1.0], [2.0, 3.0]]), "linear", [{}, {}])
    >>> float(a(0.5)), float(b(0.5))
    (1.0, 2.0)
    """
    from .. import columns

    t = np.asarray(times, dtype=float)
    vals = np.asarray(values, dtype=float)
    return columns.curves([{"t": t, "v": vals[:, c], "interp": interp, "tangent": "vector", **settings[c]}
                           for c in range(vals.shape[1])], names, file)


#: the first header cell: ``time``, or ``time (UNIT[, FPS fps])`` as :func:`write_csv` writes it
_TIME_HEAD = re.compile(
    r"^time(?:\s*\(\s*(?P<unit>frames?|seconds?)\s*(?:@\s*(?P<fps>[0-9]+(?:\.[0-9]*)?(?:[eE][+-]?[0-9]+)?)\s*fps)?\s*\))?$",
    re.IGNORECASE,
)


def time_header(time_unit: str, fps: float) -> str:
    r"""The first header cell :func:`write_csv` writes, which says how to read the time column.

    Parameters
    ----------
    time_unit : {"frame", "second"}
        The clip's time unit.
    fps : float
        The clip's frame rate.

    Returns
    -------
    str
        ``time`` for frames at 24 fps (what :func:`read_csv` assumes of a plain ``time`` column),
        else ``time (seconds @ 30 fps)`` / ``time (frames @ 25 fps)``.

    Notes
    -----
    A CSV file has no place for a clip's settings but its header; without them a reader takes a
    time column in seconds for frames (a clip at 24 fps plays 24 times too fast) and every rate for
    24 fps. The rate is written with ``repr`` (the shortest text that reads back to the same float),
    so ``30000/1001`` survives. No comma is used, so the cell needs no quoting.

    References
    ----------
    .. [1] Shafranovich, Y., "Common Format and MIME Type for Comma-Separated Values (CSV)
       Files", RFC 4180, 2005, https://www.rfc-editor.org/rfc/rfc4180

    Examples
    --------
    >>> from motioncurves.io.csv import time_header
    >>> from motioncurves.io.csv import time_header
    >>> time_header("frame", 24), time_header("second", 30)
    ('time', 'time (seconds @ 30 fps)')
    """
    if time_unit == "frame" and fps == 24:
        return "time"
    rate = repr(float(fps))
    rate = rate[:-2] if rate.endswith(".0") else rate
    return f"time ({time_unit}s @ {rate} fps)"


def read_csv(
    path: str | os.PathLike[str], interp: str = "linear", time_unit: str | None = None,
    fps: float | None = None,
) -> Clip:
    r"""Read a ``time,NAME,...`` table into a clip, one key per row and channel.

    Parameters
    ----------
    path : str or os.PathLike
        The ``.csv`` file: a header ``time,NAME,...``, then rows of numbers.
    interp : str, default "linear"
        The keys' interpolation.
    time_unit : {"frame", "second"}, optional
        The unit of the time column: by default the one the header names (``time (seconds @ 30 fps)``,
        as :func:`write_csv` writes it), else ``"frame"``.
    fps : float, optional
        The clip's frame rate: by default the header's, else 24.

    Returns
    -------
    Clip
        One channel per column after the first.

    Raises
    ------
    FormatError
        For a missing or repeated header name, rows of different lengths, cells that are not finite
        numbers, or times that do not increase (naming the file, line and column).

    Notes
    -----
    The samples are exact at the rows and, with ``linear``, straight between them (held beyond
    them), the curve a fit of the samples is measured against.

    References
    ----------
    .. [1] Shafranovich, Y., "Common Format and MIME Type for Comma-Separated Values (CSV)
       Files", RFC 4180, 2005, https://www.rfc-editor.org/rfc/rfc4180

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io.csv import read_csv, write_csv
    >>> _ = write_csv(mc.Clip({"ball.tz": mc.Curve([mc.Key(0, 0.0), mc.Key(12, 1.0)])}), "ball.csv")
    >>> read_csv("ball.csv")
    Clip(1 channels, fps=24, time_unit='frame')
    """
    file = str(path)
    if interp not in CSV_INTERPS:
        raise FormatError(f"interp must be one of {', '.join(CSV_INTERPS)}, got {interp!r}", file=file)
    if time_unit is not None and time_unit not in TIME_UNITS:
        raise FormatError(f"time_unit must be frame or second, got {time_unit!r}", file=file)
    if fps is not None and (isinstance(fps, bool) or not isinstance(fps, (int, float))
                            or not math.isfinite(fps) or fps <= 0):
        raise FormatError(f"fps must be a positive number, got {fps!r}", file=file)
    raw = read_bytes(path)
    if raw.startswith(b"\xef\xbb\xbf"):
        raw = raw[3:]
    try:
        raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise FormatError(f"not UTF-8 text (byte {e.start})", file=file) from None
    # header: the first non-blank line
    lines_before = 0
    rest = raw
    while True:
        head, nlc, tail = rest.partition(b"\n")
        lines_before += 1
        if head.strip() or not nlc:
            break
        rest = tail
    if not head.strip():
        raise FormatError("the file is empty (expected a header time,NAME,...)", file=file)
    import csv as _csv

    header = next(_csv.reader([head.decode("utf-8").rstrip("\r")]))
    hl = lines_before
    names = [h.strip() for h in header]
    head_time = _TIME_HEAD.match(names[0]) if names else None
    if head_time is None:
        raise FormatError(f'line {hl}: the header must start with "time" (or "time (seconds @ 30 fps)"), '
                          f"found {names[0]!r}", file=file)
    if time_unit is None:
        time_unit = "second" if (head_time["unit"] or "frame").lower().startswith("s") else "frame"
    if fps is None:
        fps = float(head_time["fps"]) if head_time["fps"] else 24.0
        if not math.isfinite(fps) or fps <= 0:
            raise FormatError(f"line {hl}: the header's fps must be a positive number, got {head_time['fps']!r}",
                              file=file)
    if len(names) < 2:
        raise FormatError(f"line {hl}: the header names no channel (expected time,NAME,...)", file=file)
    seen: set[str] = set()
    for j, n in enumerate(names[1:], start=2):
        if not n:
            raise FormatError(f"line {hl}, column {j}: empty channel name", file=file)
        if n in seen:
            raise FormatError(f"line {hl}, column {j}: duplicate channel name {n!r}", file=file)
        seen.add(n)
    table, line_no, _ = numeric_table(tail, sep=",", first_line=hl + 1, file=file, columns=len(names))
    if len(table) == 0:
        raise FormatError("no data rows after the header", file=file)
    t = table[:, 0]
    d = np.diff(t)
    bad = np.flatnonzero(d <= 0)
    if len(bad):
        i = int(bad[0]) + 1
        what = "duplicate" if d[i - 1] == 0 else "unsorted"
        raise FormatError(
            f"line {line_no[i]}: {what} time {float(t[i])!r} (previous row, line {line_no[i - 1]}, "
            f"has {float(t[i - 1])!r}); times must strictly increase",
            file=file,
        )
    fpu = 1.0 if time_unit == "frame" else float(fps)
    curves = keyed_curves(t, table[:, 1:], interp, [{"frames_per_unit": fpu}] * (len(names) - 1), names[1:], file)
    channels: dict[str, Curve] = dict(zip(names[1:], curves, strict=True))
    meta = {"source": {"format": "csv", "file": Path(path).name, "rows": len(table)}}
    return Clip(channels, fps=float(fps), time_unit=time_unit, meta=meta)


#: the most rows :func:`write_csv` writes unless its ``max_rows`` says otherwise (about 11.5 hours
#: of frames at 24 fps; a channel's row costs ~20 bytes)
MAX_ROWS = 1_000_000


def _frame_grid(clip: Clip, frame_range: tuple[float, float] | None, step: float, max_rows: int | None,
                file: str) -> np.ndarray:
    """Frames ``A, A + step, ...`` up to ``B`` (included when on the grid); by default the
    multiples of ``step`` covering the keyed range. The row count is checked before any array
    is made."""
    if not (isinstance(step, (int, float)) and math.isfinite(step) and step > 0):
        raise FormatError(f"the frame step must be a positive number, got {step!r}", file=file)
    if frame_range is None:
        if not clip.channels:
            raise FormatError("the clip has no channels to write", file=file)
        lo, hi = clip.time_range
        per = clip.fps if clip.time_unit == "second" else 1.0
        a = math.floor(lo * per / step + 1e-9) * step
        b = math.ceil(hi * per / step - 1e-9) * step
        what = f"the keyed range, frames {a:g}..{b:g}"
    else:
        a, b = (float(x) for x in frame_range)
        if not (math.isfinite(a) and math.isfinite(b)):
            raise FormatError(f"the frame range must be finite, got {a!r}..{b!r}", file=file)
        if b < a:
            raise FormatError(f"the frame range ends ({b:g}) before it starts ({a:g})", file=file)
        what = f"frames {a:g}..{b:g}"
    n = int(math.floor((b - a) / step * (1 + 1e-12) + 1e-9)) + 1
    if max_rows is not None and n > max_rows:
        raise FormatError(
            f"sampling {what} every {step:g} frame(s) gives {n:,} rows, more than the limit of {max_rows:,}: "
            "sample a window or a coarser step, or raise the limit (frame_range, step, max_rows; on the "
            "command line --frames A:B, --step S, --max-rows N)", file=file)
    return a + np.arange(n) * step


def format_rows(table: np.ndarray, sep: str = ",") -> str:
    """Rows of floats as text, each with repr (exact), without a Python loop per value or row."""
    r, c = table.shape
    if r == 0 or c == 0:
        return ""
    tokens = np.array(list(map(repr, table.ravel().tolist())), dtype=object)
    seps = np.full((r, c), sep, dtype=object)
    seps[:, -1] = "\n"
    out = np.empty(2 * r * c, dtype=object)
    out[0::2] = tokens
    out[1::2] = seps.ravel()
    return "".join(out.tolist())


def write_csv(
    clip: Clip,
    path: str | os.PathLike[str],
    times: Sequence[float] | np.ndarray | None = None,
    frames: Sequence[float] | np.ndarray | None = None,
    *,
    frame_range: tuple[float, float] | None = None,
    step: float = 1.0,
    max_rows: int | None = MAX_ROWS,
) -> dict[str, dict[str, Any]]:
    r"""Sample every channel and write a ``time,NAME,...`` table, atomically; report what a reader sees.

    Parameters
    ----------
    clip : Clip
        The clip.
    path : str or os.PathLike
        The file to write.
    times : array_like, optional
        Sample times in the clip's time unit.
    frames : array_like, optional
        Sample frames, converted with the clip's fps.
    frame_range : (float, float), optional
        First and last frame of the grid of every ``step`` frames.
    step : float, default 1.0
        The grid step, frames.
    max_rows : int, optional
        Refuse more rows than this (default 1,000,000; ``None``: no limit), before sampling.

    Returns
    -------
    dict
        Per channel: ``keys`` written, ``max_error`` measured on the file read back on the grid of
        :func:`motioncurves.measure.dense_times`, ``at`` (its time), ``readers`` (the error per
        reader), ``fitted`` (whether segments had to be fitted) and ``notes`` (what changed).

    Raises
    ------
    FormatError
        For more rows than ``max_rows``, times that are not finite or not increasing, or a file that
        cannot be written.

    Notes
    -----
    ``times`` are in the clip's time unit; ``frames`` are converted with its fps; or the grid of
    every ``step`` frames over ``frame_range`` (first, last frame; the last included when on the
    grid), by default the multiples of ``step`` covering the keyed range (every whole frame).
    More than ``max_rows`` rows (default :data:`MAX_ROWS`; ``None``: no limit) are refused before
    anything is sampled: a clip keyed over millions of frames would otherwise write gigabytes.
    The report (channel -> ``keys``, ``max_error``, ``at``, ``readers``, ``fitted``, ``notes``) is
    the dense measure (:mod:`motioncurves.measure`) of the file read back with :func:`read_csv`
    (linear keys at the rows, held beyond them) against the channel: the values are exact at the
    rows (``repr``), the curve between them is not kept. A rotation's columns ``NAME.x`` ...
    ``NAME.w`` are written hemisphere-continuous: a row's quaternion is negated where its dot
    product with the row written before it is negative (:math:`q` and :math:`-q` are one rotation),
    so that a reader blending the columns between rows gets the rotation, and its report is the
    angle of that blend from the channel.

    References
    ----------
    .. [1] Shafranovich, Y., "Common Format and MIME Type for Comma-Separated Values (CSV)
       Files", RFC 4180, 2005, https://www.rfc-editor.org/rfc/rfc4180

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io.csv import write_csv
    >>> report = write_csv(mc.Clip({"ball.tz": mc.Curve([mc.Key(0, 0.0), mc.Key(12, 1.0)])}), "ball.csv")
    >>> report["ball.tz"]["keys"], round(report["ball.tz"]["max_error"], 4)  # the curve between rows is lost
    (13, 0.0048)
    """
    from ..format import write_atomic

    file = str(path)
    given = [name for name, v in (("times", times), ("frames", frames), ("frame_range", frame_range))
             if v is not None]
    if len(given) > 1:
        raise FormatError(f"give {' or '.join(given)}, not both" if len(given) == 2 else
                          "give one of times, frames and frame_range", file=file)
    if (times is not None or frames is not None) and step != 1.0:
        raise FormatError("step applies to frame_range or the keyed range, not to given times or frames",
                          file=file)
    if max_rows is not None and (isinstance(max_rows, bool) or not isinstance(max_rows, int) or max_rows < 1):
        raise FormatError(f"max_rows must be a positive integer or None, got {max_rows!r}", file=file)
    if times is not None:
        t = np.asarray(times, dtype=float).ravel()
    elif frames is not None:
        t = np.asarray(clip.frames_to_times(np.asarray(frames, dtype=float).ravel()), dtype=float)
    else:
        t = np.asarray(clip.frames_to_times(_frame_grid(clip, frame_range, step, max_rows, file)), dtype=float)
    if len(t) == 0:
        raise FormatError("no times to sample", file=file)
    if max_rows is not None and len(t) > max_rows:
        raise FormatError(f"{len(t):,} sample times are more rows than the limit of {max_rows:,} (max_rows)",
                          file=file)
    if not np.all(np.isfinite(t)):
        raise FormatError("sample times must be finite", file=file)
    if np.any(np.diff(t) <= 0):
        raise FormatError("sample times must strictly increase", file=file)
    names = list(clip.names)
    for n in names:
        if any(ch in n for ch in ',"\n\r'):
            raise FormatError(
                f"channel name {n!r} cannot be a CSV column (comma, quote or newline)", file=file, channel=n
            )
    values = _hemisphere_continuous(clip, clip.sample(t))
    if not np.all(np.isfinite(values)):
        r, c = np.argwhere(~np.isfinite(values))[0]
        raise FormatError(f"the value at time {t[c]!r} is not finite", file=file, channel=names[r])
    table = np.concatenate([t[None, :], values], axis=0).T
    text = ",".join([time_header(clip.time_unit, clip.fps), *names]) + "\n" + format_rows(table)
    try:
        write_atomic(path, text)
    except OSError as e:
        raise FormatError(f"cannot write: {e.strerror or e}", file=file) from None
    from .readback import note_scene_not_kept, report_of_file

    back = read_csv(path)  # as a user reads it: the header says the time unit and fps
    report = report_of_file(clip, back, target="CSV", holds="samples at its rows, read back as linear keys "
                            "(held beyond them): sample more finely (convert --step, --frames; write_csv's step=, "
                            "times=, frames=) to keep more of the curve")
    report.update(_rotation_reports(clip, back))
    return note_scene_not_kept(report, clip, "CSV")


def _hemisphere_continuous(clip: Clip, values: np.ndarray) -> np.ndarray:
    r"""The sampled rows of ``clip`` (``clip.names`` order, one column per time) with each rotation's
    four component rows made hemisphere-continuous.

    :math:`q` and :math:`-q` are the same rotation, but a reader blending the columns straight
    between rows passes near :math:`0` between :math:`q_{i-1}` and :math:`-q_i`. Sample :math:`i`
    is written as :math:`s_i q_i`, with :math:`s_0 = 1` and :math:`s_i = -s_{i-1}` where
    :math:`q_i \cdot q_{i-1} < 0`, so that every written sample's dot product with the one
    written before it is :math:`\ge 0`: :math:`s = \prod_{j \le i} \operatorname{sgn}(q_j \cdot q_{j-1})`,
    a cumulative product.
    """
    from ..quaternion import QuaternionCurve

    row = 0
    out = values
    for ch in clip.channels.values():
        if isinstance(ch, QuaternionCurve):
            q = values[row:row + 4]
            dots = np.einsum("ij,ij->j", q[:, 1:], q[:, :-1])
            if np.any(dots < 0):
                if out is values:
                    out = values.copy()
                sign = np.concatenate([[1.0], np.cumprod(np.where(dots < 0, -1.0, 1.0))])
                out[row:row + 4] = q * sign
            row += 4
        else:
            row += 1
    return out


class _Nlerp:
    """Four component channels read back, evaluated as the unit quaternion a reader makes of them
    (each component straight between the rows, the four normalised: nlerp)."""

    def __init__(self, components: Sequence[Curve]) -> None:
        self.components = tuple(components)

    def evaluate(self, t: np.ndarray) -> np.ndarray:
        q = np.stack([np.asarray(c(t), dtype=float) for c in self.components])
        return np.asarray(q / np.linalg.norm(q, axis=0), dtype=float)

    def rows(self, t: np.ndarray) -> np.ndarray:
        """The quaternions at ``t`` as rows, shape ``(n, 4)``."""
        return self.evaluate(np.asarray(t, dtype=float)).T


def _rotation_reports(clip: Clip, back: Clip) -> dict[str, dict[str, Any]]:
    r"""The reports of the rotation channels, written as the columns ``NAME.x`` ... ``NAME.w``.

    A CSV file has no rotation channel: a reader gets four number channels, straight between the
    rows. The error is the angle between the channel and their normalised blend,
    :math:`q(t) = p(t) / \lVert p(t) \rVert` with :math:`p` the four components read back,
    measured on the dense grid of the channel and the rows (:mod:`motioncurves.measure`).
    """
    from ..measure import angle_deviation, dense_times
    from ..quaternion import QuaternionCurve
    from .readback import report_entry

    out: dict[str, dict[str, Any]] = {}
    for name, ch in clip.channels.items():
        if not isinstance(ch, QuaternionCurve):
            continue
        cols = [back.channels.get(f"{name}.{a}") for a in "xyzw"]
        if any(c is None for c in cols):
            continue
        comps = [c for c in cols if isinstance(c, Curve)]
        nlerp = _Nlerp(comps)
        worst = angle_deviation(ch, nlerp.rows, dense_times(ch, *comps))
        out[name] = report_entry(worst, {"motioncurves": worst.value}, keys=len(comps[0].keys), fitted=False,
                                 notes=[f"CSV holds the rotation as four columns {name}.x ... {name}.w, read back "
                                        f"as four number channels straight between the rows: as a unit "
                                        f"quaternion (normalised) they are {worst.value:.3g} rad from it at "
                                        f"t={worst.at:g}"])
    return out
