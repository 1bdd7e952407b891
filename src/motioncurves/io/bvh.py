"""BVH motion capture (Biovision Hierarchy): import and export.

:func:`read_bvh` makes one dense channel per joint channel, named ``JOINT.CHANNEL``
(``Hips.Xposition``, ``LeftArm.Zrotation``), with one ``linear`` key per frame at t = 0, 1, ...
(``time_unit`` ``frame``) and the clip's fps from ``Frame Time`` (snapped to the whole or NTSC rate
the printed frame time stands for: ``0.033333`` is 30 fps, ``.0083333`` is 120). Rotation
channels carry ``unit="degree"`` and ``rotation_order`` = the order of that joint's rotation
channels in the file (``"ZXY"``: the channels read Zrotation Xrotation Yrotation); position
channels carry the file's length unit when the caller names it (BVH does not record one). The
hierarchy (joint names, parents, children, offsets, channel lists, End Sites), the frame count and
frame time and the number of decimals printed per column go into ``clip.meta["bvh"]`` (plain JSON).

The parser takes any channel order, ``End Site`` blocks, CRLF line ends, tabs, frame times
without a leading zero, and reads the MOTION block with numpy in one pass. Malformed files
(unbalanced braces, a CHANNELS count that does not match its names, unknown channels, missing
OFFSET, ragged or missing frame rows, non-numbers) raise :class:`~motioncurves.errors.FormatError`
with the file and line number.

:func:`write_bvh` writes a clip back with the hierarchy from its meta; each column is printed with
the file's own number of decimals when known (else the shortest exact ``repr``), so
BVH -> clip -> BVH -> clip is bitwise stable.
"""

from __future__ import annotations

import math
import os
import re
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from ..clip import Clip
from ..curve import Curve
from ..errors import FormatError
from .csv import keyed_curve, keyed_curves, numeric_table, read_bytes

__all__ = ["read_bvh", "write_bvh", "skeleton_clip", "CHANNEL_NAMES"]

CHANNEL_NAMES = ("Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation")
_CANON = {c.lower(): c for c in CHANNEL_NAMES}

_MOTION = re.compile(rb"^[ \t]*MOTION[ \t]*\r?$", re.M)
_FRAMES = re.compile(rb"^[ \t]*Frames[ \t]*:[ \t]*(\S*)[ \t]*\r?$")
_FTIME = re.compile(rb"^[ \t]*Frame[ \t]+Time[ \t]*:[ \t]*(\S*)[ \t]*\r?$")


def _decode(raw: bytes) -> str:
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError:
        return raw.decode("latin-1")


def snap_fps(frame_time: float, text: str | None = None) -> float:
    """The frame rate a printed frame time stands for (30 for 0.0333333, 120 for .0083333)."""
    fps = 1.0 / frame_time
    decimals = 7
    if text is not None and "." in text and "e" not in text.lower():
        decimals = len(text.split(".", 1)[1])
    tol = 10.0**-decimals
    for cand in (round(fps), 24000 / 1001, 30000 / 1001, 60000 / 1001, 120000 / 1001):
        if cand > 0 and abs(1.0 / cand - frame_time) < tol and abs(cand - fps) <= 1e-3 * fps:
            return float(cand)
    return fps


# -------------------------------------------------------------------------------------------------
# hierarchy
# -------------------------------------------------------------------------------------------------


class _Tokens:
    """The hierarchy's tokens with their line numbers; JOINT/ROOT names are the rest of the line."""

    def __init__(self, text: str, file: str) -> None:
        self.file = file
        self.items: list[tuple[str, int]] = []
        for no, line in enumerate(text.splitlines(), start=1):  # one loop per hierarchy line
            parts = line.split()
            if not parts:
                continue
            if parts[0] in ("ROOT", "JOINT"):
                name = line.strip()[len(parts[0]) :].strip()
                opens = name.endswith("{")
                if opens:
                    name = name[:-1].rstrip()
                self.items.append((parts[0], no))
                self.items.append(("\0" + name, no))  # a name, whatever it holds
                if opens:
                    self.items.append(("{", no))
            else:
                self.items.extend((p, no) for p in parts)
        self.pos = 0
        self.last_line = text.count("\n") + 1

    def error(self, message: str, line: int | None = None) -> FormatError:
        if line is None:
            line = self.items[self.pos][1] if self.pos < len(self.items) else self.last_line
        return FormatError(f"line {line}: {message}", file=self.file)

    def peek(self) -> str | None:
        return self.items[self.pos][0] if self.pos < len(self.items) else None

    def next(self, what: str) -> tuple[str, int]:
        if self.pos >= len(self.items):
            raise self.error(f"the hierarchy ends early: expected {what}")
        tok = self.items[self.pos]
        self.pos += 1
        return tok

    def expect(self, word: str) -> int:
        tok, line = self.next(repr(word))
        if tok != word:
            raise self.error(f"expected {word!r}, found {_show(tok)}", line)
        return line

    def number(self, what: str) -> float:
        tok, line = self.next(what)
        try:
            x = float(tok)
        except ValueError:
            raise self.error(f"expected {what} (a number), found {_show(tok)}", line) from None
        if not math.isfinite(x):
            raise self.error(f"{what} must be finite, found {tok}", line)
        return x


def _show(tok: str) -> str:
    return repr(tok[1:]) if tok.startswith("\0") else repr(tok)


