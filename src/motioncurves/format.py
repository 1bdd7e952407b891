"""The motioncurves JSON file format (version 1): load, validate, save.

The format is documented field by field in docs/format.md and published as a JSON Schema
(``motioncurves/schema/motioncurves-1.schema.json``). It is a contract: it is extended, never
renamed. The loader validates everything and raises :class:`~motioncurves.errors.FormatError`
naming the file, channel, key index and field, the value found and what was expected. Saving is
atomic (a temporary file in the same folder, flushed, then renamed over the target), so a failed
save never harms the existing file; load -> save -> load is lossless.
"""

from __future__ import annotations

import contextlib
import difflib
import gc
import json
import math
import os
import tempfile
from collections.abc import Iterator, Mapping
from itertools import chain, compress, repeat
from operator import is_, itemgetter
from pathlib import Path
from typing import Any

import numpy as np

from .clip import TIME_UNITS, Clip
from .curve import ANTI_REGRESSION, AUTO_SMOOTHING, Curve
from .errors import FormatError, MissingFile
from .extrapolation import BEYOND_MODES, MODES, SEAMS, Extrapolation
from .keys import (
    DEFAULT_AMPLITUDE,
    DEFAULT_BACK,
    DEFAULT_PERIOD,
    EASING_INTERPS,
    EASINGS,
    GIVEN_TANGENTS,
    INTERPS,
    TANGENTS,
    Key,
)
from .quaternion import QUAT_INTERPS, QuaternionCurve, QuaternionKey

VERSION = 1

TOP_FIELDS = ("motioncurves", "fps", "time_unit", "meta", "channels")
KEYED_FIELDS = ("keys", "weighted", "auto_smoothing", "anti_regression", "pre", "post", "unit",
                "rotation_order", "inner_loop", "meta")
INNER_LOOP_FIELDS = ("proto_start", "proto_end", "num_pre_loops", "num_post_loops", "value_offset")
BSPLINE_FIELDS = ("bspline", "pre", "post", "unit", "meta")
QUAT_FIELDS = ("quaternion", "pre", "post", "meta")
KEY_FIELDS = ("t", "v", "v_in", "interp", "tangent", "in", "out", "easing", "back", "amplitude", "period",
              "tension", "continuity", "bias", "meta")
QKEY_FIELDS = ("t", "q", "interp", "in", "out", "meta")
EXTRAP_FIELDS = ("mode", "slope", "count", "beyond", "seam")
BSPLINE_DATA_FIELDS = ("degree", "knots", "control")

__all__ = ["load", "loads", "save", "dumps", "clip_from_dict", "clip_to_dict", "VERSION"]


# -------------------------------------------------------------------------------------------------
# small validators
# -------------------------------------------------------------------------------------------------


class _Ctx:
    """Where we are in the document, for error messages."""

    def __init__(self, file: str | None, channel: str | None = None, key: int | None = None) -> None:
        self.file, self.channel, self.key = file, channel, key

    def error(self, message: str, field: str | None = None) -> FormatError:
        return FormatError(message, file=self.file, channel=self.channel, key=self.key, field=field)


def _describe(x: Any) -> str:
    if isinstance(x, bool):
        return "true" if x else "false"
    if x is None:
        return "null"
    if isinstance(x, str):
        return repr(x) if len(x) < 60 else repr(x[:57] + "...")
    if isinstance(x, (int, float)):
        return repr(x)
    if isinstance(x, dict):
        return "an object"
    if isinstance(x, list):
        return "a list"
    return type(x).__name__


# spelled-out names of the short fields (a key's "time" is its "t"): the hint for an unknown
# field names the field it spells out before any near spelling (difflib finds "meta" for "time")
_SPELLED_OUT = {"time": "t", "frame": "t", "value": "v", "val": "v", "value_in": "v_in",
                "quat": "q", "quaternion": "q", "rotation": "q", "interpolation": "interp",
                "tangents": "tangent", "in_tangent": "in", "out_tangent": "out", "tangent_in": "in",
                "tangent_out": "out", "inTangent": "in", "outTangent": "out"}


def _check_fields(obj: Mapping[str, Any], allowed: tuple[str, ...], ctx: _Ctx, what: str,
                  prefix: str = "") -> None:
    for name in obj:
        if name not in allowed:
            spelled = _SPELLED_OUT.get(str(name))
            near = ([spelled] if spelled in allowed else
                    difflib.get_close_matches(str(name), allowed, n=1, cutoff=0.5))
            hint = f"; did you mean {near[0]!r}?" if near else f"; valid fields: {', '.join(allowed)}"
            raise ctx.error(f"unknown field {name!r} in {what}{hint} (free-form data belongs in \"meta\")",
                            field=prefix + str(name))


def _number(x: Any, ctx: _Ctx, field: str) -> float:
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        raise ctx.error(f"expected a number, found {_describe(x)}", field)
    try:
        f = float(x)
    except OverflowError:
        raise ctx.error("number too large", field) from None
    if not math.isfinite(f):
        raise ctx.error(f"expected a finite number, found {x!r}", field)
    return f


def _string(x: Any, ctx: _Ctx, field: str, choices: tuple[str, ...] | None = None) -> str:
    if not isinstance(x, str):
        raise ctx.error(f"expected a string, found {_describe(x)}", field)
    if choices is not None and x not in choices:
        near = difflib.get_close_matches(x, choices, n=1, cutoff=0.6)
        hint = f" (did you mean {near[0]!r}?)" if near else ""
        raise ctx.error(f"unknown {field} {x!r}{hint}; expected one of {', '.join(choices)}", field)
    return x


def _object(x: Any, ctx: _Ctx, field: str | None, what: str) -> Mapping[str, Any]:
    if not isinstance(x, dict):
        raise ctx.error(f"{what} must be an object, found {_describe(x)}", field)
    return x


def _list(x: Any, ctx: _Ctx, field: str, what: str) -> list[Any]:
    if not isinstance(x, list):
        raise ctx.error(f"{what} must be a list, found {_describe(x)}", field)
    return x


def _vector(x: Any, n: int, ctx: _Ctx, field: str) -> tuple[float, ...]:
    if not isinstance(x, list) or len(x) != n:
        raise ctx.error(f"expected a list of {n} numbers, found {_describe(x)}"
                        + (f" of length {len(x)}" if isinstance(x, list) else ""), field)
    return tuple(_number(v, ctx, field) for v in x)


def _meta(x: Any, ctx: _Ctx) -> dict[str, Any]:
    """Free-form data: any JSON, except numbers that cannot be written back (NaN, infinities)."""
    obj = dict(_object(x, ctx, "meta", "meta"))
    stack: list[tuple[Any, str]] = [(obj, "meta")]
    while stack:  # iterative: meta may nest as deep as JSON allows
        node, where = stack.pop()
        if isinstance(node, float) and not math.isfinite(node):
            raise ctx.error(f"meta must hold finite numbers, found {node!r}", where)
        if isinstance(node, dict):
            stack.extend((v, f"{where}.{k}") for k, v in node.items())
        elif isinstance(node, list):
            stack.extend((v, f"{where}[{i}]") for i, v in enumerate(node))
    return obj


# -------------------------------------------------------------------------------------------------
# reading
# -------------------------------------------------------------------------------------------------


