"""Maya ASCII animation curves: ``animCurveT*`` nodes in ``.ma`` scenes and ``.anim`` files
(animImportExport): ``read_maya(path)`` and ``write_maya(clip, path)``.

Channels are named ``NODE.ATTRIBUTE`` with Maya's long attribute name (``pCube1.translateX``):
from the curve's ``connectAttr`` destination in a ``.ma`` (DAG paths shortened to the node's own
name, short attribute names made long: ``tx`` -> ``translateX``, ``fl`` -> ``focalLength``, ...),
from the node name of an unconnected curve named ``NODE_ATTRIBUTE``, or from the ``anim`` lines
of an ``.anim`` file. Times are frames in the file's time unit (``currentUnit -t`` / ``timeUnit``:
game 15, film 24, pal 25, ntsc 30, show 48, palf 50, ntscf 60, ``Nfps``), so the clip is in frame
time with that fps. Values are in the file's units (``animCurveTA`` in degrees for
``-a degree``); each channel's ``meta.maya`` records the curve type, node and attribute.

Tangent types (``.ma`` codes / ``.anim`` names) and their motioncurves modes:

=========  ==========  =======================================================================
code       name        motioncurves
=========  ==========  =======================================================================
1          fixed       ``free`` (``aligned`` where the tangents are locked), handles from
                       the stored tangent
2          linear      ``vector`` (a third of the way to the neighbour: the chord slope)
3          flat        ``flat``
5          step        out side: ``constant`` interpolation of the segment
17         stepnext    out side: ``step_next`` interpolation
9          spline      ``maya_spline``
10         clamped     ``maya_clamped``
16         plateau     ``plateau``
18         auto        ``maya_auto`` (AnimX's autoTangent)
6, 7       slow, fast  ``maya_spline`` (Maya does not document their shape; noted in meta)
=========  ==========  =======================================================================

Tangent units, as AnimX evaluates them: a tangent is a vector (x, y) with x in **seconds**; the
Bezier control point is the key plus a third of it. A weighted curve (``.wgt yes`` / ``weighted
1``) keeps the vector's length, so a handle is ``(x fps / 3, y / 3)`` in (frames, value); a
non-weighted curve uses only its slope ``y / (x fps)`` per frame, with the handle a third of the
interval (``weighted: false``). ``.anim`` files store the tangent as an angle (degrees, in the same
seconds-by-value space) and a weight: x = w cos(angle), y = w sin(angle).

Infinity (``.pre``/``.pst``; ``preInfinity``/``postInfinity``): 0 constant -> ``constant``,
1 linear -> ``linear`` with the slope of the end key's outward tangent (Maya's rule, stated
explicitly), 3 cycle -> ``cycle``, 4 cycleRelative -> ``cycle_offset``, 5 oscillate ->
``oscillate``, each with ``seam: "far"``: at an exact repetition boundary where a cycle jumps,
Maya takes the repetition farther from the keys (AnimX's infinity evaluation; the keys keep their
own ends). Writing a cycle with another seam notes that Maya changes those instants.

Writing keeps Maya's own tangent types where a channel's keys all use modes Maya has (the list
above); any other channel is written with fixed tangents holding its resolved handles, after
:func:`motioncurves.io.usd.prepare` (easing fitted within ``tolerance`` and reported, counted
cycles written out as keys; dual values, which Maya cannot hold, are refused). Writing is atomic.
"""

from __future__ import annotations

import math
import os
import re
from collections.abc import Container, Iterator
from pathlib import Path
from typing import Any

import numpy as np

from ..clip import Clip
from ..curve import DEFAULT_ROTATION_ORDER, Curve
from ..errors import FormatError
from ..extrapolation import CYCLIC_MODES, Extrapolation, seam_note
from ..keys import Key
from ..loops import set_value
from ..quaternion import QuaternionCurve
from ._notes import Note, record

__all__ = ["read_maya", "write_maya", "TIME_UNITS", "TANGENT_CODES"]

TIME_UNITS = {"game": 15.0, "film": 24.0, "pal": 25.0, "ntsc": 30.0, "show": 48.0, "palf": 50.0, "ntscf": 60.0}
TANGENT_CODES = {1: "fixed", 2: "linear", 3: "flat", 5: "step", 6: "slow", 7: "fast", 9: "spline", 10: "clamped",
                 16: "plateau", 17: "stepnext", 18: "auto"}
_NAME_CODES = {v: k for k, v in TANGENT_CODES.items()}
_MODE = {"linear": "vector", "flat": "flat", "spline": "maya_spline", "clamped": "maya_clamped",
         "plateau": "plateau", "auto": "maya_auto", "slow": "maya_spline", "fast": "maya_spline",
         "step": "flat", "stepnext": "flat"}
_TO_MAYA = {"vector": "linear", "flat": "flat", "maya_spline": "spline", "maya_clamped": "clamped",
            "plateau": "plateau", "maya_auto": "auto", "free": "fixed", "aligned": "fixed"}
INFINITY = {0: "constant", 1: "linear", 3: "cycle", 4: "cycle_offset", 5: "oscillate"}
_INF_NAMES = {"constant": 0, "linear": 1, "cycle": 3, "cycleRelative": 4, "oscillate": 5}
_INF_TO_MAYA = {"constant": "constant", "linear": "linear", "cycle": "cycle", "cycle_offset": "cycleRelative",
                "oscillate": "oscillate"}
LONG_NAMES = {
    "tx": "translateX", "ty": "translateY", "tz": "translateZ", "rx": "rotateX", "ry": "rotateY",
    "rz": "rotateZ", "sx": "scaleX", "sy": "scaleY", "sz": "scaleZ", "v": "visibility", "fl": "focalLength",
    "fs": "fStop", "fd": "focusDistance", "ow": "orthographicWidth", "hfa": "horizontalFilmAperture",
    "vfa": "verticalFilmAperture", "hfo": "horizontalFilmOffset", "vfo": "verticalFilmOffset",
    "hs": "horizontalShake", "vs": "verticalShake", "ncp": "nearClipPlane", "fcp": "farClipPlane",
    "i": "intensity", "cl": "color", "shxy": "shearXY", "shxz": "shearXZ", "shyz": "shearYZ",
}
_SHORT = {v: k for k, v in LONG_NAMES.items()}


def _fps_of(unit: str, ctx: dict[str, Any]) -> float:
    if unit in TIME_UNITS:
        return TIME_UNITS[unit]
    m = re.fullmatch(r"(\d+(?:\.\d+)?)fps", unit)
    if m:
        return float(m.group(1))
    raise FormatError(f"unsupported Maya time unit {unit!r}; expected one of {', '.join(TIME_UNITS)} or Nfps", **ctx)


def _unit_name(fps: float) -> str:
    for k, v in TIME_UNITS.items():
        if v == fps:
            return k
    return f"{fps:g}fps"


# -------------------------------------------------------------------------------------------------
# .ma tokenising
# -------------------------------------------------------------------------------------------------

_TOKEN = re.compile(r'"((?:[^"\\]|\\.)*)"|([^\s;"]+)|(;)')


_COMMAND = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


def _excerpt(text: str, width: int = 40) -> str:
    shown = "".join(c if c.isprintable() else "?" for c in text.strip())
    return shown[:width] + ("..." if len(shown) > width else "")


def _statements(text: str, file: str) -> Iterator[tuple[int, list[str]]]:
    """(line, tokens) of every MEL statement (strings unquoted; comments skipped).

    Refused, with the line: a string that is not closed on its line, a statement that does not
    begin with a command name, and a file that ends inside a statement (a file cut short).
    """
    toks: list[str] = []
    start = 1
    line = 1
    rows = text.splitlines()
    for raw in rows:
        s = raw.strip()
        if s.startswith("//") and not toks:
            line += 1
            continue
        pos = 0
        for m in _TOKEN.finditer(raw):
            if '"' in raw[pos:m.start()]:
                message = f"line {line}: a string is not closed (the file is cut short?): {_excerpt(raw[pos:])!r}"
                if line == len(rows) and toks:  # the file ends inside the string: a statement cut short
                    raise _Cut(message, file=file, start=start, line=line, tokens=toks, clean=False)
                raise FormatError(message, file=file)
            pos = m.end()
            if m.group(3):
                if toks:
                    yield start, toks
                toks = []
                continue
            if not toks:
                start = line
                word = m.group(2)
                if word is None or not _COMMAND.fullmatch(word):
                    raise FormatError(f"line {line}: expected a MEL command, found {_excerpt(raw[m.start():])!r}",
                                      file=file)
            toks.append(m.group(1) if m.group(1) is not None else m.group(2))
        if '"' in raw[pos:]:
            message = f"line {line}: a string is not closed (the file is cut short?): {_excerpt(raw[pos:])!r}"
            if line == len(rows) and toks:  # the file ends inside the string: a statement cut short
                raise _Cut(message, file=file, start=start, line=line, tokens=toks, clean=False)
            raise FormatError(message, file=file)
        line += 1
    if toks:
        raise _Cut(f"line {line - 1}: the file ends inside the statement begun at line {start} "
                   f"({' '.join(toks[:3])} ...; the file is cut short?)", file=file, start=start, line=line - 1,
                   tokens=toks, clean=text[-1:].isspace())


class _Cut(FormatError):
    """A ``.ma`` that ends inside a statement: the statement's tokens so far, the line it begun at
    and its last line, and whether the text ends in whitespace (its last token then whole)."""

    def __init__(self, message: str, *, file: str, start: int, line: int, tokens: list[str], clean: bool) -> None:
        super().__init__(message, file=file)
        self.start, self.line, self.tokens, self.clean = start, line, tokens, clean


def _indices(spec: str, n: int, ctx: dict[str, Any]) -> range:
    m = re.fullmatch(r"\[(\d+)(?::(\d+))?\]", spec)
    if not m:
        raise FormatError(f"bad index {spec!r}", **ctx)
    a = int(m.group(1))
    b = int(m.group(2)) if m.group(2) else a
    if b < a:
        raise FormatError(f"bad index range {spec!r}", **ctx)
    return range(a, b + 1)


def _num(x: str, ctx: dict[str, Any]) -> float:
    try:
        v = float(x)
    except ValueError:
        raise FormatError(f"expected a number, found {x!r}", **ctx) from None
    if not math.isfinite(v):
        raise FormatError(f"{x!r} is not a finite number", **ctx)
    return v


def _bool(x: str) -> bool:
    return x in ("yes", "true", "1", "on")


class _Raw:
    def __init__(self, name: str, kind: str, line: int) -> None:
        self.name, self.kind, self.line = name, kind, line
        self.default_tan = 18
        self.weighted = False
        self.times: dict[int, float] = {}
        self.values: dict[int, float] = {}
        self.arrays: dict[str, dict[int, float]] = {k: {} for k in ("kit", "kot", "kix", "kiy", "kox", "koy",
                                                                     "kl", "kwl", "kbd")}
        self.pre = 0
        self.post = 0
        self.fullname: str | None = None
        #: attributes added to the node (``addAttr -sn/-ln``): user data, known
        self.dynamic: set[str] = set()
        #: the channel name motioncurves wrote the curve from (``.motioncurvesChannel``)
        self.channel: str | None = None
        #: the key count ``setAttr -s N ".ktv[...]"`` declares, and its line
        self.declared: tuple[int, int] | None = None
        #: the unknown attributes set on the node and their lines (named when it has no keys)
        self.unknown: list[str] = []


#: attributes of an animCurve node the reader applies (short names, as Maya writes a .ma)
CURVE_ATTRIBUTES = frozenset({"tan", "wgt", "pre", "pst", "ktv", "kit", "kot", "kix", "kiy", "kox", "koy", "kl",
                              "kwl", "kbd"})
#: their long names (``setAttr ".keyTimeValue[0:1]" ...`` is read as ``.ktv``)
CURVE_LONG_NAMES = {"tangentType": "tan", "weightedTangents": "wgt", "preInfinity": "pre", "postInfinity": "pst",
                    "keyTimeValue": "ktv", "keyTanInType": "kit", "keyTanOutType": "kot", "keyTanInX": "kix",
                    "keyTanInY": "kiy", "keyTanOutX": "kox", "keyTanOutY": "koy", "keyTanLocked": "kl",
                    "keyWeightLocked": "kwl", "keyBreakdown": "kbd"}