def _parse_hierarchy(text: str, file: str) -> list[dict[str, Any]]:
    tk = _Tokens(text, file)
    tk.expect("HIERARCHY")
    joints: list[dict[str, Any]] = []
    names: dict[str, int] = {}

    def joint(parent: int | None, kw_line: int) -> None:
        tok, line = tk.next("a joint name")
        if not tok.startswith("\0") or not tok[1:]:
            raise tk.error("a ROOT/JOINT needs a name", kw_line)
        name = tok[1:]
        if name in names:
            raise tk.error(
                f"duplicate joint name {name!r} (first at line {joints[names[name]]['line']})", line
            )
        index = len(joints)
        names[name] = index
        j: dict[str, Any] = {
            "name": name,
            "parent": None if parent is None else joints[parent]["name"],
            "offset": None,
            "channels": [],
            "children": [],
            "end_sites": [],
            "line": line,
        }
        joints.append(j)
        if parent is not None:
            joints[parent]["children"].append(name)
        tk.expect("{")
        while True:
            tok, line = tk.next(f"'}}' closing joint {name!r}")
            if tok == "OFFSET":
                if j["offset"] is not None:
                    raise tk.error(f"joint {name!r} has a second OFFSET", line)
                j["offset"] = [tk.number("an OFFSET value") for _ in range(3)]
            elif tok == "CHANNELS":
                if j["channels"]:
                    raise tk.error(f"joint {name!r} has a second CHANNELS line", line)
                ntok, nline = tk.next("the channel count")
                if not ntok.isdigit():
                    raise tk.error(f"CHANNELS needs a count, found {_show(ntok)}", nline)
                for _ in range(int(ntok)):
                    ctok, cline = tk.next("a channel name")
                    canon = _CANON.get(ctok.lower())
                    if canon is None:
                        raise tk.error(
                            f"joint {name!r}: {_show(ctok)} is not a channel (CHANNELS {ntok} "
                            f"needs {ntok} of {', '.join(CHANNEL_NAMES)})",
                            cline,
                        )
                    if canon in j["channels"]:
                        raise tk.error(f"joint {name!r}: channel {canon} appears twice", cline)
                    j["channels"].append(canon)
                nxt = tk.peek()
                if nxt is not None and _CANON.get(nxt.lower()) is not None:
                    raise tk.error(f"joint {name!r}: CHANNELS {ntok} is followed by more channel names")
            elif tok == "JOINT":
                joint(index, line)
            elif tok == "End":
                tk.expect("Site")
                tk.expect("{")
                tk.expect("OFFSET")
                j["end_sites"].append([tk.number("an End Site OFFSET value") for _ in range(3)])
                tk.expect("}")
            elif tok == "}":
                break
            else:
                raise tk.error(
                    f"unexpected {_show(tok)} in joint {name!r} (expected OFFSET, CHANNELS, "
                    "JOINT, End Site or '}')",
                    line,
                )
        if j["offset"] is None:
            raise tk.error(f"joint {name!r} has no OFFSET", j["line"])

    if tk.peek() != "ROOT":
        raise tk.error("expected ROOT after HIERARCHY")
    try:
        while tk.peek() == "ROOT":
            _, line = tk.next("ROOT")
            joint(None, line)
    except RecursionError:
        raise tk.error("the hierarchy is nested too deeply") from None
    if tk.pos < len(tk.items):
        tok, line = tk.items[tk.pos]
        raise tk.error(f"unexpected {_show(tok)} after the hierarchy (unbalanced braces?)", line)
    for j in joints:
        del j["line"]
        rot = "".join(c[0] for c in j["channels"] if c.endswith("rotation"))
        j["rotation_order"] = rot or None
    return joints


# -------------------------------------------------------------------------------------------------
# reading
# -------------------------------------------------------------------------------------------------


def _column_decimals(tokens: np.ndarray, shape: tuple[int, int]) -> list[int] | None:
    """Digits after the point, the most in each column (None when any number has an exponent)."""
    if tokens.size != shape[0] * shape[1] or not shape[0]:
        return None
    if np.any(np.char.find(tokens, b"e") >= 0) or np.any(np.char.find(tokens, b"E") >= 0):
        return None
    length = np.char.str_len(tokens)
    dot = np.char.find(tokens, b".")
    dec = np.where(dot >= 0, length - dot - 1, 0).reshape(shape)
    return [int(x) for x in dec.max(axis=0)]


#: byte classes of a motion block: 0 whitespace, 1 what numbers are made of (digits, signs, points,
#: exponents), 2 anything else (left to the reference parse)
_BYTE_CLASS = np.full(256, 2, np.uint8)
_BYTE_CLASS[np.frombuffer(b"0123456789.+-eE", np.uint8)] = 1
_BYTE_CLASS[np.frombuffer(b" \t\r\n\v\f", np.uint8)] = 0


def _motion_numbers(data: bytes, width: int, rows: int) -> tuple[np.ndarray, list[int] | None] | None:
    """The frame rows of a motion block and their decimals (:func:`_column_decimals`), as
    :func:`~motioncurves.io.csv.numeric_table` reads them, in fewer passes: the numbers parsed from
    the list of tokens straight to float64 (no array of strings), the rows and the digits after
    each number's point found from the token positions in the bytes. None where the block is not
    exactly ``rows`` lines of ``width`` finite numbers made of digits, signs, points and exponents
    (the reference parse then reads it and names the problem)."""
    buf = np.frombuffer(data, np.uint8)
    cls = _BYTE_CLASS[buf]
    if not rows or (cls == 2).any():
        return None
    try:
        values = np.array(data.split(), dtype=np.float64)
    except ValueError:
        return None
    if values.size != width * rows or not np.isfinite(values).all():
        return None
    space = cls == 0
    edge = np.flatnonzero(space[1:] != space[:-1]) + 1  # where a number starts or ends
    if not space[0]:
        edge = np.concatenate([[0], edge])
    if not space[-1]:
        edge = np.concatenate([edge, [len(buf)]])
    starts, ends = edge[0::2], edge[1::2]
    # every row is one line: no newline inside a row, one between rows
    nl = np.flatnonzero(buf == 10)
    first = np.searchsorted(nl, starts[::width])
    last = np.searchsorted(nl, ends[width - 1::width])
    if not ((first == last).all() and (first[1:] > last[:-1]).all()):
        return None
    decimals: list[int] | None = None
    if not ((buf == ord("e")).any() or (buf == ord("E")).any()):
        dots = np.flatnonzero(buf == ord("."))
        if len(dots) == len(starts) and (dots >= starts).all() and (dots < ends).all():
            dec = ends - dots - 1  # the usual block: a point in every number
        else:
            token = np.searchsorted(starts, dots, side="right") - 1
            dec = np.zeros(len(starts), np.int64)
            dec[token] = ends[token] - dots - 1
        decimals = [int(x) for x in dec.reshape(rows, width).max(axis=0)]
    return values.reshape(rows, width), decimals