def _extrapolation(x: Any, ctx: _Ctx, field: str) -> Extrapolation:
    if isinstance(x, str):
        return Extrapolation(_string(x, ctx, field, MODES))
    obj = _object(x, ctx, field, f"{field} (an extrapolation mode or an object)")
    _check_fields(obj, EXTRAP_FIELDS, ctx, f"the {field} extrapolation", prefix=f"{field}.")
    if "mode" not in obj:
        raise ctx.error("an extrapolation object needs a \"mode\"", f"{field}.mode")
    mode = _string(obj["mode"], ctx, f"{field}.mode", MODES)
    slope = None
    if "slope" in obj:
        if mode != "linear":
            raise ctx.error(f"\"slope\" only applies to linear extrapolation, not {mode!r}", f"{field}.slope")
        slope = _number(obj["slope"], ctx, f"{field}.slope")
    count = None
    if "count" in obj:
        c = obj["count"]
        if isinstance(c, bool) or not isinstance(c, (int, float)) or (isinstance(c, float) and not c.is_integer()):
            raise ctx.error(f"count must be an integer >= 1, found {_describe(c)}", f"{field}.count")
        if c < 1:
            raise ctx.error(f"count must be an integer >= 1, found {c!r}", f"{field}.count")
        if mode not in ("cycle", "cycle_offset", "oscillate"):
            raise ctx.error(f"\"count\" only applies to cycling modes, not {mode!r}", f"{field}.count")
        count = int(c)
    beyond = "constant"
    if "beyond" in obj:
        beyond = _string(obj["beyond"], ctx, f"{field}.beyond", BEYOND_MODES)
    seam = "near"
    if "seam" in obj:
        seam = _string(obj["seam"], ctx, f"{field}.seam", SEAMS)
        if mode not in ("cycle", "cycle_offset", "oscillate"):
            raise ctx.error(f"\"seam\" only applies to cycling modes, not {mode!r}", f"{field}.seam")
    return Extrapolation(mode, slope=slope, count=count, beyond=beyond, seam=seam)


_KEY_FIELD_SET = frozenset(KEY_FIELDS)
_INTERP_SET = frozenset(INTERPS)
_TANGENT_SET = frozenset(TANGENTS)
_NUMBER = (int, float)


def _ok_number(x: Any) -> bool:
    try:
        return x.__class__ in _NUMBER and math.isfinite(x)
    except OverflowError:  # an integer beyond float64
        return False


def _fast_key(obj: Mapping[str, Any]) -> Key | None:
    """The key if it is of the common, plainly valid shape (t, v, interp, tangent, handles); None
    sends it to the full check, which names any problem."""
    t, v = obj.get("t"), obj.get("v")
    if t.__class__ not in _NUMBER or v.__class__ not in _NUMBER or not obj.keys() <= _FAST_FIELDS:
        return None
    try:
        t, v = float(t), float(v)
    except OverflowError:  # an integer beyond float64: the full check names it
        return None
    if not (math.isfinite(t) and math.isfinite(v)):
        return None
    interp = obj.get("interp", "bezier")
    tangent = obj.get("tangent", "auto_clamped")
    if interp.__class__ is not str or interp not in _INTERP_SET:
        return None
    if tangent.__class__ is str:
        if tangent not in _TANGENT_SET:
            return None
        pair = (tangent, tangent)
    elif tangent.__class__ is list and len(tangent) == 2 and all(m.__class__ is str and m in _TANGENT_SET
                                                                 for m in tangent):
        pair = (tangent[0], tangent[1])
    else:
        return None
    handles: list[tuple[float, float] | None] = []
    for h in (obj.get("in"), obj.get("out")):
        if h is None:
            handles.append(None)
        elif h.__class__ is list and len(h) == 2 and _ok_number(h[0]) and _ok_number(h[1]):
            handles.append((float(h[0]), float(h[1])))
        else:
            return None
    return Key.plain(t, v, interp, pair, handles[0], handles[1])


_FAST_FIELDS = frozenset(("t", "v", "interp", "tangent", "in", "out"))


def _bulk_keys(raw: list[Any]) -> list[Key] | None:
    """All keys of a channel at once when every one is of the common shape (t, v, interp, tangent,
    handles) and valid, checked column by column; None sends them to the key-by-key check.

    The keys returned pass every check of :class:`~motioncurves.curve.Curve` on its keys (finite
    numbers, strictly increasing times, known names, handles present and pointing the right way)."""
    if not raw or not all(k.__class__ is dict and k.keys() <= _FAST_FIELDS for k in raw):
        return None
    ts = [k.get("t") for k in raw]
    vs = [k.get("v") for k in raw]
    if not all(x.__class__ in _NUMBER for x in ts) or not all(x.__class__ in _NUMBER for x in vs):
        return None
    try:
        t = np.array(ts, dtype=float)
        v = np.array(vs, dtype=float)
    except OverflowError:  # an integer beyond float64: the key-by-key check names it
        return None
    if not (np.isfinite(t).all() and np.isfinite(v).all()):
        return None
    interps = [k.get("interp", "bezier") for k in raw]
    tangents = [k.get("tangent", "auto_clamped") for k in raw]
    if not all(x.__class__ is str for x in interps) or not set(interps) <= _INTERP_SET:
        return None
    if not all(x.__class__ is str for x in tangents) or not set(tangents) <= _TANGENT_SET:
        return None  # (pairs of modes take the key-by-key path)
    handles: list[list[tuple[float, float] | None]] = []
    for side in ("in", "out"):
        col = [k.get(side) for k in raw]
        given = [h for h in col if h is not None]
        if given:
            if not all(h.__class__ is list and len(h) == 2 for h in given):
                return None
            flat = [x for h in given for x in h]
            if not all(x.__class__ in _NUMBER for x in flat):
                return None
            try:
                if not np.isfinite(np.array(flat, dtype=float)).all():
                    return None
            except OverflowError:
                return None
        if given and not all((h[0] <= 0) if side == "in" else (h[0] >= 0) for h in given):
            return None  # a handle pointing the wrong way
        if len(given) < len(col) and not set(tangents).isdisjoint(GIVEN_TANGENTS) and any(
                h is None and g in GIVEN_TANGENTS for h, g in zip(col, tangents, strict=True)):
            return None  # a free or aligned side without its handle
        handles.append([None if h is None else (float(h[0]), float(h[1])) for h in col])
    if not (np.diff(t) > 0).all():
        return None  # unsorted or duplicate times
    return [Key.plain(a, b, i, (g, g), hi, ho)
            for a, b, i, g, hi, ho in zip(t.tolist(), v.tolist(), interps, tangents, handles[0], handles[1],
                                          strict=True)]


def _key(x: Any, ctx: _Ctx) -> Key:
    obj = _object(x, ctx, None, "a key")
    if not obj.keys() <= _KEY_FIELD_SET:
        _check_fields(obj, KEY_FIELDS, ctx, "a key")
    fast = _fast_key(obj)
    if fast is not None:
        return fast
    for req in ("t", "v"):
        if req not in obj:
            raise ctx.error(f"a key needs \"{req}\"", req)
    kw: dict[str, Any] = {"t": _number(obj["t"], ctx, "t"), "v": _number(obj["v"], ctx, "v")}
    if "v_in" in obj:
        kw["v_in"] = _number(obj["v_in"], ctx, "v_in")
    if "interp" in obj:
        kw["interp"] = _string(obj["interp"], ctx, "interp", INTERPS)
    if "tangent" in obj:
        tg = obj["tangent"]
        if isinstance(tg, list):
            if len(tg) != 2:
                raise ctx.error(f"tangent must be a mode or a pair [in, out], found a list of {len(tg)}",
                                "tangent")
            kw["tangent"] = (_string(tg[0], ctx, "tangent", TANGENTS), _string(tg[1], ctx, "tangent", TANGENTS))
        else:
            mode = _string(tg, ctx, "tangent", TANGENTS)
            kw["tangent"] = (mode, mode)
    for side, attr in (("in", "in_handle"), ("out", "out_handle")):
        if side in obj:
            kw[attr] = _vector(obj[side], 2, ctx, side)
    if "easing" in obj:
        kw["easing"] = _string(obj["easing"], ctx, "easing", EASINGS)
    for name in ("back", "amplitude", "period", "tension", "continuity", "bias"):
        if name in obj:
            kw[name] = _number(obj[name], ctx, name)
    if "meta" in obj:
        kw["meta"] = _meta(obj["meta"], ctx)
    return Key(**kw)