#: attributes Maya's animCurve nodes have that the reader does not apply: each one set is reported
#: (read report, ``strict``: an error), with what it does
CURVE_NOT_READ = {
    "ri": "rotationInterpolation: how Maya interpolates the node's rotate curves together",
    "nds": "nodeState: a blocked node does not evaluate", "fzn": "frozen", "i": "input",
    "o": "output", "ktds": "keyTickDrawSpecial (display)", "ucc": "useCurveColor (display)",
    "cc": "curveColor (display)", "isr": "inStippleRange (display)", "osr": "outStippleRange (display)",
    "sp": "stipplePattern (display)", "spr": "stippleReverse (display)", "ihi": "isHistoricallyInteresting",
    "cch": "caching", "bnm": "binMembership", "msg": "message",
}
#: the dynamic attribute :func:`write_maya` adds to a curve it renamed: the channel's own name
CHANNEL_ATTRIBUTE = "motioncurvesChannel"
#: Maya's rotateOrder values
ROTATE_ORDERS = ("xyz", "yzx", "zxy", "xzy", "yxz", "zyx")


def _unescape(text: str) -> str:
    """A MEL string's text (as the tokeniser gives it, escapes kept) with its escapes read."""
    if "\\" not in text:
        return text
    import json

    try:
        out = json.loads(f'"{text}"')
    except ValueError:
        return text
    return out if isinstance(out, str) else text


def _setattr_parts(tk: list[str]) -> tuple[str | None, list[str], int | None]:
    """A ``setAttr`` statement's attribute, its values (flags dropped: ``-s N``, ``-k on``,
    ``-type T`` ...) and the size ``-s N`` declares."""
    args = tk[1:]
    vals: list[str] = []
    attr = None
    size = None
    i = 0
    while i < len(args):
        a = args[i]
        if a in ("-s", "-k", "-type", "-l", "-cb", "-ch", "-c"):
            if a == "-s" and i + 1 < len(args) and args[i + 1].isdigit():
                size = int(args[i + 1])
            i += 2
            continue
        if a.startswith("-") and not re.fullmatch(r"-?\d.*|-?\.\d.*|-?inf|-?nan", a):
            i += 1
            continue
        if attr is None:
            attr = a
        else:
            vals.append(a)
        i += 1
    return attr, vals, size