def _motion_table(data: bytes, line_no: int, file: str, n_channels: int, n_frames: int, fno: int,
                  raw: bytes) -> tuple[np.ndarray, list[int] | None]:
    """The frame rows and their decimals by the reference parse
    (:func:`~motioncurves.io.csv.numeric_table`), which names the line and column of a bad number."""
    table, lines, tokens = numeric_table(
        data, sep=None, first_line=line_no + 1, file=file, columns=n_channels, what="frame"
    )
    if len(table) != n_frames:
        if len(table) < n_frames:
            end = raw.count(b"\n") + 1
            raise FormatError(
                f'line {end}: the file ends after {len(table)} frame rows; "Frames: {n_frames}" '
                f"(line {fno}) declares {n_frames} (truncated?)",
                file=file,
            )
        raise FormatError(
            f"line {lines[n_frames]}: more frame rows than the {n_frames} declared on line {fno}",
            file=file,
        )
    return table, _column_decimals(tokens, table.shape)


def read_bvh(path: str | os.PathLike[str], length_unit: str | None = None) -> Clip:
    r"""Read a BVH motion-capture file into a clip of per-frame channels.

    Parameters
    ----------
    path : str or os.PathLike
        The ``.bvh`` file.
    length_unit : str, optional
        The unit of the file's lengths (``"cm"``, ``"m"``, ``"in"`` ...), recorded on the position
        channels (BVH does not say).

    Returns
    -------
    Clip
        One channel per joint channel, ``JOINT.Xposition`` ... ``JOINT.Zrotation`` (degrees), a
        linear key per frame, at the file's frame rate; the hierarchy in ``meta["bvh"]``.

    Raises
    ------
    FormatError
        For a malformed hierarchy or motion section (the message names the file and line).

    Notes
    -----
    The samples are exact at the frames and straight between them (linear keys, held beyond
    them), which is how the error of a fit of the take is measured. Rotation channels keep the
    file's Euler order (``Zrotation Xrotation Yrotation`` composes :math:`R = R_z R_x R_y`);
    :func:`skeleton_clip` turns them into quaternions.

    References
    ----------
    .. [1] Meredith, M. and S. Maddock, "Motion capture file formats explained", University of
       Sheffield, 2001 (BVH: hierarchy, channels, frames).
    .. [2] Biovision, BVH file format (as documented by the CMU Graphics Lab Motion Capture
       Database), http://mocap.cs.cmu.edu/

    Examples
    --------
    >>> from pathlib import Path
    >>> lines = ["HIERARCHY", "ROOT Hips", "{", "  OFFSET 0 0 0",
    ...          "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation",
    ...          "  End Site", "  {", "    OFFSET 0 10 0", "  }", "}", "MOTION", "Frames: 3",
    ...          "Frame Time: 0.0333333", "0 0 0 0 0 0", "1 2 0 10 0 0", "2 0 0 20 0 0"]
    >>> _ = Path("hop.bvh").write_text("\n".join(lines) + "\n")
    >>> from motioncurves.io.bvh import read_bvh
    >>> take = read_bvh("hop.bvh")
    >>> take, take.names[:3]
    (Clip(6 channels, fps=30, time_unit='frame'), ('Hips.Xposition', 'Hips.Yposition', 'Hips.Zposition'))
    >>> take["Hips.Yposition"](1.0)
    2.0
    """
    file = str(path)
    raw = read_bytes(path)
    if raw.startswith(b"\xef\xbb\xbf"):
        raw = raw[3:]
    if not raw.strip():
        raise FormatError("the file is empty", file=file)
    m = _MOTION.search(raw)
    if m is None:
        if not raw.lstrip().startswith(b"HIERARCHY"):
            raise FormatError("not a BVH file: it does not start with HIERARCHY", file=file)
        _parse_hierarchy(_decode(raw), file)  # a broken hierarchy is the first problem to report
        last = raw.count(b"\n") + 1
        raise FormatError(f"line {last}: no MOTION section (the file is truncated?)", file=file)
    hier_text = _decode(raw[: m.start()])
    joints = _parse_hierarchy(hier_text, file)
    motion_line = raw.count(b"\n", 0, m.start()) + 1
    # "Frames:" and "Frame Time:" on the next non-blank lines
    nl = raw.find(b"\n", m.end())
    pos = len(raw) if nl < 0 else nl + 1
    line_no = motion_line
    header: list[tuple[bytes, int]] = []
    while len(header) < 2:
        if pos >= len(raw):
            raise FormatError(
                f'line {line_no}: the MOTION section ends before "Frames:" and "Frame Time:"',
                file=file,
            )
        line_no += 1
        nl = raw.find(b"\n", pos)
        end = len(raw) if nl < 0 else nl
        line = raw[pos:end]
        pos = end + 1
        if line.strip():
            header.append((line, line_no))
    if _FTIME.match(header[0][0]) and _FRAMES.match(header[1][0]):
        header.reverse()
    (fl, fno), (tl, tno) = header
    fm = _FRAMES.match(fl)
    if fm is None or not fm.group(1).isdigit():
        raise FormatError(
            f'line {fno}: expected "Frames: N", found {fl.decode("latin-1").strip()!r}',
            file=file,
        )
    n_frames = int(fm.group(1))
    tm = _FTIME.match(tl)
    ft_text = tm.group(1).decode("latin-1") if tm else ""
    try:
        frame_time = float(ft_text)
    except ValueError:
        frame_time = math.nan
    if tm is None or not math.isfinite(frame_time) or frame_time <= 0:
        raise FormatError(
            f'line {tno}: expected "Frame Time: SECONDS" (> 0), found {tl.decode("latin-1").strip()!r}',
            file=file,
        )
    n_channels = sum(len(j["channels"]) for j in joints)
    if n_channels == 0:
        raise FormatError("the hierarchy declares no CHANNELS", file=file)
    if n_frames == 0:
        raise FormatError(f"line {fno}: the file holds no frames (Frames: 0)", file=file)
    data = raw[pos:] if pos < len(raw) else b""
    fast = None if b"_" in data else _motion_numbers(data, n_channels, n_frames)
    if fast is not None:
        table, decimals = fast
    else:
        table, decimals = _motion_table(data, line_no, file, n_channels, n_frames, fno, raw)
    fps = snap_fps(frame_time, ft_text)
    names, settings = [], []
    for j in joints:  # one loop per joint, then per channel
        order = j["rotation_order"]
        for ch in j["channels"]:
            rot = ch.endswith("rotation")
            names.append(f"{j['name']}.{ch}")
            settings.append({"unit": "degree" if rot else length_unit, "rotation_order": order if rot else None})
    curves = keyed_curves(np.arange(n_frames, dtype=float), table, "linear", settings, names, file)
    channels: dict[str, Curve] = dict(zip(names, curves, strict=True))
    meta: dict[str, Any] = {
        "source": {"format": "bvh", "file": Path(path).name},
        "bvh": {
            "joints": joints,
            "frames": n_frames,
            "frame_time": frame_time,
            "frame_time_text": ft_text,
            "decimals": decimals,
            "length_unit": length_unit,
        },
    }
    return Clip(channels, fps=fps, time_unit="frame", meta=meta)