def _keyed_channel(obj: Mapping[str, Any], ctx: _Ctx, fpu: float) -> Curve:
    _check_fields(obj, KEYED_FIELDS, ctx, "a keyed channel")
    keys_raw = _list(obj["keys"], ctx, "keys", "keys")
    keys = _bulk_keys(keys_raw)
    checked = keys is not None
    if keys is None:  # something unusual: key by key, naming the first problem
        keys = []
        for i, kx in enumerate(keys_raw):
            ctx.key = i
            keys.append(_key(kx, ctx))
        ctx.key = None
    kw: dict[str, Any] = {}
    if "weighted" in obj:
        if not isinstance(obj["weighted"], bool):
            raise ctx.error(f"weighted must be true or false, found {_describe(obj['weighted'])}", "weighted")
        kw["weighted"] = obj["weighted"]
    if "auto_smoothing" in obj:
        kw["auto_smoothing"] = _string(obj["auto_smoothing"], ctx, "auto_smoothing", AUTO_SMOOTHING)
    if "anti_regression" in obj:
        kw["anti_regression"] = _string(obj["anti_regression"], ctx, "anti_regression", ANTI_REGRESSION)
    for side in ("pre", "post"):
        if side in obj:
            kw[side] = _extrapolation(obj[side], ctx, side)
    for name in ("unit", "rotation_order"):
        if name in obj:
            kw[name] = _string(obj[name], ctx, name)
    if "inner_loop" in obj:
        loop = _object(obj["inner_loop"], ctx, "inner_loop", "inner_loop")
        _check_fields(loop, INNER_LOOP_FIELDS, ctx, "inner_loop", prefix="inner_loop.")
        for req in ("proto_start", "proto_end"):
            if req not in loop:
                raise ctx.error(f"an inner loop needs \"{req}\"", f"inner_loop.{req}")
        kw["inner_loop"] = dict(loop)
    if "meta" in obj:
        kw["meta"] = _meta(obj["meta"], ctx)
    try:
        if checked:
            curve = Curve.of_checked_keys(tuple(keys), frames_per_unit=fpu, **kw)
        else:
            curve = Curve(tuple(keys), frames_per_unit=fpu, **kw)
        curve.piecewise  # noqa: B018 - compile now so that every error surfaces at load time
    except FormatError as e:
        raise _file_spelling(e).within(file=ctx.file, channel=ctx.channel) from None
    except OverflowError:
        raise ctx.error("a number is too large for a float64") from None
    except ValueError as e:
        raise ctx.error(str(e)) from None
    return curve


#: the Python parameters a curve's errors name, and the file's fields they are
_FILE_FIELDS = {"in_handle": "in", "out_handle": "out"}


def _file_spelling(e: FormatError) -> FormatError:
    """A curve's error (naming Python parameters: ``in_handle``) as the file spells it (``"in"``)."""
    name = _FILE_FIELDS.get(e.field or "")
    if name is None:
        return e
    message = e.message.replace(f"give {e.field}=(dt, dv)", f'give "{name}": [dt, dv]')
    return FormatError(message, file=e.file, channel=e.channel, key=e.key, field=name)


def _bspline_channel(obj: Mapping[str, Any], ctx: _Ctx) -> Any:
    from .bspline import BSplineCurve

    _check_fields(obj, BSPLINE_FIELDS, ctx, "a B-spline channel")
    data = _object(obj["bspline"], ctx, "bspline", "bspline")
    _check_fields(data, BSPLINE_DATA_FIELDS, ctx, "bspline", prefix="bspline.")
    for req in BSPLINE_DATA_FIELDS:
        if req not in data:
            raise ctx.error(f"a B-spline needs \"{req}\"", f"bspline.{req}")
    deg = data["degree"]
    if isinstance(deg, bool) or not isinstance(deg, int) or deg < 0:
        raise ctx.error(f"degree must be an integer >= 0, found {_describe(deg)}", "bspline.degree")
    knots = [_number(x, ctx, "bspline.knots") for x in _list(data["knots"], ctx, "bspline.knots", "knots")]
    control = [_number(x, ctx, "bspline.control")
               for x in _list(data["control"], ctx, "bspline.control", "control")]
    if len(knots) != len(control) + deg + 1:
        raise ctx.error(f"a degree-{deg} B-spline with {len(control)} control values needs "
                        f"{len(control) + deg + 1} knots, found {len(knots)}", "bspline.knots")
    for i in range(1, len(knots)):
        if knots[i] < knots[i - 1]:
            raise ctx.error(f"knots must be non-decreasing: knots[{i}] = {knots[i]!r} < knots[{i - 1}] = "
                            f"{knots[i - 1]!r}", "bspline.knots")
    kw: dict[str, Any] = {}
    for side in ("pre", "post"):
        if side in obj:
            kw[side] = _extrapolation(obj[side], ctx, side)
    if "unit" in obj:
        kw["unit"] = _string(obj["unit"], ctx, "unit")
    if "meta" in obj:
        kw["meta"] = _meta(obj["meta"], ctx)
    try:
        curve = BSplineCurve(deg, tuple(knots), tuple(control), **kw)
        curve.piecewise  # noqa: B018
    except FormatError as e:
        raise e.within(file=ctx.file, channel=ctx.channel) from None
    except ValueError as e:
        raise ctx.error(str(e), "bspline") from None
    return curve


def _quaternion_channel(obj: Mapping[str, Any], ctx: _Ctx) -> QuaternionCurve:
    _check_fields(obj, QUAT_FIELDS, ctx, "a rotation channel")
    data = _object(obj["quaternion"], ctx, "quaternion", "quaternion")
    _check_fields(data, ("keys",), ctx, "quaternion", prefix="quaternion.")
    if "keys" not in data:
        raise ctx.error("a rotation channel needs \"keys\"", "quaternion.keys")
    keys = []
    for i, kx in enumerate(_list(data["keys"], ctx, "quaternion.keys", "keys")):
        ctx.key = i
        k = _object(kx, ctx, None, "a key")
        _check_fields(k, QKEY_FIELDS, ctx, "a rotation key")
        for req in ("t", "q"):
            if req not in k:
                raise ctx.error(f"a rotation key needs \"{req}\"", req)
        kw: dict[str, Any] = {"t": _number(k["t"], ctx, "t"), "q": _vector(k["q"], 4, ctx, "q")}
        if "interp" in k:
            kw["interp"] = _string(k["interp"], ctx, "interp", QUAT_INTERPS)
        if "in" in k:
            kw["in_tangent"] = _vector(k["in"], 4, ctx, "in")
        if "out" in k:
            kw["out_tangent"] = _vector(k["out"], 4, ctx, "out")
        if "meta" in k:
            kw["meta"] = _meta(k["meta"], ctx)
        keys.append(QuaternionKey(**kw))
    ctx.key = None
    kw2: dict[str, Any] = {}
    for side in ("pre", "post"):
        if side in obj:
            kw2[side] = _extrapolation(obj[side], ctx, side)
    if "meta" in obj:
        kw2["meta"] = _meta(obj["meta"], ctx)
    try:
        return QuaternionCurve(tuple(keys), **kw2)
    except FormatError as e:
        raise e.within(file=ctx.file, channel=ctx.channel) from None