class _MaState:
    """What the statements of a ``.ma`` have said so far: the time unit, the animCurve nodes (their
    settings and key arrays by index, the last statement winning), the connections of their
    outputs, the nodes' rotate orders, and what was not read (``notes``; ``strict``: an error).
    :meth:`statement` applies one statement, as :func:`_parse_ma` reads them in turn."""

    def __init__(self, file: str, strict: bool = False) -> None:
        self.file = file
        self.strict = strict
        self.fps = 24.0
        self.curves: list[_Raw] = []
        self.cur: _Raw | None = None
        self.conns: dict[str, str] = {}
        self.rotate_orders: dict[str, int] = {}
        self.notes: list[Note] = []

    def note(self, kind: str, message: str, node: str, line: int, attr: str) -> None:
        """Report an attribute not read: a note naming file, line, node and attribute, or with
        ``strict`` the error."""
        if self.strict:
            raise FormatError(f"line {line}: {message}", file=self.file, channel=node, field=attr)
        self.notes.append(Note(kind, message, file=self.file, channel=node, line=line))

    def statement(self, line: int, tk: list[str]) -> None:
        """Apply one statement (its tokens, strings unquoted) begun at ``line``."""
        file = self.file
        cmd = tk[0]
        if cmd == "currentUnit":
            for i, t in enumerate(tk):
                if t == "-t" and i + 1 < len(tk):
                    self.fps = _fps_of(tk[i + 1], {"file": file, "field": f"line {line}"})
            return
        if cmd == "createNode":
            typ = tk[1] if len(tk) > 1 else ""
            name = tk[tk.index("-n") + 1] if "-n" in tk and tk.index("-n") + 1 < len(tk) else typ
            self.create_node(typ, name, line)
            return
        if cmd in ("select", "requires", "fileInfo", "file", "relationship"):
            if cmd == "select":
                self.cur = None
            return
        if cmd == "connectAttr" and len(tk) >= 3:
            src = [t for t in tk[1:] if not t.startswith("-")]
            if len(src) >= 2 and src[0].endswith(".o"):
                self.conns.setdefault(src[0][:-2], src[1])
            return
        cur = self.cur
        if cmd == "addAttr":
            if cur is not None:
                for i, t in enumerate(tk[:-1]):
                    if t in ("-sn", "-ln", "-shortName", "-longName"):
                        cur.dynamic.add(tk[i + 1])
            return
        if cmd != "setAttr":
            return
        attr, vals, size = _setattr_parts(tk)
        if attr is None:
            return
        if not attr.startswith("."):  # setAttr "NODE.ATTR" ...: a node's rotate order is read
            node, _, a = attr.rpartition(".")
            if a in ("ro", "rotateOrder") and vals:
                code = _num(vals[0], {"file": file, "channel": node, "field": f"rotateOrder (line {line})"})
                if code not in range(len(ROTATE_ORDERS)):
                    raise FormatError(f"line {line}: rotateOrder {vals[0]} is not one of 0-5", file=file,
                                      channel=node, field="rotateOrder")
                self.rotate_orders[node.rpartition("|")[2]] = int(code)
            return
        if cur is None:
            return
        ctx: dict[str, Any] = {"file": file, "channel": cur.name, "field": f"line {line}"}
        m = re.fullmatch(r"\.(\w+)(\[[\d:]+\])?", attr)
        if not m:
            self.note("maya.form-not-read", f"attribute {attr!r} of an {cur.kind} node not read (a form the reader "
                      "does not take)",
                      cur.name, line, attr)
            return
        name, idx = m.group(1), m.group(2)
        name = CURVE_LONG_NAMES.get(name, name)
        if name == "fullname" and vals:
            cur.fullname = vals[0]
        elif name in cur.dynamic:
            if name == CHANNEL_ATTRIBUTE and vals:
                cur.channel = _unescape(vals[0])
        elif name not in CURVE_ATTRIBUTES:
            if name in CURVE_NOT_READ:
                self.note("maya.attribute-not-read",
                          f"attribute '.{name}' ({CURVE_NOT_READ[name]}) of an {cur.kind} node is not read",
                          cur.name, line, f".{name}")
            else:
                cur.unknown.append(f"'.{name}' (line {line})")
                self.note("maya.unknown-attribute", f"unknown attribute '.{name}' on an {cur.kind} node (Maya's "
                          "animCurve has no such "
                          "attribute; misspelt?), not read", cur.name, line, f".{name}")
        elif name == "tan" and vals:
            cur.default_tan = int(_num(vals[0], ctx))
        elif name == "wgt" and vals:
            cur.weighted = _bool(vals[0])
        elif name == "pre" and vals:
            cur.pre = int(_num(vals[0], ctx))
        elif name == "pst" and vals:
            cur.post = int(_num(vals[0], ctx))
        elif name == "ktv":
            if idx is None:
                raise FormatError("ktv without an index", **ctx)
            rng = _indices(idx, 0, ctx)
            if size is not None and (cur.declared is None or size > cur.declared[0]):
                cur.declared = (size, line)
            if len(vals) != 2 * len(rng):
                raise FormatError(f"ktv{idx} needs {2 * len(rng)} numbers (time, value pairs), found {len(vals)}",
                                  **ctx)
            for j, k in enumerate(rng):
                cur.times[k] = _num(vals[2 * j], {**ctx, "key": k, "field": f"ktv[{k}] time (line {line})"})
                cur.values[k] = _num(vals[2 * j + 1], {**ctx, "key": k, "field": f"ktv[{k}] value (line {line})"})
        elif name in cur.arrays:
            if idx is None:
                return
            rng = _indices(idx, 0, ctx)
            if len(vals) != len(rng):
                raise FormatError(f"{name}{idx} needs {len(rng)} values, found {len(vals)}", **ctx)
            for j, k in enumerate(rng):
                v = vals[j]
                cur.arrays[name][k] = float(_bool(v)) if v in ("yes", "no", "true", "false", "on", "off") \
                    else _num(v, {**ctx, "key": k, "field": f"{name}[{k}] (line {line})"})

    def create_node(self, typ: str, name: str, line: int) -> None:
        """A ``createNode``: an animCurve node becomes the current curve, any other node ends it."""
        if re.fullmatch(r"animCurveT[LAUT]", typ):
            self.cur = _Raw(name, typ, line)
            self.curves.append(self.cur)
        else:
            self.cur = None

    def cut_short(self, cut: _Cut) -> FormatError:
        """The error for a file that ends inside a statement: inside a key array of the current
        curve it names the node, the key index and the field cut (or missing)."""
        tk, cur = cut.tokens, self.cur
        if tk[0] != "setAttr" or cur is None:
            return FormatError(cut.message, file=cut.file, channel=cur.name if cur is not None else None)
        attr, vals, _ = _setattr_parts(tk)
        m = re.fullmatch(r"\.(\w+)(\[\d+(?::\d+)?\])", attr or "")
        name = CURVE_LONG_NAMES.get(m.group(1), m.group(1)) if m else ""
        if not m or (name != "ktv" and name not in cur.arrays):
            return FormatError(cut.message, file=cut.file, channel=cur.name)
        rng = _indices(m.group(2), 0, {"file": cut.file, "channel": cur.name})
        width = 2 if name == "ktv" else 1
        whole = len(vals) if cut.clean or not vals else len(vals) - 1  # the last value may be cut in the middle
        p = min(whole, width * len(rng) - 1)
        key = rng[p // width]
        field = ("time", "value")[p % width] if name == "ktv" else name
        state = f"cut short at {vals[p]!r}" if p < len(vals) else "missing"
        return FormatError(f"line {cut.line}: the file ends inside the statement begun at line {cut.start} (the "
                           f"{name}{m.group(2)} list of animCurve node {cur.name!r}): key {key}'s {field} is {state} "
                           "(the file is cut short?)", file=cut.file, channel=cur.name, key=key, field=field)

    def finish(self, text: str) -> None:
        """After the last statement: a curve with fewer keys than its ``setAttr -s N ".ktv"``
        declares is refused (a file cut between its statements), and a Maya-written file (its
        ``//Maya ASCII`` first line) without Maya's closing ``// End of`` line is reported."""
        for r in self.curves:
            if r.declared is not None and len(r.times) < r.declared[0]:
                missing = next(k for k in range(r.declared[0]) if k not in r.times)
                raise FormatError(f"animCurve node {r.name!r} declares {r.declared[0]} keys (setAttr -s "
                                  f"{r.declared[0]} \".ktv\", line {r.declared[1]}) but {len(r.times)} are set: "
                                  f"key {missing}'s time and value are missing (the file is cut short?)",
                                  file=self.file, channel=r.name, key=missing, field="time")
        note = end_note(text)
        if note:
            if self.strict:
                raise FormatError(note, file=self.file)
            self.notes.append(Note("maya.no-end-line", note, file=self.file))


def end_note(text: str) -> str | None:
    """What a ``.ma`` that begins as Maya writes one (``//Maya ASCII``) but lacks the ``// End of``
    comment Maya ends every file with says: it may be cut short (between statements)."""
    if not text.startswith("//Maya ASCII"):
        return None
    tail = text[-4096:].rstrip().rpartition("\n")[2].strip()
    if tail.startswith("//") and tail[2:].strip().startswith("End"):
        return None
    lines = text.count("\n") + (0 if text.endswith("\n") else 1)
    return (f"line {lines}: the file does not end with Maya's '// End of' line: it may be cut short (the curves "
            "read are those of the statements up to there)")


def _parse_ma(text: str, file: str, strict: bool = False) -> _MaState:
    state = _MaState(file, strict)
    try:
        for line, tk in _statements(text, file):
            state.statement(line, tk)
    except _Cut as cut:
        raise state.cut_short(cut) from None
    state.finish(text)
    return state


# -------------------------------------------------------------------------------------------------
# raw keys -> curves
# -------------------------------------------------------------------------------------------------


def _long(attr: str, hint: str | None = None) -> str:
    if attr in LONG_NAMES:
        return LONG_NAMES[attr]
    if attr.startswith("w[") and attr.endswith("]"):  # a blendShape's weight[i]
        return "weight" + attr[1:]
    if hint and hint.lower().startswith(attr[:1].lower()) and len(hint) > len(attr):
        return hint
    return attr


def _where(ctx: dict[str, Any]) -> dict[str, Any]:
    """The file and channel of an error context."""
    return {"file": ctx.get("file"), "channel": ctx.get("channel")}


def _build(times: list[float], values: list[float], in_types: list[str], out_types: list[str],
           tin: list[tuple[float, float] | None], tout: list[tuple[float, float] | None], locked: list[bool],
           weighted: bool, fps: float, pre: str, post: str, ctx: dict[str, Any], meta: dict[str, Any],
           extra: dict[str, Any] | None = None) -> Curve:
    n = len(times)
    keys: list[Key] = []
    for i in range(n):
        if i and times[i] <= times[i - 1]:
            raise FormatError(f"key time {times[i]!r} does not follow the previous key ({times[i - 1]!r})",
                              **_where(ctx), key=i, field="t")
        ot, it = out_types[i], in_types[i]
        interp = {"step": "constant", "stepnext": "step_next"}.get(ot, "bezier")
        if ot == "linear" and i + 1 < n and in_types[i + 1] == "linear":
            interp = "linear"
        sides = []
        handles: list[tuple[float, float] | None] = []
        for side, typ, tan in (("in", it, tin[i]), ("out", ot, tout[i])):
            if typ == "fixed":
                if tan is None:
                    raise FormatError(f"a fixed {side} tangent needs its tangent values", **_where(ctx), key=i,
                                      field=side)
                x, y = tan
                if weighted:
                    h = (x * fps / 3.0, y / 3.0)
                else:
                    if x == 0 and y != 0:
                        raise FormatError("a vertical non-weighted tangent has no finite slope", **_where(ctx), key=i,
                                          field=side)
                    slope = y / (x * fps) if x != 0 else 0.0
                    if side == "in":
                        span = times[i] - times[i - 1] if i > 0 else (times[1] - times[0] if n > 1 else 1.0)
                    else:
                        span = times[i + 1] - times[i] if i + 1 < n else (times[i] - times[i - 1] if n > 1 else 1.0)
                    h = (span / 3.0, slope * span / 3.0)
                h = (-h[0], -h[1]) if side == "in" else h
                sides.append("free")  # locking is an editing rule; the stored tangents are what Maya evaluates
                handles.append(h)
            else:
                sides.append(_MODE.get(typ, "maya_auto"))
                handles.append(None)
        if sides[0] == "aligned" and sides[1] != "aligned":
            sides[0] = "free"
        if sides[1] == "aligned" and sides[0] != "aligned":
            sides[1] = "free"
        keys.append(Key(times[i], values[i], interp=interp, tangent=(sides[0], sides[1]), in_handle=handles[0],
                        out_handle=handles[1]))
    if not keys:
        raise FormatError("the curve has no keys", **_where(ctx))
    # Maya has no auto-smoothing pass: its linear tangents stay vectors to the neighbours
    base = Curve(keys, weighted=weighted, auto_smoothing="none", anti_regression="keep_start", meta=meta,
                 **(extra or {}))
    hin, hout = base.handles

    def extrapolation(mode: str, which: str) -> Extrapolation:
        if mode == "linear":
            h = hin[0] if which == "pre" else hout[-1]
            return Extrapolation("linear", slope=float(h[1] / h[0]) if h[0] != 0 else 0.0)
        if len(keys) < 2 and mode != "constant":
            return Extrapolation()
        # Maya gives an exact repetition boundary to the repetition farther from the keys
        return Extrapolation(mode, seam="far") if mode in CYCLIC_MODES else Extrapolation(mode)

    try:
        return base.replace(pre=extrapolation(pre, "pre"), post=extrapolation(post, "post"))
    except FormatError as e:
        raise e.within(file=ctx.get("file"), channel=ctx.get("channel")) from None


_STEP_INTERP = {"step": "constant", "stepnext": "step_next"}


def _build_columns(times: list[float], values: list[float], in_types: list[str], out_types: list[str],
                   tin: list[tuple[float, float] | None], tout: list[tuple[float, float] | None], locked: list[bool],
                   weighted: bool, fps: float, pre: str, post: str, ctx: dict[str, Any],
                   meta: dict[str, Any], extra: dict[str, Any] | None = None) -> dict[str, Any] | Curve:
    """The key columns of what :func:`_build` makes key by key (its reference), for
    :func:`_curves`: every key's interpolation, tangent modes and fixed handles as arrays. A curve
    whose keys :func:`_build` would refuse is handed to it (it names the first bad key)."""
    n = len(times)
    if n == 0:
        return _build(times, values, in_types, out_types, tin, tout, locked, weighted, fps, pre, post, ctx, meta,
                      extra)
    t = np.array(times, dtype=float)
    v = np.array(values, dtype=float)
    it = np.array(in_types, dtype=object)
    ot = np.array(out_types, dtype=object)
    interp = np.full(n, "bezier", dtype=object)
    for name, code in _STEP_INTERP.items():
        interp[ot == name] = code
    lin = np.zeros(n, bool)
    lin[:-1] = (ot[:-1] == "linear") & (it[1:] == "linear")
    interp[lin] = "linear"
    nan2 = (math.nan, math.nan)
    bad = np.zeros(n, bool)
    bad[1:] = ~(t[1:] > t[:-1])
    sides: list[np.ndarray] = []
    handles: list[np.ndarray] = []
    for side, typ, tan in (("in", it, tin), ("out", ot, tout)):
        fixed = typ == "fixed"
        xy = np.array([nan2 if x is None else x for x in tan], dtype=float).reshape(n, 2)
        bad |= fixed & np.isnan(xy[:, 0])
        x, y = xy[:, 0], xy[:, 1]
        if weighted:
            h = np.stack([x * fps / 3.0, y / 3.0], axis=1)
        else:
            bad |= fixed & (x == 0) & (y != 0)
            with np.errstate(divide="ignore", invalid="ignore"):
                slope = np.where(x != 0, y / (x * fps), 0.0)
            if n > 1:
                d = np.diff(t)
                span = np.concatenate([d[:1], d]) if side == "in" else np.concatenate([d, d[-1:]])
            else:
                span = np.ones(1)
            h = np.stack([span / 3.0, slope * span / 3.0], axis=1)
        if side == "in":
            h = -h
        h[~fixed] = math.nan
        mode = np.array([_MODE.get(x, "maya_auto") for x in typ.tolist()], dtype=object)
        mode[fixed] = "free"
        sides.append(mode)
        handles.append(h)
    if bad.any():
        return _build(times, values, in_types, out_types, tin, tout, locked, weighted, fps, pre, post, ctx, meta,
                      extra)
    m_in, m_out = sides
    lone_in = (m_in == "aligned") & (m_out != "aligned")
    lone_out = (m_out == "aligned") & (m_in != "aligned")
    m_in[lone_in] = "free"
    m_out[lone_out] = "free"
    return {"t": t, "v": v, "interp": interp.tolist(), "tangent": list(zip(m_in.tolist(), m_out.tolist(), strict=True)),
            "in": handles[0], "out": handles[1], "weighted": weighted, "auto_smoothing": "none",
            "anti_regression": "keep_start", "meta": meta, "maya_infinity": (pre, post), **(extra or {})}


def _curves(channels: dict[str, Any], file: str) -> dict[str, Curve]:
    """The channels, the key columns among them (:func:`_build_columns`) made into curves of one
    key table (:func:`motioncurves.columns.curves`); a side of linear infinity takes the slope of
    the end key's handle resolved as :func:`_build` resolves it (held extrapolation), the handles
    of every such channel resolved in one pass."""
    from .. import columns

    names = [name for name, ch in channels.items() if isinstance(ch, dict)]
    if not names:
        return channels
    specs = [channels[name] for name in names]
    held = columns.KeyTable.of_arrays(specs)
    columns.check(held, names, file)
    rows = [i for i, sp in enumerate(specs) if "linear" in sp["maya_infinity"]]
    hin = hout = None
    if rows:
        sub = held.select(np.array(rows))
        hin, hout = columns.resolve_handles(sub)
    first = {r: j for j, r in enumerate(rows)}
    out = []
    for i, sp in enumerate(specs):
        n = len(sp["t"])
        ends = []
        for mode, which in zip(sp["maya_infinity"], ("pre", "post"), strict=True):
            if mode == "linear":
                assert hin is not None and hout is not None
                j = first[i]
                a, b = int(sub.key_offsets[j]), int(sub.key_offsets[j + 1])
                h = hin[a] if which == "pre" else hout[b - 1]
                ends.append(Extrapolation("linear", slope=float(h[1] / h[0]) if h[0] != 0 else 0.0))
            elif n < 2 and mode != "constant":
                ends.append(Extrapolation())
            else:
                ends.append(Extrapolation(mode, seam="far") if mode in CYCLIC_MODES else Extrapolation(mode))
        out.append({**sp, "pre": ends[0], "post": ends[1]})
    made = dict(zip(names, columns.curves(out, names, file), strict=True))
    return {name: made.get(name, ch) for name, ch in channels.items()}


def _ma_curve(r: _Raw, fps: float, file: str, channel: str, meta: dict[str, Any],
              per_key: bool = True, extra: dict[str, Any] | None = None) -> Curve | dict[str, Any]:
    ctx = {"file": file, "channel": channel}
    idx = sorted(r.times)
    if not idx:
        raise FormatError("the curve has no keys (.ktv)" + (f"; its node sets {', '.join(r.unknown)}, which the "
                          "reader does not know (.ktv misspelt?)" if r.unknown else ""), **_where(ctx))
    times = [r.times[i] for i in idx]
    values = [r.values[i] for i in idx]
    a = r.arrays

    def typ(arr: str, i: int) -> str:
        code = int(a[arr].get(i, r.default_tan))
        if code not in TANGENT_CODES:
            raise FormatError(f"unknown Maya tangent type {code}", **_where(ctx), key=idx.index(i), field=arr)
        return TANGENT_CODES[code]

    in_types = [typ("kit", i) for i in idx]
    out_types = [typ("kot", i) for i in idx]
    tin = [(a["kix"][i], a["kiy"][i]) if i in a["kix"] and i in a["kiy"] else None for i in idx]
    tout = [(a["kox"][i], a["koy"][i]) if i in a["kox"] and i in a["koy"] else None for i in idx]
    for j, (it, ot) in enumerate(zip(in_types, out_types, strict=True)):
        if it == "fixed" and tin[j] is None:
            tin[j] = (1.0, 0.0)
        if ot == "fixed" and tout[j] is None:
            tout[j] = (1.0, 0.0)
    locked = [bool(a["kl"].get(i, 1.0)) for i in idx]
    for code, name in (("pre", r.pre), ("pst", r.post)):
        if name not in INFINITY:
            raise FormatError(f"unknown Maya infinity type {name}", **_where(ctx), field=code)
    meta = {"maya": {**meta, "type": r.kind, "tangent_types": [[x, y] for x, y in zip(in_types, out_types,
                                                                                        strict=True)]}}
    return (_build if per_key else _build_columns)(times, values, in_types, out_types, tin, tout, locked, r.weighted,
                                                   fps, INFINITY[r.pre], INFINITY[r.post], ctx, meta, extra)


def _ma_channel_name(r: _Raw, conns: dict[str, str], taken: Container[str]) -> tuple[str, str | None]:
    """The channel name of an animCurve node (and the destination it is connected to): the
    connected ``node.longAttribute``, else the node named ``NODE_ATTR``, else the node's name;
    ``name#node`` where ``taken`` has the name already."""
    dest = conns.get(r.name) or r.fullname
    hint = r.name.rpartition("_")[2] if "_" in r.name else None
    if r.channel is not None and r.channel not in taken:  # the name motioncurves wrote it from
        return r.channel, dest
    if dest and "." in dest:
        node, _, attr = dest.rpartition(".")
        node = node.rpartition("|")[2]
        name = f"{node}.{_long(attr, hint)}"
    elif "_" in r.name and (r.name.rpartition("_")[2] in LONG_NAMES or r.name.rpartition("_")[2] in _SHORT):
        node, _, attr = r.name.rpartition("_")
        name = f"{node}.{_long(attr)}"
    else:
        name = r.name
    if name in taken:
        name = f"{name}#{r.name}"
    return name, dest


def _read_ma(text: str, file: str, per_key: bool = False, strict: bool = False) -> Clip:
    """The clip of a ``.ma`` text: read in bulk (:func:`motioncurves.io._maya_bulk.read_ma`) where
    it covers the file, else statement by statement and curve by curve (``per_key``: a Key object
    per key, the reference), which names the first bad key; ``strict``: what is not read is an
    error, not a note."""
    if not per_key:
        from ._maya_bulk import read_ma

        clip = read_ma(text, file, strict)
        if clip is not None:
            return clip
    return _read_ma_statements(text, file, per_key, strict)


def _read_ma_statements(text: str, file: str, per_key: bool = False, strict: bool = False) -> Clip:
    state = _parse_ma(text, file, strict)
    fps, curves, conns = state.fps, state.curves, state.conns
    if not curves:
        lines = text.count("\n") + (0 if text.endswith("\n") else 1)
        raise FormatError(f"no animation curves (animCurveT* nodes): parsing reached the end of the file, "
                          f"line {lines}, without one", file=file)
    units = ma_units(text)
    channels: dict[str, Any] = {}
    for r in curves:
        name, dest = _ma_channel_name(r, conns, channels)
        channels[name] = _ma_curve(r, fps, file, name, {"node": r.name, "destination": dest}, per_key,
                                   settings(r.kind, dest, units, state.rotate_orders))
    meta: dict[str, Any] = {"format": "ma"}
    if state.notes:
        meta["notes"] = meta_notes(state.notes)
    clip = Clip(_curves(channels, file), fps=fps, time_unit="frame", meta={"maya": meta})
    record(state.notes)
    return clip


def meta_notes(notes: list[Note]) -> list[str]:
    """The notes as ``clip.meta["maya"]["notes"]`` records them: ``FILE: line L: node 'NODE': text``
    (an attribute's), ``FILE: text`` (the file's)."""
    return [f"{n.file}: line {n.line}: node {n.channel!r}: {n.text}" if n.line is not None else f"{n.file}: {n.text}"
            for n in notes]


#: Maya's linear units (``currentUnit -l`` / ``linearUnit``, long and short) as the reader names them
LINEAR_UNITS = {"mm": "millimeter", "millimeter": "millimeter", "cm": "centimeter", "centimeter": "centimeter",
                "m": "meter", "meter": "meter", "km": "kilometer", "kilometer": "kilometer", "in": "inch",
                "inch": "inch", "ft": "foot", "foot": "foot", "yd": "yard", "yard": "yard", "mi": "mile",
                "mile": "mile"}
#: the short names an ``.anim`` file spells them with
_LINEAR_SHORT = {"millimeter": "mm", "centimeter": "cm", "meter": "m", "kilometer": "km", "inch": "in",
                 "foot": "ft", "yard": "yd", "mile": "mi"}
_CURRENT_UNIT = re.compile(r"^currentUnit\b([^;\n]*)", re.M)


def ma_units(text: str) -> tuple[str, str]:
    """The linear and angular unit of a ``.ma`` (``currentUnit -l centimeter -a degree``; Maya's
    defaults where it says none): the reader's names (``centimeter``, ``degree``/``radian``)."""
    m = _CURRENT_UNIT.search(text, 0, 1 << 16) or _CURRENT_UNIT.search(text)
    lin, ang = "centimeter", "degree"
    if m:
        tk = m.group(1).replace('"', " ").split()
        for flag, val in zip(tk, tk[1:], strict=False):
            if flag in ("-l", "-linear"):
                lin = LINEAR_UNITS.get(val, val)
            elif flag in ("-a", "-angle"):
                ang = "radian" if val.startswith("rad") else "degree"
    return lin, ang


def settings(kind: str, dest: str | None, units: tuple[str, str], orders: dict[str, int]) -> dict[str, Any]:
    """A curve's ``unit`` (animCurveTL: the scene's linear unit, animCurveTA: its angular unit) and,
    on a node's rotateX/Y/Z, its ``rotation_order`` (the composition order, ``xyz`` -> ``ZYX``:
    :class:`~motioncurves.curve.Curve`'s convention, BVH's channel order), from the node's
    ``rotateOrder`` where the file sets it, else Maya's default ``xyz`` (``ZYX``)."""
    out: dict[str, Any] = {}
    if kind == "animCurveTL":
        out["unit"] = units[0]
    elif kind == "animCurveTA":
        out["unit"] = units[1]
        if dest:
            node, _, attr = dest.rpartition(".")
            # a node without a rotateOrder of its own has Maya's default, xyz (0)
            code = orders.get(node.rpartition("|")[2], 0)
            if node and attr in ("rx", "ry", "rz", "rotateX", "rotateY", "rotateZ"):
                out["rotation_order"] = ROTATE_ORDERS[code][::-1].upper()
    return out


# -------------------------------------------------------------------------------------------------
# .anim
# -------------------------------------------------------------------------------------------------


#: the statements of an .anim file outside its animData blocks (animImportExport's header and
#: the ``anim`` line naming each attribute)
ANIM_STATEMENTS = ("animVersion", "mayaVersion", "timeUnit", "linearUnit", "angularUnit", "startTime", "endTime",
                   "startUnitless", "endUnitless", "anim", "animData")


def _read_anim(text: str, file: str, per_key: bool = False) -> Clip:
    """The clip of an ``.anim`` text: read in bulk (:func:`motioncurves.io._maya_bulk.read_anim`)
    where it covers the file, else line by line and curve by curve (``per_key``: the reference)."""
    if not per_key:
        from ._maya_bulk import read_anim

        clip = read_anim(text, file)
        if clip is not None:
            return clip
    return _read_anim_lines(text, file, per_key)


#: the fields of an .anim key line, in order (the fixed tangents' angle and weight follow)
KEY_FIELDS = ("time", "value", "inType", "outType", "tanLock", "weightLock", "breakdown")
#: the comment lines :func:`write_maya` adds to an .anim file for its own reader: the channel name
#: an ``anim`` line was written from, and a node's rotate order (which an .anim file cannot hold)
_ANIM_CHANNEL = re.compile(r"//\s*motioncurvesChannel\s+(\".*\")\s*$")
_ANIM_ORDER = re.compile(r"//\s*motioncurvesRotateOrder\s+(\S+)\s+(xyz|yzx|zxy|xzy|yxz|zyx)\s*$")


def anim_comment(raw: str, orders: dict[str, int]) -> str | None:
    """An .anim comment line: the channel name it records (``// motioncurvesChannel "NAME"``), a
    node's rotate order recorded into ``orders``, or nothing."""
    if "motioncurves" not in raw:
        return None
    m = _ANIM_CHANNEL.match(raw)
    if m:
        import json

        try:
            name = json.loads(m.group(1))
        except ValueError:
            return None
        return name if isinstance(name, str) else None
    m = _ANIM_ORDER.match(raw)
    if m:
        orders[m.group(1)] = ROTATE_ORDERS.index(m.group(2))
    return None


def anim_tail(text: str, file: str) -> None:
    """Refuse an .anim whose last statement is cut (its last line, outside a comment, ends in
    neither ``;`` nor a brace)."""
    last = text.rstrip()
    line = last.rpartition("\n")[2].strip()
    if line and not line.startswith("//") and not line.endswith((";", "}", "{")):
        n = last.count("\n") + 1
        raise FormatError(f"line {n}: the file ends inside the statement {_excerpt(line)!r} (no ';': the file "
                          "is cut short?)", file=file)


def _read_anim_lines(text: str, file: str, per_key: bool = False) -> Clip:
    fps = 24.0
    channels: dict[str, Any] = {}
    lines = text.splitlines()
    i = 0
    current: str | None = None
    given: str | None = None  # the name a motioncurvesChannel comment gives the next anim line
    mine: str | None = None  # ... and the current one
    orders: dict[str, int] = {}
    ang_deg = True
    linear = "centimeter"
    while i < len(lines):
        raw = lines[i].strip()
        ln = i + 1
        i += 1
        if not raw:
            continue
        if raw.startswith("//"):
            named = anim_comment(raw, orders)
            if named is not None:
                given = named
            continue
        tk = raw.rstrip(";").split()
        head = tk[0]
        ctx: dict[str, Any] = {"file": file, "field": f"line {ln}"}
        if head not in ANIM_STATEMENTS or (head == "animData" and not raw.endswith("{")):
            what = "an .anim statement" if channels or head in ANIM_STATEMENTS else \
                "an .anim statement (animVersion, timeUnit, anim, animData {...})"
            raise FormatError(f"line {ln}: expected {what}, found {_excerpt(raw)!r}", file=file)
        if head == "timeUnit" and len(tk) > 1:
            fps = _fps_of(tk[1], ctx)
        elif head == "angularUnit" and len(tk) > 1:
            ang_deg = tk[1].startswith("deg")
        elif head == "linearUnit" and len(tk) > 1:
            linear = LINEAR_UNITS.get(tk[1], tk[1])
        elif head == "anim":
            # anim [attrPath attrName] node row child attrIndex;
            if len(tk) >= 7:
                current = f"{tk[3]}.{tk[1].rpartition('.')[2]}"
            else:
                current = tk[1] if len(tk) > 1 else None
            mine, given = given, None
        elif head == "animData":
            name = mine if mine is not None and mine not in channels else current or f"curve{len(channels)}"
            i, curve = _anim_block(lines, i, fps, ang_deg, file, name, ln, per_key,
                                   units=(linear, "degree" if ang_deg else "radian"), orders=orders,
                                   maya_name=current)
            channels[name] = curve
            current = mine = None
    anim_tail(text, file)
    if not channels:
        raise FormatError(f"no animation curves (animData blocks): parsing reached the end of the file, "
                          f"line {len(lines)}, without one", file=file)
    return Clip(_curves(channels, file), fps=fps, time_unit="frame", meta={"maya": {"format": "anim"}})


def _key_cut(raw: str, ln: int, k: int, begun: int, clean: bool, ctx: dict[str, Any]) -> FormatError:
    """The error for an .anim whose text ends in the key line ``raw`` (key ``k``) of a keys block:
    the field cut in the middle (the last token, unless the text ends in whitespace) or missing."""
    tk = raw.rstrip(";").split()
    fields = list(KEY_FIELDS)
    if len(tk) > 2 and tk[2] == "fixed":
        fields += ["inAngle", "inWeight"]
    if len(tk) > 3 and tk[3] == "fixed":
        fields += ["outAngle", "outWeight"]
    p = len(tk) if clean or raw.endswith(";") else len(tk) - 1
    if p >= len(fields):
        field, state = fields[-1], "not followed by the keys block's '}'"
    else:
        field = fields[p]
        state = f"cut short at {tk[p]!r}" if p < len(tk) else "missing"
    return FormatError(f"line {ln}: the file ends inside key {k} of the keys block begun at line {begun}: its "
                       f"{field} is {state} (the file is cut short?)", **ctx, key=k, field=field)


def _anim_block(lines: list[str], i: int, fps: float, ang_deg: bool, file: str, name: str,
                begun: int, per_key: bool = True, units: tuple[str, str] = ("centimeter", "degree"),
                orders: dict[str, int] | None = None,
                maya_name: str | None = None) -> tuple[int, Curve | dict[str, Any]]:
    ctx: dict[str, Any] = {"file": file, "channel": name}
    closed = False
    weighted = False
    pre = post = "constant"
    kind = "animCurveTU"
    times: list[float] = []
    values: list[float] = []
    its: list[str] = []
    ots: list[str] = []
    tin: list[tuple[float, float] | None] = []
    tout: list[tuple[float, float] | None] = []
    locked: list[bool] = []
    in_keys = False
    keys_at = 0
    last = len(lines)
    while last > 0 and not lines[last - 1].strip():
        last -= 1
    while i < len(lines):
        raw = lines[i].strip()
        ln = i + 1
        i += 1
        if not raw:
            continue
        if raw.startswith("}"):
            if in_keys:
                in_keys = False
                continue
            closed = True
            break
        tk = raw.rstrip(";").split()
        c = {**ctx, "field": f"line {ln}"}
        if in_keys:
            def at(what: str, k: int = len(times), ln: int = ln) -> dict[str, Any]:
                return {**ctx, "key": k, "field": f"{what} (line {ln})"}

            if ln == last and not raw.endswith(";"):  # the text ends in this key line: cut short
                raise _key_cut(lines[i - 1], ln, len(times), keys_at, lines[i - 1][-1:].isspace(), ctx)
            if len(tk) < 7:
                raise FormatError("a key line needs time value inType outType tanLock weightLock breakdown",
                                  **at("key line"))
            t, v = _num(tk[0], at("time")), _num(tk[1], at("value"))
            it, ot = tk[2], tk[3]
            for typ, what in ((it, "inType"), (ot, "outType")):
                if typ not in _NAME_CODES:
                    raise FormatError(f"unknown Maya tangent type {typ!r}", **at(what))
            rest = [_num(x, at("tangent")) for x in tk[7:]]
            tn: list[tuple[float, float] | None] = [None, None]
            for s, typ in ((0, it), (1, ot)):
                if typ == "fixed":
                    if len(rest) < 2:
                        raise FormatError("a fixed tangent needs its angle and weight",
                                          **at(("in", "out")[s] + " tangent"))
                    a, w = rest[0], rest[1]
                    rest = rest[2:]
                    ar = math.radians(a) if ang_deg else a
                    tn[s] = (w * math.cos(ar), w * math.sin(ar))
            lock = _num(tk[4], at("tanLock"))
            times.append(t)
            values.append(v)
            its.append(it)
            ots.append(ot)
            tin.append(tn[0])
            tout.append(tn[1])
            locked.append(bool(int(lock)))
            continue
        head = tk[0]
        if head == "keys" and raw.endswith("{"):
            in_keys = True
            keys_at = ln
        elif head == "weighted" and len(tk) > 1:
            weighted = tk[1] in ("1", "true")
        elif head in ("preInfinity", "postInfinity") and len(tk) > 1:
            if tk[1] not in _INF_NAMES:
                raise FormatError(f"unknown infinity {tk[1]!r}", **c)
            val = INFINITY[_INF_NAMES[tk[1]]]
            if head == "preInfinity":
                pre = val
            else:
                post = val
        elif head == "output" and len(tk) > 1:
            kind = {"linear": "animCurveTL", "angular": "animCurveTA", "time": "animCurveTT"}.get(tk[1], "animCurveTU")
    if not closed:
        if in_keys:
            k = len(times)
            raise FormatError(f"line {len(lines)}: the file ends inside the animData block begun at line {begun}, "
                              f"in its keys block (line {keys_at}) after {'key ' + str(k - 1) if k else 'no key'}: "
                              f"key {k}'s time or the block's '}}' expected (the file is cut short?)", **ctx, key=k,
                              field="time")
        raise FormatError(f"line {len(lines)}: the file ends inside the animData block begun at line {begun} "
                          "(the file is cut short?)", **ctx)
    meta = {"maya": {"type": kind, "tangent_types": [[x, y] for x, y in zip(its, ots, strict=True)]}}
    extra = settings(kind, maya_name, units, orders or {})
    return i, (_build if per_key else _build_columns)(times, values, its, ots, tin, tout, locked, weighted, fps, pre,
                                                      post, ctx, meta, extra)


def read_maya(path: str | os.PathLike[str], *, strict: bool = False) -> Clip:
    r"""The animation curves of a Maya ASCII ``.ma`` scene or ``.anim`` file as one clip.

    Parameters
    ----------
    path : str or os.PathLike
        The file.
    strict : bool, default False
        Refuse what the reader does not read (an unknown or unsupported attribute set on an
        animCurve node, a Maya-written ``.ma`` without its closing ``// End of`` line) instead of
        reporting it in ``clip.meta["maya"]["notes"]``.

    Returns
    -------
    Clip
        One channel per animCurve, named ``NODE.attribute`` as connected (``ball.translateY``).

    Raises
    ------
    FormatError
        For a file that cannot be parsed (naming the file and line); a file cut short inside a key
        array or keys block names the channel (the animCurve node), the key index and the field
        cut; a ``.ma`` curve with fewer keys than its ``setAttr -s N ".ktv"`` declares is refused.

    Notes
    -----
    Every attribute set on an animCurve node is read or reported: an unknown one (``.tnn``,
    misspelt) or one Maya has but the reader does not apply (``.ri`` rotationInterpolation, display
    attributes; :data:`CURVE_NOT_READ`) is a note naming the file, line, node and attribute in
    ``clip.meta["maya"]["notes"]`` (``strict``: the error). Attributes added with ``addAttr`` are
    the user's data, not read. Channels :func:`write_maya` renamed to Maya's attributes read back
    under their own names (the file records them); ``animCurveTL`` curves carry the scene's
    linear unit, ``animCurveTA`` its angular unit, and a node's rotateOrder becomes its rotate
    curves' ``rotation_order`` (the composition order: Maya's ``xyz`` is ``ZYX``).

    Tangents are read as Maya stores them (in/out angles and weights, tangent types), weighted
    curves as Bézier handles, non-weighted ones as slopes; infinity types become extrapolation with
    Maya's seam rule (``far``). Values are in the file's units (``animCurveTA`` in degrees in a
    ``-a degree`` scene).

    References
    ----------
    .. [1] Autodesk Maya help, "animCurve node" and "ASCII file format (.ma)"; the ``.anim``
       format of the animImportExport plug-in.
    .. [2] Autodesk AnimX, https://github.com/Autodesk/animx (animCurve evaluation).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io.maya import read_maya, write_maya
    >>> _ = write_maya(mc.Clip({"ball.translateY": mc.Curve([mc.Key(0, 0.0), mc.Key(24, 2.0)])}), "ball.ma")
    >>> read_maya("ball.ma").names
    ('ball.translateY',)
    """
    file = str(path)
    p = Path(path)
    try:
        raw = p.read_bytes()
    except FileNotFoundError:
        from ..errors import MissingFile

        raise MissingFile(file=file) from None
    except IsADirectoryError:
        raise FormatError("is a directory, not a file", file=file) from None
    except OSError as e:
        raise FormatError(f"cannot read: {e.strerror}", file=file) from None
    if raw[:4] in (b"FOR4", b"FOR8"):
        raise FormatError("a binary Maya file (.mb): save it as Maya ASCII (.ma)", file=file)
    nul = raw.find(b"\x00")
    if nul >= 0:
        line = raw.count(b"\n", 0, nul) + 1
        raise FormatError(f"line {line}: binary data (a NUL byte at offset {nul}), not Maya ASCII text", file=file)
    text = raw.decode("utf-8", errors="replace")
    if p.suffix.lower() == ".anim" or text.lstrip().startswith("animVersion"):
        return _read_anim(text, file)
    if "createNode" not in text and not text.lstrip().startswith("//Maya"):
        first = next((ln for ln in text.splitlines() if ln.strip()), "")
        raise FormatError(f"not a Maya ASCII file (no //Maya header, no createNode): line 1 reads "
                          f"{_excerpt(first)!r}", file=file)
    return _read_ma(text, file, strict=strict)


# -------------------------------------------------------------------------------------------------
# writing
# -------------------------------------------------------------------------------------------------


def _fmt(x: float) -> str:
    return repr(float(x)) if not float(x).is_integer() else str(int(x)) if abs(x) < 1e15 else repr(float(x))


def _maya_native(ch: Any) -> bool:
    """Whether a keyed channel uses only what Maya holds as is (its own tangent types)."""
    if not isinstance(ch, Curve):
        return False
    if ch.pre.count or ch.post.count:
        return False
    for k in ch.keys:
        if k.v_in is not None or k.interp not in ("constant", "step_next", "linear", "bezier"):
            return False
        if any(m not in _TO_MAYA for m in k.tangent):
            return False
    return True


def _tangent_vec(h: tuple[float, float], weighted: bool, fps: float, side: str) -> tuple[float, float]:
    dt, dv = (-h[0], -h[1]) if side == "in" else h
    x, y = 3.0 * dt / fps, 3.0 * dv
    if not weighted:
        n = math.hypot(x, y)
        if n > 0:
            x, y = x / n, y / n
        else:
            x, y = 1.0, 0.0
    return x, y


#: Maya's own tangent types are written only when Maya evaluates them as the channel, to this
#: fraction of the value range; otherwise the resolved handles are written as fixed tangents
NATIVE_TOLERANCE = 1e-9


def _channel_rows(ch: Any, name: str, fps: float, tolerance: float | None,
                  fit_share: float = 0.5) -> tuple[dict[str, Any], dict[str, Any]]:
    """Per-key Maya data for a channel: times, values, in/out type names, tangent vectors.

    A channel whose keys use Maya's tangent types keeps them when Maya, reading them, evaluates
    the same curve (checked by reading the written node back). Maya recomputes its tangent types
    with its own rules (no Blender smoothing) and repairs overreaching handles its own way, so
    otherwise the channel is written as it evaluates here: its resolved handles, fixed.
    """
    if _maya_native(ch):
        rows, report = _channel_rows_as(ch, name, fps, tolerance, native=True)
        err = _maya_error(ch, name, rows, fps)
        if err <= NATIVE_TOLERANCE:
            return rows, report
        rows, report = _channel_rows_as(ch, name, fps, tolerance, native=False, fit_share=fit_share)
        report["notes"].insert(0, f"Maya's own tangent types would evaluate differently here (by {err:.3g} of the "
                                  "range: its rules, anti-regression or smoothing differ): written as fixed tangents")
        return rows, report
    return _channel_rows_as(ch, name, fps, tolerance, native=False, fit_share=fit_share)


#: Maya counts time in ticks of 1/6000 s: the shortest gap between two keys it keeps
TICKS_PER_SECOND = 6000.0


def _bezier_split(p: list[tuple[float, float]], t: float) -> list[tuple[float, float]]:
    """The part of the cubic Bezier ``p`` (four (time, value) control points, x monotone) up to
    time ``t``: its four control points (de Casteljau at the u where x(u) = t)."""
    x = np.array([q[0] for q in p])
    coeffs = [x[0] - t, 3 * (x[1] - x[0]), 3 * (x[2] - 2 * x[1] + x[0]), x[3] - 3 * x[2] + 3 * x[1] - x[0]]
    roots = np.polynomial.polynomial.polyroots(coeffs)
    real = [float(r.real) for r in np.atleast_1d(roots) if abs(r.imag) <= 1e-9 and -1e-9 <= r.real <= 1 + 1e-9]
    u = min(real, key=lambda r: abs(r - (t - x[0]) / (x[3] - x[0]))) if real else (t - x[0]) / (x[3] - x[0])
    u = min(max(u, 0.0), 1.0)
    pts = [np.array(q, float) for q in p]
    a = [pts[i] + u * (pts[i + 1] - pts[i]) for i in range(3)]
    b = [a[i] + u * (a[i + 1] - a[i]) for i in range(2)]
    c = b[0] + u * (b[1] - b[0])
    return [tuple(pts[0]), tuple(a[0]), tuple(b[0]), (t, float(c[1]))]


def _split_before(keys: list[Key], i: int, at: float, weighted: bool) -> tuple[Key, Key]:
    """Key ``i - 1`` with its segment ending at time ``at`` (< t_i) instead of at key ``i``, exactly
    (the same curve up to ``at``), and the key at ``at`` that ends it (holding its value)."""
    prev, k = keys[i - 1], keys[i]
    arrive = k.value_in
    if prev.interp == "linear":
        u = (at - prev.t) / (k.t - prev.t)
        return prev, Key(at, prev.v + u * (arrive - prev.v), interp="constant", tangent="free",
                         in_handle=(0.0, 0.0), out_handle=(0.0, 0.0))
    hout, hin = prev.out_handle or (0.0, 0.0), k.in_handle or (0.0, 0.0)
    h = k.t - prev.t
    if weighted:
        p = [(prev.t, prev.v), (prev.t + hout[0], prev.v + hout[1]), (k.t + hin[0], arrive + hin[1]), (k.t, arrive)]
        q = _bezier_split(p, at)
        return (prev.replace(out_handle=(q[1][0] - q[0][0], q[1][1] - q[0][1])),
                Key(at, q[3][1], interp="constant", tangent="free", in_handle=(q[2][0] - at, q[2][1] - q[3][1]),
                    out_handle=(0.0, 0.0)))
    # a Hermite in t: the same polynomial with the slope it has at ``at``
    m0 = hout[1] / hout[0] if hout[0] else 0.0
    m1 = hin[1] / hin[0] if hin[0] else 0.0
    u = (at - prev.t) / h
    h00, h10, h01, h11 = 2 * u**3 - 3 * u**2 + 1, u**3 - 2 * u**2 + u, -2 * u**3 + 3 * u**2, u**3 - u**2
    v = h00 * prev.v + h10 * h * m0 + h01 * arrive + h11 * h * m1
    d00, d10, d01, d11 = 6 * u**2 - 6 * u, 3 * u**2 - 4 * u + 1, -6 * u**2 + 6 * u, 3 * u**2 - 2 * u
    m = (d00 * prev.v + d01 * arrive) / h + d10 * m0 + d11 * m1
    h2 = at - prev.t
    return (prev.replace(out_handle=(h2 / 3.0, m0 * h2 / 3.0)),
            Key(at, float(v), interp="constant", tangent="free", in_handle=(-h2 / 3.0, -m * h2 / 3.0),
                out_handle=(0.0, 0.0)))


def single_valued(keys: list[Key], weighted: bool, pre: Extrapolation, post: Extrapolation, fps: float,
                  pre_delta: float, post_delta: float, name: str,
                  notes: list[str]) -> tuple[list[Key], list[tuple[float, float]]]:
    """Maya keys hold one value: prepared keys (:func:`motioncurves.io.usd.prepare`) rewritten
    without dual values, and the tick windows where the result differs from them.

    A jump at a key (a dual-valued key after a linear or Bezier segment) becomes a stepped key one
    tick (1/6000 s, Maya's time step) before it: the segment before ends there exactly (split,
    not squeezed) and holds its value until the key, so the curve differs only in that tick, by
    at most how far it moves in a tick. After a held segment the key's ``v_in`` means nothing and
    is dropped. A jump at the first key is written the same way a tick before it when nothing
    repeats the keyed range; when the keys cycle after it (the period is the keyed range), the
    first key holds the value before the jump and a key a tick after it starts the curve.
    ``cycleRelative`` offsets are last - first on both sides: the last key's value (seen alone
    only at its own instant when the keys cycle after it) is set to carry the channel's offset.
    Refused, in one line "Maya cannot hold ...", where no single-valued keys can: offsets that
    differ before and after the keys, or an offset the held last value contradicts.
    """
    tick = fps / TICKS_PER_SECOND
    out: list[Key] = []
    windows: list[tuple[float, float]] = []
    at: list[str] = []
    for i, k in enumerate(keys):
        if k.v_in is None or i == 0:
            out.append(k)
            continue
        prev = out[-1]
        if prev.interp not in ("linear", "bezier") or k.v_in == k.v:
            out.append(k.replace(v_in=None))
            continue
        eps = min(tick, (k.t - prev.t) / 3.0)
        head, step = _split_before([prev, k], 1, k.t - eps, weighted)
        out[-1] = head
        out.append(step)
        out.append(k.replace(v_in=None, in_handle=(0.0, 0.0)))
        windows.append((k.t - eps, k.t))
        at.append(f"{k.t:g}")
    first = out[0]
    n = len(out)
    if first.v_in is not None and first.v_in != first.v and n > 1:
        if pre.cyclic:
            out[0] = first.replace(v_in=None)  # v_in only says what the offset before the keys is
        elif not post.cyclic:
            eps = min(tick, (out[1].t - first.t) / 3.0)
            value = first.v_in + (pre.slope or 0.0) * (-eps if pre.mode == "linear" else 0.0)
            slope = pre.slope or 0.0
            lead = Key(first.t - eps, value, interp="constant", tangent="free",
                       in_handle=(-eps, -slope * eps) if pre.mode == "linear" else (0.0, 0.0), out_handle=(0.0, 0.0))
            out = [lead, first.replace(v_in=None, in_handle=(0.0, 0.0))] + out[1:]
            windows.append((first.t - eps, first.t))
            at.append(f"{first.t:g}")
        else:
            # the keyed range is the period: the first key holds the value before the jump and the
            # curve starts a tick later, on the segment split there
            nxt = out[1]
            eps = min(tick, (nxt.t - first.t) / 3.0)
            tail = _split_after(first.replace(v_in=None), nxt, first.t + eps, weighted)
            out = [first.replace(v=first.v_in, v_in=None, interp="constant", in_handle=first.in_handle,
                                 out_handle=(0.0, 0.0)), *tail] + out[2:]
            windows.append((first.t, first.t + eps))
            at.append(f"{first.t:g}")
    if at:
        notes.append(f"Maya keys hold one value: the jump{'s' if len(at) > 1 else ''} at t={', '.join(at[:6])}"
                     f"{', ...' if len(at) > 6 else ''} written across one tick (1/6000 s) beside the key")
    if len(out) > 1:
        out = _maya_offsets(out, weighted, pre, post, pre_delta, post_delta, tick, name, notes, windows)
    return out, windows


def _split_after(first: Key, nxt: Key, at: float, weighted: bool) -> list[Key]:
    """The segment from ``first`` to ``nxt`` from time ``at`` on (the same curve), as the key at
    ``at`` starting it and ``nxt`` with its in handle for that part."""
    # the part after ``at`` of the segment, reversed in time, is the part before ``at`` of the
    # reversed segment
    span = first.t + nxt.t
    rev_prev = nxt.replace(t=span - nxt.t, v_in=None, interp=first.interp,
                           out_handle=(-(nxt.in_handle or (0.0, 0.0))[0], (nxt.in_handle or (0.0, 0.0))[1]))
    rev_k = first.replace(t=span - first.t, v_in=None,
                          in_handle=(-(first.out_handle or (0.0, 0.0))[0], (first.out_handle or (0.0, 0.0))[1]))
    head, cut = _split_before([rev_prev, rev_k], 1, span - at, weighted)
    new_nxt = nxt.replace(in_handle=(-head.out_handle[0], head.out_handle[1]) if head.out_handle else (0.0, 0.0))
    hin = cut.in_handle or (0.0, 0.0)
    start = Key(at, cut.v, interp=first.interp, tangent="free", in_handle=(0.0, 0.0), out_handle=(-hin[0], hin[1]))
    return [start, new_nxt]


def _maya_offsets(keys: list[Key], weighted: bool, pre: Extrapolation, post: Extrapolation, pre_delta: float,
                  post_delta: float, tick: float, name: str, notes: list[str],
                  windows: list[tuple[float, float]]) -> list[Key]:
    """The last key's value set so that Maya's ``cycleRelative`` (last - first, both sides) repeats
    with the channel's offsets (see :func:`single_valued`)."""
    want = []
    if post.mode == "cycle_offset":
        want.append(("after", post_delta))
    if pre.mode == "cycle_offset":
        want.append(("before", pre_delta))
    if not want:
        return keys
    scale = 1e-12 * max(1.0, max(abs(k.v) for k in keys), max(abs(d) for _, d in want))
    if len(want) == 2 and abs(want[0][1] - want[1][1]) > scale:
        raise FormatError(f"Maya cannot hold a cycle with offset {pre_delta:.6g} before the keys and {post_delta:.6g} "
                          "after them (its keys hold one value and cycleRelative repeats last - first on both sides)",
                          channel=name)
    delta = want[0][1]
    first, last = keys[0], keys[-1]
    target = first.v + delta
    if abs((last.v - first.v) - delta) <= scale:
        return keys
    if not post.cyclic:
        raise FormatError(f"Maya cannot hold a cycle with offset {delta:.6g} before the keys whose last key holds "
                          f"{last.v:.6g} after them (its cycleRelative repeats last - first)", channel=name)
    # the keys cycle after the last key too: its own value is seen only at its instant
    prev = keys[-2]
    if prev.interp in ("linear", "bezier"):
        eps = min(tick, (last.t - prev.t) / 3.0)
        head, step = _split_before(keys[-2:], 1, last.t - eps, weighted)
        keys = keys[:-2] + [head, step, last.replace(v=target, in_handle=(0.0, 0.0))]
        windows.append((last.t - eps, last.t))
    else:
        keys = [k.replace(v_in=None) for k in set_value(keys, len(keys) - 1, target)]
    notes.append(f"the last key's own value written as {target:.6g} so that Maya's cycleRelative repeats with the "
                 f"channel's offset {delta:.6g}")
    return keys


def _channel_rows_as(ch: Any, name: str, fps: float, tolerance: float | None,
                     native: bool, fit_share: float = 0.5) -> tuple[dict[str, Any], dict[str, Any]]:
    from .usd import prepare

    report: dict[str, Any] = {"notes": [], "max_error": 0.0, "fitted": False}
    if native:
        curve: Curve = ch
        hin, hout = curve.handles
        keys = list(curve.keys)
        weighted = curve.weighted
        pre, post = curve.pre, curve.post
        types = []
        for i, k in enumerate(keys):
            it = _TO_MAYA[k.tangent[0]]
            ot = _TO_MAYA[k.tangent[1]]
            if k.interp == "constant":
                ot = "step"
            elif k.interp == "step_next":
                ot = "stepnext"
            elif k.interp == "linear":
                ot = "linear"
            if i > 0 and keys[i - 1].interp == "linear":
                it = "linear"
            types.append((it, ot))
        hin_l = [(float(h[0]), float(h[1])) for h in hin]
        hout_l = [(float(h[0]), float(h[1])) for h in hout]
        note = seam_note(ch, "far", "Maya") if len(keys) > 1 else None
        if note:
            report["notes"].append(note)
    else:
        p = prepare(ch, name, tolerance=tolerance, target="Maya", seam="far", fit_share=fit_share,
                    dual_offsets=False)
        pw = ch.piecewise
        pre_delta = float(pw.cycle_delta if pw.pre_cycle_delta is None else pw.pre_cycle_delta)
        keys, windows = single_valued(p.keys, p.weighted, p.pre, p.post, fps, pre_delta, float(pw.cycle_delta),
                                      name, p.notes)
        weighted, pre, post = p.weighted, p.pre, p.post
        report["windows"] = windows
        report.update(p.report())
        report["tolerance"] = p.tolerance
        types = []
        for i, k in enumerate(keys):
            ot = {"constant": "step", "step_next": "stepnext", "linear": "linear"}.get(k.interp, "fixed")
            it = "linear" if i > 0 and keys[i - 1].interp == "linear" else "fixed"
            types.append((it, ot))
        hin_l = [k.in_handle or (0.0, 0.0) for k in keys]
        hout_l = [k.out_handle or (0.0, 0.0) for k in keys]
    # linear infinity: Maya continues the end key's outward tangent; make it carry the slope
    n = len(keys)
    for side, e in (("pre", pre), ("post", post)):
        if e.mode != "linear":
            continue
        curve_slope = e.slope
        if curve_slope is None:
            from ..curve import end_slopes

            if isinstance(ch, Curve):
                curve_slope = end_slopes(ch, *ch.handles)[0 if side == "pre" else 1]
            else:
                curve_slope = 0.0
        j = 0 if side == "pre" else n - 1
        h = hin_l[j] if side == "pre" else hout_l[j]
        have = h[1] / h[0] if h[0] != 0 else None
        # Maya continues a fixed tangent; its other types (linear, step, ...) at an end key give it
        # their own slope (a linear out tangent at the last key mirrors the one coming in)
        kind = types[j][0] if side == "pre" else types[j][1]
        if have is None or kind != "fixed" or not math.isclose(have, curve_slope, rel_tol=1e-12, abs_tol=1e-15):
            span = (keys[1].t - keys[0].t if side == "pre" else keys[-1].t - keys[-2].t) if n > 1 else 1.0
            new = (-span / 3.0, -curve_slope * span / 3.0) if side == "pre" else (span / 3.0, curve_slope * span / 3.0)
            if side == "pre":
                hin_l[j] = new
                types[j] = ("fixed", types[j][1])
            else:
                hout_l[j] = new
                types[j] = (types[j][0], "fixed")
    rows = {"t": [k.t for k in keys], "v": [k.v for k in keys], "types": types, "hin": hin_l, "hout": hout_l,
            "locked": [k.tangent == ("aligned", "aligned") for k in keys], "weighted": weighted,
            "pre": pre, "post": post}
    return rows, report


def _infinity_code(e: Extrapolation, name: str) -> str:
    if e.count is not None:
        raise FormatError("Maya infinity has no cycle count", channel=name, field="count")
    return _INF_TO_MAYA[e.mode]


def _node_attr(name: str) -> tuple[str, str]:
    node, dot, attr = name.rpartition(".")
    if not dot:
        return name, "value"
    return node, attr


def legal_name(name: str) -> str:
    """``name`` as a legal Maya node or attribute name: letters, digits and ``_``, not beginning
    with a digit (``mixamorig:Hips`` -> ``mixamorig_Hips``, ``Cube.001`` -> ``Cube_001``,
    ``2nd`` -> ``_2nd``)."""
    out = re.sub(r"[^A-Za-z0-9_]", "_", name) or "_"
    return "_" + out if out[0].isdigit() else out


_GLTF_WEIGHT = re.compile(r"^(?P<node>.+)\.weights\.(?P<k>\d+)$")
#: the Maya attribute (long, short) and curve type of each transform property and axis
_TRANSFORM = {("translate", k): (f"translate{a}", f"t{a.lower()}", "animCurveTL") for k, a in enumerate("XYZ")}
_TRANSFORM.update({("rotate", k): (f"rotate{a}", f"r{a.lower()}", "animCurveTA") for k, a in enumerate("XYZ")})
_TRANSFORM.update({("scale", k): (f"scale{a}", f"s{a.lower()}", "animCurveTU") for k, a in enumerate("XYZ")})
_MAYA_LINEAR = {0.001: "millimeter", 0.01: "centimeter", 1.0: "meter", 1000.0: "kilometer", 0.0254: "inch",
                0.3048: "foot", 0.9144: "yard", 1609.344: "mile"}


class _Target:
    """Where a channel goes in a Maya file: the node (a legal Maya name), the attribute (long,
    and as connected), the animCurve type and node name, and what was renamed (``notes``)."""

    def __init__(self, name: str, node: str | None, attr: str, short: str, kind: str, curve: str) -> None:
        self.name, self.node, self.attr, self.short, self.kind, self.curve = name, node, attr, short, kind, curve
        self.notes: list[str] = []

    @property
    def maya_name(self) -> str:
        """The channel's name as Maya (and a reader not knowing motioncurves' record) sees it."""
        return f"{self.node}.{self.attr}" if self.node is not None else self.curve


def _source_target(name: str, ch: Any) -> tuple[str | None, str, str, str, str | None]:
    """(node, long attribute, attribute as connected, curve type, what the name was) of a
    channel: BVH's ``Xposition``/``Xrotation``, glTF's ``translation.x``/``scale.x`` and morph
    ``weights.K``, the 3-D scene's ``tx``/``rx``/``sx`` and Maya's own names as the transform's
    attributes; any other ``NODE.ATTR`` as it is (legal names)."""
    from ..scene import _PROPS, _split

    meta_kind = ((getattr(ch, "meta", None) or {}).get("maya", {}) or {}).get("type")
    if "." not in name:
        return None, "value", "value", meta_kind or "animCurveTU", None
    m = _GLTF_WEIGHT.match(name)
    if m:
        k = int(m.group("k"))
        return f"{m.group('node')}_blendShape", f"weight[{k}]", f"w[{k}]", "animCurveTU", "glTF morph weight"
    split = _split(name) if isinstance(ch, Curve) or ch is None else None
    if split is not None:
        what = _PROPS.get(split[1])
        if what is not None and (what[0], what[1]) in _TRANSFORM:
            attr, short, kind = _TRANSFORM[(what[0], what[1])]
            source = None if split[1] in (attr, short) else split[1]
            return split[0], attr, short, meta_kind or kind, source
    node, attr = _node_attr(name)
    long = _long(attr)
    return node, long, _SHORT.get(long, attr), meta_kind or "animCurveTU", None


def maya_targets(clip: Clip) -> dict[str, _Target]:
    """Every channel's :class:`_Target`: node names made legal and unique per source node, curve
    node names unique, and a note for each renaming (node, attribute)."""
    nodes: dict[str, str] = {}
    used_nodes: set[str] = set()
    used_curves: set[str] = set()
    out: dict[str, _Target] = {}
    for name, ch in clip.channels.items():
        node, attr, short, kind, source = _source_target(name, ch)
        if node is not None:
            mnode = nodes.get(node)
            if mnode is None:
                mnode = base = legal_name(node)
                i = 2
                while mnode in used_nodes:
                    mnode, i = f"{base}_{i}", i + 1
                used_nodes.add(mnode)
                nodes[node] = mnode
            legal_attr = attr if re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*(\[\d+\])?", attr) else legal_name(attr)
            short = short if legal_attr == attr else legal_attr
            cname = legal_name(f"{mnode}_{legal_attr}".replace("[", "_").replace("]", ""))
        else:
            mnode, legal_attr = None, attr
            cname = legal_name(name)
        base, i = cname, 2
        while cname in used_curves:
            cname, i = f"{base}_{i}", i + 1
        used_curves.add(cname)
        t = _Target(name, mnode, legal_attr, short, kind, cname)
        if t.maya_name != name:
            why = []
            if node is not None and mnode is not None and mnode != node:
                why.append(f"{node!r} is not a legal Maya node name" if mnode.startswith(legal_name(node)) and
                           legal_name(node) != node else f"node {node!r} written as {mnode!r}")
            if source == "glTF morph weight":
                why.append(f"a glTF morph target weight is the weight[{attr[7:-1]}] of a blendShape node "
                           f"{mnode!r}: the deformer of {name.rpartition('.weights.')[0]!r}'s mesh, which the file "
                           "does not hold, nor the targets' shapes")
            elif source is not None:
                why.append(f"{source!r} is Maya's {attr} ({kind})")
            elif legal_attr != attr:
                why.append(f"{attr!r} is not a legal Maya attribute name")
            t.notes.append(f"written as Maya's {t.maya_name}" + (f" ({'; '.join(why)})" if why else "")
                           + f"; read back by motioncurves as {name!r} (the file records it)")
        out[name] = t
    return out


def _units(clip: Clip, targets: dict[str, _Target]) -> tuple[str, str, dict[str, str]]:
    """The scene's linear unit (that of its animCurveTL channels, Maya's centimetre where none
    says), its angular unit (radian where every animCurveTA channel is in radians, else degree)
    and a note per channel written in a unit it does not say it is in."""
    from ..scene import METRES, RADIANS

    lengths = [n for n, t in targets.items() if t.kind == "animCurveTL"]
    angles = [n for n, t in targets.items() if t.kind == "animCurveTA"]

    def unit(n: str) -> str | None:
        u = getattr(clip.channels[n], "unit", None)
        return str(u).lower() if u else None

    known = [m for n in lengths if (u := unit(n)) in METRES and (m := _MAYA_LINEAR.get(METRES[u])) is not None]
    linear = max(set(known), key=known.count) if known else "centimeter"
    notes: dict[str, str] = {}
    why = "BVH records none" if "bvh" in (clip.meta or {}) else "the channel records none"
    for n in lengths:
        u = unit(n)
        if u is None:
            notes[n] = f"its length unit is not known ({why}): written as it is, in the scene's {linear}s"
        elif u not in METRES or _MAYA_LINEAR.get(METRES[u]) != linear:
            notes[n] = f"its unit {u!r} is not the scene's {linear}: written as it is (not converted)"
    rad = [RADIANS.get(u or "degree") == 1.0 for n in angles if (u := unit(n)) is not None or True]
    angular = "radian" if angles and all(rad) else "degree"
    for n, r in zip(angles, rad, strict=True):
        if r and angular == "degree":
            notes[n] = "its unit is radians, the scene's degrees: written as it is (not converted)"
    return linear, angular, notes


def _rotate_orders(clip: Clip, targets: dict[str, _Target]) -> tuple[dict[str, str], dict[str, str]]:
    """Each Maya node's rotate order (Maya's name: ``xyz`` = X acts first) from its rotate curves'
    ``rotation_order`` (the composition order, BVH's channel order: ``ZYX`` is ``xyz``), and a note
    per channel whose order is not its node's or not an order."""
    orders: dict[str, str] = {}
    notes: dict[str, str] = {}
    for n, t in targets.items():
        if t.kind != "animCurveTA" or t.node is None or t.attr not in ("rotateX", "rotateY", "rotateZ"):
            continue
        o = getattr(clip.channels[n], "rotation_order", None)
        if not o:
            # the documented default (R = Rx Ry Rz, Z acting first: the 3-D preview's, the glTF
            # writer's) is Maya's zyx, not Maya's own default xyz: set it, and say so
            o = DEFAULT_ROTATION_ORDER
            notes[n] = (f"it has no rotation_order: the default {DEFAULT_ROTATION_ORDER} (Z acts first, as the "
                        f"3-D preview and the glTF writer compose it) is Maya's rotateOrder zyx, not Maya's "
                        f"default xyz")
        maya = str(o)[::-1].lower()
        if maya not in ROTATE_ORDERS:
            notes[n] = f"its rotation_order {o!r} is not an order of x, y, z: the node's rotateOrder is not set"
            continue
        if orders.setdefault(t.node, maya) != maya:
            notes[n] = (f"its rotation_order {o!r} differs from that of {t.node!r}'s other rotate curves "
                        f"(rotateOrder {orders[t.node]})")
    return orders, notes


def _ma_node(name: str, tgt: _Target, rows: dict[str, Any], fps: float) -> tuple[list[str], str | None]:
    """One channel's animCurve node (its lines) and the connection to its attribute."""
    cname = tgt.curve
    n = len(rows["t"])
    out = [f'createNode {tgt.kind} -n "{cname}";']
    if tgt.maya_name != name:  # the channel's own name, for our reader (Maya keeps it as user data)
        import json

        out.append(f'\taddAttr -ci true -sn "mcch" -ln "{CHANNEL_ATTRIBUTE}" -dt "string";')
        out.append(f'\tsetAttr ".{CHANNEL_ATTRIBUTE}" -type "string" {json.dumps(name, ensure_ascii=False)};')
    out += ['\tsetAttr ".tan" 1;', f'\tsetAttr ".wgt" {"yes" if rows["weighted"] else "no"};']
    ktv = " ".join(f"{_fmt(t)} {_fmt(v)}" for t, v in zip(rows["t"], rows["v"], strict=True))
    out.append(f'\tsetAttr -s {n} ".ktv[0:{n - 1}]" {ktv};')
    codes_in = " ".join(str(_NAME_CODES[a]) for a, _ in rows["types"])
    codes_out = " ".join(str(_NAME_CODES[b]) for _, b in rows["types"])
    out.append(f'\tsetAttr -s {n} ".kit[0:{n - 1}]" {codes_in};')
    out.append(f'\tsetAttr -s {n} ".kot[0:{n - 1}]" {codes_out};')
    vi = [_tangent_vec(h, rows["weighted"], fps, "in") for h in rows["hin"]]
    vo = [_tangent_vec(h, rows["weighted"], fps, "out") for h in rows["hout"]]
    out.append(f'\tsetAttr -s {n} ".kl[0:{n - 1}]" ' + " ".join("yes" if x else "no" for x in rows["locked"]) + ";")
    for key, vals in (("kix", [x for x, _ in vi]), ("kiy", [y for _, y in vi]), ("kox", [x for x, _ in vo]),
                      ("koy", [y for _, y in vo])):
        out.append(f'\tsetAttr -s {n} ".{key}[0:{n - 1}]" ' + " ".join(repr(float(x)) for x in vals) + ";")
    out.append(f'\tsetAttr ".pre" {_INF_NAMES[_infinity_code(rows["pre"], name)]};')
    out.append(f'\tsetAttr ".pst" {_INF_NAMES[_infinity_code(rows["post"], name)]};')
    conn = f'connectAttr "{cname}.o" "{tgt.node}.{tgt.short}";' if tgt.node is not None else None
    return out, conn


def _ma_header(fps: float, linear: str = "centimeter", angular: str = "degree") -> list[str]:
    return ["//Maya ASCII 2020 scene", "//Name: motioncurves export", "//Codeset: UTF-8", 'requires maya "2020";',
            f"currentUnit -l {linear} -a {angular} -t {_unit_name(fps)};"]


class _Plan:
    """How a clip is written to Maya: each channel's target, the scene's units, the nodes' rotate
    orders, and the notes per channel (renamings, units, orders)."""

    def __init__(self, clip: Clip, anim: bool) -> None:
        self.targets = maya_targets(clip)
        self.linear, self.angular, unit_notes = _units(clip, self.targets)
        self.orders, order_notes = _rotate_orders(clip, self.targets)
        self.notes: dict[str, list[str]] = {n: list(t.notes) for n, t in self.targets.items()}
        for n, note in [*unit_notes.items(), *order_notes.items()]:
            self.notes[n].append(note)
        bvh = clip.meta.get("bvh") if isinstance(clip.meta, dict) else None
        if isinstance(bvh, dict) and self.targets:  # once per file, on its first channel
            nodes = list(dict.fromkeys(t.node for t in self.targets.values() if t.node is not None))
            shown = ", ".join(nodes[:8]) + (f", and {len(nodes) - 8} more" if len(nodes) > 8 else "")
            first = next(iter(self.targets))
            self.notes[first].append(
                f"the BVH skeleton (joints, OFFSETs, hierarchy) is not written: the curves connect to the "
                f"{len(nodes)} joint{'s' if len(nodes) != 1 else ''} the Maya scene must already have, named "
                f"{shown}")
        said: set[str] = set()
        for n, t in self.targets.items():
            if t.node in self.orders and t.node not in said and t.attr.startswith("rotate"):
                said.add(t.node)
                o = self.orders[t.node]
                self.notes[n].append(f"{t.node}.rotateOrder {o} (from the channels' rotation_order "
                                     f"{o[::-1].upper()})" + (": an .anim file holds no rotateOrder (recorded in a "
                                                              "comment for motioncurves; set it in Maya)" if anim
                                                              else ""))


def _ma_text(clip: Clip, fps: float, tolerance: float | None, report: dict[str, Any],
             shares: dict[str, float] | None = None, plan: _Plan | None = None) -> str:
    plan = plan or _Plan(clip, anim=False)
    out = _ma_header(fps, plan.linear, plan.angular)
    conns = []
    for name, ch in clip.channels.items():
        rows, rep = _channel_rows(ch, name, fps, tolerance, (shares or {}).get(name, 0.5))
        report[name] = rep
        lines, conn = _ma_node(name, plan.targets[name], rows, fps)
        out.extend(lines)
        if conn:
            conns.append(conn)
    out.extend(conns)
    out.extend(f'setAttr "{node}.ro" {ROTATE_ORDERS.index(o)};' for node, o in plan.orders.items())
    out.append("// End of motioncurves export")
    return "\n".join(out) + "\n"


def _maya_error(ch: Any, name: str, rows: dict[str, Any], fps: float) -> float:
    """How far what Maya evaluates from ``rows`` (as this module reads it back) is from ``ch``
    under Maya's seam rule: the dense measure (:mod:`motioncurves.measure`), relative to the
    channel's value range."""
    from .readback import measure, value_range, with_seam

    tgt = maya_targets(Clip({name: ch}))[name]
    lines, conn = _ma_node(name, tgt, rows, fps)
    text = "\n".join(_ma_header(fps) + lines + ([conn] if conn else []) + ["// End of motioncurves export"]) + "\n"
    back = _read_ma(text, "<verify>")
    ref = with_seam(ch, "far")
    ours: Any = back[back.names[0]]
    worst, _ = measure(ref, {"maya": ours})
    return worst.value / max(value_range(ref), 1e-12)


def _same_keys(written: tuple[Any, Any], back: Curve, file: str, name: str) -> None:
    """Raise where the keys read back differ from the times and values written (the first key
    and field that differ), which the text written (``repr`` of each number) keeps exactly."""
    t, v = (np.asarray(x, dtype=float) for x in written)
    bt = np.array([k.t for k in back.keys], dtype=float)
    bv = np.array([k.v for k in back.keys], dtype=float)
    n = min(len(t), len(bt))
    bad = np.flatnonzero((t[:n] != bt[:n]) | (v[:n] != bv[:n]))
    if bad.size:
        k = int(bad[0])
        field, a, b = ("time", t[k], bt[k]) if t[k] != bt[k] else ("value", v[k], bv[k])
        a, b = float(a), float(b)
        raise FormatError(f"the written channel does not read back: {field} {a!r} written, {b!r} read",
                          file=file, channel=name, key=k, field=field)
    if len(t) != len(bt):
        raise FormatError(f"the written channel does not read back: {len(t)} keys written, {len(bt)} read",
                          file=file, channel=name, key=n, field="time")


def _anim_text(clip: Clip, fps: float, tolerance: float | None, report: dict[str, Any],
               shares: dict[str, float] | None = None, plan: _Plan | None = None) -> str:
    import json

    plan = plan or _Plan(clip, anim=True)
    lo, hi = clip.time_range
    out = ["animVersion 1.1;", "mayaVersion 2020;", f"timeUnit {_unit_name(fps)};",
           f"linearUnit {_LINEAR_SHORT.get(plan.linear, 'cm')};",
           f"angularUnit {'rad' if plan.angular == 'radian' else 'deg'};", f"startTime {_fmt(lo)};",
           f"endTime {_fmt(hi)};"]
    out.extend(f"// motioncurvesRotateOrder {node} {o}" for node, o in plan.orders.items())
    for name, ch in clip.channels.items():
        rows, rep = _channel_rows(ch, name, fps, tolerance, (shares or {}).get(name, 0.5))
        report[name] = rep
        rep["written_keys"] = (rows["t"], rows["v"])
        tgt = plan.targets[name]
        output = {"animCurveTL": "linear", "animCurveTA": "angular", "animCurveTT": "time"}.get(tgt.kind, "unitless")
        if tgt.maya_name != name:  # the channel's own name, for our reader
            out.append(f"// motioncurvesChannel {json.dumps(name, ensure_ascii=False)}")
        if tgt.node is not None:
            path = tgt.attr.partition("[")[0] + "." + tgt.attr if "[" in tgt.attr else tgt.attr
            out.append(f"anim {path} {tgt.attr} {tgt.node} 0 0 0;")
        else:
            out.append(f"anim {tgt.curve};")
        out.append("animData {")
        out.append("  input time;")
        out.append(f"  output {output};")
        out.append(f"  weighted {1 if rows['weighted'] else 0};")
        out.append(f"  preInfinity {_infinity_code(rows['pre'], name)};")
        out.append(f"  postInfinity {_infinity_code(rows['post'], name)};")
        out.append("  keys {")
        for i, t in enumerate(rows["t"]):
            it, ot = rows["types"][i]
            parts = [_fmt(t), repr(float(rows["v"][i])), it, ot, "1" if rows["locked"][i] else "0", "0", "0"]
            for typ, h, side in ((it, rows["hin"][i], "in"), (ot, rows["hout"][i], "out")):
                if typ == "fixed":
                    x, y = _tangent_vec(h, rows["weighted"], fps, side)
                    parts += [repr(math.degrees(math.atan2(y, x))), repr(math.hypot(x, y))]
            out.append("    " + " ".join(parts) + ";")
        out.append("  }")
        out.append("}")
    return "\n".join(out) + "\n"


#: rounds of writing, measuring and refitting before a channel's figure is reported as it is
MAX_ROUNDS = 5


def write_maya(clip: Clip, path: str | os.PathLike[str], *, tolerance: float | None = None,
               max_angle: float | None = None) -> dict[str, Any]:
    r"""Write a clip as a Maya ASCII ``.ma`` (animCurve nodes) or ``.anim`` file, atomically.

    Parameters
    ----------
    clip : Clip
        The clip; channels named ``NODE.attribute``.
    path : str or os.PathLike
        The ``.ma`` or ``.anim`` file.
    tolerance : float, optional
        Relative to each channel's value range (default 1e-6), where segments must be fitted.
    max_angle : float, optional
        Rotation (quaternion) channels: the largest rotation error of their Euler angles, in
        degrees (default :data:`motioncurves.euler.DEFAULT_MAX_ANGLE`; when given, a rotation
        measured over it is refused).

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
    ``max_error`` is measured on the text written, read back with :func:`read_maya`, on the dense
    grid against the channel under Maya's seam rule (``far``); a fitted channel over its
    tolerance (relative to its range, default 1e-6) is fitted again more tightly.

    Each channel goes to the Maya attribute it stands for (:func:`maya_targets`): BVH
    ``J.Xposition``/``Xrotation``, glTF ``N.translation.x``/``scale.x`` and the 3-D scene's
    ``N.tx``/``rx``/``sx`` to ``translateX`` (animCurveTL, in the scene's linear unit: that of the
    channels, ``currentUnit -l meter`` for glTF), ``rotateX`` (animCurveTA, degrees or radians) and
    ``scaleX`` (animCurveTU); glTF morph ``N.weights.K`` to ``weight[K]`` of the blendShape node
    ``N_blendShape``; any other ``NODE.ATTR`` as it is. Node and attribute names are made legal
    Maya names (``mixamorig:Hips`` -> ``mixamorig_Hips``), a node's ``rotateOrder`` is set from its
    rotate curves' ``rotation_order`` (``setAttr "N.ro"``; an ``.anim`` holds none: a comment and
    a note), and the file records each renamed channel's own name (a ``motioncurvesChannel``
    string attribute, an ``.anim`` comment), which :func:`read_maya` gives back. A renamed
    channel's entry has ``maya_name`` (Maya's ``NODE.attr``), every entry ``maya`` (node,
    attribute, curve type and curve node) and a note saying what changed; the keys of an
    ``.anim`` read back must be the times and values written, else the error names the first key
    and field that differ.

    A rotation (quaternion) channel ``NODE.rotation`` is written as the animCurveTA curves of
    ``NODE.rotateX``, ``rotateY``, ``rotateZ`` (degrees, the node's rotateOrder xyz),
    continuous Euler angles keyed at its keys plus what the tolerance needs
    (:func:`motioncurves.io.rotations.write_as_euler`); its ``max_error`` is the rotation angle
    (radians) read back with :func:`read_maya`.

    References
    ----------
    .. [1] Autodesk Maya help, "animCurve node" and "ASCII file format (.ma)"; the ``.anim``
       format of the animImportExport plug-in.
    .. [2] Autodesk AnimX, https://github.com/Autodesk/animx (animCurve evaluation).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io.maya import write_maya
    >>> report = write_maya(mc.Clip({"ball.translateY": mc.Curve([mc.Key(0, 0.0), mc.Key(24, 2.0)])}), "ball.ma")
    >>> report["ball.translateY"]["max_error"]
    0.0
    """
    from ..format import write_atomic
    from .readback import in_frames, in_windows, read_back, regressed, report_entry, tolerance_of, with_seam

    file = str(path)
    suffix = Path(file).suffix.lower()
    if suffix not in (".ma", ".anim"):
        raise FormatError(f"a Maya file ends in .ma or .anim, not {suffix!r}", file=file)
    if any(isinstance(ch, QuaternionCurve) for ch in clip.channels.values()):
        from .rotations import write_as_euler

        return write_as_euler(clip, file, fmt="maya", write=write_maya, max_angle=max_angle, tolerance=tolerance)
    source = clip
    if clip.time_unit == "second":
        clip = clip.replace(channels={n: in_frames(ch, clip.fps) if isinstance(ch, Curve) else ch
                                      for n, ch in clip.channels.items()}, time_unit="frame")
    fps = clip.fps
    shares = {name: 0.5 for name in clip.channels}
    errors: dict[str, float] = {}
    final: dict[str, Any] = {}
    plan = _Plan(clip, anim=suffix == ".anim")
    for rnd in range(MAX_ROUNDS):
        report: dict[str, Any] = {}
        try:
            text = (_ma_text(clip, fps, tolerance, report, shares, plan) if suffix == ".ma"
                    else _anim_text(clip, fps, tolerance, report, shares, plan))
            back = _read_ma(text, file) if suffix == ".ma" else _read_anim(text, file)
        except FormatError as e:
            raise e.within(file=file) from None
        again = False
        for name, ch in clip.channels.items():
            rep = report[name]
            ours = back.channels.get(name)  # (the file records the channel's name where Maya's differs)
            if ours is None:
                raise FormatError(f"the written channel does not read back (written as "
                                  f"{plan.targets[name].maya_name!r}; read back: "
                                  f"{', '.join(map(repr, back.channels)) or 'no channels'})",
                                  file=file, channel=name, field="name")
            if "written_keys" in rep:
                _same_keys(rep.pop("written_keys"), ours, file, name)
            ref = with_seam(ch, "far")
            tol = rep.pop("tolerance", None)
            windows = rep.pop("windows", [])
            if tol is None:
                tol = tolerance_of(ref, 1e-6 if tolerance is None else tolerance)
            m = read_back(ref, {"motioncurves": ours}, tol=tol)
            shortened = regressed(ref, ours)  # pairs at Maya's regression limit, shortened as Maya does
            limit = in_windows(ref, m.grid, shortened) & (m.errors > tol)
            excluded = m.excluded | in_windows(ref, m.grid, windows) | limit
            worst, between = m.worst, m.where(~excluded)
            if (between.value > tol and rep.get("fitted") and shares[name] > 1e-5 and rnd + 1 < MAX_ROUNDS
                    and between.value < 0.5 * errors.get(name, math.inf)):
                errors[name] = between.value
                shares[name] /= 16.0
                again = True
            notes = [*plan.notes[name], *rep["notes"]]
            if worst.value > tol:
                if between.value <= tol:
                    where = " and the ticks beside jumps" if windows else ""
                    notes.append(f"error {worst.value:.3g} at t={worst.at:g}, only at single instants{where} "
                                 f"(between them: {between.value:.3g}): Maya's keys hold one value")
                    if limit.any():
                        from .usd import _limit_note

                        notes.append(_limit_note("Maya", shortened, m.where(limit).value))
                else:
                    notes.append(f"error {worst.value:.3g} at t={worst.at:g} is over the tolerance {tol:.3g}")
            final[name] = report_entry(worst, m.each, keys=len(ours.keys), fitted=bool(rep.get("fitted")), notes=notes)
            tgt = plan.targets[name]
            final[name]["maya"] = {"node": tgt.node, "attribute": tgt.attr, "type": tgt.kind, "curve": tgt.curve}
            if tgt.maya_name != name:
                final[name]["maya_name"] = tgt.maya_name
        if not again:
            break
    try:
        write_atomic(file, text)
    except OSError as e:
        raise FormatError(f"cannot write: {e.strerror or e}", file=file) from None
    return {name: final[name] for name in source.channels}