# -------------------------------------------------------------------------------------------------
# writing
# -------------------------------------------------------------------------------------------------


def _num(x: float) -> str:
    return repr(float(x))


def _hierarchy_text(joints: list[Mapping[str, Any]], file: str) -> str:
    by_name = {j["name"]: j for j in joints}
    out: list[str] = ["HIERARCHY"]

    def emit(j: Mapping[str, Any], depth: int) -> None:
        pad = "\t" * depth
        out.append(f"{pad}{'ROOT' if j.get('parent') is None else 'JOINT'} {j['name']}")
        out.append(pad + "{")
        out.append(f"{pad}\tOFFSET {' '.join(_num(x) for x in j['offset'])}")
        if j["channels"]:
            out.append(f"{pad}\tCHANNELS {len(j['channels'])} {' '.join(j['channels'])}")
        for c in j.get("children", []):
            if c not in by_name:
                raise FormatError(
                    f"the BVH hierarchy in meta names an unknown child joint {c!r}",
                    file=file,
                    field="meta.bvh.joints",
                )
            emit(by_name[c], depth + 1)
        for site in j.get("end_sites", []):
            out.append(f"{pad}\tEnd Site")
            out.append(pad + "\t{")
            out.append(f"{pad}\t\tOFFSET {' '.join(_num(x) for x in site)}")
            out.append(pad + "\t}")
        out.append(pad + "}")

    for j in joints:
        if j.get("parent") is None:
            emit(j, 0)
    return "\n".join(out) + "\n"


def _check_joints(joints: Any, file: str) -> list[Mapping[str, Any]]:
    if not isinstance(joints, list) or not joints:
        raise FormatError(
            "the clip's meta holds no BVH hierarchy (meta.bvh.joints): read it from a BVH file "
            "to keep the skeleton",
            file=file,
            field="meta.bvh.joints",
        )
    for i, j in enumerate(joints):
        ok = (
            isinstance(j, Mapping)
            and isinstance(j.get("name"), str)
            and isinstance(j.get("channels"), list)
            and isinstance(j.get("offset"), list)
            and len(j["offset"]) == 3
            and all(c in CHANNEL_NAMES for c in j["channels"])
        )
        if not ok:
            raise FormatError(
                f"meta.bvh.joints[{i}] is not a joint (name, offset, channels)",
                file=file,
                field="meta.bvh.joints",
            )
    return joints


def _frame_span(lo: float, hi: float, per: float) -> tuple[int, int]:
    """The first and last whole frame of the time range ``lo..hi`` (``per`` frames a time unit): a
    bound within float32 rounding of a frame instant (4 float32 ulp of the bound, as glTF stores key
    times) counts as that frame, so a float32 key time a hair past frame 74 gives no 76th frame; a
    bound truly between frames takes the frame beyond it (floor of ``lo``, ceil of ``hi``)."""

    def snap(t: float, up: bool) -> int:
        x = t * per
        r = round(x)
        slack = 4.0 * float(np.spacing(np.float32(abs(t)))) * per + 1e-9
        if abs(x - r) <= slack:
            return int(r)
        return math.ceil(x) if up else math.floor(x)

    return snap(lo, False), snap(hi, True)