def clip_from_dict(data: object, *, file: str | None = None) -> Clip:
    """Validate a decoded document (parsed JSON) and build its clip.

    Parameters
    ----------
    data : object
        The decoded document (a dict, as ``json.loads`` returns it; anything else is refused
        with a FormatError).
    file : str, optional
        The file name the errors name.

    Returns
    -------
    Clip
        The clip the document describes.

    Raises
    ------
    FormatError
        For anything the format does not allow: a missing or unknown field, a wrong type, a
        number that is not finite, keys out of order, an unknown mode; the one-line message names
        the file, the channel, the key index and the field.

    Notes
    -----
    The validation follows the JSON Schema and adds what a schema cannot say (strictly
    increasing times, handles pointing the right way, a ``free`` tangent with its handle).
    Nothing is dropped silently: free-form data belongs in ``meta``, and an unknown field is an
    error, not ignored.

    References
    ----------
    .. [1] motioncurves file format, ``docs/format.md`` and the JSON Schema
       ``motioncurves/schema/motioncurves-1.schema.json``.
    .. [2] Bray, T. (ed.), "The JavaScript Object Notation (JSON) Data Interchange Format",
       RFC 8259, 2017, https://www.rfc-editor.org/rfc/rfc8259

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import format as fmt
    >>> clip = mc.Clip({"ball.tz": mc.Curve([mc.Key(0, 0.0), mc.Key(12, 1.0)])})
    >>> fmt.clip_from_dict(fmt.clip_to_dict(clip))
    Clip(1 channels, fps=24, time_unit='frame')
    >>> fmt.clip_from_dict({"motioncurves": 1, "fps": -1, "channels": {}}, file="take.json")
    Traceback (most recent call last):
    ...
    motioncurves.errors.FormatError: take.json: field fps: fps must be > 0, found -1
    """
    ctx = _Ctx(file)
    top = _object(data, ctx, None, "the document")
    if "motioncurves" not in top:
        raise ctx.error("not a motioncurves document: the \"motioncurves\" version field is missing",
                        "motioncurves")
    ver = top["motioncurves"]
    if isinstance(ver, bool) or not isinstance(ver, int):
        raise ctx.error(f"the format version must be an integer, found {_describe(ver)}", "motioncurves")
    if ver > VERSION or ver < 1:
        raise ctx.error(f"format version {ver} is not supported (this motioncurves reads version {VERSION})",
                        "motioncurves")
    _check_fields(top, TOP_FIELDS, ctx, "the document")
    fps = _number(top.get("fps", 24), ctx, "fps")
    if fps <= 0:
        raise ctx.error(f"fps must be > 0, found {top['fps']!r}", "fps")
    time_unit = _string(top.get("time_unit", "frame"), ctx, "time_unit", TIME_UNITS)
    fpu = 1.0 if time_unit == "frame" else fps
    meta = _meta(top["meta"], ctx) if "meta" in top else None
    if "channels" not in top:
        raise ctx.error("the document has no \"channels\"", "channels")
    chans_raw = _object(top["channels"], ctx, "channels", "channels")
    bulk = _bulk_channels(chans_raw, fpu, file)
    if bulk is None:  # something to report (or unusual): channel by channel, naming the first problem
        channels = _channels_one_by_one(chans_raw, fpu, file)
        layout = None
    else:
        channels, layout = bulk
    try:
        clip = Clip(channels, fps=fps, time_unit=time_unit, meta=meta)
    except FormatError as e:
        raise e.within(file=file) from None
    if layout is not None:
        clip.__dict__["_layout"] = layout  # the engine table is compiled already
    return clip


def _channels_one_by_one(chans_raw: Mapping[str, Any], fpu: float, file: str | None) -> dict[str, Any]:
    """Every channel parsed, checked and compiled on its own, in document order: the reference
    path, and the one that names the first problem of a document."""
    channels: dict[str, Any] = {}
    for name, ch in chans_raw.items():
        channels[name] = _channel(name, ch, fpu, file)
    return channels


def _channel(name: str, ch: Any, fpu: float, file: str | None) -> Any:
    cctx = _Ctx(file, channel=name)
    if not name:
        raise cctx.error("channel names must not be empty")
    obj = _object(ch, cctx, None, "a channel")
    kinds = [k for k in ("keys", "bspline", "quaternion") if k in obj]
    if not kinds:
        raise cctx.error("a channel needs \"keys\", \"bspline\" or \"quaternion\"")
    if len(kinds) > 1:
        raise cctx.error(f"a channel has one of \"keys\", \"bspline\", \"quaternion\", found {kinds}")
    if kinds[0] == "keys":
        return _keyed_channel(obj, cctx, fpu)
    if kinds[0] == "bspline":
        return _bspline_channel(obj, cctx)
    return _quaternion_channel(obj, cctx)


# -------------------------------------------------------------------------------------------------
# the bulk path: every keyed channel of the document at once
# -------------------------------------------------------------------------------------------------

#: channel fields the bulk path reads (an inner loop takes the channel-by-channel path)
_BULK_CHANNEL_FIELDS = frozenset(KEYED_FIELDS) - {"inner_loop"}
_NUMBER_TYPES = frozenset((int, float))
_T, _V = itemgetter("t"), itemgetter("v")
_Layout = tuple[list[int], Any, list[Any]]


class _NotPlain(Exception):
    """The bulk path does not apply (a problem to name, or an unusual document)."""


def _bulk_channels(chans_raw: Mapping[str, Any], fpu: float, file: str | None
                   ) -> tuple[dict[str, Any], _Layout | None] | None:
    """Every channel of a valid document, its keyed channels parsed, checked, resolved and
    compiled all at once (:mod:`motioncurves.columns`); None when anything is to be reported or
    unusual, for the channel-by-channel path to name the first problem.

    Keys whose fields are all of ``t, v, interp, tangent, in, out`` are read column by column
    (one pass over all keys of all channels per field, types checked per column); a channel with
    other key fields (``v_in``, easing parameters, key meta) or an inner loop, and B-spline and
    rotation channels, are read on their own.
    """
    names = list(chans_raw)
    objs = list(chans_raw.values())
    plain: list[int] = []
    for i, (name, obj) in enumerate(zip(names, objs, strict=True)):
        if name and obj.__class__ is dict and obj.keys() <= _BULK_CHANNEL_FIELDS:
            raw = obj.get("keys")
            if raw.__class__ is list and raw:
                plain.append(i)
    try:
        if plain:
            keyed = _bulk_keys_of([objs[i]["keys"] for i in plain])
            if keyed is None:
                return None
            extra, cols = keyed
            if extra:  # channels with uncommon key fields are read on their own
                keep = [j for j in range(len(plain)) if j not in extra]
                plain = [plain[j] for j in keep]
                if plain:
                    keyed = _bulk_keys_of([objs[i]["keys"] for i in plain])
                    if keyed is None or keyed[0]:
                        return None
                    cols = keyed[1]
        table, extras = _bulk_table([objs[i] for i in plain], cols, fpu, file, [names[i] for i in plain]) \
            if plain else (None, [])
    except (_NotPlain, FormatError, TypeError, ValueError, OverflowError, KeyError):
        return None
    channels: dict[str, Any] = {}
    st = None
    if table is not None:
        from . import columns

        if columns.bad_channels(table).any():
            return None
        hin, hout = columns.resolve_handles(table)
        try:
            st = columns.compile_table(table, hin, hout)
        except (FormatError, ValueError, OverflowError):
            return None
        hin.setflags(write=False)
        hout.setflags(write=False)
        made = dict(zip(plain, Curve.all_of_table(table, extras, (hin, hout, st)), strict=True))
    else:
        made = {}
    try:
        for i, (name, obj) in enumerate(zip(names, objs, strict=True)):
            channels[name] = made[i] if i in made else _channel(name, obj, fpu, file)
    except FormatError:
        return None
    if st is not None and len(made) == len(names):
        return channels, (list(range(len(names))), st, [])
    return channels, None