def write_bvh(clip: Clip, path: str | os.PathLike[str],
              precision: int | str | None = None) -> dict[str, dict[str, Any]]:
    r"""Write a clip as BVH, atomically, with the hierarchy it was read with; report what a reader sees.

    Parameters
    ----------
    clip : Clip
        A clip with its hierarchy in ``meta["bvh"]`` (read from BVH).
    path : str or os.PathLike
        The file to write.
    precision : int or "repr", optional
        Digits after the point for every value; ``"repr"`` for the shortest exact text; default the
        source file's digits per column when the clip came from BVH, else ``"repr"``.

    Returns
    -------
    dict
        Per channel: ``keys`` written, ``max_error`` measured on the file read back on the grid of
        :func:`motioncurves.measure.dense_times`, ``at`` (its time), ``readers`` (the error per
        reader), ``fitted`` (whether segments had to be fitted) and ``notes`` (what changed).

    Raises
    ------
    FormatError
        For what the format cannot hold (``<format> cannot hold ...``) or a file that cannot be
        written; an existing file is then left as it was.

    Notes
    -----
    Frames are the whole frames of the keyed range, at the clip's fps. ``precision``: digits after
    the point for every value; ``"repr"`` for the shortest exact text; ``None`` (default) for the
    source file's digits per column when the clip came from BVH, else ``"repr"``. The report
    (channel -> ``keys``, ``max_error``, ``at``, ``readers``, ``fitted``, ``notes``) is the dense
    measure (:mod:`motioncurves.measure`) of the file read back with :func:`read_bvh` (a linear key
    per frame, held beyond them) against the channel.

    BVH holds one sample per frame: a curve between frames is not kept, and the report measures what
    that costs.

    References
    ----------
    .. [1] Meredith, M. and S. Maddock, "Motion capture file formats explained", University of
       Sheffield, 2001 (BVH: hierarchy, channels, frames).
    .. [2] Biovision, BVH file format (as documented by the CMU Graphics Lab Motion Capture
       Database), http://mocap.cs.cmu.edu/

    Examples
    --------
    >>> from pathlib import Path
    >>> lines = ["HIERARCHY", "ROOT Hips", "{", "  OFFSET 0 0 0",
    ...          "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation",
    ...          "  End Site", "  {", "    OFFSET 0 10 0", "  }", "}", "MOTION", "Frames: 3",
    ...          "Frame Time: 0.0333333", "0 0 0 0 0 0", "1 2 0 10 0 0", "2 0 0 20 0 0"]
    >>> _ = Path("hop.bvh").write_text("\n".join(lines) + "\n")
    >>> from motioncurves.io.bvh import read_bvh, write_bvh
    >>> report = write_bvh(read_bvh("hop.bvh"), "out.bvh")
    >>> report["Hips.Yposition"]["keys"], report["Hips.Yposition"]["max_error"]
    (3, 0.0)
    """
    from ..format import write_atomic

    file = str(path)
    bvh = (clip.meta or {}).get("bvh") if isinstance(clip.meta, Mapping) else None
    gltf = (clip.meta or {}).get("gltf") if isinstance(clip.meta, Mapping) else None
    if not isinstance(bvh, Mapping) and isinstance(gltf, Mapping) and isinstance(gltf.get("skeleton"), Mapping):
        return _write_node_tree(clip, path, precision)
    if not isinstance(bvh, Mapping):
        raise FormatError(
            "the clip's meta holds no BVH hierarchy (meta.bvh): read it from a BVH file to keep the skeleton",
            file=file,
            field="meta.bvh",
        )
    joints = _check_joints(bvh.get("joints"), file)
    names = [f"{j['name']}.{c}" for j in joints for c in j["channels"]]
    if not names:
        raise FormatError("the BVH hierarchy (meta.bvh) has no joint channels, so nothing animated would be "
                          "written; not written", file=file, field="meta.bvh")
    missing = [n for n in names if n not in clip.channels]
    if missing:
        raise FormatError(
            f"the clip has no channel {missing[0]!r} for the BVH hierarchy"
            + (f" (and {len(missing) - 1} more)" if len(missing) > 1 else ""),
            file=file,
            channel=missing[0],
        )
    lo, hi = clip.time_range
    per = 1.0 if clip.time_unit == "frame" else clip.fps
    f0, f1 = _frame_span(lo, hi, per)
    frames = np.arange(f0, f1 + 1, dtype=float)
    times = frames if clip.time_unit == "frame" else frames / clip.fps
    values = np.empty((len(names), len(times)))
    for r, n in enumerate(names):  # one loop per channel
        ch = clip.channels[n]
        if isinstance(ch, Curve) and len(ch.keys) == len(times) and np.array_equal(ch.times, times):
            values[r] = ch.values  # the keys themselves: exact whatever the interpolation
        else:
            values[r] = np.asarray(ch(times), dtype=float)
    if not np.all(np.isfinite(values)):
        r = int(np.argwhere(~np.isfinite(values))[0][0])
        raise FormatError("a value is not finite", file=file, channel=names[r])
    # number formats, per column
    decs: list[int | None]
    if precision is None:
        known = bvh.get("decimals")
        if isinstance(known, list) and len(known) == len(names) and all(isinstance(d, int) for d in known):
            decs = list(known)
        else:
            decs = [None] * len(names)
    elif precision == "repr":
        decs = [None] * len(names)
    elif isinstance(precision, int) and not isinstance(precision, bool) and 0 <= precision <= 17:
        decs = [precision] * len(names)
    else:
        raise FormatError(f"precision must be 0..17, 'repr' or None, got {precision!r}", file=file)
    cols = np.empty((len(times), len(names)), dtype=object)
    for r, d in enumerate(decs):  # one loop per channel; map() formats the column in C
        col = values[r].tolist()
        cols[:, r] = list(map(repr, col)) if d is None else list(map(f"%.{d}f".__mod__, col))
    seps = np.full(cols.shape, " ", dtype=object)
    seps[:, -1] = "\n"
    flat = np.empty(2 * cols.size, dtype=object)
    flat[0::2] = cols.ravel()
    flat[1::2] = seps.ravel()
    ft_text = bvh.get("frame_time_text")
    ft_val = bvh.get("frame_time")
    if (
        isinstance(ft_text, str)
        and isinstance(ft_val, (int, float))
        and ft_val > 0
        and snap_fps(float(ft_val), ft_text) == clip.fps
    ):
        frame_time = ft_text
    else:
        frame_time = f"{1.0 / clip.fps:.7f}"
    text = (
        _hierarchy_text(joints, file)
        + f"MOTION\nFrames: {len(times)}\nFrame Time: {frame_time}\n"
        + "".join(flat.tolist())
    )
    try:
        write_atomic(path, text)
    except OSError as e:
        raise FormatError(f"cannot write: {e.strerror or e}", file=file) from None
    from .readback import report_of_file

    written = {n for n in names}
    part = clip.replace(channels={n: ch for n, ch in clip.channels.items() if n in written})
    report = report_of_file(part, read_bvh(path), target="BVH",
                            holds="one sample per frame, read back as linear keys (held beyond them), with "
                                  "the printed digits")
    for n in clip.channels:
        if n not in written:
            report[n] = {"keys": 0, "max_error": math.inf, "at": None, "readers": {}, "fitted": False,
                         "notes": ["not written: the BVH hierarchy has no such joint channel"]}
    return report


# -------------------------------------------------------------------------------------------------
# the skeleton as node transforms (for glTF and other scene formats)
# -------------------------------------------------------------------------------------------------

#: Metres per length unit, for the units BVH files are commonly in.
METRES = {"m": 1.0, "meter": 1.0, "metre": 1.0, "meters": 1.0, "metres": 1.0,
          "cm": 0.01, "centimeter": 0.01, "centimetre": 0.01, "centimeters": 0.01, "centimetres": 0.01,
          "mm": 0.001, "millimeter": 0.001, "millimetre": 0.001, "millimeters": 0.001, "millimetres": 0.001,
          "in": 0.0254, "inch": 0.0254, "inches": 0.0254, "ft": 0.3048, "foot": 0.3048, "feet": 0.3048}


def skeleton_clip(clip: Clip, scale: float | None = None, file: str | None = None) -> Clip:
    r"""A BVH clip as node transforms: a quaternion per joint, translations where the joint moves.

    Parameters
    ----------
    clip : Clip
        A clip read by :func:`read_bvh` (its ``meta["bvh"]``).
    scale : float, optional
        Multiplies lengths (default: to metres when the clip knows its length unit, else 1).
    file : str, optional
        The file name errors name.

    Returns
    -------
    Clip
        ``JOINT.rotation`` quaternion channels, ``JOINT.translation.x|y|z`` for joints with position
        channels, and the hierarchy in ``meta["gltf"]["skeleton"]``.

    Raises
    ------
    FormatError
        For a clip without a BVH hierarchy, or missing channels.

    Notes
    -----
    The joint transforms are BVH's: a joint's local translation is its ``OFFSET`` plus its position
    channels, its rotation the product of its rotation channels in the order the file lists them
    (``CHANNELS 3 Zrotation Xrotation Yrotation``: ``R = Rz Rx Ry``, see
    :func:`~motioncurves.quaternion.euler_to_quaternion`). Every frame becomes a key (linear for
    translations, slerp for rotations), exact at the frames. ``scale`` multiplies lengths (default:
    to metres, glTF's unit, when the clip knows its length unit, else 1).

    References
    ----------
    .. [1] Meredith, M. and S. Maddock, "Motion capture file formats explained", University of
       Sheffield, 2001 (BVH: hierarchy, channels, frames).
    .. [2] Biovision, BVH file format (as documented by the CMU Graphics Lab Motion Capture
       Database), http://mocap.cs.cmu.edu/

    Examples
    --------
    >>> from pathlib import Path
    >>> lines = ["HIERARCHY", "ROOT Hips", "{", "  OFFSET 0 0 0",
    ...          "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation",
    ...          "  End Site", "  {", "    OFFSET 0 10 0", "  }", "}", "MOTION", "Frames: 3",
    ...          "Frame Time: 0.0333333", "0 0 0 0 0 0", "1 2 0 10 0 0", "2 0 0 20 0 0"]
    >>> _ = Path("hop.bvh").write_text("\n".join(lines) + "\n")
    >>> from motioncurves.io.bvh import read_bvh, skeleton_clip
    >>> skeleton_clip(read_bvh("hop.bvh")).names[:4]
    ('Hips.translation.x', 'Hips.translation.y', 'Hips.translation.z', 'Hips.rotation.x')
    """
    from ..quaternion import QuaternionCurve, QuaternionKey, euler_to_quaternion

    meta = clip.meta if isinstance(clip.meta, Mapping) else {}
    bvh = meta.get("bvh")
    if not isinstance(bvh, Mapping):
        raise FormatError("the clip's meta holds no BVH hierarchy (meta.bvh): read it from a BVH file",
                          file=file, field="meta.bvh")
    joints = _check_joints(bvh.get("joints"), file or "")
    notes: list[str] = []
    if scale is None:
        unit = bvh.get("length_unit")
        scale = METRES.get(str(unit).lower()) if unit is not None else None
        if scale is None:
            scale = 1.0
            notes.append("BVH records no length unit: lengths written as in the file (glTF expects metres; "
                         "give the unit with --length-unit)" if unit is None else
                         f"unknown length unit {unit!r}: lengths written as in the file")
    names = [f"{j['name']}.{c}" for j in joints for c in j["channels"]]
    missing = [n for n in names if n not in clip.channels]
    if missing:
        raise FormatError(f"the clip has no channel {missing[0]!r} for the BVH hierarchy", file=file,
                          channel=missing[0])
    lo, hi = clip.time_range
    per = 1.0 if clip.time_unit == "frame" else clip.fps
    f0, f1 = _frame_span(lo, hi, per)
    frames = np.arange(f0, f1 + 1, dtype=float)
    times = frames if clip.time_unit == "frame" else frames / clip.fps
    tl = times.tolist()

    def column(name: str) -> np.ndarray:
        ch = clip.channels[name]
        return np.asarray(ch(times), dtype=float).reshape(len(times))

    channels: dict[str, Any] = {}
    nodes: list[dict[str, Any]] = []
    for j in joints:  # one loop per joint
        name = j["name"]
        offset = [float(x) * scale for x in j["offset"]]
        node: dict[str, Any] = {"name": name, "translation": offset, "children": list(j.get("children", [])),
                                "extras": {"bvh": {"channels": list(j["channels"])}}}
        if j.get("parent") is None:  # the root records the metres per BVH length unit, for the way back
            node["extras"]["bvh"]["metres_per_unit"] = float(scale)
        for k, end in enumerate(j.get("end_sites", [])):
            end_name = f"{name}_end" if k == 0 else f"{name}_end{k + 1}"
            node["children"].append(end_name)
            nodes.append({"name": end_name, "translation": [float(x) * scale for x in end], "children": []})
        nodes.append(node)
        pos = [c for c in j["channels"] if c.endswith("position")]
        if pos:
            for axis, base in zip("xyz", offset, strict=True):
                ch_name = f"{name}.{axis.upper()}position"
                vals = base + scale * column(ch_name) if ch_name in clip.channels else np.full(len(tl), base)
                channels[f"{name}.translation.{axis}"] = keyed_curve(tl, vals.tolist(), "linear")
        rot = [c for c in j["channels"] if c.endswith("rotation")]
        if rot:
            angles = np.stack([column(f"{name}.{c}") for c in rot], axis=1)
            q = euler_to_quaternion(angles, "".join(c[0] for c in rot))
            channels[f"{name}.rotation"] = QuaternionCurve(
                tuple(QuaternionKey(t, tuple(row)) for t, row in zip(tl, q.tolist(), strict=True)))
    roots = [j["name"] for j in joints if j.get("parent") is None]
    src = meta.get("source")
    source: Mapping[str, Any] = src if isinstance(src, Mapping) else {}
    gmeta = {"name": Path(str(source.get("file") or "animation")).stem or "animation",
             "skeleton": {"nodes": nodes, "roots": roots}, "notes": notes}
    return Clip(channels, fps=clip.fps, time_unit=clip.time_unit,
                meta={"source": meta.get("source"), "gltf": gmeta})