_MISSING = object()


def _bulk_keys_of(raws: list[list[Any]]) -> tuple[set[int], dict[str, Any]] | None:
    """The key columns of channels ``raws`` (lists of key objects), or the channels (indices)
    whose keys have fields the columns do not hold.

    One pass over all keys per field present: ``t`` and ``v`` (their types checked per column),
    then ``interp``, ``tangent``, ``in``, ``out`` while the keys hold more fields than counted so
    far (a document of ``{"t": .., "v": ..}`` keys is read in two passes). Raises on a key that is
    not a plain valid one (:class:`_NotPlain`, or the TypeError/KeyError of reading it)."""
    counts = list(map(len, raws))
    flat = list(chain.from_iterable(raws))
    K = len(flat)
    cols: dict[str, Any] = {"counts": counts}
    for name, get in (("t", _T), ("v", _V)):
        x = list(map(get, flat))
        if not set(map(type, x)) <= _NUMBER_TYPES:
            raise _NotPlain
        cols[name] = np.fromiter(x, float, K)
    total = sum(map(len, flat))
    found = 2 * K
    for name in ("interp", "tangent", "in", "out"):
        if found == total:
            break
        x = list(map(dict.get, flat, repeat(name), repeat(_MISSING)))
        missing = np.fromiter(map(is_, x, repeat(_MISSING)), bool, K)
        found += K - int(np.count_nonzero(missing))
        if name == "interp":
            code = np.fromiter(map(_INTERP_OR_DEFAULT.get, x, repeat(-1)), np.int8, K)
            if code.min() < 0:
                raise _NotPlain
            cols["interp"] = code
        elif name == "tangent":
            try:
                code = np.fromiter(map(_TANGENT_OR_DEFAULT.get, x, repeat(-1)), np.int8, K)
                cols["m_in"] = cols["m_out"] = code
            except TypeError:  # pairs [in, out]
                pairs = [(m, m) if m.__class__ is str or m is _MISSING else tuple(m)
                         if m.__class__ is list and len(m) == 2 else (None, None) for m in x]
                cols["m_in"] = np.fromiter((_TANGENT_OR_DEFAULT.get(a, -1) for a, _ in pairs), np.int8, K)
                cols["m_out"] = np.fromiter((_TANGENT_OR_DEFAULT.get(b, -1) for _, b in pairs), np.int8, K)
            if cols["m_in"].min() < 0 or cols["m_out"].min() < 0:
                raise _NotPlain
        else:
            given = list(compress(x, ~missing))
            if set(map(type, given)) != {list} or set(map(len, given)) != {2}:
                raise _NotPlain
            nums = list(chain.from_iterable(given))
            if not set(map(type, nums)) <= _NUMBER_TYPES:
                raise _NotPlain
            h = np.full((K, 2), np.nan)
            h[~missing] = np.fromiter(nums, float, len(nums)).reshape(-1, 2)
            cols[name] = h
    if found != total:  # other key fields somewhere: those channels are read key by key
        odd = np.fromiter((not (k.keys() <= _FAST_FIELDS) for k in flat), bool, K)
        ch = np.repeat(np.arange(len(raws)), counts)
        return set(np.unique(ch[odd]).tolist()), {}
    return set(), cols


def _codes_with_default(names: tuple[str, ...], default: str) -> dict[Any, int]:
    codes: dict[Any, int] = {name: i for i, name in enumerate(names)}
    codes[_MISSING] = codes[default]
    return codes


_INTERP_OR_DEFAULT = _codes_with_default(INTERPS, "bezier")
_TANGENT_OR_DEFAULT = _codes_with_default(TANGENTS, "auto_clamped")


def _bulk_table(objs: list[Mapping[str, Any]], cols: dict[str, Any], fpu: float, file: str | None,
                names: list[str]) -> tuple[Any, list[dict[str, Any]]]:
    """The key table of the plain keyed channels ``objs`` (columns ``cols``), their settings read
    channel by channel where given (FormatError as the one-by-one path raises it)."""
    from . import columns
    from .columns import ANTI_REGRESSIONS, SMOOTHINGS, KeyTable

    C = len(objs)
    counts = cols["counts"]
    K = int(sum(counts))
    ko = np.zeros(C + 1, np.int64)
    np.cumsum(counts, out=ko[1:])
    weighted = np.ones(C, bool)
    smoothing = np.ones(C, np.int8)
    anti = np.zeros(C, np.int8)
    hold = Extrapolation()
    pre = [hold] * C
    post = [hold] * C
    extras: list[dict[str, Any]] = [_NO_EXTRAS] * C
    for c, obj in enumerate(objs):
        if len(obj) == 1:
            continue
        ctx = _Ctx(file, channel=names[c])
        if "weighted" in obj:
            if not isinstance(obj["weighted"], bool):
                raise ctx.error("weighted must be true or false", "weighted")
            weighted[c] = obj["weighted"]
        if "auto_smoothing" in obj:
            smoothing[c] = SMOOTHINGS.index(_string(obj["auto_smoothing"], ctx, "auto_smoothing", AUTO_SMOOTHING))
        if "anti_regression" in obj:
            anti[c] = ANTI_REGRESSIONS.index(_string(obj["anti_regression"], ctx, "anti_regression",
                                                     ANTI_REGRESSION))
        if "pre" in obj:
            pre[c] = _extrapolation(obj["pre"], ctx, "pre")
        if "post" in obj:
            post[c] = _extrapolation(obj["post"], ctx, "post")
        ex: dict[str, Any] = {}
        for name in ("unit", "rotation_order"):
            if name in obj:
                ex[name] = _string(obj[name], ctx, name)
        if "meta" in obj:
            ex["meta"] = _meta(obj["meta"], ctx)
        if ex:
            extras[c] = ex
    t, v = cols["t"], cols["v"]
    bez = columns.INTERP_CODE["bezier"]
    ac = columns.TANGENT_CODE["auto_clamped"]
    table = KeyTable(
        key_offsets=ko, t=t, v=v, vin=v,
        interp=cols.get("interp", np.full(K, bez, np.int8)),
        m_in=cols.get("m_in", np.full(K, ac, np.int8)), m_out=cols.get("m_out", np.full(K, ac, np.int8)),
        hin=cols.get("in", np.full((K, 2), np.nan)), hout=cols.get("out", np.full((K, 2), np.nan)),
        weighted=weighted, smoothing=smoothing, anti_regression=anti, pre=tuple(pre), post=tuple(post),
        frames_per_unit=np.full(C, float(fpu)))
    return table, extras