# -------------------------------------------------------------------------------------------------
# a node tree (glTF's skeleton) as a BVH hierarchy
# -------------------------------------------------------------------------------------------------

#: the rotation channels a joint gets when its node does not say (``extras.bvh.channels``)
DEFAULT_ROTATION = ["Zrotation", "Xrotation", "Yrotation"]


def joints_of_node_tree(clip: Clip, file: str | None = None) -> tuple[list[dict[str, Any]], list[str]]:
    r"""The BVH hierarchy of a clip's node tree (``meta["gltf"]["skeleton"]``, as read from glTF).

    Parameters
    ----------
    clip : Clip
        A clip with ``meta["gltf"]["skeleton"]`` (``nodes``: ``name``, ``children``, rest
        ``translation``/``rotation``/``scale``/``matrix``, ``extras``; ``roots``).
    file : str, optional
        The file errors name.

    Returns
    -------
    joints : list of dict
        ``meta["bvh"]["joints"]`` entries (``name``, ``parent``, ``offset``, ``channels``,
        ``children``, ``end_sites``) in depth-first order from the roots.
    notes : list of str
        What BVH cannot keep of the tree.

    Notes
    -----
    A joint's ``OFFSET`` is its node's rest translation; a node whose translation is animated
    (``NODE.translation.x|y|z``) gets ``X/Y/Zposition`` channels (the animated translation less
    the offset); every joint gets three rotation channels, in the order its node's
    ``extras.bvh.channels`` records (what :func:`skeleton_clip` writes), else Z, X, Y. A leaf node
    with no animation becomes its parent's ``End Site``. Node scale (rest or animated), rest
    matrices and animated weights have no BVH equivalent: they are named in ``notes``.
    """
    sk = clip.meta["gltf"]["skeleton"]  # type: ignore[index]
    nodes = {n["name"]: n for n in sk.get("nodes", []) if isinstance(n, Mapping) and isinstance(n.get("name"), str)}
    notes: list[str] = []
    moved = {n.split(".")[0] for n in clip.channels if ".translation" in n}
    turned = {n.split(".")[0] for n in clip.channels if n.endswith(".rotation") or ".rotation." in n}
    animated = moved | turned | {n.split(".")[0] for n in clip.channels}
    joints: list[dict[str, Any]] = []
    dropped_scale: list[str] = []

    def visit(name: str, parent: str | None) -> None:
        node = nodes[name]
        if node.get("scale") is not None and [float(x) for x in node["scale"]] != [1.0, 1.0, 1.0]:
            dropped_scale.append(name)
        if node.get("matrix") is not None:
            notes.append(f"node {name!r}: a rest matrix has no BVH equivalent (its offset is taken as 0)")
        extras = node.get("extras")
        given = extras.get("bvh", {}).get("channels") if isinstance(extras, Mapping) and \
            isinstance(extras.get("bvh"), Mapping) else None
        pos = [c for c in (given or []) if c.endswith("position")]
        rot = [c for c in (given or []) if c.endswith("rotation")] or list(DEFAULT_ROTATION)
        if name in moved and not pos:
            pos = ["Xposition", "Yposition", "Zposition"]
        j: dict[str, Any] = {"name": name, "parent": parent, "offset": [float(x) for x in node.get("translation")
                                                                       or (0.0, 0.0, 0.0)],
                             "channels": (pos + rot) if given is None else [c for c in given if c in pos + rot],
                             "children": [], "end_sites": []}
        joints.append(j)
        for c in node.get("children", []):
            if c not in nodes:
                continue
            kid = nodes[c]
            if not kid.get("children") and c not in animated:
                j["end_sites"].append([float(x) for x in kid.get("translation") or (0.0, 0.0, 0.0)])
                if kid.get("rotation") is not None or kid.get("scale") is not None:
                    notes.append(f"node {c!r} written as an End Site: its rest rotation/scale is not kept")
            else:
                j["children"].append(c)
                visit(c, name)

    for r in sk.get("roots", []):
        if r in nodes:
            visit(r, None)
    if dropped_scale:
        notes.append(f"BVH has no scale: the rest scale of {len(dropped_scale)} node(s) is not kept "
                     f"({', '.join(dropped_scale[:3])}{', ...' if len(dropped_scale) > 3 else ''})")
    return joints, notes


def _metres_per_unit(clip: Clip, joints: list[dict[str, Any]]) -> float | None:
    """The metres per length unit a root node's ``extras.bvh.metres_per_unit`` records (what
    :func:`skeleton_clip` writes), or None where no root records a positive finite one."""
    nodes = {n.get("name"): n for n in clip.meta["gltf"]["skeleton"].get("nodes", [])  # type: ignore[index]
             if isinstance(n, Mapping)}
    for j in joints:
        if j.get("parent") is not None:
            continue
        extras = nodes.get(j["name"], {}).get("extras")
        bvh = extras.get("bvh") if isinstance(extras, Mapping) else None
        got = bvh.get("metres_per_unit") if isinstance(bvh, Mapping) else None
        if isinstance(got, (int, float)) and not isinstance(got, bool) and math.isfinite(got) and got > 0:
            return float(got)
    return None


def _nothing_written(clip: Clip) -> str:
    """Why a clip with a node tree gives BVH nothing animated: its channels by kind (one line)."""
    kinds: dict[str, list[str]] = {}
    for n in clip.channels:
        parts = n.split(".")
        prop = parts[-2] if len(parts) >= 3 and len(parts[-1]) == 1 else parts[-1] if len(parts) > 1 else n
        kind = {"scale": "scale", "weights": "morph weights"}.get(prop, f"{prop} (not a node's translation or "
                                                                         "rotation)")
        kinds.setdefault(kind, []).append(n)
    said = "; ".join(f"{kind}: {', '.join(names[:3])}" + (f" and {len(names) - 3} more" if len(names) > 3 else "")
                     for kind, names in kinds.items())
    count = len(clip.channels)
    return (f"BVH cannot hold any of the clip's {count} channel{'s' if count != 1 else ''} (it holds joint "
            f"translations and rotations only), so nothing animated would be written ({said or 'no channels'}); "
            "not written")