_NO_EXTRAS: dict[str, Any] = {}


@contextlib.contextmanager
def _gc_paused() -> Iterator[None]:
    """Pause Python's cyclic garbage collector while a document is built: it makes hundreds of
    thousands of small objects (JSON values, keys) that hold no cycles, and the collector's
    repeated passes over them cost a quarter of the load time of a large clip."""
    was = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was:
            gc.enable()


def loads(text: str | bytes, *, file: str | None = None) -> Clip:
    """Parse and validate a motioncurves document from a string (or UTF-8 bytes).

    Parameters
    ----------
    text : str or bytes
        The JSON text.
    file : str, optional
        The file name the errors name.

    Returns
    -------
    Clip
        The clip.

    Notes
    -----
    Invalid JSON and invalid documents raise :class:`~motioncurves.errors.FormatError` with the
    line and column, or the channel, key and field (:func:`clip_from_dict`).

    References
    ----------
    .. [1] motioncurves file format, ``docs/format.md`` and the JSON Schema
       ``motioncurves/schema/motioncurves-1.schema.json``.
    .. [2] Bray, T. (ed.), "The JavaScript Object Notation (JSON) Data Interchange Format",
       RFC 8259, 2017, https://www.rfc-editor.org/rfc/rfc8259

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import format as fmt
    >>> clip = mc.Clip({"ball.tz": mc.Curve([mc.Key(0, 0.0), mc.Key(12, 1.0)])})
    >>> fmt.loads(fmt.dumps(clip))
    Clip(1 channels, fps=24, time_unit='frame')
    """
    with _gc_paused():
        return _loads(text, file)


def _loads(text: str | bytes, file: str | None) -> Clip:
    if isinstance(text, (bytes, bytearray)):
        raw = bytes(text)
        try:
            text = raw.decode("utf-8")
        except UnicodeDecodeError as e:
            raise FormatError(f"not UTF-8 text (byte {e.start} is 0x{raw[e.start]:02x})", file=file) from None
    if not text.strip():
        raise FormatError("the document is empty", file=file)
    try:
        data = json.loads(text)
    except json.JSONDecodeError as e:
        raise FormatError(f"not valid JSON: {e.msg.removesuffix(' at')} at line {e.lineno}, column {e.colno}",
                          file=file) from None
    except RecursionError:
        raise FormatError("not valid JSON: nested too deeply", file=file) from None
    except ValueError as e:  # an integer of more digits than Python converts (sys.get_int_max_str_digits)
        raise FormatError(f"not valid JSON: {str(e).split(';')[0]}", file=file) from None
    return clip_from_dict(data, file=file)


def load(path: str | os.PathLike[str]) -> Clip:
    """Read and validate a motioncurves file.

    Parameters
    ----------
    path : str or os.PathLike
        The ``.json`` file.

    Returns
    -------
    Clip
        The clip.

    Notes
    -----
    A file that cannot be read, is not JSON or is not a valid document raises
    :class:`~motioncurves.errors.FormatError` naming the file and the place
    (:func:`clip_from_dict`). ``motioncurves.load`` is this function; other formats are read by
    :func:`motioncurves.io.read_any`.

    References
    ----------
    .. [1] motioncurves file format, ``docs/format.md`` and the JSON Schema
       ``motioncurves/schema/motioncurves-1.schema.json``.
    .. [2] Bray, T. (ed.), "The JavaScript Object Notation (JSON) Data Interchange Format",
       RFC 8259, 2017, https://www.rfc-editor.org/rfc/rfc8259

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import format as fmt
    >>> clip = mc.Clip({"ball.tz": mc.Curve([mc.Key(0, 0.0), mc.Key(12, 1.0)])})
    >>> fmt.save(clip, "ball.json")
    >>> fmt.load("ball.json")
    Clip(1 channels, fps=24, time_unit='frame')
    """
    return loads(read_file_bytes(path), file=str(path))


def require_file(path: str | os.PathLike[str]) -> Path:
    """The path, if it names an existing file; else a FormatError naming it (for readers that hand
    the path to another library): :class:`~motioncurves.errors.MissingFile`, a ``FileNotFoundError``
    too, when it does not exist."""
    p = Path(path)
    if not p.exists():
        raise MissingFile(file=str(p))  # a FileNotFoundError too
    if p.is_dir():
        raise FormatError("is a directory, not a file", file=str(p))
    return p


def read_file_bytes(path: str | os.PathLike[str]) -> bytes:
    """A file's bytes, or a FormatError naming the file (for every reader)."""
    p = require_file(path)
    try:
        return p.read_bytes()
    except OSError as e:
        raise FormatError(f"cannot read: {e.strerror or e}", file=str(p)) from None


# -------------------------------------------------------------------------------------------------
# writing
# -------------------------------------------------------------------------------------------------


def extrapolation_to_json(e: Extrapolation) -> Any:
    """An extrapolation as the file writes it (a mode name, or an object with its parameters)."""
    if e.slope is None and e.count is None and e.beyond == "constant" and e.seam == "near":
        return e.mode
    out: dict[str, Any] = {"mode": e.mode}
    if e.slope is not None:
        out["slope"] = e.slope
    if e.count is not None:
        out["count"] = e.count
    if e.beyond != "constant":
        out["beyond"] = e.beyond
    if e.seam != "near":
        out["seam"] = e.seam
    return out


def _key_to_json(k: Key, hin: Any, hout: Any) -> dict[str, Any]:
    d: dict[str, Any] = {"t": k.t, "v": k.v}
    if k.v_in is not None:
        d["v_in"] = k.v_in
    d["interp"] = k.interp
    d["tangent"] = k.tangent[0] if k.tangent[0] == k.tangent[1] else list(k.tangent)
    d["in"] = [float(hin[0]), float(hin[1])]
    d["out"] = [float(hout[0]), float(hout[1])]
    if k.interp in EASING_INTERPS:
        d["easing"] = k.easing
    elif k.easing != "auto":
        d["easing"] = k.easing
    for name, default in (("back", DEFAULT_BACK), ("amplitude", DEFAULT_AMPLITUDE), ("period", DEFAULT_PERIOD),
                          ("tension", 0.0), ("continuity", 0.0), ("bias", 0.0)):
        val = getattr(k, name)
        if val != default:
            d[name] = val
    if k.meta is not None:
        d["meta"] = dict(k.meta)
    return d