def _write_node_tree(clip: Clip, path: str | os.PathLike[str], precision: int | str | None) -> dict[str, Any]:
    """:func:`write_bvh` of a clip with a node tree (read from glTF): the hierarchy of
    :func:`joints_of_node_tree`, every whole frame of the clip's range, Euler angles continuous
    from frame to frame (:func:`motioncurves.euler.euler_branch`); the report measures, per node
    channel, what a reader of the BVH evaluates (linear keys per frame, the angles composed in
    the channel order) against the clip on the dense grid: translations in the clip's units, rotations
    as the angle between the two (radians, as glTF's report)."""
    from ..euler import euler_branch
    from ..measure import angle_deviation, deviation
    from ..quaternion import QuaternionCurve, euler_to_quaternion
    from .csv import keyed_curve

    file = str(path)
    joints, notes = joints_of_node_tree(clip, file)
    if not joints:
        raise FormatError("the clip's node tree (meta.gltf.skeleton) has no root node", file=file,
                          field="meta.gltf.skeleton")
    unit = _metres_per_unit(clip, joints)  # lengths back in the source BVH's unit where the glTF records it
    if unit is None:
        unit = 1.0
        notes.append("BVH offsets and positions are written in metres (glTF's unit): the glTF records no "
                     "source BVH length unit (extras.bvh.metres_per_unit on a root node)")
    for j in joints:
        j["offset"] = [x / unit for x in j["offset"]]
        j["end_sites"] = [[x / unit for x in e] for e in j["end_sites"]]
    lo, hi = clip.time_range
    per = 1.0 if clip.time_unit == "frame" else clip.fps
    f0, f1 = _frame_span(lo, hi, per)
    frames = np.arange(f0, f1 + 1, dtype=float)
    times = frames if clip.time_unit == "frame" else frames / clip.fps
    tl = times.tolist()
    nodes = {n["name"]: n for n in clip.meta["gltf"]["skeleton"]["nodes"]}  # type: ignore[index]
    channels: dict[str, Curve] = {}
    used: set[str] = set()
    for j in joints:  # one loop per joint
        name = j["name"]
        for axis, c in enumerate("XYZ"):
            if f"{c}position" in j["channels"]:
                ch = clip.channels.get(f"{name}.translation.{c.lower()}")
                vals = (np.asarray(ch(times), float) / unit - j["offset"][axis]) if ch is not None \
                    else np.zeros(len(tl))
                used.add(f"{name}.translation.{c.lower()}")
                channels[f"{name}.{c}position"] = keyed_curve(tl, vals.tolist(), "linear")
        rot = [c for c in j["channels"] if c.endswith("rotation")]
        if rot:
            q = clip.channels.get(f"{name}.rotation")
            if not isinstance(q, QuaternionCurve):
                from ..quaternion import QuaternionKey

                x, y, z, w = (float(v) for v in nodes[name].get("rotation") or (0.0, 0.0, 0.0, 1.0))
                q = QuaternionCurve((QuaternionKey(tl[0], (x, y, z, w)),))  # the rest rotation (glTF: x, y, z, w)
            else:
                used.add(f"{name}.rotation")
            order = "".join(c[0] for c in reversed(rot)).lower()
            e = euler_branch(q, times, order)  # degrees about X, Y, Z
            for c in rot:
                channels[f"{name}.{c}"] = keyed_curve(tl, e[:, "XYZ".index(c[0])].tolist(), "linear")
    if not used:  # nothing animated: a skeleton at rest only, which would mislead
        raise FormatError(_nothing_written(clip), file=file)
    bvh_meta = {"joints": joints, "frame_time": 1.0 / clip.fps}
    flat = Clip(channels, fps=clip.fps, time_unit=clip.time_unit, meta={"bvh": bvh_meta})
    write_bvh(flat, path, "repr" if precision is None else precision)
    back = read_bvh(path)
    scale = 1.0 if clip.time_unit == "frame" else clip.fps  # (the BVH reads back in frames)
    report: dict[str, Any] = {}
    for j in joints:
        name = j["name"]
        for axis, c in enumerate("XYZ"):
            key = f"{name}.translation.{c.lower()}"
            if key in used:
                src = clip.channels[key]
                got = back.channels[f"{name}.{c}position"]

                def moved(t: np.ndarray, g: Any = got, o: float = j["offset"][axis]) -> np.ndarray:
                    out: np.ndarray = (np.asarray(g(np.asarray(t) * scale), float) + o) * unit  # in metres
                    return out

                d = deviation(src, moved)
                report[key] = {"keys": len(tl), "max_error": d.value, "at": d.at if d.value > 0 else None,
                               "readers": {"motioncurves": d.value}, "fitted": False,
                               "notes": ["as X/Y/Zposition less the joint's OFFSET, one sample per frame"]}
        key = f"{name}.rotation"
        if key in used:
            rot = [c for c in j["channels"] if c.endswith("rotation")]
            cols = [back.channels[f"{name}.{c}"] for c in rot]
            order = "".join(c[0] for c in rot)

            def quats(t: np.ndarray, cols: list[Any] = cols, order: str = order) -> np.ndarray:
                tt = np.asarray(t, float) * scale
                return euler_to_quaternion(np.stack([np.asarray(c(tt), float) for c in cols], axis=1), order)

            d = angle_deviation(clip.channels[key], quats)
            report[key] = {"keys": len(tl), "max_error": d.value, "at": d.at if d.value > 0 else None,
                           "readers": {"motioncurves": d.value}, "fitted": False,
                           "notes": [f"as Euler angles {' '.join(rot)} (degrees, continuous), one sample per frame; "
                                     "max_error is the rotation angle in radians"]}
    for n in clip.channels:
        if n not in used and n.split(".")[0] not in report:
            report[n] = {"keys": 0, "max_error": math.inf, "at": None, "readers": {}, "fitted": False,
                         "notes": ["not written: BVH holds joint translations and rotations only"]}
    if notes:
        first = next(iter(report))
        report[first]["notes"] = list(report[first]["notes"]) + notes
    return report