def _channel_to_json(ch: Any, keys: Any = None) -> dict[str, Any]:
    """A channel's object in the document (``keys``: its keys' JSON already made, if given)."""
    if isinstance(ch, Curve):
        if keys is None:
            hin, hout = ch.handles
            keys = [_key_to_json(k, hin[i], hout[i]) for i, k in enumerate(ch.keys)]
        d: dict[str, Any] = {"keys": keys}
        if not ch.weighted:
            d["weighted"] = False
        if ch.auto_smoothing != "continuous_acceleration":
            d["auto_smoothing"] = ch.auto_smoothing
        if ch.anti_regression != "contain":
            d["anti_regression"] = ch.anti_regression
        if ch.unit is not None:
            d["unit"] = ch.unit
        if ch.rotation_order is not None:
            d["rotation_order"] = ch.rotation_order
        if ch.inner_loop is not None:
            d["inner_loop"] = ch.inner_loop.to_dict()
    elif isinstance(ch, QuaternionCurve):
        qkeys = []
        for k in ch.keys:
            kd: dict[str, Any] = {"t": k.t, "q": list(k.q), "interp": k.interp}
            if k.in_tangent is not None:
                kd["in"] = list(k.in_tangent)
            if k.out_tangent is not None:
                kd["out"] = list(k.out_tangent)
            if k.meta is not None:
                kd["meta"] = dict(k.meta)
            qkeys.append(kd)
        d = {"quaternion": {"keys": qkeys}}
    else:  # B-spline
        d = {"bspline": {"degree": int(ch.degree), "knots": [float(x) for x in ch.knots],
                         "control": [float(x) for x in ch.control]}}
        if getattr(ch, "unit", None) is not None:
            d["unit"] = ch.unit
    for side in ("pre", "post"):
        e = getattr(ch, side)
        if e is not _HOLD and e != _HOLD:
            d[side] = extrapolation_to_json(e)
    if getattr(ch, "meta", None) is not None:
        d["meta"] = dict(ch.meta)
    return d


_HOLD = Extrapolation()


def clip_to_dict(clip: Clip) -> dict[str, Any]:
    """The document for a clip, as a dict ready for ``json.dumps``.

    Parameters
    ----------
    clip : Clip
        The clip.

    Returns
    -------
    dict
        The document: ``motioncurves`` (the format version), ``fps``, ``time_unit``,
        ``channels`` (and ``meta``), with every key's resolved handles written.

    Notes
    -----
    Handles are written resolved, also for automatic modes, so that a reader that does not
    recompute them (a script, another tool) draws the same curve; motioncurves recomputes
    automatic handles on reading, so the document stays editable by mode.

    References
    ----------
    .. [1] motioncurves file format, ``docs/format.md`` and the JSON Schema
       ``motioncurves/schema/motioncurves-1.schema.json``.
    .. [2] Bray, T. (ed.), "The JavaScript Object Notation (JSON) Data Interchange Format",
       RFC 8259, 2017, https://www.rfc-editor.org/rfc/rfc8259

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import format as fmt
    >>> clip = mc.Clip({"ball.tz": mc.Curve([mc.Key(0, 0.0), mc.Key(12, 1.0)])})
    >>> doc = fmt.clip_to_dict(clip)
    >>> list(doc), doc["channels"]["ball.tz"]["keys"][0]["out"]
    (['motioncurves', 'fps', 'time_unit', 'channels'], [4.0, 0.0])
    """
    d = _top(clip)
    d["channels"] = {name: _channel_to_json(ch) for name, ch in clip.channels.items()}
    return d


def _top(clip: Clip) -> dict[str, Any]:
    d: dict[str, Any] = {"motioncurves": VERSION, "fps": clip.fps, "time_unit": clip.time_unit}
    if clip.meta is not None:
        d["meta"] = dict(clip.meta)
    return d


class _RawJSON:
    """JSON text already written (the keys of a channel, the channels), put in place by _pretty."""

    __slots__ = ("text",)

    def __init__(self, text: str) -> None:
        self.text = text


def _pretty(obj: Any, depth: int, inline_at: int) -> str:
    """JSON with one line per key (objects and lists deeper than ``inline_at`` stay inline)."""
    if obj.__class__ is _RawJSON:
        return obj.text  # type: ignore[no-any-return]
    pad = " " * (depth + 1)
    end = " " * depth
    if isinstance(obj, dict) and obj and depth < inline_at:
        items = [f"{pad}{json.dumps(k)}: {_pretty(v, depth + 1, inline_at)}" for k, v in obj.items()]
        return "{\n" + ",\n".join(items) + "\n" + end + "}"
    if isinstance(obj, list) and obj and depth <= inline_at and isinstance(obj[0], dict):
        items = [pad + _pretty(v, depth + 1, inline_at) for v in obj]
        return "[\n" + ",\n".join(items) + "\n" + end + "]"
    return json.dumps(obj, allow_nan=False)


def dumps(clip: Clip) -> str:
    """The document as JSON text: readable, one key per line, floats written exactly.

    Parameters
    ----------
    clip : Clip
        The clip.

    Returns
    -------
    str
        The JSON text, ending with a newline.

    Notes
    -----
    Floats are written as ``repr`` (the shortest text that reads back to the same float64), so a
    save and load round trip is exact; each key is one line, so files diff well under version
    control. The keys of curves backed by a key table (a loaded clip's, a reader's) are written
    from the columns, one formatted line per key for the whole table: the same text as the
    key-by-key writer (floats as ``repr``, which is what ``json.dumps`` writes).

    References
    ----------
    .. [1] motioncurves file format, ``docs/format.md``.
    .. [2] Steele, G. L. and J. L. White, "How to print floating-point numbers accurately",
       *PLDI '90*, pp. 112-126, 1990 (shortest round-trip output).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import format as fmt
    >>> clip = mc.Clip({"ball.tz": mc.Curve([mc.Key(0, 0.0), mc.Key(12, 0.1)])})
    >>> text = fmt.dumps(clip)
    >>> text.splitlines()[1], fmt.loads(text)["ball.tz"].keys[1].v == 0.1
    (' "motioncurves": 1,', True)
    """
    with _gc_paused():  # hundreds of thousands of strings and tuples, no cycles
        _compile_in_bulk(clip)
        lines_of: dict[int, list[str] | None] = {}
        items = []
        for name, ch in clip.channels.items():
            raw = _keys_text(ch, lines_of) if isinstance(ch, Curve) else None
            if raw is not None:
                d = _channel_to_json(ch, _RawJSON(raw))
                text = "{\n   \"keys\": " + raw + "\n  }" if len(d) == 1 else _pretty(d, 2, 4)
            else:
                text = _pretty(_channel_to_json(ch), 2, 4)
            items.append("  " + _quote(name) + ": " + text)
    doc = _top(clip)
    doc["channels"] = _RawJSON("{\n" + ",\n".join(items) + "\n }" if items else "{}")
    return _pretty(doc, 0, 4) + "\n"


def _compile_in_bulk(clip: Clip) -> None:
    """Resolve and compile the keyed curves that have no bulk result yet (a clip built from
    :class:`~motioncurves.curve.Curve` objects) all together, as the clip's first sample does,
    so that their keys are written from one key table rather than channel by channel. A clip
    whose curves cannot be compiled together is written key by key (the per-channel writer
    reports nothing the bulk one would not)."""
    if any(isinstance(ch, Curve) and ch.inner_loop is None and "_bulk" not in ch.__dict__
           for ch in clip.channels.values()):
        try:
            clip.table  # noqa: B018 - compiles every keyed curve in bulk and keeps the result on it
        except (FormatError, ValueError, OverflowError):
            pass


_quote = json.encoder.encode_basestring_ascii  # what json.dumps writes for a string
_KEY_LINE = '{"t": %r, "v": %r, "interp": %s, "tangent": %s, "in": [%r, %r], "out": [%r, %r]}'


def _keys_text(ch: Curve, lines_of: dict[int, list[str] | None]) -> str | None:
    """The "keys" list of a table-backed curve as text, or None (the key-by-key writer serves)."""
    bulk = ch.__dict__.get("_bulk")
    if bulk is None or ch.inner_loop is not None:
        return None
    table, row = bulk.table, bulk.row
    key = id(bulk.hin)
    if key not in lines_of:
        lines_of[key] = _key_lines(table, bulk.hin, bulk.hout)
    lines = lines_of[key]
    if lines is None:
        return None
    a, b = int(table.key_offsets[row]), int(table.key_offsets[row + 1])
    return "[\n    " + ",\n    ".join(lines[a:b]) + "\n   ]"


def _key_lines(table: Any, hin: np.ndarray, hout: np.ndarray) -> list[str] | None:
    """One JSON line per key of a key table (None if some key needs the key-by-key writer: a
    dual value, easing parameters, key meta, a handle that is not finite)."""
    if table.dual is not None or table.easing is not None or table.params is not None or table.key_meta is not None:
        return None
    if (table.interp >= len(INTERPS) - len(EASING_INTERPS)).any():
        return None  # easing keys write their easing
    if not (np.isfinite(hin).all() and np.isfinite(hout).all()):
        return None
    interp = np.array([json.dumps(x) for x in INTERPS], dtype=object)[table.interp].tolist()
    nt = len(TANGENTS)
    pair = np.array([json.dumps(a if a == b else [a, b]) for a in TANGENTS for b in TANGENTS], dtype=object)
    tangent = pair[table.m_in.astype(np.int64) * nt + table.m_out].tolist()
    return list(map(_KEY_LINE.__mod__, zip(table.t.tolist(), table.v.tolist(), interp, tangent,
                                            hin[:, 0].tolist(), hin[:, 1].tolist(), hout[:, 0].tolist(),
                                            hout[:, 1].tolist(), strict=True)))


#: suffixes of the temporary files atomic writes use (``.tmp``; USD's binary export needs ``.usdc``)
TEMPORARY_SUFFIXES = (".tmp", ".usdc")


def refuse_special_target(path: str | os.PathLike[str]) -> None:
    """Refuse to write ``path`` by rename when it exists and is not a regular file.

    An atomic write replaces the target with a new file: a device (``/dev/full``, a terminal), a
    named pipe or a socket would become a plain file, and a folder cannot be replaced. Links are
    followed (``/dev/stdout`` is a link to a device). A path that does not exist is fine.

    Parameters
    ----------
    path : str or os.PathLike
        The file an atomic write is about to replace.

    Raises
    ------
    FormatError
        ``PATH: is not a regular file (a device or pipe): ...`` or ``PATH: is a folder, ...``.
    """
    import stat

    try:
        mode = os.stat(path).st_mode
    except (OSError, ValueError):
        return  # absent (or unreadable: the write itself says why)
    if stat.S_ISREG(mode):
        return
    if stat.S_ISDIR(mode):
        raise FormatError("is a folder, not a file: give the output a file name", file=str(path))
    raise FormatError("is not a regular file (a device or pipe): motioncurves writes its output by replacing "
                      "the file, which would turn it into a plain file; give a file name", file=str(path))


def temporary_for(path: str | os.PathLike[str], suffix: str = ".tmp") -> tuple[int, str]:
    """A new temporary file beside ``path`` for an atomic write: ``(fd, name)``.

    Its name is ``.NAME.XXXXXXXX<suffix>`` in the same folder (so the final rename stays on one
    file system); :func:`stale_temporaries` finds the ones a killed process left behind. A
    ``path`` that exists and is not a regular file (a device, a pipe, a folder) is refused
    (:func:`refuse_special_target`, a :class:`~motioncurves.errors.FormatError`).
    """
    refuse_special_target(path)
    p = Path(path)
    folder = p.parent if str(p.parent) else Path(".")
    return tempfile.mkstemp(prefix=f".{p.name}.", suffix=suffix, dir=folder)


def stale_temporaries(path: str | os.PathLike[str]) -> list[Path]:
    """Temporary files of atomic writes to ``path`` that still exist.

    A write removes its temporary file on any error it can see; only a process killed outright
    (SIGKILL, power loss) between creating and renaming it leaves one. Callers that own ``path``
    (a batch run, before and after its jobs) remove them.
    """
    import glob as _glob

    p = Path(path)
    folder = p.parent if str(p.parent) else Path(".")
    stem = _glob.escape(f".{p.name}.")
    # mkstemp's random part is 8 characters of [a-z0-9_]
    return sorted(q for suffix in TEMPORARY_SUFFIXES for q in folder.glob(f"{stem}{'[a-z0-9_]' * 8}{suffix}")
                  if q.is_file())


def settle_temporary(tmp: str | os.PathLike[str], target: str | os.PathLike[str]) -> None:
    """Give a temporary about to replace ``target`` the file's owner, group and mode (where
    permitted), or for a new file the usual mode, 0666 less the umask, rather than mkstemp's
    private 0600. Every atomic writer calls this before its rename; a target that has become a
    device, pipe or folder meanwhile is refused (:func:`refuse_special_target`)."""
    refuse_special_target(target)
    try:
        old: os.stat_result | None = os.stat(target)
    except OSError:
        old = None
    if old is not None and hasattr(os, "chown"):
        # owner and group first: a chown by a non-root user clears the set-id bits, which the
        # chmod below puts back
        try:
            os.chown(tmp, old.st_uid, old.st_gid)
        except OSError:
            try:
                os.chown(tmp, -1, old.st_gid)  # not the owner, but the group where allowed
            except OSError:
                pass
    try:
        if old is not None:
            os.chmod(tmp, old.st_mode & 0o7777)
        else:
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(tmp, 0o666 & ~umask)
    except OSError:
        pass


def write_atomic(path: str | os.PathLike[str], data: str | bytes) -> None:
    """Write ``data`` to ``path`` via a temporary file in the same folder and a rename.

    An existing file keeps its mode and, where the user may set them, its owner and group (the
    owner is kept only by a user allowed to give files away, root; the group whenever the user
    belongs to it). A new file gets the usual mode, 0666 less the umask.

    Notes
    -----
    The rename makes the result a new file: other hard links to the old one keep the old content
    (``st_nlink > 1`` before the write tells a caller so).
    """
    p = Path(path)
    raw = data.encode("utf-8") if isinstance(data, str) else data
    fd, tmp = temporary_for(p)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(raw)
            f.flush()
            os.fsync(f.fileno())
        settle_temporary(tmp, p)
        os.replace(tmp, p)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def save(clip: Clip, path: str | os.PathLike[str]) -> None:
    """Save a clip to a motioncurves file, atomically.

    Parameters
    ----------
    clip : Clip
        The clip.
    path : str or os.PathLike
        The file to write.

    Raises
    ------
    FormatError
        When the file cannot be written (the message names it).

    Notes
    -----
    The document is serialised completely first, then written to a temporary file beside the
    target and renamed over it (``os.replace``), so the existing file is untouched on any
    failure and a reader never sees half a file.

    References
    ----------
    .. [1] motioncurves file format, ``docs/format.md`` and the JSON Schema
       ``motioncurves/schema/motioncurves-1.schema.json``.
    .. [2] Bray, T. (ed.), "The JavaScript Object Notation (JSON) Data Interchange Format",
       RFC 8259, 2017, https://www.rfc-editor.org/rfc/rfc8259

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import format as fmt
    >>> clip = mc.Clip({"ball.tz": mc.Curve([mc.Key(0, 0.0), mc.Key(12, 1.0)])})
    >>> fmt.save(clip, "ball.json")
    >>> fmt.load("ball.json").names
    ('ball.tz',)
    """
    text = dumps(clip)  # serialise fully before touching the disk
    try:
        write_atomic(path, text)
    except OSError as e:
        raise FormatError(f"cannot write: {e.strerror or e}", file=str(path)) from None
